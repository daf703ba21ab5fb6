#pragma once
/// \file
/// PredictiveIK<Model, Parameterization, Solver, Tasks>: the receding-horizon QP of
/// Eq. 11 (Eq. 23 for Newmark-beta), in the corrected forms of docs/corrections.md.
///
/// Variables x = [alpha; s]: alpha (B nv) parameterizes the future trajectory
/// through the linear map of the parameterization (trajectory/linear_map.hpp),
/// s stacks one slack vector per predicted instant and task row. At each
/// predicted instant j (times tau from the parameterization):
///
///   J_hat_t(tau_J) qdot_j = rdot_t(t_0 + tau_r) + K_t exp(-K_t tau_e) e_t(t_0) + s_{t,j}
///   q-  <= q_j     <= q+,   qdot- <= qdot_j <= qdot+,   qddot- <= qddot_j <= qddot+,   |qdddot_j| <= j+
///
/// for every task t (only its selected rows), J_hat from Eq. 7 with the chosen
/// order, e = [log(R_hat R^T)^vee; p_hat - p]. The cost is
///
///   sum_j 1/2 |q_j - q_ref|^2_{Q_q} + 1/2 |qdot_j|^2_{Q_qdot} + 1/2 |qddot_j|^2_{Q_qddot}
///         + 1/2 |qdddot_j|^2_{Q_qdddot} + sum_t lambda_t / 2 |s_{t,j}|^2
///
/// with diagonal weights. With `eliminate_slack`, s = J_hat qdot - b is substituted
/// into the cost (same minimizer, no equality rows). For one instant and one block
/// (Euler, ExplicitNextStep, NewmarkBeta) the limits are box bounds on alpha;
/// otherwise they are rows of A, except the limits of an instant and kind that only one
/// block of alpha moves (one nonzero coefficient of the map): those are bounds on that
/// block (the tightest of them), and their rows get infinite sides (unless the bounds
/// exclude each other: then every limit is a row, and the solver reports infeasible).
///
/// `step()` builds the QP from the current state, solves it warm-started from
/// the previous working set and, only when the solver reports `optimal` with a
/// finite solution, advances the state to t_0 + dt (instant 0 of the map). Any
/// other outcome is returned as a status and leaves the state untouched; the QP
/// stays available (`problem()`) to be written out with `write_qp_json` (io/qp_json_write.hpp).
///
/// Sizes: with a compile-time model (SerialChain), a compile-time TaskSet and a
/// fixed-size (or the default) solver, every size is a compile-time constant
/// and nothing is allocated at all (the static path); otherwise they are
/// Eigen::Dynamic, allocated at construction. `step()` never touches the heap
/// (provided the model's kinematics, the reference callables and the solver do not).
/// With several instants or blocks, a static QP has limit rows for every derivative
/// kind unless the task set names the limited kinds: limit_kinds<K>(tasks(...)).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <type_traits>
#include <limits>
#include <stdexcept>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "predik/ik/error_dynamics.hpp"
#include "predik/ik/future_jacobian.hpp"
#include "predik/ik/settings.hpp"
#include "predik/ik/task.hpp"
#include "predik/ik/task_set.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"
#include "predik/qp/solver_concept.hpp"
#include "predik/trajectory/linear_map.hpp"

namespace predik {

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
  explicit operator bool() const { return advanced; }
};

/// Selects the default solver of PredictiveIK: ActiveSetSolver with the QP's sizes
/// (fixed when every size is known at compile time).
struct DefaultSolver {};

template <IkModel Model, TrajectoryParameterization Param, class SolverArg = DefaultSolver,
          class Tasks = std::vector<Task<typename Model::Scalar>>>
