// test_solvers.hpp: the fixed sizes of the static B-spline IK tests (8 instants and 2 blocks of a
// 6-joint chain: 12 coefficients slack-eliminated, 60 with the slacks of the pose task).
#include "test_solvers.hpp"

template class predik::ActiveSetSolver<double, 12, 192>;
template class predik::ActiveSetSolver<double, 60, 240>;
