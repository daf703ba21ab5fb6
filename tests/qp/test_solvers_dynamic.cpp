// test_solvers.hpp: the solver with run-time sizes.
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double>;