class PredictiveIK {
 public:
  using Scalar = typename Model::Scalar;
  static constexpr int NV = Model::NV;
  static constexpr int P = Param::num_instants;
  static constexpr int B = Param::num_blocks;
  static constexpr int kDyn = Eigen::Dynamic;
  /// Task rows per instant (compile-time for a TaskSet of fixed-size tasks).
  static constexpr int M = detail::task_rows<Model, Tasks>::value;
  /// Limits are box bounds on alpha for one instant and one block, rows of A otherwise.
  static constexpr bool kBox = P == 1 && B == 1;
  static constexpr int NA = NV == kDyn ? kDyn : B * NV;  ///< alpha
  static constexpr int MT = M == kDyn ? kDyn : P * M;    ///< task rows (and slacks) over the horizon
  /// The slacks are substituted into the cost at compile time (eliminate_slack(tasks(...))).
  static constexpr bool kEliminate = detail::is_slack_eliminated<Tasks>;
  static constexpr int MS = kEliminate ? 0 : MT;  ///< slack variables and task rows of the QP
  /// The kinds of limits the QP may have (limit_kinds<...>(tasks(...)); every kind otherwise): on the static
  /// path each of them has a row (or a bound) at every instant, the other kinds none.
  static constexpr unsigned kLimitKinds = detail::limit_kinds_of<Tasks>;
  static constexpr int kNumLimitKinds = std::popcount(kLimitKinds);
  /// Every size of the QP is a compile-time constant: the static path. It is taken when the model and the
  /// task set have fixed sizes and the QP's constraint matrix fits Eigen's limit for a fixed-size object
  /// (EIGEN_STACK_ALLOCATION_LIMIT, 128 KB by default); larger QPs get dynamic sizes, allocated at construction.
  static constexpr bool kStatic =
      NV != kDyn && M != kDyn &&
      std::size_t(NA + MS) * std::size_t(MS + (kBox ? 0 : kNumLimitKinds * P * NV)) * sizeof(Scalar) <=
          std::size_t(EIGEN_STACK_ALLOCATION_LIMIT);
  static constexpr int NX = kStatic ? NA + MS : kDyn;
  /// At least one row: a box-only static QP (slacks eliminated) gets one zero row with infinite bounds,
  /// since the fixed-size solver has no form without rows.
  static constexpr int MR = kStatic ? std::max(1, MS + (kBox ? 0 : kNumLimitKinds * P * NV)) : kDyn;
  using Solver =
      std::conditional_t<std::is_same_v<SolverArg, DefaultSolver>, ActiveSetSolver<Scalar, NX, MR>, SolverArg>;
  static_assert(QpSolver<Solver>, "PredictiveIK: the solver must model QpSolver (qp/solver_concept.hpp)");
  static_assert(std::is_same_v<typename Solver::Scalar, Scalar>, "PredictiveIK: solver and model scalars differ");
  static_assert((Solver::N == kDyn && Solver::M == kDyn) || (Solver::N == NX && Solver::M == MR),
                "PredictiveIK: a fixed-size solver must have the IK's sizes (NX, MR)");
  /// The QP's sizes: the solver's (a dynamic solver takes the IK's QP with dynamic sizes).
  static constexpr int QN = Solver::N, QM = Solver::M;

  using VectorV = Eigen::Matrix<Scalar, NV, 1>;
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Jacobian = Eigen::Matrix<Scalar, 6, NV>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  using Problem = QpProblem<Scalar, QN, QM>;
  using Result = QpResult<Scalar, QN, QM>;
  using Settings = IkSettings<Scalar, NV>;
  using FrameIndex = std::decay_t<decltype(std::declval<const Model&>().frame_index(std::string{}))>;

  struct State {
    Scalar t = Scalar(0);
    VectorV q, dq, ddq;
  };

  /// Throws std::invalid_argument naming the task, the frame or the setting at fault.
  PredictiveIK(const Model& model, Param param, Tasks tasks, Settings settings = {});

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
  /// Starts at rest at q.
  template <class Q>
  void reset(const Scalar& t, const Eigen::MatrixBase<Q>& q) {
    if (q.size() != n_)
      throw std::invalid_argument("PredictiveIK::reset: q must have " + std::to_string(n_) + " entries");
    state_.t = t;
    state_.q = q;
    state_.dq.setZero();
    state_.ddq.setZero();
    warm_ = false;
  }

  /// Builds and solves the QP at the current state; advances by dt when optimal.
  IkStepResult<Scalar> step();

