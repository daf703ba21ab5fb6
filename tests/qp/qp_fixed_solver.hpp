#pragma once
// ActiveSetSolver<double, 13, 6> (the IK's Newmark QP on a 7-joint arm with a 6-D pose task) is
// compiled once, in qp_fixed_solver.cpp, for the test programs that include this header.
#include "predik/qp/active_set.hpp"

extern template class predik::ActiveSetSolver<double, 13, 6>;
