#pragma once
/// \file
/// Offline motion retargeting (paper Sec. IV-C): each frame of a target motion
/// drives the robot link of the same name through a position or pose task of
/// the predictive IK (`PredictiveIK` over a `KinematicTree<double>`), under the
/// robot's joint position and velocity limits (and acceleration limits, if
/// given), with the standard IK (Euler), Newmark-beta or cubic B-splines.
///
/// Initial posture: the middle of each joint's position range (0 for a joint
/// without limits), then a pre-roll: the standard IK tracks the first target,
/// held still, for `pre_roll` seconds and the result (with zero velocity and
/// acceleration) is the state at the first target time. The pre-roll is not
/// part of the output; every method starts from the same state.
///
/// A target out of reach shows up as tracking error (the task slack absorbs
/// it). A step whose QP is not solved to optimality follows the previous
/// step's predicted trajectory (B-spline: its next instants) while that stays
/// within the limits, else brakes every joint towards rest within its
/// acceleration limit (or `failure_deceleration`); it is counted and listed
/// (`failures`: time, status, fallback, the QP as `predik qp` JSON), prints one
/// warning line, and the run goes on from that state.
///
/// Only the joints on the task frames' root paths are QP variables by default
/// (RetargetOptions::joint_selection); the others hold the initial posture.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "predik/ik/predictive_ik.hpp"
#include "predik/io/qp_json_write.hpp"
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/retarget/joint_selection.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/retarget_ik.hpp"
#include "predik/trajectory/trajectory.hpp"

#include "predik/config.hpp"
// The non-template functions below are defined here for header-only use, and in
// libpredik (src/lib/retarget.cpp) with PREDIK_SEPARATE_COMPILATION (predik/config.hpp).
#if !defined(PREDIK_SEPARATE_COMPILATION) || defined(PREDIK_DEFINE_RETARGET)
#define PREDIK_RETARGET_DEFINITIONS 1
#else
#define PREDIK_RETARGET_DEFINITIONS 0
#endif

