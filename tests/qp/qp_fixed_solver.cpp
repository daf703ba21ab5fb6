// The fixed-size solver shared by the QP test programs (qp_fixed_solver.hpp).
#include "qp_fixed_solver.hpp"

template class predik::ActiveSetSolver<double, 13, 6>;
