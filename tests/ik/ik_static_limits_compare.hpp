#pragma once
// Shared by the files of the test program test_ik_static_limits: the run that compares the static path
// with limit kinds known at compile time (limit_kinds<...>(tasks(...))) with the run-time path and
// with the static path that has rows for every kind. Each instantiation of compare() and its IK type
// is compiled in a file of its own (test_ik_static_limits_*.cpp, which include
// ik_static_limits_compare_impl.hpp); the IK types are declared here, so that the test file's own
// uses of them are not compiled again.
#include "ik_static_common.hpp"
#include "predik/ik/ik.hpp"

namespace predik_test {

inline constexpr unsigned kVelAcc = limit::velocity | limit::acceleration;
inline constexpr unsigned kVelJerk = limit::velocity | limit::jerk;
inline constexpr unsigned kPosVelAcc = limit::position | kVelAcc;

struct Worst {
  double dynamic = 0;  ///< largest state difference with the run-time path
  double all = 0;      ///< with the static path that has rows for every kind
  int engaged = 0;     ///< steps on which the velocity limit was active
};

/// Steps the run-time path and both static paths from the same state (each cold-started), `steps` times.
/// `jerk`: a velocity and a jerk limit instead of the velocity and acceleration limits of settings_for.
template <unsigned Kinds, bool Eliminated, class Param>
Worst compare(const Param& param, int steps, bool jerk);

}  // namespace predik_test

namespace predik {
extern template class PredictiveIK<predik_test::Chain6, CubicBSpline<5, 8, double>, DefaultSolver,
                                   LimitKinds<predik_test::PoseSet, predik_test::kVelAcc>>;
extern template class PredictiveIK<predik_test::Chain6, CubicBSpline<5, 8, double>, DefaultSolver,
                                   LimitKinds<predik_test::EliminatedPoseSet, predik_test::kVelAcc>>;
extern template class PredictiveIK<predik_test::Chain6, CubicBSpline<5, 8, double>, DefaultSolver,
                                   LimitKinds<predik_test::EliminatedPoseSet, predik_test::kVelJerk>>;
extern template class PredictiveIK<predik_test::Chain6, NewmarkBeta<double>, DefaultSolver,
                                   LimitKinds<predik_test::PoseSet, predik_test::kVelAcc>>;
extern template class PredictiveIK<predik_test::Chain6, NewmarkBeta<double>, DefaultSolver,
                                   LimitKinds<predik_test::EliminatedPoseSet, predik_test::kVelAcc>>;
extern template class PredictiveIK<predik_test::Chain6, CubicBSpline<5, 8, double>, DefaultSolver,
                                   LimitKinds<predik_test::PoseSet, predik_test::kPosVelAcc>>;
}  // namespace predik
