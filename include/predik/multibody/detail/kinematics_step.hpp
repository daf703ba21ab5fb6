#pragma once
/// \file
/// The per-joint recursion shared by SerialChain and KinematicTree (any
/// Scalar), in structured (R, p) form: the errata's "Efficient form" of the
/// CMTM product (Eq. 30, 32), generalized to order K by the Leibniz rule.
///
/// A world vector x that is fixed in a frame with world angular velocity omega
/// obeys x' = omega x x, hence x^{(m+1)} = sum_i binom(m, i) omega^{(i)} x x^{(m-i)}.
/// This gives the derivatives of the joint axis z = M a and of the lever
/// r = R_parent p_placement. Then, for a revolute joint,
///   omega_child^{(k)} = omega_parent^{(k)} + sum_i binom(k, i) z^{(i)} q^{(k+1-i)},
///   p_child^{(k)}     = p_parent^{(k)} + r^{(k)},
/// and for a prismatic joint omega_child = omega_parent,
///   p_child^{(k)} = p_parent^{(k)} + r^{(k)} + sum_i binom(k, i) z^{(i)} q^{(k-i)}.

#include <cmath>
#include <stdexcept>
#include <string>

#include "predik/multibody/frame_state.hpp"
#include "predik/multibody/joints.hpp"
#include "predik/spatial/constants.hpp"

namespace predik::detail {

template <int N>
struct BinomialTable {
  int c[N + 1][N + 1]{};
  constexpr BinomialTable() {
    for (int n = 0; n <= N; ++n)
      for (int k = 0; k <= n; ++k) c[n][k] = binomial(n, k);
  }
};
inline constexpr BinomialTable<kMaxDerivativeOrder + 1> kBinom{};

/// Fills x[1..K] for a vector x[0] fixed in a frame whose world angular
/// velocity derivatives are w[0..K-1].
template <int K, class S, std::size_t NW, std::size_t NX>
inline void rotating_derivatives(const std::array<Vector3<S>, NW>& w, std::array<Vector3<S>, NX>& x) {
  static_assert(K <= static_cast<int>(NW) && K < static_cast<int>(NX));
  for (int m = 0; m < K; ++m) {
    Vector3<S> acc = w[0].cross(x[static_cast<std::size_t>(m)]);
    for (int i = 1; i <= m; ++i)
      acc += S(kBinom.c[m][i]) * w[static_cast<std::size_t>(i)].cross(x[static_cast<std::size_t>(m - i)]);
    x[static_cast<std::size_t>(m + 1)] = acc;
  }
}

/// Child frame motion from the parent's, for one joint, derivatives up to K.
/// `qd[k]` = q^{(k)} of this joint (k = 0..K; unused for a fixed joint).
/// `z` receives the world axis and its derivatives (unused for a fixed joint).
/// `identity_rotation`: the placement's rotation is the identity (skips a 3x3 product).
template <int K, class JointModel, class S>
inline void joint_step(const JointModel& joint, const Transform<S>& placement, bool identity_rotation, const S* qd,
                       const FrameState<S>& parent, FrameState<S>& child, AxisDerivatives<S>& z) {
  static_assert(K >= 0 && K <= kMaxDerivativeOrder);
  using std::cos;
  using std::sin;
  constexpr JointType type = JointModel::type;
  // R_child = R_parent (R_placement Rot(a, q)); the local factor is off the
  // critical path of the recursion.
  if constexpr (type == JointType::revolute) {
    const S c = S(cos(qd[0])), s = S(sin(qd[0]));
    if (identity_rotation) {
      joint.rotate(parent.pose.R, c, s, child.pose.R);
    } else {
      Matrix3<S> L;
      joint.rotate(placement.R, c, s, L);
      child.pose.R.noalias() = parent.pose.R * L;
    }
  } else {
    if (identity_rotation)
      child.pose.R = parent.pose.R;
    else
      child.pose.R.noalias() = parent.pose.R * placement.R;
  }
  std::array<Vector3<S>, K + 1> r;
  r[0].noalias() = parent.pose.R * placement.p;
  rotating_derivatives<K>(parent.w, r);
  if constexpr (type != JointType::fixed) {
    z[0] = joint.world_axis(child.pose.R);   // Rot(a, q) a = a: z = R_child a
    rotating_derivatives<K>(parent.w, z);
  }
  if constexpr (type == JointType::revolute) {
    child.pose.p = parent.pose.p + r[0];
    for (int k = 1; k <= K; ++k) child.dp[k - 1] = parent.dp[k - 1] + r[k];
    for (int k = 0; k < K; ++k) {
      Vector3<S> acc = parent.w[k] + z[0] * qd[k + 1];
      for (int i = 1; i <= k; ++i) acc += (S(kBinom.c[k][i]) * qd[k + 1 - i]) * z[i];
      child.w[k] = acc;
    }
  } else if constexpr (type == JointType::prismatic) {
    child.pose.p = parent.pose.p + r[0] + z[0] * qd[0];
    for (int k = 1; k <= K; ++k) {
      Vector3<S> acc = parent.dp[k - 1] + r[k];
      for (int i = 0; i <= k; ++i) acc += (S(kBinom.c[k][i]) * qd[k - i]) * z[i];
      child.dp[k - 1] = acc;
    }
    for (int k = 0; k < K; ++k) child.w[k] = parent.w[k];
  } else {
    child.pose.p = parent.pose.p + r[0];
    for (int k = 1; k <= K; ++k) child.dp[k - 1] = parent.dp[k - 1] + r[k];
    for (int k = 0; k < K; ++k) child.w[k] = parent.w[k];
  }
}

/// True when R is exactly the identity (then joint_step skips a product).
template <class S>
inline bool is_identity_rotation(const Matrix3<S>& R) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (scalar_value(R(i, j)) != (i == j ? 1.0 : 0.0)) return false;
  return true;
}

