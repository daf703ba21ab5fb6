// ik_test_types.hpp: the run-time path's B-spline IK on the test chain.
#include "ik_test_types.hpp"

template class predik::PredictiveIK<predik_test::Chain6, predik::CubicBSpline<5, 8, double>,
                                    predik::ActiveSetSolver<double>>;
