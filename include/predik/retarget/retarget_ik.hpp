#pragma once
/// \file
/// The retargeting driver's options, its result, and the predictive IK it
/// builds for one method (detail::make_retarget_ik, with the task reference
/// read from the resampled motion). retarget() itself, the metrics and the
/// CSV writers are in driver.hpp, which includes this header; a file that only
/// builds the driver's IK includes this one, which defines no non-template
/// function that instantiates every method's IK.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "predik/ik/predictive_ik.hpp"
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/retarget/joint_selection.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/trajectory/trajectory.hpp"

namespace predik {

enum class RetargetMethod { standard, newmark, bspline };
enum class RetargetTasks { position, pose };
/// The QP's variables: the joints on the task frames' root paths (the others
/// cannot move a task frame), every joint, or the joints named in
/// RetargetOptions::joints. Joints that are not variables hold the initial posture.
enum class RetargetJoints { task_paths, all, listed };

inline const char* to_string(RetargetMethod m) {
  switch (m) {
    case RetargetMethod::standard:
      return "standard";
    case RetargetMethod::newmark:
      return "newmark";
    case RetargetMethod::bspline:
      return "bspline";
  }
  return "?";
}

/// "standard", "newmark" or "bspline"; throws std::invalid_argument naming the value.
inline RetargetMethod parse_retarget_method(const std::string& s) {
  for (RetargetMethod m : {RetargetMethod::standard, RetargetMethod::newmark, RetargetMethod::bspline})
    if (s == to_string(m)) return m;
  throw std::invalid_argument("unknown method '" + s + "' (expected standard, newmark or bspline)");
}

inline RetargetTasks parse_retarget_tasks(const std::string& s) {
  if (s == "position") return RetargetTasks::position;
  if (s == "pose") return RetargetTasks::pose;
  throw std::invalid_argument("unknown task kind '" + s + "' (expected position or pose)");
}

struct RetargetOptions {
  RetargetMethod method = RetargetMethod::newmark;
  RetargetTasks tasks = RetargetTasks::pose;
  double dt = 0.005;             ///< IK time step (s); the targets are resampled to it
  double gain = 10.0;            ///< K of the error dynamics (1/s)
  double slack_weight = 1000.0;  ///< lambda of the position rows
  /// Orientation rows get lambda L^2 (L in m): an error of 1 rad costs as much
  /// as one of L metres, so wrist and shoulder joints are filtered alike.
  double orientation_length = 0.3;
  bool eliminate_slack = true;             ///< substitute the slack into the cost (same minimizer, smaller QP)
  double velocity_weight = 1e-3;           ///< Q_qdot = w I
  double acceleration_weight = 1e-2;       ///< Q_qddot = w I (0 for the standard IK, which has no acceleration term)
  double posture_weight = 0.0;             ///< Q_q = w I, towards the initial posture
  double beta = 0.5, gamma = 11.0 / 12.0;  ///< Newmark-beta
  double knot_spacing = 0.02;              ///< B-spline h (N_B = 5 bases, N = 8 predicted steps)
  /// Acceleration limit for every joint (rad/s^2) when the model has none; inf: none.
  double acceleration_limit = std::numeric_limits<double>::infinity();
  double pre_roll = 3.0;  ///< s
  bool progress = false;  ///< percentage on stderr
  /// Task kind and weight of one target frame (a multiplier of its rows'
  /// slack weights); frames not listed get `tasks` and weight 1.
  struct FrameTask {
    std::string frame;
    RetargetTasks tasks = RetargetTasks::pose;
    double weight = 1.0;
  };
  std::vector<FrameTask> frame_tasks;
  RetargetJoints joint_selection = RetargetJoints::task_paths;
  std::vector<std::string> joints;  ///< for RetargetJoints::listed: joint names
  /// A step whose QP is not optimal brakes every joint towards rest within its
  /// acceleration limit, or within this deceleration (rad/s^2) where the joint has none.
  double failure_deceleration = 10.0;
  std::string failure_dir;       ///< where the failed QPs go as `predik qp` JSON ("" : not written)
  int failure_files = 20;        ///< at most this many QP files and warning lines per run
  bool failure_warnings = true;  ///< one line on stderr per failed step (up to failure_files)
  /// Steps (0-based) whose QP result is discarded as if the solver had stopped
  /// at max_iterations: the fallback runs there (tests and what-if studies).
  std::vector<std::size_t> forced_failures;
};

/// Relative tolerance of the limit checks: a sample violates a limit L when it is
/// beyond it by more than tol (1 + |L|). 10x the QP solver's feasibility
/// tolerance (1e-9 (1 + |bound|)), because the QP bounds its own variables: for
/// Newmark the joint accelerations, whose bound for a velocity limit carries a
/// 1 / (gamma dt) factor, so a velocity excess the solver accepts reaches a few
/// 1e-9 rad/s at limits of about 3 rad/s.
inline constexpr double retarget_limit_tolerance = 1e-8;

/// A step whose QP did not reach `optimal`.
struct RetargetFailure {
  double t = 0;  ///< start of the step (s)
  QpStatus status = QpStatus::invalid_input;
  std::string qp_file;  ///< the QP as `predik qp` JSON, "" if not written
  /// The state followed the previous step's predicted trajectory (B-spline), else the joints braked.
  bool followed_prediction = false;
};

/// The joint trajectory of one run: row k is the state at t[k] (row 0: initial state).
struct RetargetResult {
  RetargetMethod method = RetargetMethod::newmark;
  std::vector<std::string> joint_names;  ///< every joint of the robot (the columns of q, dq, ddq)
  std::vector<std::string> qp_joints;    ///< the joints that were QP variables (the others held still)
  std::vector<std::string> frames;       ///< task frames, in target order
  std::vector<double> t;
  Eigen::MatrixXd q, dq, ddq;        ///< (steps + 1) x nv
  Eigen::MatrixXd position_error;    ///< (steps + 1) x frames, |p_target - p| (m)
  Eigen::MatrixXd rotation_error;    ///< (steps + 1) x frames, angle of R_target R^T (rad)
  std::vector<double> step_seconds;  ///< wall time of each IK step
  int failed_steps = 0;
  std::optional<QpStatus> first_failure;
  std::vector<RetargetFailure> failures;                             ///< every failed step, in order
  Eigen::VectorXd lower, upper, velocity_limit, acceleration_limit;  ///< limits used
  std::string initial_posture;                                       ///< how the initial posture was chosen
};

namespace detail {

/// A task reference read from the resampled motion: the sample nearest t
/// (t is on the grid up to rounding); before the first / after the last
/// sample the pose is held with zero velocity. Does not allocate.
struct ResampledReference {
  const ResampledMotion* motion = nullptr;
  std::size_t frame = 0;
  bool hold = false;  ///< always the first sample, at rest (pre-roll)

