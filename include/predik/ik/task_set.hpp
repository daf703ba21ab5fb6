#pragma once
/// \file
/// Compile-time task sets: each task type knows how many rows it adds to the
/// QP, so that with a compile-time model (SerialChain) and a parameterization of
/// fixed horizon every size of the IK's QP is a compile-time constant.
///
///     auto set = tasks(PoseTask{.frame = "flange", .reference = circle},
///                      PositionTask<decltype(f), axes::xy>{.frame = "elbow", .reference = f, .weight = 10});
///
/// The reference of a frame task is any callable `void(const Scalar& t, TaskReference<Scalar>& out)`
/// (its own type per task: no std::function, no allocation). A PostureTask pulls
/// every joint towards a target posture through slack rows, like the frame tasks.
///
/// The run-time form (`std::vector<Task<Scalar>>`, task.hpp) goes through the
/// same per-task code (detail::FrameTaskSlot): the two forms give the same QP.

#include <Eigen/Core>
#include <array>
#include <bit>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "predik/ik/error_dynamics.hpp"
#include "predik/ik/future_jacobian.hpp"
#include "predik/ik/task.hpp"
#include "predik/trajectory/linear_map.hpp"

namespace predik {

/// Linear axes of a PositionTask: bit k is the world axis x, y, z (k = 0, 1, 2).
namespace axes {
inline constexpr unsigned x = 1, y = 2, z = 4, xy = 3, xz = 5, yz = 6, xyz = 7;
}  // namespace axes

/// The frame's origin follows the reference's position on the chosen world axes (rows vx vy vz).
template <class Ref, unsigned Axes = axes::xyz>
struct PositionTask {
  static_assert(Axes >= 1 && Axes <= 7, "PositionTask: Axes is a non-empty mask of axes::x | axes::y | axes::z");
  static constexpr int rows = std::popcount(Axes);
  static constexpr std::array<int, rows> motion_rows = [] {
    std::array<int, rows> r{};
    int c = 0;
    for (int k = 0; k < 3; ++k)
      if (Axes & (1u << k)) r[std::size_t(c++)] = 3 + k;
    return r;
  }();
  std::string frame;
  Ref reference;
  double gain = 10;      ///< K of edot = -K e (1/s)
  double weight = 1000;  ///< lambda: weight of the slack
};

/// The frame's orientation follows the reference's (rows wx wy wz).
template <class Ref>
struct OrientationTask {
  static constexpr int rows = 3;
  static constexpr std::array<int, 3> motion_rows{0, 1, 2};
  std::string frame;
  Ref reference;
  double gain = 10;
  double weight = 1000;
};

/// The frame's full pose follows the reference (6 rows, angular first).
template <class Ref>
struct PoseTask {
  static constexpr int rows = 6;
  static constexpr std::array<int, 6> motion_rows{0, 1, 2, 3, 4, 5};
  std::string frame;
  Ref reference;
  double gain = 10;
  double weight = 1000;
};

/// Every joint towards a constant posture: qdot_j = K exp(-K tau) (target - q) + s (nv rows).
template <class Target>
struct PostureTask {
  static constexpr int rows = Target::RowsAtCompileTime;
  Target target;
  double gain = 1;
  double weight = 1;
};

/// A compile-time set of tasks (a tuple of task types).
template <class... Ts>
struct TaskSet {
  static_assert(sizeof...(Ts) >= 1, "TaskSet: at least one task");
  std::tuple<Ts...> items;
};

template <class... Ts>
TaskSet<std::decay_t<Ts>...> tasks(Ts&&... t) {
  return TaskSet<std::decay_t<Ts>...>{std::tuple<std::decay_t<Ts>...>(std::forward<Ts>(t)...)};
}

/// A task set whose slacks are substituted into the cost at compile time (the `eliminate_slack` form of
/// docs/ik.md: same minimizer, no slack variables and no task rows), so that the static path can have it:
/// `eliminate_slack(tasks(...))`.
template <class Set>
struct SlackEliminated {
  Set set;
};

template <class... Ts>
SlackEliminated<TaskSet<Ts...>> eliminate_slack(TaskSet<Ts...> set) {
  return {std::move(set)};
}

/// Derivative kinds that may be limited (bit k is Derivative k), for limit_kinds<...>(tasks(...)).
namespace limit {
inline constexpr unsigned none = 0, position = 1, velocity = 2, acceleration = 4, jerk = 8, all = 15;
}  // namespace limit

/// A task set with the kinds of limits the QP has, known at compile time: the static path then has rows
/// (or bounds) only for these kinds, instead of rows for every kind at every instant, most of them with
/// infinite bounds. A finite limit of another kind (from the settings or the model) is refused at
/// construction. Without it every kind is kept (Kinds = limit::all). `limit_kinds<limit::velocity>(tasks(...))`;
/// it combines with eliminate_slack in either order.
template <class Set, unsigned Kinds>
struct LimitKinds {
  static_assert(Kinds <= limit::all, "LimitKinds: Kinds is a mask of limit::position | velocity | acceleration | jerk");
  Set set;
};

template <unsigned Kinds, class... Ts>
LimitKinds<TaskSet<Ts...>, Kinds> limit_kinds(TaskSet<Ts...> set) {
  return {std::move(set)};
}
template <unsigned Kinds, class Set>
LimitKinds<SlackEliminated<Set>, Kinds> limit_kinds(SlackEliminated<Set> set) {
  return {std::move(set)};
}
template <unsigned Kinds, class... Ts>
LimitKinds<SlackEliminated<TaskSet<Ts...>>, Kinds> eliminate_slack(LimitKinds<TaskSet<Ts...>, Kinds> set) {
  return {SlackEliminated<TaskSet<Ts...>>{std::move(set.set)}};
}

namespace detail {

/// Throws naming the task (`who()` builds the name only then: no allocation on success).
template <class Who, class G, class W>
void check_gains(const Who& who, const G& gain, const W& weight) {
  using std::isfinite;
  if (!(gain >= G(0)) || !isfinite(gain)) throw std::invalid_argument(who() + ": gain K must be finite and >= 0");
  if (!(weight > W(0)) || !isfinite(weight))
    throw std::invalid_argument(who() + ": slack weight lambda must be finite and > 0");
}

/// One frame task inside the IK: its frame, its rows of the 6-D motion vector (Rows of them, or a
/// run-time count), the Jacobians and error at t_0. The same code serves both task forms.
template <class Model, class Ref, int Rows>
struct FrameTaskSlot {
  using Scalar = typename Model::Scalar;
  using Jacobian = Eigen::Matrix<Scalar, 6, Model::NV>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  using FrameIndex = std::decay_t<decltype(std::declval<const Model&>().frame_index(std::string{}))>;
  static constexpr int rows = Rows;