namespace predik {
namespace detail {

inline void record_state(const KinematicTree<double>& model, KinematicTreeData<double>& data,
                         const ResampledMotion& targets, const std::vector<std::size_t>& target_frames,
                         const std::vector<std::size_t>& link_frames, RetargetResult& r, std::size_t row,
                         std::size_t sample, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                         const Eigen::VectorXd& ddq) {
  r.q.row(static_cast<Eigen::Index>(row)) = q.transpose();
  r.dq.row(static_cast<Eigen::Index>(row)) = dq.transpose();
  r.ddq.row(static_cast<Eigen::Index>(row)) = ddq.transpose();
  forward_kinematics(model, data, q);
  for (std::size_t f = 0; f < target_frames.size(); ++f) {
    const Transform<double>& X = frame_placement(model, data, link_frames[f]);
    const TargetSample& s = targets.samples[sample][target_frames[f]];
    r.position_error(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(f)) = (s.p - X.p).norm();
    r.rotation_error(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(f)) =
        rotation_angle(s.q.toRotationMatrix(), X.R);
  }
}

/// Runs the main loop of one method from `q0` (at rest) over all samples.
template <class Param>
void run_method(const KinematicTree<double>& model, const ResampledMotion& targets,
                const std::vector<std::size_t>& target_frames, const std::vector<std::size_t>& link_frames, Param param,
                const RetargetOptions& o, const Eigen::VectorXd& q0, RetargetResult& r) {
  const bool standard = o.method == RetargetMethod::standard;
  auto ik = make_retarget_ik(model, targets, target_frames, std::move(param), o, standard, false, r, q0);
  const Eigen::Index n = model.nv();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  ik.reset(targets.t.front(), q0, zero, zero);
  KinematicTreeData<double> data(model);
  const std::size_t steps = targets.t.size() - 1;
  record_state(model, data, targets, target_frames, link_frames, r, 0, 0, q0, zero, zero);
  int last_percent = -1;
  Eigen::VectorXd q_brake(n), dq_brake(n), ddq_brake(n);
  // The last successful step's predicted states at t_0 + j dt, j = 1..P (column j - 1); the next failed
  // step follows column `next` while there is one and it is within the limits.
  constexpr int P = Param::num_instants, B = Param::num_blocks;
  Eigen::MatrixXd pred_q(n, P), pred_dq(n, P), pred_ddq(n, P);
  int next = P;
  const auto tol = [](double limit) { return retarget_limit_tolerance * (1.0 + std::abs(limit)); };
  for (std::size_t k = 0; k < steps; ++k) {
    // The fallback of this step, from the state before it: the previous prediction, else brake towards rest.
    bool follow = false;
    {
      const auto& st = ik.state();
      if (next < P) {
        follow = true;
        for (Eigen::Index i = 0; i < n && follow; ++i) {
          const double q1 = pred_q(i, next), dq1 = pred_dq(i, next), ddq1 = pred_ddq(i, next);
          const double a = r.acceleration_limit[i], jump = (dq1 - st.dq[i]) / o.dt;
          follow = std::isfinite(q1) && std::isfinite(dq1) && std::isfinite(ddq1) &&
                   q1 >= r.lower[i] - tol(r.lower[i]) && q1 <= r.upper[i] + tol(r.upper[i]) &&
                   std::abs(dq1) <= r.velocity_limit[i] + tol(r.velocity_limit[i]) && std::abs(ddq1) <= a + tol(a) &&
                   std::abs(jump) <= a + tol(a);
        }
      }
      if (follow) {
        q_brake = pred_q.col(next);
        dq_brake = pred_dq.col(next);
        ddq_brake = pred_ddq.col(next);
      } else {
        for (Eigen::Index i = 0; i < n; ++i) {
          const double a = std::isfinite(r.acceleration_limit[i]) ? r.acceleration_limit[i] : o.failure_deceleration;
          ddq_brake[i] = std::clamp(-st.dq[i] / o.dt, -a, a);
          dq_brake[i] = st.dq[i] + o.dt * ddq_brake[i];
          q_brake[i] = std::clamp(st.q[i] + o.dt * dq_brake[i], r.lower[i], r.upper[i]);
        }
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto res = ik.step();
    const auto t1 = std::chrono::steady_clock::now();
    if (res.advanced && std::find(o.forced_failures.begin(), o.forced_failures.end(), k) != o.forced_failures.end())
      res.advanced = false, res.status = QpStatus::max_iterations;
    r.step_seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
    if (res.advanced && P > 1) {
      // the prediction of this step, from the state before it (the offsets of its QP)
      const auto& prm = ik.parameterization();
      const auto alpha = ik.alpha();
      for (int j = 0; j < P; ++j) {
        pred_q.col(j) = ik.offsets(Derivative::position).col(j);
        pred_dq.col(j) = ik.offsets(Derivative::velocity).col(j);
        pred_ddq.col(j) = ik.offsets(Derivative::acceleration).col(j);
        for (int b = 0; b < B; ++b) {
          pred_q.col(j) += prm.position.C(j, b) * alpha.segment(b * n, n);
          pred_dq.col(j) += prm.velocity.C(j, b) * alpha.segment(b * n, n);
          pred_ddq.col(j) += prm.acceleration.C(j, b) * alpha.segment(b * n, n);
        }
      }
      next = 1;  // column 0 is the state the step advanced to
    }
    if (!res.advanced) {
      ++r.failed_steps;
      if (!r.first_failure) r.first_failure = res.status;
      next = follow ? next + 1 : P;
      RetargetFailure failure{targets.t[k], res.status, {}, follow};
      const bool report = static_cast<int>(r.failures.size()) < o.failure_files;
      if (report && !o.failure_dir.empty()) {
        failure.qp_file = o.failure_dir + "/failed_qp_" + to_string(o.method) + "_" + std::to_string(k) + ".json";
        write_qp_json(failure.qp_file, ik.problem());
      }
      if (report && o.failure_warnings)
        std::fprintf(stderr, "%spredik retarget: warning: %s step at t = %.4f s: QP %s; %s%s%s\n",
                     o.progress ? "\n" : "", to_string(o.method), targets.t[k],
                     std::string(to_string(res.status)).c_str(),
                     follow ? "following the previous step's prediction" : "braking within the acceleration limits",
                     failure.qp_file.empty() ? "" : ", QP written to ", failure.qp_file.c_str());
      r.failures.push_back(std::move(failure));
      ik.reset(targets.t[k + 1], q_brake, dq_brake, ddq_brake);
    }
    const auto& st = ik.state();
    record_state(model, data, targets, target_frames, link_frames, r, k + 1, k + 1, st.q, st.dq, st.ddq);
    if (o.progress) {
      const int percent = static_cast<int>(100.0 * static_cast<double>(k + 1) / static_cast<double>(steps));
      if (percent / 5 != last_percent / 5 || k + 1 == steps) {
        std::fprintf(stderr, "\rpredik retarget: %-8s %3d%%", to_string(o.method), percent);
        if (k + 1 == steps) std::fprintf(stderr, "\n");
        std::fflush(stderr);
        last_percent = percent;
      }
    }
  }
}

}  // namespace detail

/// Retargets `targets` (resampled at o.dt) onto `model`. Throws
/// std::invalid_argument naming a target frame the robot does not have, or a
/// time step that differs from o.dt.
PREDIK_INLINE RetargetResult retarget(const KinematicTree<double>& model, const ResampledMotion& targets,
                                      const RetargetOptions& o)
#if PREDIK_RETARGET_DEFINITIONS
{
  if (targets.t.size() < 2) throw std::invalid_argument("retarget: fewer than 2 target samples");
  if (model.nv() == 0) throw std::invalid_argument("retarget: the robot has no moving joint");
  if (!(o.pre_roll >= 0 && o.pre_roll / o.dt <= 1e9))
    throw std::invalid_argument("retarget: pre-roll of " + std::to_string(o.pre_roll) + " s at a time step of " +
                                std::to_string(o.dt) + " s is out of range (at most 1e9 steps)");
  if (std::abs(targets.dt - o.dt) > 1e-12 * o.dt)
    throw std::invalid_argument("retarget: targets resampled at " + std::to_string(targets.dt) + " s, the IK steps " +
                                std::to_string(o.dt) + " s");
  RetargetResult r;
  r.method = o.method;
  r.joint_names = model.joint_names();
  std::vector<std::size_t> target_frames, link_frames;
  for (std::size_t f = 0; f < targets.frames.size(); ++f) {
    const std::string& name = targets.frames[f];
    bool found = false;
    for (const auto& link : model.links()) found = found || link.name == name;
    if (!found)
      throw std::invalid_argument("target frame '" + name + "' is not a link of the robot (the CSV's column group '" +
                                  name + ".*' must name a link)");
    target_frames.push_back(f);
    link_frames.push_back(model.frame_index(name));
    r.frames.push_back(name);
  }
  const Eigen::Index n = model.nv();
  r.lower = model.position_lower();
  r.upper = model.position_upper();
  r.velocity_limit = model.velocity_limit();
  r.acceleration_limit = model.acceleration_limit();
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(r.acceleration_limit[i])) r.acceleration_limit[i] = o.acceleration_limit;

  // Initial posture: middle of the limits (0 where a side is unlimited), clamped.
  Eigen::VectorXd q0 = mid_range_posture(model);
  r.initial_posture = "middle of the joint position limits (0 where unlimited), then a " + std::to_string(o.pre_roll) +
                      " s pre-roll of the standard IK onto the first target";

  // Only some joints as QP variables: run on the model with the others fixed at q0, then widen the result.
  if (o.joint_selection != RetargetJoints::all) {
    std::vector<Eigen::Index> keep;
    if (o.joint_selection == RetargetJoints::listed) {
      try {
        keep = named_coordinates(model, o.joints);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("retarget: joint list: ") + e.what());
      }
      if (keep.empty()) throw std::invalid_argument("retarget: joint list: no joint given");
    } else {
      keep = task_path_coordinates(model, link_frames);
      if (keep.empty()) throw std::invalid_argument("retarget: no moving joint moves a target frame");
    }
    if (static_cast<Eigen::Index>(keep.size()) < n) {
      RetargetOptions sub = o;
      sub.joint_selection = RetargetJoints::all;
      const RetargetResult rr = retarget(fix_joints(model, q0, keep), targets, sub);
      RetargetResult full = r;
      full.qp_joints = rr.qp_joints;
      full.t = rr.t;
      full.position_error = rr.position_error;
      full.rotation_error = rr.rotation_error;
      full.step_seconds = rr.step_seconds;
      full.failed_steps = rr.failed_steps;
      full.first_failure = rr.first_failure;
      full.failures = rr.failures;
      full.initial_posture = rr.initial_posture + "; the " +
                             std::to_string(n - static_cast<Eigen::Index>(keep.size())) +
                             " joints that are not QP variables hold the middle of their limits";
      const Eigen::Index rows = rr.q.rows();
      full.q = q0.transpose().replicate(rows, 1);
      full.dq = Eigen::MatrixXd::Zero(rows, n);
      full.ddq = Eigen::MatrixXd::Zero(rows, n);
      for (std::size_t i = 0; i < keep.size(); ++i) {
        const auto c = static_cast<Eigen::Index>(i);
        full.q.col(keep[i]) = rr.q.col(c);
        full.dq.col(keep[i]) = rr.dq.col(c);
        full.ddq.col(keep[i]) = rr.ddq.col(c);
      }
      return full;
    }
  }
  r.qp_joints = r.joint_names;

  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  if (o.pre_roll > 0) {
    RetargetOptions pre = o;
    auto ik = detail::make_retarget_ik(model, targets, target_frames, Euler<>(o.dt), pre, true, true, r, q0);
    ik.reset(targets.t.front(), q0, zero, zero);
    const auto steps = static_cast<std::size_t>(std::ceil(o.pre_roll / o.dt));
    for (std::size_t k = 0; k < steps; ++k) {
      if (!ik.step().advanced) break;
    }
    q0 = ik.state().q;
  }

