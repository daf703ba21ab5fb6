#pragma once
/// \file
/// Compile-time serial chain `SerialChain<Scalar, Joints...>` (the Model) and
/// its Data. The joint list is a template pack expanded with fold expressions:
/// fixed-size Eigen, no heap allocation in forward_kinematics or
/// frame_jacobians.
///
/// Frames: 0 is "base" (the world), i = 1..N is the child frame of joint i-1
/// ("link1".."linkN", the joint frame), and add_frame() appends frames rigidly
/// attached to a joint frame (e.g. a tool tip).
/// Joint i: `parent_T_joint(q) = placement[i] * motion_i(q)`, where parent is
/// the frame of joint i-1 (the base for i = 0).

#include <array>
#include <cmath>
#include <vector>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "predik/multibody/detail/kinematics_step.hpp"
#include "predik/multibody/detail/simd_kinematics.hpp"
#include "predik/multibody/frame_state.hpp"
#include "predik/multibody/joints.hpp"
#include "predik/spatial/transform.hpp"

namespace predik {

template <class Scalar_, class... Joints>
class SerialChain {
 public:
  using Scalar = Scalar_;
  static constexpr std::size_t num_joints = sizeof...(Joints);
  static constexpr int NV = (0 + ... + Joints::nv);
  static constexpr std::size_t max_extra_frames = 8;
  using Vector = Eigen::Matrix<Scalar, NV, 1>;
  using Jacobian = Eigen::Matrix<Scalar, 6, NV>;
  using FrameIndex = std::size_t;
  using JointTuple = std::tuple<Joints...>;
  using Placements = std::array<Transform<Scalar>, num_joints>;

  /// coordinate[i]: index in q of joint i, -1 for a fixed joint.
  static constexpr std::array<int, num_joints> coordinate = [] {
    std::array<int, num_joints> c{};
    constexpr std::array<int, num_joints> nvs{Joints::nv...};
    int n = 0;
    for (std::size_t i = 0; i < num_joints; ++i) c[i] = nvs[i] ? n++ : -1;
    return c;
  }();

  struct Data {
    Data() = default;
    explicit Data(const SerialChain&) {}
    std::array<FrameState<Scalar>, num_joints + 1> link{};   ///< link[0] base, link[i+1] frame of joint i
    std::array<AxisDerivatives<Scalar>, num_joints> axis{};  ///< world axis derivatives per joint
    std::array<FrameState<Scalar>, max_extra_frames> extra{};
    std::array<Vector, kMaxDerivativeOrder + 1> qd{};  ///< last q, dq, ... given to forward_kinematics
    int order = -1;                                    ///< derivative order of the last forward_kinematics
    /// State of the vector path (detail/simd_kinematics.hpp, double only):
    /// axis derivatives of joint i, origin derivatives of link i.
    struct Slots {
      std::array<std::array<detail::Slot4, kMaxDerivativeOrder + 1>, num_joints> z{};
      std::array<std::array<detail::Slot4, kMaxDerivativeOrder + 1>, num_joints + 1> p{};
    };
    struct NoSlots {};
    std::conditional_t<std::is_same_v<Scalar, double>, Slots, NoSlots> simd{};
  };