  FrameIndex frame;
  std::array<int, 6> motion_rows{};
  int count = 0;
  Scalar gain, weight;
  Ref reference;
  std::array<Jacobian, 3> J{};  ///< J, Jdot, Jddot at t_0
  Vector6 error = Vector6::Zero();

  int num_rows() const { return Rows == Eigen::Dynamic ? count : Rows; }
  int motion_row(int c) const { return motion_rows[std::size_t(c)]; }

  template <class Data, class State>
  void start(const Model& model, Data& data, const State& s, TaskReference<Scalar>& ref) {
    frame_jacobians<2>(model, data, frame, J);
    reference(s.t, ref);
    error = pose_error(ref.pose, frame_placement(model, data, frame));
  }

  /// Rows of G (num_rows() x nv) and b of instant `tm`: G qdot_j = b + s.
  template <class G, class B>
  void fill(JacobianPrediction prediction, const InstantTimes<Scalar>& tm, const Scalar& t0, Jacobian& Jhat,
            TaskReference<Scalar>& ref, const Eigen::MatrixBase<G>& G_, const Eigen::MatrixBase<B>& b_) {
    using std::exp;
    auto& Gr = const_cast<Eigen::MatrixBase<G>&>(G_);
    auto& br = const_cast<Eigen::MatrixBase<B>&>(b_);
    predict_jacobian(prediction, tm.jacobian, J[0], J[1], J[2], Jhat);
    reference(t0 + tm.reference, ref);
    const Scalar decay = gain * exp(-gain * tm.error);
    for (int c = 0; c < num_rows(); ++c) {
      const int k = motion_row(c);
      Gr.row(c) = Jhat.row(k);
      br[c] = ref.velocity[k] + decay * error[k];
    }
  }
  const Vector6& error6() const { return error; }
};

/// A posture task inside the IK: G = I, b = K exp(-K tau) (target - q_0).
template <class Model, class Target>
struct PostureTaskSlot {
  using Scalar = typename Model::Scalar;
  using Jacobian = Eigen::Matrix<Scalar, 6, Model::NV>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  static constexpr int rows = Target::RowsAtCompileTime;

