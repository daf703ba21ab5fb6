// ik_test_types.hpp: the run-time path's NewmarkBeta IK on the test chain.
#include "ik_test_types.hpp"

template class predik::PredictiveIK<predik_test::Chain6, predik::NewmarkBeta<double>, predik::ActiveSetSolver<double>>;