  const State& state() const { return state_; }
  const Param& parameterization() const { return param_; }
  const Model& model() const { return model_; }
  /// The kinematics workspace of the last assemble(). For a KinematicTree it
  /// is restricted to the task frames (set_active_frames): the other frames
  /// are not computed and asking for them throws; call
  /// data().clear_active_frames() to have every frame computed again.
  typename Model::Data& data() { return data_; }
  /// The QP of the last step() (valid also when it failed): write it with write_qp_json (io/qp_json_write.hpp).
  const Problem& problem() const { return problem_; }
  const Result& result() const { return result_; }
  Solver& solver() { return solver_; }
  /// alpha of the last successful solve (B nv; blocks alpha_0 .. alpha_{B-1}).
  auto alpha() const { return result_.x.head(na_); }
  /// Slack of the last successful solve, per instant then task row (P m).
  const auto& slack() const { return slack_; }
  /// Error e_t(t_0) of task `task` at the last step (6, angular first; unselected rows too; zero for a posture).
  Vector6 task_error(std::size_t task) const { return tasks_.error(task); }
  Eigen::Index num_variables() const { return na_ + ns_; }
  Eigen::Index num_rows() const { return task_rows_ + limit_rows_; }
  Eigen::Index num_task_rows() const { return m_; }
  /// Future Jacobians and right-hand sides of the last step (P m x nv, P m): G qdot_j = b + s.
  const auto& predicted_jacobians() const { return G_; }
  const auto& tracking_rhs() const { return b_; }
  /// Offsets of the linear map at the last step: x_j = (C (x) I) alpha + offsets(d).col(j).
  const auto& offsets(Derivative d) const { return offsets_[std::size_t(d)]; }
  /// The weight (nv) and the limits (nv each) of one derivative order, as resolved at construction.
  const VectorV& weight(Derivative d) const { return weight_[std::size_t(d)]; }
  const VectorV& lower_limit(Derivative d) const { return lo_[std::size_t(d)]; }
  const VectorV& upper_limit(Derivative d) const { return hi_[std::size_t(d)]; }

 private:
  using MatrixG = Eigen::Matrix<Scalar, MT, NV>;
  using VectorT = Eigen::Matrix<Scalar, MT, 1>;
  using VectorM = Eigen::Matrix<Scalar, M, 1>;
  using MatrixOff = Eigen::Matrix<Scalar, NV, P>;
  using MatrixA = Eigen::Matrix<Scalar, NA, NA>;
  using MatrixVV = Eigen::Matrix<Scalar, NV, NV>;
  using MatrixMV = Eigen::Matrix<Scalar, M, NV>;

  const auto& map(int kind) const { return param_.map(Derivative(kind)); }

  /// Rows of instant j (m of them) of a task-row matrix or vector, with the compile-time count where known.
  template <class X>
  static auto rows_of(X& x, int j, Eigen::Index m) {
    return x.template middleRows<M>(j * m, m);
  }
  template <class X>
  static auto segment_of(X& x, int j, Eigen::Index m) {
    return x.template segment<M>(j * m, m);
  }
  /// Block i of nv entries of a vector over alpha.
  template <class X>
  static auto block_of(X& x, int i, Eigen::Index n) {
    return x.template segment<NV>(i * n, n);
  }

  /// a * b; on the static path coefficient-wise and inlined (Eigen sends a fixed-size matrix-vector
  /// product, or a product at its size threshold, to its general kernels with run-time sizes).
  template <class L, class R>
  static auto product(const L& a, const R& b) {
    if constexpr (kStatic)
      return a.lazyProduct(b);
    else
      return a * b;
  }

  /// Every entry finite: x * 0 is 0 for a finite x and NaN otherwise; one vectorizable reduction
  /// instead of allFinite()'s per-entry test.
  template <class X>
  static bool all_finite(const Eigen::MatrixBase<X>& x) {
    if constexpr (std::is_floating_point_v<Scalar>)
      return (x.array() * Scalar(0)).sum() == Scalar(0);
    else
      return x.allFinite();
  }

  /// H's weight part (constant), the slack diagonal, the -I of the task rows and the limit rows of A.
  void build_constant_parts();

  /// Fills the state-dependent parts of the QP. Returns true when the QP is ready; otherwise
  /// sets `failure`: infeasible when a limit on a quantity the variables cannot change is
  /// violated, invalid_input on a non-finite state or reference.
  bool assemble(QpStatus& failure);

  void compute_slack();

  void advance();