  Target target;
  Scalar gain, weight;
  Eigen::Matrix<Scalar, Target::RowsAtCompileTime, 1> error;

  int num_rows() const { return int(target.size()); }

  template <class Data, class State>
  void start(const Model&, Data&, const State& s, TaskReference<Scalar>&) {
    error = target - s.q;
  }

  template <class G, class B>
  void fill(JacobianPrediction, const InstantTimes<Scalar>& tm, const Scalar&, Jacobian&, TaskReference<Scalar>&,
            const Eigen::MatrixBase<G>& G_, const Eigen::MatrixBase<B>& b_) {
    using std::exp;
    auto& Gr = const_cast<Eigen::MatrixBase<G>&>(G_);
    auto& br = const_cast<Eigen::MatrixBase<B>&>(b_);
    Gr.setIdentity();
    br = (gain * exp(-gain * tm.error)) * error;
  }
  Vector6 error6() const { return Vector6::Zero(); }
};

/// The slot of a compile-time task type.
template <class Model, class T>
struct slot_of;
template <class Model, class Ref, unsigned Axes>
struct slot_of<Model, PositionTask<Ref, Axes>> {
  using type = FrameTaskSlot<Model, Ref, PositionTask<Ref, Axes>::rows>;
};
template <class Model, class Ref>
struct slot_of<Model, OrientationTask<Ref>> {
  using type = FrameTaskSlot<Model, Ref, 3>;
};
template <class Model, class Ref>
struct slot_of<Model, PoseTask<Ref>> {
  using type = FrameTaskSlot<Model, Ref, 6>;
};
template <class Model, class Target>
struct slot_of<Model, PostureTask<Target>> {
  using type = PostureTaskSlot<Model, Target>;
};

template <class Model, class T>
auto make_slot(const Model& model, T&& t) {
  using Task = std::decay_t<T>;
  using Slot = typename slot_of<Model, Task>::type;
  using Scalar = typename Model::Scalar;
  if constexpr (requires { t.target; }) {
    if (t.target.size() != model.nv())
      throw std::invalid_argument("PredictiveIK: posture task has " + std::to_string(t.target.size()) +
                                  " entries, the model has " + std::to_string(model.nv()) + " coordinates");
    return Slot{std::forward<T>(t).target, Scalar(t.gain), Scalar(t.weight), {}};
  } else {
    Slot s{model.frame_index(t.frame), {}, Task::rows, Scalar(t.gain), Scalar(t.weight), std::forward<T>(t).reference};
    for (int c = 0; c < Task::rows; ++c) s.motion_rows[std::size_t(c)] = Task::motion_rows[std::size_t(c)];
    return s;
  }
}

template <class T>
std::string task_name(const T& t, std::size_t i) {
  if constexpr (requires { t.frame; })
    return "PredictiveIK: task " + std::to_string(i) + " (frame '" + t.frame + "')";
  else
    return "PredictiveIK: task " + std::to_string(i) + " (posture)";
}

/// Rows per instant of a task container: a compile-time constant, or Eigen::Dynamic.
template <class Model, class Tasks>
struct task_rows {
  static constexpr int value = Eigen::Dynamic;  // std::vector<Task<Scalar>>
};
template <class Model, class... Ts>
struct task_rows<Model, TaskSet<Ts...>> {
  static constexpr bool all_fixed = ((Ts::rows != Eigen::Dynamic) && ...);
  static constexpr int value = all_fixed ? (0 + ... + Ts::rows) : Eigen::Dynamic;
};

template <class Model, class Set>
struct task_rows<Model, SlackEliminated<Set>> : task_rows<Model, Set> {};

template <class Model, class Set, unsigned Kinds>
struct task_rows<Model, LimitKinds<Set, Kinds>> : task_rows<Model, Set> {};

template <class T>
inline constexpr bool is_slack_eliminated = false;
template <class Set>
inline constexpr bool is_slack_eliminated<SlackEliminated<Set>> = true;
template <class Set, unsigned Kinds>
inline constexpr bool is_slack_eliminated<LimitKinds<Set, Kinds>> = is_slack_eliminated<Set>;

/// The kinds of limits a task container allows (limit::all but for limit_kinds<...>(tasks(...))).
template <class T>
inline constexpr unsigned limit_kinds_of = limit::all;
template <class Set, unsigned Kinds>
inline constexpr unsigned limit_kinds_of<LimitKinds<Set, Kinds>> = Kinds;

/// The tasks inside the IK: a tuple of slots (compile-time set) or a vector of slots (run-time list).
template <class Model, class Tasks>
class TaskStore;

template <class Model>
class TaskStore<Model, std::vector<Task<typename Model::Scalar>>> {
 public:
  using Scalar = typename Model::Scalar;
  using Slot = FrameTaskSlot<Model, ReferenceFunction<Scalar>, Eigen::Dynamic>;

