// test_solvers.hpp: the fixed sizes of the static B-spline IKs with limit kinds (test_ik_static_limits):
// velocity and acceleration rows with the task rows (60, 144), or slack-eliminated (12, 96).
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 60, 144>;
template class predik::ActiveSetSolver<double, 12, 96>;