  const std::size_t rows = targets.t.size();
  r.t = targets.t;
  r.q.resize(static_cast<Eigen::Index>(rows), n);
  r.dq.resize(static_cast<Eigen::Index>(rows), n);
  r.ddq.resize(static_cast<Eigen::Index>(rows), n);
  r.position_error.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(target_frames.size()));
  r.rotation_error.resizeLike(r.position_error);
  r.step_seconds.reserve(rows);
  switch (o.method) {
    case RetargetMethod::standard:
      detail::run_method(model, targets, target_frames, link_frames, Euler<>(o.dt), o, q0, r);
      break;
    case RetargetMethod::newmark:
      detail::run_method(model, targets, target_frames, link_frames, NewmarkBeta<>(o.dt, o.beta, o.gamma), o, q0, r);
      break;
    case RetargetMethod::bspline:
      detail::run_method(model, targets, target_frames, link_frames, CubicBSpline<5, 8>(o.dt, o.knot_spacing), o, q0,
                         r);
      break;
  }
  return r;
}
#else
    ;
#endif

/// Figures of merit of a run (see docs/retargeting.md).
struct RetargetMetrics {
  struct Frame {
    std::string name;
    double position_rms = 0, position_max = 0;  ///< m
    double rotation_rms = 0, rotation_max = 0;  ///< rad
  };
  std::vector<Frame> frames;
  /// Joint acceleration and jerk by finite differences of the joint velocities
  /// (the same yardstick for every method): a_k = (dq_k - dq_{k-1}) / dt.
  double acceleration_rms = 0, acceleration_peak = 0;  ///< rad/s^2
  double jerk_rms = 0, jerk_peak = 0;                  ///< rad/s^3
  double velocity_peak = 0;                            ///< rad/s
  std::size_t acceleration_peak_joint = 0;             ///< where acceleration_peak occurs
  double acceleration_peak_time = 0;                   ///< s
  /// Samples (joint x instant) outside a position / velocity / acceleration
  /// limit L by more than limit_tolerance (1 + |L|); acceleration: the method's own qddot.
  int position_violations = 0, velocity_violations = 0, acceleration_violations = 0;
  int failed_steps = 0;
  double limit_tolerance = 0;  ///< relative tolerance of the limit checks (see compute_metrics)
  double step_mean_us = 0, step_median_us = 0, step_max_us = 0;

