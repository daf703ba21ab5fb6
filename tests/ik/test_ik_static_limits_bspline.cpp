// test_ik_static_limits: compare() and the static IK of the B-spline with limit_kinds<kVelAcc>, slack form.
#include "ik_static_limits_compare_impl.hpp"

template class predik::PredictiveIK<predik_test::Chain6, predik::CubicBSpline<5, 8, double>, predik::DefaultSolver,
                                    predik::LimitKinds<predik_test::PoseSet, predik_test::kVelAcc>>;
template predik_test::Worst predik_test::compare<predik_test::kVelAcc, false>(const predik::CubicBSpline<5, 8, double>&,
                                                                              int, bool);