  /// placements[i]: frame of joint i-1 (base for i = 0) to frame of joint i at q = 0.
  explicit SerialChain(const Placements& placements, JointTuple joints = {})
      : placement_(placements), joints_(std::move(joints)) {
    for (std::size_t i = 0; i < num_joints; ++i) {
      joint_name_[i] = "joint" + std::to_string(i + 1);
      for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(detail::scalar_value(placement_[i].p[a])))
          throw std::invalid_argument("SerialChain: non-finite placement of " + joint_name_[i]);
        for (int b = 0; b < 3; ++b)
          if (!std::isfinite(detail::scalar_value(placement_[i].R(a, b))))
            throw std::invalid_argument("SerialChain: non-finite placement of " + joint_name_[i]);
      }
    }
    normalize_axes(std::make_index_sequence<num_joints>{});
    for (std::size_t i = 0; i < num_joints; ++i) rotation_[i] = detail::classify_rotation(placement_[i].R);
    frame_name_[0] = "base";
    for (std::size_t i = 1; i <= num_joints; ++i) frame_name_[i] = "link" + std::to_string(i);
    const Scalar inf = Scalar(std::numeric_limits<double>::infinity());
    lower_ = Vector::Constant(-inf);
    upper_ = Vector::Constant(inf);
    velocity_ = Vector::Constant(inf);
    acceleration_ = Vector::Constant(inf);
  }

  /// Adds a frame rigidly attached to the frame of joint `parent_joint_index`
  /// (0-based) by `placement` (joint_T_frame). Returns its FrameIndex.
  FrameIndex add_frame(std::string name, std::size_t parent_joint_index, const Transform<Scalar>& placement) {
    if (parent_joint_index >= num_joints)
      throw std::invalid_argument("add_frame '" + name + "': joint index " + std::to_string(parent_joint_index) +
                                  " out of range (chain has " + std::to_string(num_joints) + " joints)");
    if (num_extra_ >= max_extra_frames)
      throw std::invalid_argument("add_frame '" + name + "': more than " + std::to_string(max_extra_frames) +
                                  " extra frames");
    for (std::size_t f = 0; f < num_frames(); ++f)
      if (frame_name(f) == name) throw std::invalid_argument("add_frame: duplicate frame name '" + name + "'");
    extra_[num_extra_] =
        ExtraFrame{std::move(name), parent_joint_index, placement, detail::classify_rotation(placement.R)};
    return num_joints + 1 + num_extra_++;
  }

  std::size_t num_frames() const { return num_joints + 1 + num_extra_; }
  const std::string& frame_name(FrameIndex f) const {
    return f <= num_joints ? frame_name_[f] : extra_[f - num_joints - 1].name;
  }
  FrameIndex frame_index(std::string_view name) const {
    for (std::size_t f = 0; f < num_frames(); ++f)
      if (frame_name(f) == name) return f;
    throw std::invalid_argument("unknown frame '" + std::string(name) + "'");
  }
  /// Joint whose frame carries frame f (-1 for the base).
  int frame_parent_joint(FrameIndex f) const {
    if (f == 0) return -1;
    return f <= num_joints ? static_cast<int>(f - 1) : static_cast<int>(extra_[f - num_joints - 1].joint);
  }

  Eigen::Index nv() const { return NV; }
  std::vector<std::string> joint_names() const {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < num_joints; ++i)
      if (coordinate[i] >= 0) names.push_back(joint_name_[i]);
    return names;
  }
  /// Renames joint i (pack index, fixed joints included) or frame f.
  void set_joint_name(std::size_t i, std::string name) { joint_name_.at(i) = std::move(name); }
  void set_link_name(std::size_t link, std::string name) {
    if (link > num_joints)
      throw std::invalid_argument("set_link_name: link index " + std::to_string(link) + " out of range");
    frame_name_[link] = std::move(name);
  }

  const Vector& position_lower() const { return lower_; }
  const Vector& position_upper() const { return upper_; }
  const Vector& velocity_limit() const { return velocity_; }
  const Vector& acceleration_limit() const { return acceleration_; }
  void set_position_limits(const Vector& lower, const Vector& upper) {
    for (int i = 0; i < NV; ++i)
      if (!(detail::scalar_value(lower[i]) <= detail::scalar_value(upper[i])))
        throw std::invalid_argument("set_position_limits: lower > upper for coordinate " + std::to_string(i));
    lower_ = lower;
    upper_ = upper;
  }
  void set_velocity_limit(const Vector& v) { velocity_ = checked_positive(v, "set_velocity_limit"); }
  void set_acceleration_limit(const Vector& a) { acceleration_ = checked_positive(a, "set_acceleration_limit"); }

  const Placements& placements() const { return placement_; }
  /// How placements()[i].R is applied (identity, signed permutation or general).
  const detail::RotationPattern& rotation_pattern(std::size_t i) const { return rotation_[i]; }
  const JointTuple& joints() const { return joints_; }
  /// joint_T_frame of an extra frame (identity for base and link frames).
  Transform<Scalar> frame_offset(FrameIndex f) const {
    return f <= num_joints ? Transform<Scalar>::Identity() : extra_[f - num_joints - 1].offset;
  }

  template <class Other>
  SerialChain<Other, Joints...> cast() const {
    typename SerialChain<Other, Joints...>::Placements pl;
    for (std::size_t i = 0; i < num_joints; ++i) pl[i] = placement_[i].template cast<Other>();
    SerialChain<Other, Joints...> out(pl, joints_);
    for (std::size_t i = 0; i < num_joints; ++i) out.set_joint_name(i, joint_name_[i]);
    for (std::size_t l = 0; l <= num_joints; ++l) out.set_link_name(l, frame_name_[l]);
    for (std::size_t e = 0; e < num_extra_; ++e)
      out.add_frame(extra_[e].name, extra_[e].joint, extra_[e].offset.template cast<Other>());
    out.set_limits_unchecked(lower_.template cast<Other>(), upper_.template cast<Other>(),
                             velocity_.template cast<Other>(), acceleration_.template cast<Other>());
    return out;
  }
  template <class V>
  void set_limits_unchecked(const V& lo, const V& up, const V& vel, const V& acc) {
    lower_ = lo;
    upper_ = up;
    velocity_ = vel;
    acceleration_ = acc;
  }

  // ---- used by the algorithms ---------------------------------------------
  struct ExtraFrame {
    std::string name;
    std::size_t joint = 0;
    Transform<Scalar> offset;
    detail::RotationPattern rotation{};
  };
  std::size_t num_extra_frames() const { return num_extra_; }
  const ExtraFrame& extra_frame(std::size_t e) const { return extra_[e]; }

 private:
  template <std::size_t... I>
  void normalize_axes(std::index_sequence<I...>) {
    (normalize_axis(std::get<I>(joints_), I), ...);
  }
  template <class J>
  void normalize_axis(J& j, std::size_t i) {
    if constexpr (std::is_same_v<J, Revolute> || std::is_same_v<J, Prismatic>) {
      const double n = j.axis.norm();
      if (!std::isfinite(n) || n < 1e-12)
        throw std::invalid_argument("SerialChain: zero or non-finite axis of " + joint_name_[i]);
      j.axis /= n;
    }
  }
  static Vector checked_positive(const Vector& v, const char* what) {
    for (int i = 0; i < NV; ++i)
      if (!(detail::scalar_value(v[i]) > 0.0))
        throw std::invalid_argument(std::string(what) + ": non-positive value for coordinate " + std::to_string(i));
    return v;
  }

  Placements placement_;
  std::array<detail::RotationPattern, num_joints> rotation_{};
  JointTuple joints_;
  std::array<std::string, num_joints> joint_name_;
  std::array<std::string, num_joints + 1> frame_name_;
  std::array<ExtraFrame, max_extra_frames> extra_;
  std::size_t num_extra_ = 0;
  Vector lower_, upper_, velocity_, acceleration_;
};