  int limit_violations() const { return position_violations + velocity_violations + acceleration_violations; }
};

PREDIK_INLINE RetargetMetrics compute_metrics(const RetargetResult& r, double dt,
                                              double limit_tolerance = retarget_limit_tolerance)
#if PREDIK_RETARGET_DEFINITIONS
{
  RetargetMetrics m;
  m.limit_tolerance = limit_tolerance;
  const Eigen::Index rows = r.q.rows(), n = r.q.cols();
  for (std::size_t f = 0; f < r.frames.size() && rows >= 2; ++f) {
    RetargetMetrics::Frame fr;
    fr.name = r.frames[f];
    const auto pe = r.position_error.col(static_cast<Eigen::Index>(f)).tail(rows - 1);
    const auto re = r.rotation_error.col(static_cast<Eigen::Index>(f)).tail(rows - 1);
    fr.position_rms = std::sqrt(pe.squaredNorm() / static_cast<double>(pe.size()));
    fr.position_max = pe.maxCoeff();
    fr.rotation_rms = std::sqrt(re.squaredNorm() / static_cast<double>(re.size()));
    fr.rotation_max = re.maxCoeff();
    m.frames.push_back(fr);
  }
  if (rows >= 2 && n > 0) {
    const Eigen::MatrixXd acc = (r.dq.bottomRows(rows - 1) - r.dq.topRows(rows - 1)) / dt;
    m.acceleration_rms = std::sqrt(acc.squaredNorm() / static_cast<double>(acc.size()));
    Eigen::Index pk = 0, pj = 0;
    m.acceleration_peak = acc.cwiseAbs().maxCoeff(&pk, &pj);
    m.acceleration_peak_joint = static_cast<std::size_t>(pj);
    m.acceleration_peak_time = r.t[static_cast<std::size_t>(pk + 1)];
    if (rows >= 3) {
      const Eigen::MatrixXd jerk = (acc.bottomRows(rows - 2) - acc.topRows(rows - 2)) / dt;
      m.jerk_rms = std::sqrt(jerk.squaredNorm() / static_cast<double>(jerk.size()));
      m.jerk_peak = jerk.cwiseAbs().maxCoeff();
    }
  }
  if (r.dq.size() > 0) m.velocity_peak = r.dq.cwiseAbs().maxCoeff();
  const auto tol = [&](double limit) { return limit_tolerance * (1.0 + std::abs(limit)); };
  for (Eigen::Index k = 0; k < rows; ++k)
    for (Eigen::Index i = 0; i < n; ++i) {
      if (r.q(k, i) < r.lower[i] - tol(r.lower[i]) || r.q(k, i) > r.upper[i] + tol(r.upper[i])) ++m.position_violations;
      if (std::abs(r.dq(k, i)) > r.velocity_limit[i] + tol(r.velocity_limit[i])) ++m.velocity_violations;
      if (std::abs(r.ddq(k, i)) > r.acceleration_limit[i] + tol(r.acceleration_limit[i])) ++m.acceleration_violations;
      if (!std::isfinite(r.q(k, i)) || !std::isfinite(r.dq(k, i))) ++m.position_violations;
    }
  m.failed_steps = r.failed_steps;
  if (!r.step_seconds.empty()) {
    std::vector<double> s = r.step_seconds;
    std::sort(s.begin(), s.end());
    double sum = 0;
    for (double x : s) sum += x;
    m.step_mean_us = 1e6 * sum / static_cast<double>(s.size());
    m.step_median_us = 1e6 * s[s.size() / 2];
    m.step_max_us = 1e6 * s.back();
  }
  return m;
}
#else
    ;
