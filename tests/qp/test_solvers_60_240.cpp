// test_solvers.hpp: ActiveSetSolver<double, 60, 240> (one fixed size per file).
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 60, 240>;
