#pragma once
/// \file
/// The planar experiment of Sec. IV-A/B (set-up in docs/planar4.md): a
/// 4-DoF planar arm (revolute z joints, 1 m links) tracking the x-y position of
/// the tip of link 4 along a quadratic Bezier curve, with |qdot_i| <= 0.5 rad/s,
/// solved by the standard IK (Euler), the explicit baseline [10], Newmark-beta
/// and cubic B-splines. Used by `predik planar4`, the tests and the benchmarks;
/// its four IKs are compiled in libpredik (src/lib/planar4.cpp).
/// Not part of predik/predik.hpp.

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "predik/ik/predictive_ik.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/trajectory.hpp"

namespace predik::planar4 {

using Chain = SerialChain<double, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ>;
using Vec4 = Eigen::Vector4d;
using Solver = ActiveSetSolver<double>;

enum class Method { standard, explicit_step, newmark, bspline };
inline constexpr Method all_methods[] = {Method::standard, Method::explicit_step, Method::newmark, Method::bspline};

inline const char* method_name(Method m) {
  switch (m) {
    case Method::standard:
      return "standard";
    case Method::explicit_step:
      return "explicit";
    case Method::newmark:
      return "newmark";
    case Method::bspline:
      return "bspline";
  }
  return "?";
}

inline std::optional<Method> parse_method(const std::string& s) {
  for (Method m : all_methods)
    if (s == method_name(m)) return m;
  return std::nullopt;
}

struct Options {
  double K = 10.0;
  double lambda = 1000.0;
  double w_vel = 1e-3;  ///< Q_qdot = w_vel I
  double w_acc = 1e-4;  ///< Q_qddot = w_acc I (not used by the standard method)
  double w_jerk = 0.0;  ///< Q_qdddot = w_jerk I (not used by the standard method)
  double jerk_limit = std::numeric_limits<double>::infinity();  ///< |qdddot| limit at every predicted instant
  double beta = 0.5;
  double gamma = 11.0 / 12.0;
  double h = 0.02;  ///< B-spline knot spacing (N_B = 5, N = 8 are compile-time)
  double dt = 0.005;
  int steps = 800;
  double velocity_limit = 0.5;
  bool eliminate_slack = false;
  double solver_tolerance = 1e-12;  ///< QpSettings::tolerance (feasibility is met to about this, scaled)
  /// Jacobian prediction; empty: frozen for explicit (the baseline [10]), second order otherwise.
  std::optional<JacobianPrediction> jacobian;
};

/// q_0 = [20, -10, -70, 120] deg.
inline Vec4 initial_q() {
  constexpr double d = std::numbers::pi / 180.0;
  return Vec4(20 * d, -10 * d, -70 * d, 120 * d);
}

/// The arm: joint i+1 sits 1 m along x of joint i's frame; frame "tip" is 1 m along x of link 4.
inline Chain make_chain(double velocity_limit = 0.5) {
  Chain::Placements pl;
  for (std::size_t i = 0; i < 4; ++i) {
    pl[i] = Transform<double>::Identity();
    if (i > 0) pl[i].p = Eigen::Vector3d(1.0, 0.0, 0.0);
  }
  Chain chain(pl);
  Transform<double> tip = Transform<double>::Identity();
  tip.p = Eigen::Vector3d(1.0, 0.0, 0.0);
  chain.add_frame("tip", 3, tip);
  chain.set_velocity_limit(Vec4::Constant(velocity_limit));
  return chain;
}

/// Tip position (x, y) at q.
inline Eigen::Vector2d tip_position(const Chain& chain, const Vec4& q) {
  Chain::Data data(chain);
  forward_kinematics(chain, data, q);
  return frame_placement(chain, data, chain.frame_index("tip")).p.head<2>();
}

/// The Bezier reference r(t) = ((T-t)^2 r0 + 2t(T-t) r1 + t^2 r2) / T^2, held at r2 for t > T.
struct Reference {
  double T = 4.0;
  Eigen::Vector2d r0, r1, r2;
  explicit Reference(const Eigen::Vector2d& r0_)
      : r0(r0_), r1(r0_ + Eigen::Vector2d(1.5, 0.6)), r2(r0_ - Eigen::Vector2d(1.0, 2.0)) {}
  Eigen::Vector2d position(double t) const {
    if (t >= T) return r2;
    const double u = T - t;
    return (u * u * r0 + 2 * t * u * r1 + t * t * r2) / (T * T);
  }
  Eigen::Vector2d velocity(double t) const {
    if (t >= T) return Eigen::Vector2d::Zero();
    return (-2 * (T - t) * r0 + 2 * (T - 2 * t) * r1 + 2 * t * r2) / (T * T);
  }
};

struct Row {
  double t;
  Eigen::Vector2d e;
  Vec4 q, dq, ddq;
};

struct Run {
  Method method;
  std::vector<Row> rows;                ///< row k: state at t_{k+1}
  std::vector<double> step_seconds;     ///< wall time of each ik.step() (kinematics, assembly, solve)
  QpStatus status = QpStatus::optimal;  ///< first non-optimal status, if any
  int failed_step = -1;                 ///< step index of the failure (the run stops there)
};

struct Metrics {
  double max_error_after_2s = 0;  ///< max |e| over rows with t >= 2 s
  double max_error_mid = 0;       ///< max |e| over rows with 2 s <= t <= 3.9 s (before the reference stops at T = 4 s)
  double max_error = 0;           ///< max |e| over all rows
  double velocity_tv = 0;         ///< sum_k sum_i |qdot_{k+1,i} - qdot_{k,i}| (qdot_0 = 0)
  double acc_rms = 0;             ///< sqrt(mean over rows and joints of qddot^2)
  double acc_peak = 0;            ///< max over rows and joints of |qddot|
  double jerk_rms = 0;            ///< sqrt(mean over rows and joints of ((qddot_{k+1} - qddot_k) / dt)^2), qddot_0 = 0
  double jerk_peak = 0;           ///< max over rows and joints of |qddot_{k+1} - qddot_k| / dt
  double max_velocity = 0;        ///< max over rows and joints of |qdot|
  double median_step_us = 0;
  int velocity_sign_changes = 0;  ///< sign changes of qdot_{k+1,i} - qdot_{k,i} (chattering), summed over joints
};

/// The task of the experiment: x-y of the tip along the Bezier reference.
inline Task<double> make_task(const Chain& chain, const Options& o) {
  const Reference ref(tip_position(chain, initial_q()));
  Task<double> task(
      "tip", TaskKind::position,
      [ref](const double& t, TaskReference<double>& out) {
        out.pose.R.setIdentity();
        out.pose.p << ref.position(t), 0.0;
        out.velocity.setZero();
        out.velocity.segment<2>(3) = ref.velocity(t);
      },
      o.K, o.lambda);
  task.axes = TaskAxes::linear("xy");
  return task;
}

/// The IK of one method, reset to (q_0, 0, 0) at t = 0. `chain` must outlive it.
template <class Param>
PredictiveIK<Chain, Param, Solver> make_ik(Method method, const Chain& chain, Param param, const Options& o,
                                           JacobianPrediction jac) {
  using IK = PredictiveIK<Chain, Param, Solver>;
  typename IK::Settings s;
  s.jacobian_prediction = jac;
  s.eliminate_slack = o.eliminate_slack;
  s.velocity_weight = Eigen::VectorXd::Constant(4, o.w_vel);
  s.acceleration_weight = Eigen::VectorXd::Constant(4, method == Method::standard ? 0.0 : o.w_acc);
  s.jerk_weight = method == Method::standard ? 0.0 : o.w_jerk;
  s.jerk_limit = o.jerk_limit;
  IK ik(chain, std::move(param), {make_task(chain, o)}, s);
  ik.solver().settings().tolerance = o.solver_tolerance;
  ik.reset(0.0, initial_q(), Vec4::Zero(), Vec4::Zero());
  return ik;
}

namespace detail {

template <class Param>
Run run_with(Method method, const Chain& chain, Param param, const Options& o, JacobianPrediction jac) {
  const Reference ref(tip_position(chain, initial_q()));
  auto ik = make_ik(method, chain, std::move(param), o, jac);
  Run run;
  run.method = method;
  run.rows.reserve(std::size_t(o.steps));
  run.step_seconds.reserve(std::size_t(o.steps));
  Chain::Data data(chain);
  const auto tip = chain.frame_index("tip");
  for (int k = 0; k < o.steps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto res = ik.step();
    const auto t1 = std::chrono::steady_clock::now();
    run.step_seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
    if (res.status != QpStatus::optimal) {
      run.status = res.status;
      run.failed_step = k;
      break;
    }
    const auto& st = ik.state();
    forward_kinematics(chain, data, st.q);
    Row row;
    row.t = (k + 1) * o.dt;
    row.e = ref.position(row.t) - frame_placement(chain, data, tip).p.head<2>();
    row.q = st.q;
    row.dq = st.dq;
    row.ddq = st.ddq;
    run.rows.push_back(row);
  }
  return run;
}

}  // namespace detail

/// Runs one method for o.steps steps (the run stops at the first failed QP, see Run::status).
inline Run run(Method method, const Options& o) {
  const Chain chain = make_chain(o.velocity_limit);
  const JacobianPrediction jac =
      o.jacobian ? *o.jacobian
                 : (method == Method::explicit_step ? JacobianPrediction::frozen : JacobianPrediction::second_order);
  switch (method) {
    case Method::standard:
      return detail::run_with(method, chain, Euler<>(o.dt), o, jac);
    case Method::explicit_step:
      return detail::run_with(method, chain, ExplicitNextStep<>(o.dt), o, jac);
    case Method::newmark:
      return detail::run_with(method, chain, NewmarkBeta<>(o.dt, o.beta, o.gamma), o, jac);
    case Method::bspline:
      return detail::run_with(method, chain, CubicBSpline<5, 8>(o.dt, o.h), o, jac);
  }
  return {};
}

inline Metrics metrics(const Run& run) {
  Metrics m;
  Vec4 prev = Vec4::Zero();
  Vec4 prev_diff = Vec4::Zero();
  double acc2 = 0, jerk2 = 0;
  Vec4 prev_acc = Vec4::Zero();
  const double dt = run.rows.size() > 1 ? run.rows[1].t - run.rows[0].t : 1.0;
  for (const Row& r : run.rows) {
    const Vec4 jerk = (r.ddq - prev_acc) / dt;
    prev_acc = r.ddq;
    jerk2 += jerk.squaredNorm();
    m.jerk_peak = std::max(m.jerk_peak, jerk.cwiseAbs().maxCoeff());
    const double en = r.e.norm();
    m.max_error = std::max(m.max_error, en);
    if (r.t >= 2.0 - 1e-12) m.max_error_after_2s = std::max(m.max_error_after_2s, en);
    if (r.t >= 2.0 - 1e-12 && r.t <= 3.9 + 1e-12) m.max_error_mid = std::max(m.max_error_mid, en);
    const Vec4 diff = r.dq - prev;
    m.velocity_tv += diff.cwiseAbs().sum();
    for (int i = 0; i < 4; ++i)
      if (diff[i] * prev_diff[i] < 0 && std::abs(diff[i]) > 1e-9 && std::abs(prev_diff[i]) > 1e-9)
        ++m.velocity_sign_changes;
    prev_diff = diff;
    prev = r.dq;
    acc2 += r.ddq.squaredNorm();
    m.acc_peak = std::max(m.acc_peak, r.ddq.cwiseAbs().maxCoeff());
    m.max_velocity = std::max(m.max_velocity, r.dq.cwiseAbs().maxCoeff());
  }
  if (!run.rows.empty()) m.acc_rms = std::sqrt(acc2 / (4.0 * double(run.rows.size())));
  if (!run.rows.empty()) m.jerk_rms = std::sqrt(jerk2 / (4.0 * double(run.rows.size())));
  if (!run.step_seconds.empty()) {
    std::vector<double> s = run.step_seconds;
    std::nth_element(s.begin(), s.begin() + std::ptrdiff_t(s.size() / 2), s.end());
    m.median_step_us = 1e6 * s[s.size() / 2];
  }
  return m;
}

}  // namespace predik::planar4

#if PREDIK_EXTERN_TEMPLATES  // compiled once in libpredik (src/lib/planar4.cpp)
namespace predik {
extern template class PredictiveIK<planar4::Chain, Euler<double>, planar4::Solver>;
extern template class PredictiveIK<planar4::Chain, ExplicitNextStep<double>, planar4::Solver>;
extern template class PredictiveIK<planar4::Chain, NewmarkBeta<double>, planar4::Solver>;
extern template class PredictiveIK<planar4::Chain, CubicBSpline<5, 8, double>, planar4::Solver>;
}  // namespace predik
#endif
