// test_solvers.hpp: ActiveSetSolver<double, 60, 48> (one fixed size per file).
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 60, 48>;