  const Model& model_;
  typename Model::Data data_;
  Param param_;
  detail::TaskStore<Model, Tasks> tasks_;
  JacobianPrediction jacobian_prediction_ = JacobianPrediction::second_order;
  bool eliminate_ = false, warm_start_ = true;
  Scalar fixed_limit_tolerance_{1e-9};
  Eigen::Index n_ = 0, m_ = 0, na_ = 0, ns_ = 0, task_rows_ = 0, limit_rows_ = 0;
  std::array<bool, kNumDerivatives> limited_{}, weighted_{};
  /// bound_block_[j][kind]: the only block of alpha that the map moves at instant j for that kind
  /// (its limits are bounds on that block), or -1 (limit rows of A).
  std::array<std::array<int, kNumDerivatives>, std::size_t(P)> bound_block_{};
  std::array<VectorV, kNumDerivatives> weight_, lo_, hi_;
  VectorV posture_;
  State state_;
  TaskReference<Scalar> ref_;
  Jacobian Jhat_;
  MatrixG G_;
  MatrixA H0_;
  MatrixVV W_;
  MatrixMV GL_;
  VectorT b_, slack_;
  VectorM lambda_rows_, res_rows_;
  VectorV res_n_;
  std::array<MatrixOff, kNumDerivatives> offsets_;
  Problem problem_;
  Result result_;
  Solver solver_;
  bool warm_ = false;
};

