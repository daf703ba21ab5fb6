// test_solvers.hpp: ActiveSetSolver<double, 6, 1> (one fixed size per file).
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 6, 1>;
