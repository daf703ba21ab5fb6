// ik_test_types.hpp: the run-time path's Euler IK on the test chain.
#include "ik_test_types.hpp"

template class predik::PredictiveIK<predik_test::Chain6, predik::Euler<double>, predik::ActiveSetSolver<double>>;
