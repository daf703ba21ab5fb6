#pragma once
/// \file
/// PredictiveIK<Model, Parameterization, Solver>: the receding-horizon QP of
/// Eq. 11 (Eq. 23 for Newmark-beta), in the corrected forms of docs/corrections.md.
///
/// Variables x = [alpha; s]: alpha (B nv) parameterizes the future trajectory
/// through the linear map of the parameterization (trajectory/linear_map.hpp),
/// s stacks one slack vector per predicted instant and task row. At each
/// predicted instant j (times tau from the parameterization):
///
///   J_hat_t(tau_J) qdot_j = rdot_t(t_0 + tau_r) + K_t exp(-K_t tau_e) e_t(t_0) + s_{t,j}
///   q-  <= q_j     <= q+,   qdot- <= qdot_j <= qdot+,   qddot- <= qddot_j <= qddot+
///
/// for every task t (only its selected rows), J_hat from Eq. 7 with the chosen
/// order, e = [log(R_hat R^T)^vee; p_hat - p]. The cost is
///
///   sum_j 1/2 |q_j - q_ref|^2_{Q_q} + 1/2 |qdot_j|^2_{Q_qdot} + 1/2 |qddot_j|^2_{Q_qddot}
///         + sum_t lambda_t / 2 |s_{t,j}|^2
///
/// with diagonal weights. With `eliminate_slack`, s = J_hat qdot - b is substituted
/// into the cost (same minimizer, no equality rows). For one instant and one block
/// (Euler, ExplicitNextStep, NewmarkBeta) the limits are box bounds on alpha;
/// otherwise they are rows of A.
///
/// `step()` builds the QP from the current state, solves it warm-started from
/// the previous working set and, only when the solver reports `optimal` with a
/// finite solution, advances the state to t_0 + dt (instant 0 of the map). Any
/// other outcome is returned as a status and leaves the state untouched; the QP
/// stays available (`problem()`) to be written out with `write_problem_json`.
///
/// Sizes are Eigen::Dynamic, allocated at construction: `step()` does not touch
/// the heap (provided the model's kinematics, the reference callables and the
/// solver do not).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "predik/ik/error_dynamics.hpp"
#include "predik/ik/future_jacobian.hpp"
#include "predik/ik/task.hpp"
#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"
#include "predik/qp/solver_concept.hpp"
#include "predik/trajectory/linear_map.hpp"

namespace predik {

namespace detail {

/// Writes `p` in the `predik qp` JSON format (docs/qp.md, "JSON format"): P, q, A, l, u,
/// with the variable bounds appended as unit rows of A. Throws std::runtime_error naming the path.
template <class Scalar, int N, int M>
void write_qp_json_file(const QpProblem<Scalar, N, M>& p, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("write_problem_json: cannot open '" + path + "' for writing");
  f.precision(17);
  auto num = [&](const Scalar& v) {
    if (std::isfinite(double(v)))
      f << double(v);
    else
      f << "null";
  };
  const Eigen::Index n = p.num_variables(), m = p.num_rows();
  f << "{\n  \"P\": [";
  for (Eigen::Index i = 0; i < n; ++i) {
    f << (i ? ",\n    [" : "\n    [");
    for (Eigen::Index k = 0; k < n; ++k) {
      if (k) f << ", ";
      num(p.H(i, k));
    }
    f << "]";
  }
  f << "],\n  \"q\": [";
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i) f << ", ";
    num(p.g[i]);
  }
  std::vector<Eigen::Index> bounded;
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::isfinite(double(p.lb[i])) || std::isfinite(double(p.ub[i]))) bounded.push_back(i);
  f << "],\n  \"A\": [";
  bool first = true;
  for (Eigen::Index r = 0; r < m; ++r) {
    f << (first ? "\n    [" : ",\n    [");
    first = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (k) f << ", ";
      num(p.A(r, k));
    }
    f << "]";
  }
  for (Eigen::Index i : bounded) {
    f << (first ? "\n    [" : ",\n    [");
    first = false;
    for (Eigen::Index k = 0; k < n; ++k) f << (k ? ", " : "") << (k == i ? 1 : 0);
    f << "]";
  }
  auto side = [&](const char* name, auto rows, auto bounds) {
    f << "],\n  \"" << name << "\": [";
    bool fst = true;
    for (Eigen::Index r = 0; r < m; ++r) {
      if (!fst) f << ", ";
      fst = false;
      num(rows[r]);
    }
    for (Eigen::Index i : bounded) {
      if (!fst) f << ", ";
      fst = false;
      num(bounds[i]);
    }
  };
  side("l", p.lA, p.lb);
  side("u", p.uA, p.ub);
  f << "]\n}\n";
  if (!f) throw std::runtime_error("write_problem_json: write to '" + path + "' failed");
}

}  // namespace detail

