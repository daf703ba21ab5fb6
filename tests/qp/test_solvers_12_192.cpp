// test_solvers.hpp: ActiveSetSolver<double, 12, 192> (one fixed size per file).
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 12, 192>;