#endif

/// Markdown lines for metrics.md: the limit tolerance and the failed steps of a run.
PREDIK_INLINE std::string retarget_failure_notes(const RetargetResult& r, const RetargetMetrics& m)
#if PREDIK_RETARGET_DEFINITIONS
{
  std::ostringstream s;
  s << "\nLimit checks: a (joint, instant) counts as a violation beyond " << m.limit_tolerance
    << " (1 + |limit|), 10x the QP solver's feasibility tolerance (its bounds are on the QP's own variables).\n";
  if (r.failures.empty()) {
    s << "\nFailed steps of " << to_string(r.method) << ": none.\n";
    return s.str();
  }
  s << "\nFailed steps of " << to_string(r.method) << " (QP not optimal; the state followed the previous step's "
    << "predicted trajectory where it had one within the limits, else the joints braked within their acceleration "
    << "limits): " << r.failures.size()
    << "\n\n| t (s) | QP status | fallback | QP file |\n| --- | --- | --- | --- |\n";
  for (const auto& f : r.failures)
    s << "| " << f.t << " | " << to_string(f.status) << " | " << (f.followed_prediction ? "prediction" : "brake")
      << " | " << (f.qp_file.empty() ? "-" : "`" + f.qp_file + "`") << " |\n";
  return s.str();
}
#else
    ;