/// The kinematics surface PredictiveIK uses (docs/architecture.md, "Kinematics API").
template <class M>
concept IkModel = requires(const M& m) {
  typename M::Scalar;
  typename M::Data;
  { M::NV } -> std::convertible_to<int>;
  { m.nv() } -> std::convertible_to<Eigen::Index>;
  m.frame_index(std::string{});
  m.position_lower();
  m.position_upper();
  m.velocity_limit();
  m.acceleration_limit();
};

/// The outcome of one PredictiveIK::step().
template <class Scalar>
struct IkStepResult {
  QpStatus status = QpStatus::invalid_input;
  bool advanced = false;         ///< the state moved to t + dt (only when status == optimal)
  int iterations = 0;            ///< solver iterations
  Scalar objective = Scalar(0);  ///< QP objective (without constant terms)
};

template <IkModel Model, TrajectoryParameterization Param, QpSolver Solver>
class PredictiveIK {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int NV = Model::NV;
  static constexpr int P = Param::num_instants;
  static constexpr int B = Param::num_blocks;
  static_assert(std::is_same_v<typename Solver::Scalar, Scalar>, "PredictiveIK: solver and model scalars differ");
  static_assert(Solver::N == Eigen::Dynamic && Solver::M == Eigen::Dynamic,
                "PredictiveIK: the solver must have dynamic sizes (the workspace is sized at construction)");
  using VectorV = Eigen::Matrix<Scalar, NV, 1>;
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Jacobian = Eigen::Matrix<Scalar, 6, NV>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  using Problem = QpProblem<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Result = QpResult<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using FrameIndex = std::decay_t<decltype(std::declval<const Model&>().frame_index(std::string{}))>;

  struct Settings {
    JacobianPrediction jacobian_prediction = JacobianPrediction::second_order;
    bool eliminate_slack = false;  ///< substitute s = J_hat qdot - b into the cost
    bool warm_start = true;        ///< warm-start each solve from the previous working set
    /// Diagonal weights (nv each); empty means zero. posture: q_ref of the Q_q term (empty: zero).
    VectorX posture_weight, posture, velocity_weight, acceleration_weight;
    /// Limits (nv each); empty means the model's. +-infinity disables a side.
    VectorX position_lower, position_upper, velocity_limit, acceleration_limit;
    /// Slack on the limits of quantities the variables cannot change (explicit q_1).
    Scalar fixed_limit_tolerance = Scalar(1e-9);
  };

  struct State {
    Scalar t = Scalar(0);
    VectorV q, dq, ddq;
  };

