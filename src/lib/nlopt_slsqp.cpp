// libpredik: the NLopt SLSQP backend with run-time sizes.
#include "predik/qp/nlopt_slsqp.hpp"

template class predik::NloptSlsqpSolver<double>;