namespace detail {

#if PREDIK_SIMD_AVX2
/// serial_fk for double in vector registers (detail/simd_kinematics.hpp).
template <int K, class... Joints, std::size_t... I>
inline void serial_fk_simd(const SerialChain<double, Joints...>& model,
                           typename SerialChain<double, Joints...>::Data& data, std::index_sequence<I...>) {
  using Chain = SerialChain<double, Joints...>;
  using simd::v4;
  constexpr std::size_t N = Chain::num_joints;
  double qs[padded_lanes(N)] = {}, sn[padded_lanes(N)], cs[padded_lanes(N)];
  for (std::size_t i = 0; i < N; ++i) qs[i] = Chain::coordinate[i] >= 0 ? data.qd[0][Chain::coordinate[i]] : 0.0;
  sincos_block(qs, sn, cs, padded_lanes(N));  // all angles at once, in vector lanes
  simd::Motion<K> parent = simd::Motion<K>::identity();
  for (int k = 0; k <= K; ++k) simd::store(data.simd.p[0][static_cast<std::size_t>(k)], simd::broadcast(0));
  const auto step = [&](auto index) {
    constexpr std::size_t i = decltype(index)::value;
    using J = std::tuple_element_t<i, typename Chain::JointTuple>;
    constexpr int A = joint_axis_index<J>::value;
    constexpr simd::StepKind kind = J::type == JointType::revolute    ? simd::StepKind::revolute
                                    : J::type == JointType::prismatic ? simd::StepKind::prismatic
                                                                      : simd::StepKind::fixed;
    const Transform<double>& placement = model.placements()[i];
    double q[K + 1];
    if constexpr (J::nv == 1) {
      constexpr int c = Chain::coordinate[i];
      for (int k = 0; k <= K; ++k) q[k] = data.qd[static_cast<std::size_t>(k)][c];
    } else {
      for (int k = 0; k <= K; ++k) q[k] = 0;
    }
    const double c = cs[i], s = sn[i];
    const double* axis = nullptr;
    if constexpr (A < 0 && kind != simd::StepKind::fixed) axis = std::get<i>(model.joints()).axis.data();
    v4 m0, m1, m2;
    simd::compose(parent.c0, parent.c1, parent.c2, placement.R.data(),
                  model.rotation_pattern(i).kind == RotationKind::identity, m0, m1, m2);
    const v4 r0 = parent.c0 * placement.p[0] + parent.c1 * placement.p[1] + parent.c2 * placement.p[2];
    simd::Motion<K> child;
    v4 z[K + 1];
    simd::joint_step<K, kind, A>(parent, m0, m1, m2, r0, q, c, s, 1.0, axis, child, z);
    simd::write_state<K>(child, data.link[i + 1]);
    if constexpr (kind != simd::StepKind::fixed)
      for (int k = 0; k <= K; ++k) simd::store(data.simd.z[i][static_cast<std::size_t>(k)], z[k]);
    simd::store(data.simd.p[i + 1][0], child.p);
    for (int k = 1; k <= K; ++k) simd::store(data.simd.p[i + 1][static_cast<std::size_t>(k)], child.dp[k - 1]);
    parent = child;
  };
  (step(std::integral_constant<std::size_t, I>{}), ...);
  for (std::size_t e = 0; e < model.num_extra_frames(); ++e) {
    const auto& f = model.extra_frame(e);
    offset_step<K>(f.offset, f.rotation, data.link[f.joint + 1], data.extra[e]);
  }
  data.order = K;
}
#endif

template <int K, class Scalar, class... Joints, std::size_t... I>
inline void serial_fk(const SerialChain<Scalar, Joints...>& model, typename SerialChain<Scalar, Joints...>::Data& data,
                      std::index_sequence<I...>) {
#if PREDIK_SIMD_AVX2
  if constexpr (std::is_same_v<Scalar, double>) {
    serial_fk_simd<K>(model, data, std::index_sequence<I...>{});
    return;
  }
#endif
  using Chain = SerialChain<Scalar, Joints...>;
  const auto step = [&](auto index) {
    constexpr std::size_t i = decltype(index)::value;
    using J = std::tuple_element_t<i, typename Chain::JointTuple>;
    Scalar qd[K + 1];
    if constexpr (J::nv == 1) {
      constexpr int c = Chain::coordinate[i];
      for (int k = 0; k <= K; ++k) qd[k] = data.qd[static_cast<std::size_t>(k)][c];
    } else {
      for (int k = 0; k <= K; ++k) qd[k] = Scalar(0);
    }
    joint_step<K>(std::get<i>(model.joints()), model.placements()[i], model.rotation_pattern(i), qd, data.link[i],
                  data.link[i + 1], data.axis[i]);
  };
  (step(std::integral_constant<std::size_t, I>{}), ...);
  for (std::size_t e = 0; e < model.num_extra_frames(); ++e) {
    const auto& f = model.extra_frame(e);
    offset_step<K>(f.offset, f.rotation, data.link[f.joint + 1], data.extra[e]);
  }
  data.order = K;
}

template <class Chain>
inline const FrameState<typename Chain::Scalar>& serial_frame_state(const Chain& model,
                                                                    const typename Chain::Data& data,
                                                                    std::size_t frame) {
  if (frame >= model.num_frames())
    throw std::invalid_argument("frame index " + std::to_string(frame) + " out of range (" +
                                std::to_string(model.num_frames()) + " frames)");
  return frame <= Chain::num_joints ? data.link[frame] : data.extra[frame - Chain::num_joints - 1];
}

}  // namespace detail

