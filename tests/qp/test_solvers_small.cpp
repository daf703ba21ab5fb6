// test_solvers.hpp: the small fixed sizes.
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 13, 6>;
template class predik::ActiveSetSolver<double, 12, 6>;
template class predik::ActiveSetSolver<double, 6, 1>;