  void operator()(const double& t, TaskReference<double>& out) const {
    const auto& m = *motion;
    const double x = (t - m.t.front()) / m.dt;
    const double last = static_cast<double>(m.t.size() - 1);
    std::size_t k = 0;
    bool at_rest = hold;
    if (!hold) {
      if (x < -0.5)
        at_rest = true;
      else if (x > last + 0.5)
        k = m.t.size() - 1, at_rest = true;
      else
        k = static_cast<std::size_t>(std::clamp(std::round(x), 0.0, last));
    }
    const TargetSample& s = m.samples[k][frame];
    out.pose.R = s.q.toRotationMatrix();
    out.pose.p = s.p;
    if (at_rest) {
      out.velocity.setZero();
    } else {
      out.velocity.head<3>() = s.omega;
      out.velocity.tail<3>() = s.v;
    }
  }
};

/// The angle of the rotation between a and b, in [0, pi].
inline double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return predik::rotation_angle(Eigen::Matrix3d(a * b.transpose()));
}

template <class Param>
using RetargetIK = PredictiveIK<KinematicTree<double>, Param, ActiveSetSolver<double>>;

template <class Param>
RetargetIK<Param> make_retarget_ik(const KinematicTree<double>& model, const ResampledMotion& targets,
                                   const std::vector<std::size_t>& target_frames, Param param, const RetargetOptions& o,
                                   bool standard, bool hold, const RetargetResult& limits,
                                   const Eigen::VectorXd& posture) {
  std::vector<Task<double>> tasks;
  for (std::size_t f = 0; f < target_frames.size(); ++f) {
    const ResampledReference ref{&targets, target_frames[f], hold};
    const std::string& frame = targets.frames[target_frames[f]];
    RetargetTasks kind = o.tasks;
    double weight = 1.0;
    for (const auto& ft : o.frame_tasks)
      if (ft.frame == frame) kind = ft.tasks, weight = ft.weight;
    tasks.emplace_back(frame, TaskKind::position, ref, o.gain, weight * o.slack_weight);
    if (kind == RetargetTasks::pose)
      tasks.emplace_back(frame, TaskKind::orientation, ref, o.gain,
                         weight * o.slack_weight * o.orientation_length * o.orientation_length);
  }
  const Eigen::Index n = model.nv();
  typename RetargetIK<Param>::Settings s;
  s.eliminate_slack = o.eliminate_slack;
  s.velocity_weight = Eigen::VectorXd::Constant(n, o.velocity_weight);
  s.acceleration_weight = Eigen::VectorXd::Constant(n, standard ? 0.0 : o.acceleration_weight);
  s.posture_weight = Eigen::VectorXd::Constant(n, o.posture_weight);
  s.posture = posture;
  s.position_lower = limits.lower;
  s.position_upper = limits.upper;
  s.velocity_limit = limits.velocity_limit;
  s.acceleration_limit = limits.acceleration_limit;
  return RetargetIK<Param>(model, std::move(param), std::move(tasks), s);
}

}  // namespace detail

}  // namespace predik