/// Forward kinematics with q and its first K derivatives: `qd[k]` = q^{(k)}
/// (size nv each). Fills the world placement, angular-velocity derivatives
/// (orders 0..K-1) and origin-position derivatives (orders 0..K) of every frame.
template <int K, class Scalar, class... Joints>
void forward_kinematics(const SerialChain<Scalar, Joints...>& model,
                        typename SerialChain<Scalar, Joints...>::Data& data,
                        const std::array<typename SerialChain<Scalar, Joints...>::Vector, K + 1>& qd) {
  static_assert(K >= 0 && K <= kMaxDerivativeOrder);
  for (int k = 0; k <= K; ++k) data.qd[static_cast<std::size_t>(k)] = qd[static_cast<std::size_t>(k)];
  detail::serial_fk<K>(model, data, std::make_index_sequence<sizeof...(Joints)>{});
}

/// Forward kinematics from (q, dq, ...): as many derivatives as arguments (1 to 5).
template <class Scalar, class... Joints, class... V>
requires(sizeof...(V) >= 1 && sizeof...(V) <= kMaxDerivativeOrder + 1) void forward_kinematics(
    const SerialChain<Scalar, Joints...>& model, typename SerialChain<Scalar, Joints...>::Data& data,
    const Eigen::MatrixBase<V>&... qd) {
  std::size_t k = 0;
  ((data.qd[k++] = qd), ...);
  detail::serial_fk<static_cast<int>(sizeof...(V)) - 1>(model, data, std::make_index_sequence<sizeof...(Joints)>{});
}