// Members with a body of any size are defined here, outside the class (not inline): g++ at -O2 compiles an
// inline member in every file that calls it, even for a class declared `extern template` (end of this
// file); defined here, the instantiations libpredik holds are compiled once, there.
template <IkModel Model, TrajectoryParameterization Param, class SolverArg, class Tasks>
PredictiveIK<Model, Param, SolverArg, Tasks>::PredictiveIK(const Model& model, Param param, Tasks tasks,
                                                           Settings settings)
    : model_(model), data_(model), param_(std::move(param)), tasks_(model, std::move(tasks)) {
  n_ = Eigen::Index(model_.nv());
  if (NV != kDyn && n_ != NV) throw std::invalid_argument("PredictiveIK: model.nv() differs from Model::NV");
  eliminate_ = settings.eliminate_slack || kEliminate;
  if (kStatic && eliminate_ != kEliminate)
    throw std::invalid_argument(
        "PredictiveIK: eliminate_slack changes the QP's sizes, which are fixed for a compile-time task set: "
        "write eliminate_slack(tasks(...)) instead of the setting");
  jacobian_prediction_ = settings.jacobian_prediction;
  warm_start_ = settings.warm_start;
  fixed_limit_tolerance_ = settings.fixed_limit_tolerance;
  m_ = 0;
  tasks_.for_each([&](const auto& t) { m_ += t.num_rows(); });
  if (M != kDyn && m_ != M) throw std::logic_error("PredictiveIK: task rows differ from their compile-time count");
  // a tree computes only what the tasks need: the root paths of their
  // frames (a humanoid's legs are skipped when the tasks are its hands)
  if constexpr (requires(typename Model::Data & d, std::span<const std::size_t> f) { d.set_active_frames(model, f); }) {
    std::vector<std::size_t> frames;
    tasks_.for_each([&](const auto& t) {
      if constexpr (requires { t.frame; }) frames.push_back(static_cast<std::size_t>(t.frame));
    });
    if (!frames.empty()) data_.set_active_frames(model_, frames);
  }
  const VectorV zero = VectorV::Zero(n_);
  const VectorV inf = VectorV::Constant(n_, std::numeric_limits<Scalar>::infinity());
  settings.posture_weight.resolve(weight_[0], n_, zero, "posture_weight");
  settings.posture.resolve(posture_, n_, zero, "posture");
  settings.velocity_weight.resolve(weight_[1], n_, zero, "velocity_weight");
  settings.acceleration_weight.resolve(weight_[2], n_, zero, "acceleration_weight");
  settings.jerk_weight.resolve(weight_[3], n_, zero, "jerk_weight");
  settings.position_lower.resolve(lo_[0], n_, VectorV(model_.position_lower()), "position_lower");
  settings.position_upper.resolve(hi_[0], n_, VectorV(model_.position_upper()), "position_upper");
  settings.velocity_limit.resolve(hi_[1], n_, VectorV(model_.velocity_limit()), "velocity_limit");
  settings.acceleration_limit.resolve(hi_[2], n_, VectorV(model_.acceleration_limit()), "acceleration_limit");
  settings.jerk_limit.resolve(hi_[3], n_, inf, "jerk_limit");
  static constexpr const char* weight_names[] = {"posture_weight", "velocity_weight", "acceleration_weight",
                                                 "jerk_weight"};
  for (int kind = 0; kind < kNumDerivatives; ++kind)
    for (Eigen::Index k = 0; k < n_; ++k)
      if (!(weight_[kind][k] >= Scalar(0)) || !std::isfinite(double(weight_[kind][k])))
        throw std::invalid_argument(std::string("PredictiveIK: setting ") + weight_names[kind] +
                                    " must be finite and >= 0 at coordinate " + std::to_string(k));
  for (Eigen::Index k = 0; k < n_; ++k) {
    if (!(lo_[0][k] <= hi_[0][k]))
      throw std::invalid_argument("PredictiveIK: position_lower > position_upper at coordinate " + std::to_string(k));
    for (int kind = 1; kind < kNumDerivatives; ++kind)
      if (!(hi_[kind][k] >= Scalar(0)))
        throw std::invalid_argument("PredictiveIK: negative velocity, acceleration or jerk limit at coordinate " +
                                    std::to_string(k));
  }
  for (int kind = 1; kind < kNumDerivatives; ++kind) lo_[kind] = -hi_[kind];
  for (int kind = 0; kind < kNumDerivatives; ++kind) weighted_[kind] = (weight_[kind].array() != Scalar(0)).any();
  for (int kind = 0; kind < kNumDerivatives; ++kind) {
    // the static path has a row for every allowed kind (its sizes are fixed); the others only for limited kinds
    const bool allowed = (kLimitKinds >> kind) & 1u;
    limited_[kind] = kStatic && !kBox && allowed;  // (bounds need no fixed size)
    for (Eigen::Index k = 0; k < n_; ++k)
      if (std::isfinite(double(lo_[kind][k])) || std::isfinite(double(hi_[kind][k]))) {
        if (!allowed)
          throw std::invalid_argument(std::string("PredictiveIK: a finite ") + derivative_name(Derivative(kind)) +
                                      " limit at coordinate " + std::to_string(k) +
                                      ", but the task set's limit_kinds exclude that kind");
        limited_[kind] = true;
      }
  }

  na_ = Eigen::Index(B) * n_;
  ns_ = eliminate_ ? 0 : Eigen::Index(P) * m_;
  int kinds = 0;
  for (bool l : limited_) kinds += l ? 1 : 0;
  task_rows_ = eliminate_ ? 0 : Eigen::Index(P) * m_;
  limit_rows_ = kBox ? 0 : Eigen::Index(P) * n_ * kinds;
  const Eigen::Index nx = na_ + ns_, mrows = task_rows_ + limit_rows_;
  if constexpr (QN == kDyn) {
    problem_.resize(nx, mrows);
    result_.resize(nx, mrows);
    solver_.reserve(nx, mrows);
  }

  G_.setZero(Eigen::Index(P) * m_, n_);
  b_.setZero(Eigen::Index(P) * m_);
  lambda_rows_.resize(m_);
  Eigen::Index row = 0;
  tasks_.for_each([&](const auto& t) {
    for (int c = 0; c < t.num_rows(); ++c) lambda_rows_[row++] = t.weight;
  });
  for (auto& O : offsets_) O.setZero(n_, P);
  Jhat_.setZero(6, n_);
  if (eliminate_) {
    W_.setZero(n_, n_);
    GL_.setZero(m_, n_);
  }
  res_rows_.setZero(m_);
  slack_.setZero(Eigen::Index(P) * m_);
  res_n_.setZero(n_);
  state_.q.setZero(n_);
  state_.dq.setZero(n_);
  state_.ddq.setZero(n_);

  build_constant_parts();
}

