// libpredik: the fixed-size active-set solver of a 7-joint arm with one 6-D task in a single-step method
// (Euler, explicit next-step, Newmark): 7 joint variables and 6 slacks, 6 task rows, the limits as bounds.
#include "predik/qp/active_set.hpp"

template class predik::ActiveSetSolver<double, 13, 6>;
