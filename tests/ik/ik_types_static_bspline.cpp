// ik_static_common.hpp: the static path's IK of CubicBSpline<5, 8, double> on the one-task set, slack form.
#include "ik_static_common.hpp"

template class predik::PredictiveIK<predik_test::Chain6, predik::CubicBSpline<5, 8, double>, predik::DefaultSolver,
                                    predik_test::PoseSet>;
