// test_solvers.hpp: the fixed sizes of the static B-spline IKs with limit kinds (test_ik_static_limits):
// position, velocity and acceleration rows with the task rows (60, 192), or the task rows alone (60, 48).
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 60, 192>;
template class predik::ActiveSetSolver<double, 60, 48>;