  /// Throws std::invalid_argument naming the task, the frame or the setting at fault.
  PredictiveIK(const Model& model, Param param, std::vector<Task<Scalar>> tasks, Settings settings = {})
      : model_(model), data_(model), param_(std::move(param)), settings_(std::move(settings)) {
    n_ = Eigen::Index(model_.nv());
    if (NV != Eigen::Dynamic && n_ != NV)
      throw std::invalid_argument("PredictiveIK: model.nv() differs from Model::NV");
    if (tasks.empty()) throw std::invalid_argument("PredictiveIK: no task");
    m_ = 0;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      auto& t = tasks[i];
      const std::string who = "PredictiveIK: task " + std::to_string(i) + " (frame '" + t.frame + "')";
      if (!t.reference) throw std::invalid_argument(who + ": no reference trajectory");
      if (!(t.gain >= Scalar(0))) throw std::invalid_argument(who + ": gain K must be >= 0");
      if (!(t.slack_weight > Scalar(0))) throw std::invalid_argument(who + ": slack weight lambda must be > 0");
      if (t.axes.count() == 0) throw std::invalid_argument(who + ": no axis selected");
      ResolvedTask r{model_.frame_index(t.frame), {}, 0, m_, t.gain, t.slack_weight, std::move(t.reference), {}};
      for (int k = 0; k < 6; ++k)
        if (t.axes.rows[k]) r.rows[r.count++] = k;
      for (auto& J : r.jacobians) J.setZero(6, n_);
      m_ += r.count;
      tasks_.push_back(std::move(r));
    }
    // a tree computes only what the tasks need: the root paths of their
    // frames (a humanoid's legs are skipped when the tasks are its hands)
    if constexpr (requires(typename Model::Data & d, std::span<const std::size_t> f) {
                    d.set_active_frames(model, f);
                  }) {
      std::vector<std::size_t> frames;
      for (const auto& t : tasks_) frames.push_back(static_cast<std::size_t>(t.frame));
      data_.set_active_frames(model_, frames);
    }
    auto vec_or = [&](VectorX& v, const VectorX& fallback, const char* name) {
      if (v.size() == 0) v = fallback;
      if (v.size() != n_)
        throw std::invalid_argument(std::string("PredictiveIK: setting ") + name + " has " + std::to_string(v.size()) +
                                    " entries, the model has " + std::to_string(n_) + " coordinates");
    };
    const VectorX zero = VectorX::Zero(n_);
    vec_or(settings_.posture_weight, zero, "posture_weight");
    vec_or(settings_.posture, zero, "posture");
    vec_or(settings_.velocity_weight, zero, "velocity_weight");
    vec_or(settings_.acceleration_weight, zero, "acceleration_weight");
    vec_or(settings_.position_lower, VectorX(model_.position_lower()), "position_lower");
    vec_or(settings_.position_upper, VectorX(model_.position_upper()), "position_upper");
    VectorX vl = model_.velocity_limit(), al = model_.acceleration_limit();
    vec_or(settings_.velocity_limit, vl, "velocity_limit");
    vec_or(settings_.acceleration_limit, al, "acceleration_limit");
    for (Eigen::Index k = 0; k < n_; ++k) {
      if (!(settings_.position_lower[k] <= settings_.position_upper[k]))
        throw std::invalid_argument("PredictiveIK: position_lower > position_upper at coordinate " + std::to_string(k));
      if (!(settings_.velocity_limit[k] >= Scalar(0)) || !(settings_.acceleration_limit[k] >= Scalar(0)))
        throw std::invalid_argument("PredictiveIK: negative velocity or acceleration limit at coordinate " +
                                    std::to_string(k));
    }
    lo_[0] = settings_.position_lower;
    hi_[0] = settings_.position_upper;
    hi_[1] = settings_.velocity_limit;
    lo_[1] = -hi_[1];
    hi_[2] = settings_.acceleration_limit;
    lo_[2] = -hi_[2];
    for (int kind = 0; kind < 3; ++kind) {
      limited_[kind] = false;
      for (Eigen::Index k = 0; k < n_; ++k)
        if (std::isfinite(double(lo_[kind][k])) || std::isfinite(double(hi_[kind][k]))) limited_[kind] = true;
    }

    na_ = Eigen::Index(B) * n_;
    ns_ = settings_.eliminate_slack ? 0 : Eigen::Index(P) * m_;
    box_ = (P == 1 && B == 1);
    int kinds = 0;
    for (bool l : limited_) kinds += l ? 1 : 0;
    task_rows_ = settings_.eliminate_slack ? 0 : Eigen::Index(P) * m_;
    limit_rows_ = box_ ? 0 : Eigen::Index(P) * n_ * kinds;
    const Eigen::Index nx = na_ + ns_, mrows = task_rows_ + limit_rows_;
    problem_.resize(nx, mrows);
    result_.resize(nx, mrows);
    solver_.reserve(nx, mrows);

    G_.setZero(Eigen::Index(P) * m_, n_);
    b_.setZero(Eigen::Index(P) * m_);
    lambda_rows_.resize(m_);
    gain_rows_.resize(m_);
    for (const auto& t : tasks_)
      for (int c = 0; c < t.count; ++c) {
        lambda_rows_[t.offset + c] = t.slack_weight;
        gain_rows_[t.offset + c] = t.gain;
      }
    for (auto& M : offsets_) M.setZero(n_, P);
    Jhat_.setZero(6, n_);
    W_.setZero(n_, n_);
    GL_.setZero(m_, n_);
    res_rows_.setZero(m_);
    slack_.setZero(Eigen::Index(P) * m_);
    res_n_.setZero(n_);
    state_.q.setZero(n_);
    state_.dq.setZero(n_);
    state_.ddq.setZero(n_);