#endif

/// Writes `t`, then per joint NAME.q, NAME.dq, NAME.ddq.
PREDIK_INLINE void write_joints_csv(const std::string& path, const RetargetResult& r)
#if PREDIK_RETARGET_DEFINITIONS
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << "t";
  for (const auto& name : r.joint_names) out << ',' << name << ".q," << name << ".dq," << name << ".ddq";
  out << '\n';
  out.precision(10);
  for (Eigen::Index k = 0; k < r.q.rows(); ++k) {
    out << r.t[static_cast<std::size_t>(k)];
    for (Eigen::Index i = 0; i < r.q.cols(); ++i) out << ',' << r.q(k, i) << ',' << r.dq(k, i) << ',' << r.ddq(k, i);
    out << '\n';
  }
  if (!out) throw std::runtime_error("error while writing '" + path + "'");
}
#else
    ;
#endif

/// Writes `t`, then per task frame F.pos_err (m), F.rot_err (rad).
PREDIK_INLINE void write_errors_csv(const std::string& path, const RetargetResult& r)
#if PREDIK_RETARGET_DEFINITIONS
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << "t";
  for (const auto& name : r.frames) out << ',' << name << ".pos_err," << name << ".rot_err";
  out << '\n';
  out.precision(8);
  for (Eigen::Index k = 0; k < r.position_error.rows(); ++k) {
    out << r.t[static_cast<std::size_t>(k)];
    for (Eigen::Index f = 0; f < r.position_error.cols(); ++f)
      out << ',' << r.position_error(k, f) << ',' << r.rotation_error(k, f);
    out << '\n';
  }
  if (!out) throw std::runtime_error("error while writing '" + path + "'");
}
#else
    ;
#endif

}  // namespace predik
