#pragma once
// Shared by the static-path test files: a moving 6-D target for the test chain, the settings, and the
// runs that construct the IKs. Each IK type is compiled once for the whole test program: the runs are
// declared here and defined in ik_static_runs.hpp, which only test_ik_static_one_step.cpp and
// test_ik_static_bspline.cpp include and instantiate; the static IKs of the one-task sets below, which
// test_ik_static_limits.cpp builds too, are compiled once in the library ik_test_types
// (ik_types_static_*.cpp).
#include <cmath>

#include "ik_test_chain.hpp"
#include "predik/ik/predictive_ik.hpp"
#include "predik/ik/settings.hpp"
#include "predik/ik/task_set.hpp"
#include "predik/trajectory/trajectory.hpp"

namespace predik_test {

/// A moving 6-D target around the chain's tool pose at q = 0.2: a 5 cm circle and a slow roll.
struct Circle {
  Transform<double> start;
  void operator()(const double& t, TaskReference<double>& out) const {
    const double w = 2.0, r = 0.05;
    out.pose.p = start.p + Eigen::Vector3d(0, r * std::sin(w * t), r * (std::cos(w * t) - 1));
    out.pose.R = Eigen::AngleAxisd(0.3 * std::sin(t), Eigen::Vector3d::UnitZ()).toRotationMatrix() * start.R;
    out.velocity << 0, 0, 0.3 * std::cos(t), 0, r * w * std::cos(w * t), -r * w * std::sin(w * t);
  }
};

inline Circle circle(const Chain6& chain) {
  return Circle{placement_at(chain, Eigen::VectorXd::Constant(6, 0.2), "tool")};
}

template <class Param>
IkSettings<double, 6> settings_for() {
  IkSettings<double, 6> s;
  s.velocity_weight = 1e-3;
  s.acceleration_weight = 1e-4;
  s.posture_weight = 1e-6;
  s.velocity_limit = 0.8;  // engages on the fast part of the circle
  s.acceleration_limit = 30.0;
  return s;
}

/// The one-task set of the static-path tests, in the slack form and slack-eliminated.
using PoseSet = TaskSet<PoseTask<Circle>>;
using EliminatedPoseSet = SlackEliminated<PoseSet>;

}  // namespace predik_test

namespace predik {
extern template class PredictiveIK<predik_test::Chain6, NewmarkBeta<double>, DefaultSolver, predik_test::PoseSet>;
extern template class PredictiveIK<predik_test::Chain6, NewmarkBeta<double>, DefaultSolver,
                                   predik_test::EliminatedPoseSet>;
extern template class PredictiveIK<predik_test::Chain6, CubicBSpline<5, 8, double>, DefaultSolver,
                                   predik_test::PoseSet>;
extern template class PredictiveIK<predik_test::Chain6, CubicBSpline<5, 8, double>, DefaultSolver,
                                   predik_test::EliminatedPoseSet>;
}  // namespace predik

namespace predik_test {

/// Constructs the static-path IK of `param` on `set` (PoseSet or EliminatedPoseSet) and runs 200 steps
/// from rest at q = 0.2; returns how many advanced. It allocates nothing when the static path does not.
template <class Param, class Set>
int run_static(const Chain6& chain, const Param& param, const Set& set, const IkSettings<double, 6>& s);

/// Constructs (and destroys) the run-time path's Newmark IK on the same task.
void construct_dynamic_newmark(const Chain6& chain, const Circle& c, const IkSettings<double, 6>& s);

/// Runs both paths side by side for `steps` steps; returns the largest state difference.
/// `Eliminated`: both in the slack-eliminated form (the static one by eliminate_slack(tasks(...))).
template <bool Eliminated, class Param>
double static_vs_dynamic(const Param& param, int steps, int& engaged);

}  // namespace predik_test