/// A frame rigidly attached to `base` by `offset` (base_T_frame), up to K.
template <int K, class S>
inline void offset_step(const Transform<S>& offset, const FrameState<S>& base, FrameState<S>& out) {
  std::array<Vector3<S>, K + 1> r;
  r[0] = base.pose.R * offset.p;
  rotating_derivatives<K>(base.w, r);
  out.pose.R = base.pose.R * offset.R;
  out.pose.p = base.pose.p + r[0];
  for (int k = 1; k <= K; ++k) out.dp[k - 1] = base.dp[k - 1] + r[k];
  for (int k = 0; k < K; ++k) out.w[k] = base.w[k];
}

/// Column `col` of J^{(k)}, k = 0..Order, for a joint with axis derivatives z
/// and origin state `joint`, at the origin of `frame` (errata, "Efficient
/// form", with the Leibniz rule for k > 2):
///   revolute  J^{(k)} = [z^{(k)}; sum_i binom(k, i) z^{(i)} x r^{(k-i)}],  r = p_frame - p_joint
///   prismatic J^{(k)} = [0; z^{(k)}].
/// Accumulate: add factor * column (mimic joints) instead of assigning.
template <int Order, bool Accumulate, JointType Type, class S, class Jac, std::size_t N>
inline void jacobian_column(const AxisDerivatives<S>& z, const FrameState<S>& joint, const FrameState<S>& frame,
                            const S& factor, std::array<Jac, N>& out, Eigen::Index col) {
  static_assert(Order + 1 <= static_cast<int>(N));
  if constexpr (Type == JointType::revolute) {
    std::array<Vector3<S>, Order + 1> r;
    r[0] = frame.pose.p - joint.pose.p;
    for (int k = 1; k <= Order; ++k) r[k] = frame.dp[k - 1] - joint.dp[k - 1];
    for (int k = 0; k <= Order; ++k) {
      Vector3<S> lin = z[0].cross(r[k]);
      for (int i = 1; i <= k; ++i) lin += S(kBinom.c[k][i]) * z[i].cross(r[k - i]);
      auto c = out[k].col(col);
      if constexpr (Accumulate) {
        c.template head<3>() += factor * z[k];
        c.template tail<3>() += factor * lin;
      } else {
        c.template head<3>() = z[k];
        c.template tail<3>() = lin;
      }
    }
  } else if constexpr (Type == JointType::prismatic) {
    for (int k = 0; k <= Order; ++k) {
      auto c = out[k].col(col);
      if constexpr (Accumulate) {
        c.template tail<3>() += factor * z[k];
      } else {
        c.template head<3>().setZero();
        c.template tail<3>() = z[k];
      }
    }
  }
}

inline void check_order(int requested, int computed) {
  if (requested > computed)
    throw std::invalid_argument("frame_jacobians of order " + std::to_string(requested) +
                                " needs forward_kinematics with that many derivatives of q (last call had " +
                                std::to_string(computed < 0 ? 0 : computed) + (computed < 0 ? ", none made)" : ")"));
}

}  // namespace predik::detail