/// out[k] = d^k J / dt^k at `frame`, k = 0..Order: 6 x nv, rows (wx wy wz vx vy vz),
/// world-aligned at the frame origin (Eq. 24-25, 32). Needs forward_kinematics
/// with at least Order derivatives of q.
template <int Order, class Scalar, class... Joints>
void frame_jacobians(const SerialChain<Scalar, Joints...>& model,
                     const typename SerialChain<Scalar, Joints...>::Data& data, std::size_t frame,
                     std::array<typename SerialChain<Scalar, Joints...>::Jacobian, Order + 1>& out) {
  static_assert(Order >= 0 && Order <= kMaxDerivativeOrder);
  using Chain = SerialChain<Scalar, Joints...>;
  detail::check_order(Order, data.order);
  const FrameState<Scalar>& f = detail::serial_frame_state(model, data, frame);
  const int support = model.frame_parent_joint(frame);  // joints 0..support move the frame
  const Scalar one(1);
#if PREDIK_SIMD_AVX2
  constexpr bool vector_path = std::is_same_v<Scalar, double>;  // detail/simd_kinematics.hpp
  [[maybe_unused]] detail::simd::v4 pf[Order + 1];
  if constexpr (vector_path)
    for (int k = 0; k <= Order; ++k) pf[k] = detail::simd::load3(f.position_derivative(k).data());
#endif
  const auto column = [&](auto index) {
    constexpr std::size_t i = decltype(index)::value;
    using J = std::tuple_element_t<i, typename Chain::JointTuple>;
    if constexpr (J::nv == 1) {
      constexpr int c = Chain::coordinate[i];
      if (static_cast<int>(i) <= support) {
#if PREDIK_SIMD_AVX2
        if constexpr (vector_path) {
          detail::simd::jacobian_column<Order, false, J::type == JointType::revolute>(
              data.simd.z[i].data(), data.simd.p[i + 1].data(), pf, 1.0, out, c, c + 1 == Chain::NV);
          return;
        }
#endif
        detail::jacobian_column<Order, false, J::type>(data.axis[i], data.link[i + 1], f, one, out, c);
      } else {
        for (int k = 0; k <= Order; ++k) out[static_cast<std::size_t>(k)].col(c).setZero();
      }
    }
  };
  [&]<std::size_t... I>(std::index_sequence<I...>) { (column(std::integral_constant<std::size_t, I>{}), ...); }
  (std::make_index_sequence<sizeof...(Joints)>{});
}

/// world_T_frame.
template <class Scalar, class... Joints>
const Transform<Scalar>& frame_placement(const SerialChain<Scalar, Joints...>& model,
                                         const typename SerialChain<Scalar, Joints...>::Data& data, std::size_t frame) {
  return detail::serial_frame_state(model, data, frame).pose;
}

/// Full motion of a frame (placement, derivatives of origin and angular velocity).
template <class Scalar, class... Joints>
const FrameState<Scalar>& frame_state(const SerialChain<Scalar, Joints...>& model,
                                      const typename SerialChain<Scalar, Joints...>::Data& data, std::size_t frame) {
  return detail::serial_frame_state(model, data, frame);
}

}  // namespace predik
