#pragma once
/// \file
/// The algorithms on a KinematicTree and its Data: forward kinematics (the
/// portable path, and the vector path for double with AVX2,
/// detail/simd_kinematics.hpp), frame Jacobians and their time derivatives,
/// and the frame accessors. Free functions, as for SerialChain.

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "predik/multibody/detail/kinematics_step.hpp"
#include "predik/multibody/detail/simd_kinematics.hpp"
#include "predik/multibody/frame_state.hpp"
#include "predik/multibody/joints.hpp"
#include "predik/multibody/kinematic_tree_data.hpp"
#include "predik/multibody/kinematic_tree_model.hpp"
#include "predik/spatial/inline.hpp"
#include "predik/spatial/transform.hpp"

namespace predik {

namespace detail {

/// Calls f(type, aligned) with type = std::integral_constant<JointType,
/// revolute or prismatic> and aligned = std::integral_constant<int, 0, 1, 2,
/// or -1 for a general axis> (KinematicTree::aligned_axis_index): the one place
/// where a tree joint's run-time kind becomes the template arguments of the
/// per-joint step, for both forward-kinematics paths. Fixed joints never get
/// here (they are folded into the anchors).
template <class F>
PREDIK_ALWAYS_INLINE void visit_joint_kind(JointType type, int aligned_axis, F&& f) {
  const auto with_axis = [&](auto t) PREDIK_ALWAYS_INLINE_LAMBDA {
    switch (aligned_axis) {
      case 0:
        f(t, std::integral_constant<int, 0>{});
        break;
      case 1:
        f(t, std::integral_constant<int, 1>{});
        break;
      case 2:
        f(t, std::integral_constant<int, 2>{});
        break;
      default:
        f(t, std::integral_constant<int, -1>{});
        break;
    }
  };
  if (type == JointType::revolute)
    with_axis(std::integral_constant<JointType, JointType::revolute>{});
  else
    with_axis(std::integral_constant<JointType, JointType::prismatic>{});
}

/// The joint model of the portable step for a tree joint of type Type with
/// aligned axis A (0..2, sign +-1) or a general unit axis (A = -1).
template <JointType Type, int A, class Scalar>
PREDIK_ALWAYS_INLINE auto tree_joint_model(const Scalar& sign, const Eigen::Matrix<Scalar, 3, 1>& axis) {
  if constexpr (Type == JointType::revolute) {
    if constexpr (A >= 0)
      return AlignedRevolute<A, Scalar>{sign};
    else
      return RuntimeRevolute<Scalar>{&axis};
  } else {
    if constexpr (A >= 0)
      return AlignedPrismatic<A, Scalar>{sign};
    else
      return RuntimePrismatic<Scalar>{&axis};
  }
}

#if PREDIK_SIMD_AVX2
/// A frame's Motion read back from its FrameState (orders 0..K).
template <int K>
PREDIK_ALWAYS_INLINE simd::Motion<K> load_motion(const FrameState<double>& f) {
  simd::Motion<K> m;
  const double* R = f.pose.R.data();
  m.c0 = simd::load3(R);
  m.c1 = simd::load3(R + 3);
  m.c2 = simd::load3(R + 6);
  m.p = simd::load3(f.pose.p.data());
  for (int k = 0; k < K; ++k) {
    m.w[k] = simd::load3(f.w[static_cast<std::size_t>(k)].data());
    m.dp[k] = simd::load3(f.dp[static_cast<std::size_t>(k)].data());
  }
  return m;
}

/// tree_fk for double in vector registers (detail/simd_kinematics.hpp). The
/// parent's motion stays in registers when the parent is the previous
/// joint's child (a chain), and is read back from data.link otherwise.
template <int K>
inline void tree_fk_simd(const KinematicTree<double>& model, KinematicTreeData<double>& data) {
  using simd::v4;
  const auto& joints = model.joints();
  const std::vector<std::size_t>& list = data.restricted ? data.active_joints : model.moving_joints();
  const std::size_t n = list.size();
  auto& S = data.simd;
  for (std::size_t l = 0; l < n; ++l) {
    const TreeJoint<double>& jt = joints[list[l]];
    const double q = data.qd[0][model.driving_coordinate(list[l])];
    S.angle[l] = jt.mimic ? jt.mimic->multiplier * q + jt.mimic->offset : q;
  }
  sincos_block(S.angle.data(), S.sin.data(), S.cos.data(), n);  // all angles at once, in vector lanes
  data.link[0].set_identity();
  simd::Motion<K> carry = simd::Motion<K>::identity();
  std::size_t carry_link = 0;
  for (std::size_t l = 0; l < n; ++l) {
    const std::size_t j = list[l];
    const TreeJoint<double>& jt = joints[j];
    const std::size_t P = model.anchor(jt.parent_link);
    const simd::Motion<K> parent = P == carry_link ? carry : load_motion<K>(data.link[P]);
    const int c = model.driving_coordinate(j);
    double q[K + 1];
    if (jt.mimic) {
      for (int k = 0; k <= K; ++k) q[k] = jt.mimic->multiplier * data.qd[static_cast<std::size_t>(k)][c];
      q[0] += jt.mimic->offset;
    } else {
      for (int k = 0; k <= K; ++k) q[k] = data.qd[static_cast<std::size_t>(k)][c];
    }
    const Transform<double>& placement = model.anchor_placement(j);
    v4 m0, m1, m2;
    simd::compose(parent.c0, parent.c1, parent.c2, placement.R.data(),
                  model.anchor_placement_rotation(j).kind == RotationKind::identity, m0, m1, m2);
    const v4 r0 = parent.c0 * placement.p[0] + parent.c1 * placement.p[1] + parent.c2 * placement.p[2];
    const int a = model.aligned_axis_index(j);
    const double sign = a >= 0 ? jt.axis[a] : 1.0;
    const double* axis = jt.axis.data();
    simd::Motion<K> child;
    v4 z[K + 1];
    const double cs = S.cos[l], sn = S.sin[l];
    visit_joint_kind(jt.type, a, [&](auto type, auto aligned) PREDIK_ALWAYS_INLINE_LAMBDA {
      constexpr simd::StepKind kind =
          decltype(type)::value == JointType::revolute ? simd::StepKind::revolute : simd::StepKind::prismatic;
      simd::joint_step<K, kind, decltype(aligned)::value>(parent, m0, m1, m2, r0, q, cs, sn, sign, axis, child, z);
    });
    simd::write_state<K>(child, data.link[jt.child_link]);
    for (int k = 0; k <= K; ++k) simd::store(S.z[j][static_cast<std::size_t>(k)], z[k]);
    simd::store(S.p[j][0], child.p);
    for (int k = 1; k <= K; ++k) simd::store(S.p[j][static_cast<std::size_t>(k)], child.dp[k - 1]);
    carry = child;
    carry_link = jt.child_link;
  }
  for (const std::size_t l : data.restricted ? data.active_attached : model.attached_links())
    offset_step<K>(model.anchor_offset(l), model.anchor_rotation(l), data.link[model.anchor(l)], data.link[l]);
  data.order = K;
}
#endif

template <int K, class Scalar>
void tree_fk(const KinematicTree<Scalar>& model, KinematicTreeData<Scalar>& data) {
#if PREDIK_SIMD_AVX2
  if constexpr (std::is_same_v<Scalar, double>) {
    tree_fk_simd<K>(model, data);
    return;
  }
#endif
  const auto& joints = model.joints();
  data.link[0].set_identity();
  for (const std::size_t j : data.restricted ? data.active_joints : model.moving_joints()) {
    const TreeJoint<Scalar>& jt = joints[j];
    Scalar qd[K + 1];
    const int c = model.driving_coordinate(j);
    if (jt.mimic) {
      for (int k = 0; k <= K; ++k) qd[k] = jt.mimic->multiplier * data.qd[static_cast<std::size_t>(k)][c];
      qd[0] += jt.mimic->offset;
    } else {
      for (int k = 0; k <= K; ++k) qd[k] = data.qd[static_cast<std::size_t>(k)][c];
    }
    const FrameState<Scalar>& parent = data.link[model.anchor(jt.parent_link)];
    FrameState<Scalar>& child = data.link[jt.child_link];
    const Transform<Scalar>& placement = model.anchor_placement(j);
    const RotationPattern& rot = model.anchor_placement_rotation(j);
    AxisDerivatives<Scalar>& z = data.axis[j];
    const int a = model.aligned_axis_index(j);
    const Scalar sign = a >= 0 ? jt.axis[a] : Scalar(1);
    visit_joint_kind(jt.type, a, [&](auto type, auto aligned) PREDIK_ALWAYS_INLINE_LAMBDA {
      joint_step<K>(tree_joint_model<decltype(type)::value, decltype(aligned)::value>(sign, jt.axis), placement, rot,
                    qd, parent, child, z);
    });
  }
  for (const std::size_t l : data.restricted ? data.active_attached : model.attached_links())
    offset_step<K>(model.anchor_offset(l), model.anchor_rotation(l), data.link[model.anchor(l)], data.link[l]);
  data.order = K;
}

template <class Scalar>
inline void tree_check(const KinematicTree<Scalar>& model, const KinematicTreeData<Scalar>& data) {
  if (data.link.size() != model.links().size() || data.axis.size() != model.joints().size())
    throw std::invalid_argument("KinematicTree::Data was not built for this model");
}

template <class Scalar>
inline void tree_check_active(const KinematicTree<Scalar>& model, const KinematicTreeData<Scalar>& data,
                              std::size_t frame) {
  if (!data.is_active(frame))
    throw std::invalid_argument("frame '" + model.links()[frame].name +
                                "' is not among the active frames of this Data (set_active_frames)");
}

template <class Scalar, class V>
inline void tree_store(const KinematicTree<Scalar>& model, KinematicTreeData<Scalar>& data, std::size_t k,
                       const Eigen::MatrixBase<V>& v) {
  if (v.size() != model.nv())
    throw std::invalid_argument("forward_kinematics: derivative " + std::to_string(k) + " of q has size " +
                                std::to_string(v.size()) + ", the model has nv = " + std::to_string(model.nv()));
  data.qd[k] = v;
}

}  // namespace detail

/// Forward kinematics with q and its first K derivatives (`qd[k]` = q^{(k)},
/// size nv): world placement, angular-velocity derivatives (orders 0..K-1) and
/// origin-position derivatives (orders 0..K) of every link.
template <int K, class Scalar>
void forward_kinematics(const KinematicTree<Scalar>& model, KinematicTreeData<Scalar>& data,
                        const std::array<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>, K + 1>& qd) {
  static_assert(K >= 0 && K <= kMaxDerivativeOrder);
  detail::tree_check(model, data);
  for (std::size_t k = 0; k <= static_cast<std::size_t>(K); ++k) detail::tree_store(model, data, k, qd[k]);
  detail::tree_fk<K>(model, data);
}

/// Forward kinematics from (q, dq, ...): as many derivatives as arguments (1 to 5).
template <class Scalar, class... V>
requires(sizeof...(V) >= 1 && sizeof...(V) <= kMaxDerivativeOrder + 1) void forward_kinematics(
    const KinematicTree<Scalar>& model, KinematicTreeData<Scalar>& data, const Eigen::MatrixBase<V>&... qd) {
  detail::tree_check(model, data);
  std::size_t k = 0;
  (detail::tree_store(model, data, k++, qd), ...);
  detail::tree_fk<static_cast<int>(sizeof...(V)) - 1>(model, data);
}

/// out[k] = d^k J / dt^k at link frame `frame`, k = 0..Order: 6 x nv, rows
/// (wx wy wz vx vy vz), world-aligned at the frame origin (Eq. 24-25, 32). A
/// mimic joint's column is added, times its multiplier, to its master's. Each
/// out[k] is resized to 6 x nv if needed (only then does it allocate).
template <int Order, class Scalar>
void frame_jacobians(const KinematicTree<Scalar>& model, const KinematicTreeData<Scalar>& data, std::size_t frame,
                     std::array<Eigen::Matrix<Scalar, 6, Eigen::Dynamic>, Order + 1>& out) {
  static_assert(Order >= 0 && Order <= kMaxDerivativeOrder);
  detail::tree_check(model, data);
  detail::check_order(Order, data.order);
  if (frame >= model.links().size())
    throw std::invalid_argument("frame index " + std::to_string(frame) + " out of range (" +
                                std::to_string(model.links().size()) + " frames)");
  detail::tree_check_active(model, data, frame);
  for (auto& m : out) {
    if (m.cols() != model.nv()) m.resize(6, model.nv());
    m.setZero();
  }
  const FrameState<Scalar>& f = data.link[frame];
  const auto& joints = model.joints();
#if PREDIK_SIMD_AVX2
  if constexpr (std::is_same_v<Scalar, double>) {
    using detail::simd::v4;
    v4 pf[Order + 1];
    for (int k = 0; k <= Order; ++k) pf[k] = detail::simd::load3(f.position_derivative(k).data());
    for (const std::size_t ju : model.support(frame)) {  // non-mimic joints first: assigned, then mimic ones added
      const TreeJoint<Scalar>& jt = joints[ju];
      const int c = model.driving_coordinate(ju);
      const detail::Slot4* zs = data.simd.z[ju].data();
      const detail::Slot4* ps = data.simd.p[ju].data();
      // columns come in any order: the linear rows are 3-wide stores (last = true)
      if (!jt.mimic) {
        if (jt.type == JointType::revolute)
          detail::simd::jacobian_column<Order, false, true>(zs, ps, pf, 1.0, out, c, true);
        else
          detail::simd::jacobian_column<Order, false, false>(zs, ps, pf, 1.0, out, c, true);
      } else {
        const double factor = jt.mimic->multiplier;
        if (jt.type == JointType::revolute)
          detail::simd::jacobian_column<Order, true, true>(zs, ps, pf, factor, out, c, true);
        else
          detail::simd::jacobian_column<Order, true, false>(zs, ps, pf, factor, out, c, true);
      }
    }
    return;
  }
#endif
  for (const std::size_t ju : model.support(frame)) {  // non-mimic joints first: assigned, then mimic ones added
    const TreeJoint<Scalar>& jt = joints[ju];
    const int c = model.driving_coordinate(ju);
    const FrameState<Scalar>& js = data.link[jt.child_link];
    if (!jt.mimic) {
      if (jt.type == JointType::revolute)
        detail::jacobian_column<Order, false, JointType::revolute>(data.axis[ju], js, f, Scalar(1), out, c);
      else
        detail::jacobian_column<Order, false, JointType::prismatic>(data.axis[ju], js, f, Scalar(1), out, c);
    } else {
      const Scalar factor = jt.mimic->multiplier;
      if (jt.type == JointType::revolute)
        detail::jacobian_column<Order, true, JointType::revolute>(data.axis[ju], js, f, factor, out, c);
      else
        detail::jacobian_column<Order, true, JointType::prismatic>(data.axis[ju], js, f, factor, out, c);
    }
  }
}

/// world_T_frame of a link.
template <class Scalar>
const Transform<Scalar>& frame_placement(const KinematicTree<Scalar>& model, const KinematicTreeData<Scalar>& data,
                                         std::size_t frame) {
  if (frame >= model.links().size() || frame >= data.link.size())
    throw std::invalid_argument("frame index " + std::to_string(frame) + " out of range");
  detail::tree_check_active(model, data, frame);
  return data.link[frame].pose;
}

/// Full motion of a link frame (placement, derivatives of origin and angular velocity).
template <class Scalar>
const FrameState<Scalar>& frame_state(const KinematicTree<Scalar>& model, const KinematicTreeData<Scalar>& data,
                                      std::size_t frame) {
  if (frame >= model.links().size() || frame >= data.link.size())
    throw std::invalid_argument("frame index " + std::to_string(frame) + " out of range");
  detail::tree_check_active(model, data, frame);
  return data.link[frame];
}

}  // namespace predik

#include "predik/config.hpp"
#if PREDIK_EXTERN_TEMPLATES  // compiled once in libpredik (src/lib/kinematic_tree.cpp)
namespace predik {
namespace detail {
extern template void tree_fk<0, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
extern template void tree_fk<1, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
extern template void tree_fk<2, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
extern template void tree_fk<3, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
extern template void tree_fk<4, double>(const KinematicTree<double>&, KinematicTreeData<double>&);
}  // namespace detail
#define PREDIK_TREE_JACOBIANS(ORDER)                                               \
  extern template void frame_jacobians<ORDER, double>(                             \
      const KinematicTree<double>&, const KinematicTreeData<double>&, std::size_t, \
      std::array<Eigen::Matrix<double, 6, Eigen::Dynamic>, ORDER + 1>&);
PREDIK_TREE_JACOBIANS(0)
PREDIK_TREE_JACOBIANS(1)
PREDIK_TREE_JACOBIANS(2)
PREDIK_TREE_JACOBIANS(3)
PREDIK_TREE_JACOBIANS(4)
#undef PREDIK_TREE_JACOBIANS
}  // namespace predik
#endif