  TaskStore(const Model& model, std::vector<Task<Scalar>> tasks) {
    if (tasks.empty()) throw std::invalid_argument("PredictiveIK: no task");
    slots_.reserve(tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      auto& t = tasks[i];
      const std::string who = task_name(t, i);
      if (!t.reference) throw std::invalid_argument(who + ": no reference trajectory");
      check_gains([&] { return who; }, t.gain, t.slack_weight);
      if (t.axes.count() == 0) throw std::invalid_argument(who + ": no axis selected");
      Slot s{model.frame_index(t.frame), {}, 0, t.gain, t.slack_weight, std::move(t.reference)};
      for (int k = 0; k < 6; ++k)
        if (t.axes.rows[std::size_t(k)]) s.motion_rows[std::size_t(s.count++)] = k;
      for (auto& J : s.J) J.setZero(6, model.nv());
      slots_.push_back(std::move(s));
    }
  }
  template <class F>
  void for_each(F&& f) {
    for (auto& s : slots_) f(s);
  }
  template <class F>
  void for_each(F&& f) const {
    for (const auto& s : slots_) f(s);
  }
  std::size_t size() const { return slots_.size(); }
  Eigen::Matrix<Scalar, 6, 1> error(std::size_t i) const { return slots_.at(i).error; }

 private:
  std::vector<Slot> slots_;
};

template <class Model, class... Ts>
class TaskStore<Model, TaskSet<Ts...>> {
 public:
  using Scalar = typename Model::Scalar;

  TaskStore(const Model& model, TaskSet<Ts...> set)
      : slots_(make_slots(model, std::move(set), std::index_sequence_for<Ts...>{})) {}

  template <class F>
  void for_each(F&& f) {
    std::apply([&](auto&... s) { (f(s), ...); }, slots_);
  }
  template <class F>
  void for_each(F&& f) const {
    std::apply([&](const auto&... s) { (f(s), ...); }, slots_);
  }
  static constexpr std::size_t size() { return sizeof...(Ts); }
  Eigen::Matrix<Scalar, 6, 1> error(std::size_t i) const {
    if (i >= size()) throw std::out_of_range("PredictiveIK::task_error: no task " + std::to_string(i));
    Eigen::Matrix<Scalar, 6, 1> e = Eigen::Matrix<Scalar, 6, 1>::Zero();
    std::size_t k = 0;
    for_each([&](const auto& s) {
      if (k++ == i) e = s.error6();
    });
    return e;
  }

 private:
  template <std::size_t... I>
  static auto make_slots(const Model& model, TaskSet<Ts...>&& set, std::index_sequence<I...>) {
    (check_gains([&] { return task_name(std::get<I>(set.items), I); }, std::get<I>(set.items).gain,
                 std::get<I>(set.items).weight),
     ...);
    return std::tuple<typename slot_of<Model, Ts>::type...>{make_slot(model, std::move(std::get<I>(set.items)))...};
  }
  std::tuple<typename slot_of<Model, Ts>::type...> slots_;
};

template <class Model, class Set>
class TaskStore<Model, SlackEliminated<Set>> : public TaskStore<Model, Set> {
 public:
  TaskStore(const Model& model, SlackEliminated<Set> s) : TaskStore<Model, Set>(model, std::move(s.set)) {}
};

template <class Model, class Set, unsigned Kinds>
class TaskStore<Model, LimitKinds<Set, Kinds>> : public TaskStore<Model, Set> {
 public:
  TaskStore(const Model& model, LimitKinds<Set, Kinds> s) : TaskStore<Model, Set>(model, std::move(s.set)) {}
};

}  // namespace detail
}  // namespace predik
