// test_ik_static_limits: compare() and the static IK of Newmark with limit_kinds<kVelAcc>, slack form.
#include "ik_static_limits_compare_impl.hpp"

template class predik::PredictiveIK<predik_test::Chain6, predik::NewmarkBeta<double>, predik::DefaultSolver,
                                    predik::LimitKinds<predik_test::PoseSet, predik_test::kVelAcc>>;
template predik_test::Worst predik_test::compare<predik_test::kVelAcc, false>(const predik::NewmarkBeta<double>&, int,
                                                                              bool);