template <IkModel Model, TrajectoryParameterization Param, class SolverArg, class Tasks>
auto PredictiveIK<Model, Param, SolverArg, Tasks>::step() -> IkStepResult<Scalar> {
  IkStepResult<Scalar> out;
  if (assemble(out.status)) {
    solver_.settings().warm_start = warm_start_ && warm_;
    out.status = solver_.solve(problem_, result_);
    out.iterations = result_.iterations;
    out.objective = result_.objective;
    if (out.status == QpStatus::optimal && !all_finite(result_.x)) out.status = QpStatus::numerical_issue;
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

template <IkModel Model, TrajectoryParameterization Param, class SolverArg, class Tasks>
void PredictiveIK<Model, Param, SolverArg, Tasks>::build_constant_parts() {
  H0_.setZero(na_, na_);
  for (int kind = 0; kind < kNumDerivatives; ++kind) {
    const auto& C = map(kind).C;
    for (int i1 = 0; i1 < B; ++i1)
      for (int i2 = 0; i2 < B; ++i2) {
        Scalar c(0);
        for (int j = 0; j < P; ++j) c += C(j, i1) * C(j, i2);
        if (c != Scalar(0)) H0_.block(i1 * n_, i2 * n_, n_, n_).diagonal() += c * weight_[kind];
      }
  }
  problem_.H.setZero();
  problem_.H.topLeftCorner(na_, na_) = H0_;
  // one block (Euler, ExplicitNextStep, Newmark) in the slack form: H = diag(weights, lambdas), and the
  // solver may read its diagonal only
  problem_.hessian_diagonal = (B == 1 && !eliminate_);
  for (int j = 0; j < P && ns_ > 0; ++j)
    for (Eigen::Index r = 0; r < m_; ++r) problem_.H(na_ + j * m_ + r, na_ + j * m_ + r) = lambda_rows_[r];
  problem_.A.setZero();
  for (Eigen::Index r = task_rows_ + limit_rows_; r < problem_.A.rows(); ++r) {  // the padding row, if any
    problem_.lA[r] = -std::numeric_limits<Scalar>::infinity();
    problem_.uA[r] = std::numeric_limits<Scalar>::infinity();
  }
  for (Eigen::Index r = 0; r < task_rows_; ++r) problem_.A(r, na_ + r) = Scalar(-1);
  Eigen::Index row = task_rows_;
  if (!kBox)
    for (int j = 0; j < P; ++j)
      for (int kind = 0; kind < kNumDerivatives; ++kind) {
        int& only = bound_block_[std::size_t(j)][std::size_t(kind)];
        int nonzero = 0;
        for (int i = 0; i < B; ++i)
          if (map(kind).C(j, i) != Scalar(0)) {
            only = i;
            ++nonzero;
          }
        if (nonzero != 1) only = -1;
        if (!limited_[kind]) continue;
        for (Eigen::Index k = 0; k < n_; ++k, ++row)
          for (int i = 0; i < B; ++i) problem_.A(row, i * n_ + k) = map(kind).C(j, i);
      }
}

template <IkModel Model, TrajectoryParameterization Param, class SolverArg, class Tasks>
bool PredictiveIK<Model, Param, SolverArg, Tasks>::assemble(QpStatus& failure) {
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  if (!all_finite(state_.q) || !all_finite(state_.dq) || !all_finite(state_.ddq)) {
    failure = QpStatus::invalid_input;
    return false;
  }
  forward_kinematics(model_, data_, state_.q, state_.dq, state_.ddq);
  tasks_.for_each([&](auto& t) { t.start(model_, data_, state_, ref_); });
  for (int j = 0; j < P; ++j) {
    const InstantTimes<Scalar>& tm = param_.times[std::size_t(j)];
    Eigen::Index row = j * m_;
    tasks_.for_each([&](auto& t) {
      const int c = t.num_rows();
      t.fill(jacobian_prediction_, tm, state_.t, Jhat_, ref_, G_.middleRows(row, c), b_.segment(row, c));
      row += c;
    });
    for (int kind = 0; kind < kNumDerivatives; ++kind)
      param_.offset(Derivative(kind), j, state_.q, state_.dq, state_.ddq, offsets_[kind].col(j));
  }
  if (!all_finite(G_) || !all_finite(b_)) {
    failure = QpStatus::invalid_input;
    return false;
  }

  // Gradient of the weight terms.
  auto& g = problem_.g;
  g.setZero();
  for (int kind = 0; kind < kNumDerivatives; ++kind) {
    if (!weighted_[kind]) continue;  // a zero weight adds nothing
    const auto& C = map(kind).C;
    for (int j = 0; j < P; ++j) {
      if (kind == 0)
        res_n_ = weight_[0].cwiseProduct(offsets_[0].col(j) - posture_);
      else
        res_n_ = weight_[kind].cwiseProduct(offsets_[kind].col(j));
      for (int i = 0; i < B; ++i)
        if (C(j, i) != Scalar(0)) block_of(g, i, n_) += C(j, i) * res_n_;
    }
  }

  // Tracking constraints: rows of A, or least-squares terms of the cost.
  const auto& Cv = param_.velocity.C;
  if (!eliminate_) {
    for (int j = 0; j < P; ++j) {
      const auto Gj = rows_of(G_, j, m_);
      res_rows_.noalias() = product(Gj, offsets_[1].col(j));
      for (int i = 0; i < B; ++i) problem_.A.template block<M, NV>(j * m_, i * n_, m_, n_) = Cv(j, i) * Gj;
      segment_of(problem_.lA, j, m_) = segment_of(b_, j, m_) - res_rows_;
      segment_of(problem_.uA, j, m_) = segment_of(problem_.lA, j, m_);
    }
  } else if constexpr (!kStatic || kEliminate) {  // sizes fixed for the slack form do not fit this form
    problem_.H = H0_;
    for (int j = 0; j < P; ++j) {
      const auto Gj = rows_of(G_, j, m_);
      GL_.noalias() = lambda_rows_.asDiagonal() * Gj;
      W_.noalias() = product(Gj.transpose(), GL_);
      res_rows_.noalias() = product(Gj, offsets_[1].col(j));
      res_rows_ -= segment_of(b_, j, m_);
      res_n_.noalias() = product(GL_.transpose(), res_rows_);
      for (int i1 = 0; i1 < B; ++i1) {
        block_of(g, i1, n_) += Cv(j, i1) * res_n_;
        for (int i2 = 0; i2 < B; ++i2)
          problem_.H.template block<NV, NV>(i1 * n_, i2 * n_, n_, n_) += (Cv(j, i1) * Cv(j, i2)) * W_;
      }
    }
  }

  // Limits.
  problem_.lb.setConstant(-inf);
  problem_.ub.setConstant(inf);
  // lo <= c alpha_block + d <= hi at instant j, one coordinate at a time, intersected with the bounds so far
  auto tighten_bounds = [&](int kind, int j, Scalar c, Eigen::Index block) {
    for (Eigen::Index k = 0; k < n_; ++k) {
      const Scalar d = offsets_[kind](k, j);
      Scalar l = (lo_[kind][k] - d) / c, u = (hi_[kind][k] - d) / c;
      if (c < Scalar(0)) std::swap(l, u);
      const Eigen::Index v = block * n_ + k;
      if (l > problem_.lb[v]) problem_.lb[v] = l;
      if (u < problem_.ub[v]) problem_.ub[v] = u;
    }
  };
  if constexpr (kBox) {
    for (int kind = 0; kind < kNumDerivatives; ++kind) {
      if (!limited_[kind]) continue;
      const Scalar c = map(kind).C(0, 0);
      if (c != Scalar(0)) {
        tighten_bounds(kind, 0, c, 0);
        continue;
      }
      for (Eigen::Index k = 0; k < n_; ++k) {  // alpha cannot move it: the limit holds or the step fails
        const Scalar d = offsets_[kind](k, 0);
        if (d < lo_[kind][k] - fixed_limit_tolerance_ || d > hi_[kind][k] + fixed_limit_tolerance_) {
          failure = QpStatus::infeasible;
          return false;
        }
      }
    }
    for (Eigen::Index k = 0; k < n_; ++k)
      if (problem_.lb[k] > problem_.ub[k]) {
        failure = QpStatus::infeasible;
        return false;
      }
  } else {
    auto limit_rows = [&](int j, int kind, Eigen::Index row) {
      problem_.lA.template segment<NV>(row, n_) = lo_[kind] - offsets_[kind].col(j);
      problem_.uA.template segment<NV>(row, n_) = hi_[kind] - offsets_[kind].col(j);
    };
    Eigen::Index row = task_rows_;
    bool bounded = false;
    for (int j = 0; j < P; ++j)
      for (int kind = 0; kind < kNumDerivatives; ++kind) {
        if (!limited_[kind]) continue;
        const int only = bound_block_[std::size_t(j)][std::size_t(kind)];
        if (only >= 0) {  // bounds on the one block the limit involves; its rows are inactive
          bounded = true;
          problem_.lA.template segment<NV>(row, n_).setConstant(-inf);
          problem_.uA.template segment<NV>(row, n_).setConstant(inf);
          tighten_bounds(kind, j, map(kind).C(j, only), only);
        } else {
          limit_rows(j, kind, row);
        }
        row += n_;
      }
    bool empty = false;
    if (bounded)
      for (Eigen::Index v = 0; v < na_; ++v) empty = empty || problem_.lb[v] > problem_.ub[v];
    if (empty) {  // limits that exclude each other: as rows, for the solver to decide (and a QP that can be written)
      problem_.lb.setConstant(-inf);
      problem_.ub.setConstant(inf);
      row = task_rows_;
      for (int j = 0; j < P; ++j)
        for (int kind = 0; kind < kNumDerivatives; ++kind) {
          if (!limited_[kind]) continue;
          limit_rows(j, kind, row);
          row += n_;
        }
    }
  }
  return true;
}

template <IkModel Model, TrajectoryParameterization Param, class SolverArg, class Tasks>
void PredictiveIK<Model, Param, SolverArg, Tasks>::compute_slack() {
  for (int j = 0; j < P; ++j) {
    param_.evaluate(Derivative::velocity, j, result_.x.head(na_), offsets_[1].col(j), res_n_);
    segment_of(slack_, j, m_).noalias() = product(rows_of(G_, j, m_), res_n_);
    segment_of(slack_, j, m_) -= segment_of(b_, j, m_);
  }
}

template <IkModel Model, TrajectoryParameterization Param, class SolverArg, class Tasks>
void PredictiveIK<Model, Param, SolverArg, Tasks>::advance() {
  const auto alpha = result_.x.head(na_);
  param_.evaluate(Derivative::position, 0, alpha, offsets_[0].col(0), state_.q);
  param_.evaluate(Derivative::velocity, 0, alpha, offsets_[1].col(0), state_.dq);
  param_.evaluate(Derivative::acceleration, 0, alpha, offsets_[2].col(0), state_.ddq);
  state_.t += param_.dt;
}

template <class Model, class Param, class... Ts>
PredictiveIK(const Model&, Param, TaskSet<Ts...>, IkSettings<typename Model::Scalar, Model::NV>)
    -> PredictiveIK<Model, Param, DefaultSolver, TaskSet<Ts...>>;
template <class Model, class Param, class... Ts>
PredictiveIK(const Model&, Param, TaskSet<Ts...>) -> PredictiveIK<Model, Param, DefaultSolver, TaskSet<Ts...>>;
template <class Model, class Param, class Set>
PredictiveIK(const Model&, Param, SlackEliminated<Set>, IkSettings<typename Model::Scalar, Model::NV>)
    -> PredictiveIK<Model, Param, DefaultSolver, SlackEliminated<Set>>;
template <class Model, class Param, class Set>
PredictiveIK(const Model&, Param, SlackEliminated<Set>)
    -> PredictiveIK<Model, Param, DefaultSolver, SlackEliminated<Set>>;
template <class Model, class Param, class Set, unsigned Kinds>
PredictiveIK(const Model&, Param, LimitKinds<Set, Kinds>, IkSettings<typename Model::Scalar, Model::NV>)
    -> PredictiveIK<Model, Param, DefaultSolver, LimitKinds<Set, Kinds>>;
template <class Model, class Param, class Set, unsigned Kinds>
PredictiveIK(const Model&, Param, LimitKinds<Set, Kinds>)
    -> PredictiveIK<Model, Param, DefaultSolver, LimitKinds<Set, Kinds>>;
template <class Model, class Param, class S>
PredictiveIK(const Model&, Param, std::vector<Task<S>>, IkSettings<typename Model::Scalar, Model::NV>)
    -> PredictiveIK<Model, Param, DefaultSolver, std::vector<Task<S>>>;
template <class Model, class Param, class S>
PredictiveIK(const Model&, Param, std::vector<Task<S>>)
    -> PredictiveIK<Model, Param, DefaultSolver, std::vector<Task<S>>>;

}  // namespace predik

#include "predik/config.hpp"
#if PREDIK_EXTERN_TEMPLATES  // compiled once in libpredik (src/lib/predictive_ik_tree.cpp)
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
