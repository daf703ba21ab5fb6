// libpredik: the dense active-set QP solver with run-time sizes.
#include "predik/qp/active_set.hpp"

template class predik::ActiveSetSolver<double>;
