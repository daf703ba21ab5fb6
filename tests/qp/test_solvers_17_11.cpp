// test_solvers.hpp: ActiveSetSolver<double, 17, 11> (one fixed size per file).
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 17, 11>;