    build_constant_parts();
  }

  /// Sets the current time and state; resets the warm start.
  template <class Q, class DQ, class DDQ>
  void reset(const Scalar& t, const Eigen::MatrixBase<Q>& q, const Eigen::MatrixBase<DQ>& dq,
             const Eigen::MatrixBase<DDQ>& ddq) {
    if (q.size() != n_ || dq.size() != n_ || ddq.size() != n_)
      throw std::invalid_argument("PredictiveIK::reset: state vectors must have " + std::to_string(n_) + " entries");
    state_.t = t;
    state_.q = q;
    state_.dq = dq;
    state_.ddq = ddq;
    warm_ = false;
  }

  /// Builds and solves the QP at the current state; advances by dt when optimal.
  IkStepResult<Scalar> step() {
    IkStepResult<Scalar> out;
    out.status = assemble();
    if (out.status == QpStatus::optimal) {
      solver_.settings().warm_start = settings_.warm_start && warm_;
      out.status = solver_.solve(problem_, result_);
      out.iterations = result_.iterations;
      out.objective = result_.objective;
      if (out.status == QpStatus::optimal && !result_.x.allFinite()) out.status = QpStatus::numerical_issue;
    }
    if (out.status != QpStatus::optimal) {
      warm_ = false;
      result_.active_bounds.setConstant(ActiveSide::inactive);
      result_.active_rows.setConstant(ActiveSide::inactive);
      return out;
    }
    warm_ = true;
    compute_slack();
    advance();
    out.advanced = true;
    return out;
  }

  const State& state() const { return state_; }
  const Settings& settings() const { return settings_; }
  const Param& parameterization() const { return param_; }
  const Model& model() const { return model_; }
  /// The kinematics workspace of the last assemble(). For a KinematicTree it
  /// is restricted to the task frames (set_active_frames): the other frames
  /// are not computed and asking for them throws; call
  /// data().clear_active_frames() to have every frame computed again.
  typename Model::Data& data() { return data_; }
  /// The QP of the last step() (valid also when it failed).
  const Problem& problem() const { return problem_; }
  const Result& result() const { return result_; }
  Solver& solver() { return solver_; }
  /// alpha of the last successful solve (B nv; column-major blocks alpha_0 .. alpha_{B-1}).
  auto alpha() const { return result_.x.head(na_); }
  /// Slack of the last successful solve, per instant then task row (P m).
  const VectorX& slack() const { return slack_; }
  /// Error e_t(t_0) of task `task` at the last step (6, angular first; unselected rows too).
  const Vector6& task_error(std::size_t task) const { return tasks_.at(task).error; }
  Eigen::Index num_variables() const { return na_ + ns_; }
  Eigen::Index num_rows() const { return task_rows_ + limit_rows_; }
  Eigen::Index num_task_rows() const { return m_; }
  /// Future Jacobians and right-hand sides of the last step (P m x nv, P m): G qdot_j = b + s.
  const MatrixX& predicted_jacobians() const { return G_; }
  const VectorX& tracking_rhs() const { return b_; }
  /// Offsets of the linear map at the last step: x_j = (C (x) I) alpha + offsets[order].col(j).
  const MatrixX& offsets(int order) const { return offsets_.at(std::size_t(order)); }

  /// Writes the last QP as a `predik qp` JSON file (minimize 1/2 x^T P x + q^T x, l <= A x <= u;
  /// variable bounds appended as rows of A, null for an infinite side). Throws on I/O failure.
  void write_problem_json(const std::string& path) const { predik::detail::write_qp_json_file(problem_, path); }

 private:
  struct ResolvedTask {
    FrameIndex frame;
    std::array<int, 6> rows;
    int count;
    Eigen::Index offset;  ///< first row of this task within one instant's m rows
    Scalar gain;
    Scalar slack_weight;
    ReferenceFunction<Scalar> reference;
    std::array<Jacobian, 3> jacobians;  ///< J, Jdot, Jddot at t_0
    Vector6 error = Vector6::Zero();
  };

  const DerivativeMap<Scalar, P, B>& map(int kind) const {
    return kind == 0 ? param_.position : kind == 1 ? param_.velocity : param_.acceleration;
  }
  const VectorX& weight(int kind) const {
    return kind == 0 ? settings_.posture_weight : kind == 1 ? settings_.velocity_weight : settings_.acceleration_weight;
  }

  /// H's weight part (constant), the slack diagonal, the -I of the task rows and the limit rows of A.
  void build_constant_parts() {
    H0_.setZero(na_, na_);
    for (int kind = 0; kind < 3; ++kind) {
      const auto& C = map(kind).C;
      const VectorX& w = weight(kind);
      for (int i1 = 0; i1 < B; ++i1)
        for (int i2 = 0; i2 < B; ++i2) {
          Scalar c(0);
          for (int j = 0; j < P; ++j) c += C(j, i1) * C(j, i2);
          H0_.block(i1 * n_, i2 * n_, n_, n_).diagonal() += c * w;
        }
    }
    problem_.H.setZero();
    problem_.H.topLeftCorner(na_, na_) = H0_;
    for (int j = 0; j < P && ns_ > 0; ++j)
      for (Eigen::Index r = 0; r < m_; ++r) problem_.H(na_ + j * m_ + r, na_ + j * m_ + r) = lambda_rows_[r];
    problem_.A.setZero();
    for (Eigen::Index r = 0; r < task_rows_; ++r) problem_.A(r, na_ + r) = Scalar(-1);
    Eigen::Index row = task_rows_;
    if (!box_)
      for (int j = 0; j < P; ++j)
        for (int kind = 0; kind < 3; ++kind) {
          if (!limited_[kind]) continue;
          for (Eigen::Index k = 0; k < n_; ++k, ++row)
            for (int i = 0; i < B; ++i) problem_.A(row, i * n_ + k) = map(kind).C(j, i);
        }
  }

  /// Fills the state-dependent parts of the QP. Returns optimal when the QP is ready,
  /// infeasible when a limit on a quantity the variables cannot change is violated,
  /// invalid_input on a non-finite state or reference.
  QpStatus assemble() {
    using std::exp;
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    if (!state_.q.allFinite() || !state_.dq.allFinite() || !state_.ddq.allFinite()) return QpStatus::invalid_input;
    forward_kinematics(model_, data_, state_.q, state_.dq, state_.ddq);
    for (auto& t : tasks_) {
      frame_jacobians<2>(model_, data_, t.frame, t.jacobians);
      t.reference(state_.t, ref_);
      t.error = pose_error(ref_.pose, frame_placement(model_, data_, t.frame));
    }
    for (int j = 0; j < P; ++j) {
      const InstantTimes<Scalar>& tm = param_.times[j];
      for (auto& t : tasks_) {
        predict_jacobian(settings_.jacobian_prediction, tm.jacobian, t.jacobians[0], t.jacobians[1], t.jacobians[2],
                         Jhat_);
        t.reference(state_.t + tm.reference, ref_);
        const Scalar decay = t.gain * exp(-t.gain * tm.error);
        for (int c = 0; c < t.count; ++c) {
          const Eigen::Index R = j * m_ + t.offset + c;
          G_.row(R) = Jhat_.row(t.rows[c]);
          b_[R] = ref_.velocity[t.rows[c]] + decay * t.error[t.rows[c]];
        }
      }
      for (int kind = 0; kind < 3; ++kind) {
        const auto& E = map(kind).E;
        offsets_[kind].col(j) = E(j, 0) * state_.q + E(j, 1) * state_.dq + E(j, 2) * state_.ddq;
      }
    }
    if (!G_.allFinite() || !b_.allFinite()) return QpStatus::invalid_input;

    // Gradient of the weight terms.
    auto& g = problem_.g;
    g.setZero();
    for (int kind = 0; kind < 3; ++kind) {
      const auto& C = map(kind).C;
      const VectorX& w = weight(kind);
      for (int j = 0; j < P; ++j) {
        if (kind == 0)
          res_n_ = w.cwiseProduct(offsets_[0].col(j) - settings_.posture);
        else
          res_n_ = w.cwiseProduct(offsets_[kind].col(j));
        for (int i = 0; i < B; ++i) g.segment(i * n_, n_) += C(j, i) * res_n_;
      }
    }

    // Tracking constraints: rows of A, or least-squares terms of the cost.
    const auto& Cv = param_.velocity.C;
    if (!settings_.eliminate_slack) {
      for (int j = 0; j < P; ++j) {
        const auto Gj = G_.middleRows(j * m_, m_);
        res_rows_.noalias() = Gj * offsets_[1].col(j);
        for (int i = 0; i < B; ++i) problem_.A.block(j * m_, i * n_, m_, n_) = Cv(j, i) * Gj;
        problem_.lA.segment(j * m_, m_) = b_.segment(j * m_, m_) - res_rows_;
        problem_.uA.segment(j * m_, m_) = problem_.lA.segment(j * m_, m_);
      }
    } else {
      problem_.H = H0_;
      for (int j = 0; j < P; ++j) {
        const auto Gj = G_.middleRows(j * m_, m_);
        GL_.noalias() = lambda_rows_.asDiagonal() * Gj;
        W_.noalias() = Gj.transpose() * GL_;
        res_rows_.noalias() = Gj * offsets_[1].col(j);
        res_rows_ -= b_.segment(j * m_, m_);
        res_n_.noalias() = GL_.transpose() * res_rows_;
        for (int i1 = 0; i1 < B; ++i1) {
          g.segment(i1 * n_, n_) += Cv(j, i1) * res_n_;
          for (int i2 = 0; i2 < B; ++i2) problem_.H.block(i1 * n_, i2 * n_, n_, n_) += (Cv(j, i1) * Cv(j, i2)) * W_;
        }
      }
    }

    // Limits.
    problem_.lb.setConstant(-inf);
    problem_.ub.setConstant(inf);
    if (box_) {
      for (int kind = 0; kind < 3; ++kind) {
        if (!limited_[kind]) continue;
        const Scalar c = map(kind).C(0, 0);
        for (Eigen::Index k = 0; k < n_; ++k) {
          const Scalar d = offsets_[kind](k, 0);
          const Scalar lo = lo_[kind][k], hi = hi_[kind][k];
          if (c == Scalar(0)) {
            if (d < lo - settings_.fixed_limit_tolerance || d > hi + settings_.fixed_limit_tolerance)
              return QpStatus::infeasible;
            continue;
          }
          Scalar l = (lo - d) / c, u = (hi - d) / c;
          if (c < Scalar(0)) std::swap(l, u);
          if (l > problem_.lb[k]) problem_.lb[k] = l;
          if (u < problem_.ub[k]) problem_.ub[k] = u;
        }
      }
      for (Eigen::Index k = 0; k < n_; ++k)
        if (problem_.lb[k] > problem_.ub[k]) return QpStatus::infeasible;
    } else {
      Eigen::Index row = task_rows_;
      for (int j = 0; j < P; ++j)
        for (int kind = 0; kind < 3; ++kind) {
          if (!limited_[kind]) continue;
          problem_.lA.segment(row, n_) = lo_[kind] - offsets_[kind].col(j);
          problem_.uA.segment(row, n_) = hi_[kind] - offsets_[kind].col(j);
          row += n_;
        }
    }
    return QpStatus::optimal;
  }

  void compute_slack() {
    const auto& Cv = param_.velocity.C;
    for (int j = 0; j < P; ++j) {
      res_n_ = offsets_[1].col(j);
      for (int i = 0; i < B; ++i) res_n_ += Cv(j, i) * result_.x.segment(i * n_, n_);
      slack_.segment(j * m_, m_).noalias() = G_.middleRows(j * m_, m_) * res_n_;
      slack_.segment(j * m_, m_) -= b_.segment(j * m_, m_);
    }
  }

  void advance() {
    auto sample = [&](int kind, VectorV& out) {
      out = offsets_[kind].col(0);
      for (int i = 0; i < B; ++i) out += map(kind).C(0, i) * result_.x.segment(i * n_, n_);
    };
    sample(0, state_.q);
    sample(1, state_.dq);
    sample(2, state_.ddq);
    state_.t += param_.dt;
  }

  const Model& model_;
  typename Model::Data data_;
  Param param_;
  Settings settings_;
  std::vector<ResolvedTask> tasks_;
  Eigen::Index n_ = 0, m_ = 0, na_ = 0, ns_ = 0, task_rows_ = 0, limit_rows_ = 0;
  bool box_ = false;
  std::array<bool, 3> limited_{};
  std::array<VectorX, 3> lo_, hi_;
  State state_;
  TaskReference<Scalar> ref_;
  Jacobian Jhat_;
  MatrixX G_, H0_, W_, GL_;
  VectorX b_, lambda_rows_, gain_rows_, res_rows_, slack_;
  VectorV res_n_;
  std::array<MatrixX, 3> offsets_;
  Problem problem_;
  Result result_;
  Solver solver_;
  bool warm_ = false;
};

}  // namespace predik

#include "predik/config.hpp"
#if PREDIK_EXTERN_TEMPLATES  // compiled once in libpredik (src/lib/predictive_ik_*.cpp)
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/trajectory.hpp"
namespace predik {
extern template class PredictiveIK<KinematicTree<double>, Euler<double>, ActiveSetSolver<double>>;
extern template class PredictiveIK<KinematicTree<double>, ExplicitNextStep<double>, ActiveSetSolver<double>>;
extern template class PredictiveIK<KinematicTree<double>, NewmarkBeta<double>, ActiveSetSolver<double>>;
extern template class PredictiveIK<KinematicTree<double>, CubicBSpline<5, 8, double>, ActiveSetSolver<double>>;
}  // namespace predik
#endif
