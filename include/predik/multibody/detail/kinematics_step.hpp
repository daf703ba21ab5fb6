#pragma once
/// \file
/// The per-joint recursion shared by SerialChain and KinematicTree (any
/// Scalar), in structured (R, p) form: the structured form (docs/corrections.md) of the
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

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "predik/multibody/frame_state.hpp"
#include "predik/multibody/joints.hpp"
#include "predik/spatial/constants.hpp"
#include "predik/spatial/sincos.hpp"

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

/// How a joint placement's rotation is applied: the product A * R is a plain
/// copy for the identity and a signed column permutation for a rotation by
/// multiples of 90 degrees (URDF `rpy="1.5708 0 0"` and the like, which most
/// robot descriptions use), and a general 3x3 product otherwise.
enum class RotationKind : unsigned char { identity, signed_permutation, general };

struct RotationPattern {
  RotationKind kind = RotationKind::general;
  /// signed_permutation: column j of R is sign_j e_{k_j}, stored as column[j] = k_j, negate[j] = (sign_j < 0)
  std::array<unsigned char, 3> column{0, 1, 2};
  std::array<bool, 3> negate{false, false, false};
};

/// Classifies R. For double and float, entries within 1e-14 of 0 or +-1 count
/// as exact (the cosine of a rounded pi/2 is 6e-17, not 0): the result then
/// differs from the general product by rounding only. Other scalars (Jets,
/// whose derivative parts must flow through) are `identity` only when R is
/// exactly the identity, `general` otherwise.
template <class S>
inline RotationPattern classify_rotation(const Matrix3<S>& R) {
  RotationPattern out;
  if constexpr (std::is_arithmetic_v<S>) {
    constexpr double tol = 1e-14;
    std::array<bool, 3> used{false, false, false};
    bool perm = true, identity = true;
    for (int j = 0; j < 3 && perm; ++j) {
      int hit = -1;
      for (int i = 0; i < 3; ++i) {
        const double v = static_cast<double>(R(i, j));
        if (std::abs(std::abs(v) - 1.0) <= tol) {
          if (hit >= 0) perm = false;
          hit = i;
          out.negate[static_cast<std::size_t>(j)] = v < 0;
        } else if (!(std::abs(v) <= tol)) {
          perm = false;
        }
      }
      if (hit < 0 || used[static_cast<std::size_t>(hit)]) perm = false;
      if (!perm) break;
      used[static_cast<std::size_t>(hit)] = true;
      out.column[static_cast<std::size_t>(j)] = static_cast<unsigned char>(hit);
      identity = identity && hit == j && !out.negate[static_cast<std::size_t>(j)];
    }
    if (perm) {
      out.kind = identity ? RotationKind::identity : RotationKind::signed_permutation;
      return out;
    }
    out = RotationPattern{};
  } else {
    bool identity = true;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (!(R(i, j) == S(i == j ? 1.0 : 0.0))) identity = false;
    if (identity) out.kind = RotationKind::identity;
  }
  return out;
}

/// out = A * R for R described by `pattern` (out must not alias A). Returns A
/// itself for the identity (out untouched).
template <class S>
PREDIK_ALWAYS_INLINE const Matrix3<S>& apply_rotation(const Matrix3<S>& A, const Matrix3<S>& R,
                                                      const RotationPattern& pattern, Matrix3<S>& out) {
  switch (pattern.kind) {
    case RotationKind::identity:
      return A;
    case RotationKind::signed_permutation:
      for (std::size_t j = 0; j < 3; ++j) {
        if (pattern.negate[j])
          out.col(static_cast<Eigen::Index>(j)) = -A.col(pattern.column[j]);
        else
          out.col(static_cast<Eigen::Index>(j)) = A.col(pattern.column[j]);
      }
      return out;
    case RotationKind::general:
      break;
  }
  out.noalias() = A * R;
  return out;
}

/// a x b, written out: Eigen's cross() is an out-of-line call once the
/// caller has grown past the inliner's budget (seen in the profile).
template <class S>
PREDIK_ALWAYS_INLINE Vector3<S> cross(const Vector3<S>& a, const Vector3<S>& b) {
  return Vector3<S>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}
/// acc += f (a x b)
template <class S>
PREDIK_ALWAYS_INLINE void add_cross(Vector3<S>& acc, const S& f, const Vector3<S>& a, const Vector3<S>& b) {
  acc[0] += f * (a[1] * b[2] - a[2] * b[1]);
  acc[1] += f * (a[2] * b[0] - a[0] * b[2]);
  acc[2] += f * (a[0] * b[1] - a[1] * b[0]);
}
/// acc += a x b
template <class S>
PREDIK_ALWAYS_INLINE void add_cross(Vector3<S>& acc, const Vector3<S>& a, const Vector3<S>& b) {
  acc[0] += a[1] * b[2] - a[2] * b[1];
  acc[1] += a[2] * b[0] - a[0] * b[2];
  acc[2] += a[0] * b[1] - a[1] * b[0];
}
/// A 3x3 times a 3-vector, written out (same reason).
template <class S>
PREDIK_ALWAYS_INLINE Vector3<S> mul(const Matrix3<S>& R, const Vector3<S>& v) {
  return Vector3<S>(R(0, 0) * v[0] + R(0, 1) * v[1] + R(0, 2) * v[2], R(1, 0) * v[0] + R(1, 1) * v[1] + R(1, 2) * v[2],
                    R(2, 0) * v[0] + R(2, 1) * v[1] + R(2, 2) * v[2]);
}
/// The Leibniz rule for a cross product: (a x b)^{(m)} = sum_i binom(m, i) a^{(i)} x b^{(m-i)}.
template <class S, std::size_t NA, std::size_t NB>
PREDIK_ALWAYS_INLINE Vector3<S> leibniz_cross(const std::array<Vector3<S>, NA>& a, const std::array<Vector3<S>, NB>& b,
                                              std::size_t m) {
  Vector3<S> acc = cross(a[0], b[m]);
  for (std::size_t i = 1; i <= m; ++i) {
    const int c = kBinom.c[m][i];
    if (c == 1)
      add_cross(acc, a[i], b[m - i]);
    else
      add_cross(acc, S(c), a[i], b[m - i]);
  }
  return acc;
}

/// Fills x[1..K] for a vector x[0] fixed in a frame whose world angular
/// velocity derivatives are w[0..K-1]: x^{(m+1)} = (w x x)^{(m)}.
template <int K, class S, std::size_t NW, std::size_t NX>
PREDIK_ALWAYS_INLINE void rotating_derivatives(const std::array<Vector3<S>, NW>& w, std::array<Vector3<S>, NX>& x) {
  static_assert(K <= static_cast<int>(NW) && K < static_cast<int>(NX));
  for (std::size_t m = 0; m < static_cast<std::size_t>(K); ++m) x[m + 1] = leibniz_cross(w, x, m);
}

/// Child frame motion from the parent's, for one joint, derivatives up to K.
/// `qd[k]` = q^{(k)} of this joint (k = 0..K; unused for a fixed joint).
/// `z` receives the world axis and its derivatives (unused for a fixed joint).
/// `rotation` describes placement.R (classify_rotation), to skip or cheapen a product.
template <int K, class JointModel, class S>
inline void joint_step(const JointModel& joint, const Transform<S>& placement, const RotationPattern& rotation,
                       const S* qd, const FrameState<S>& parent, FrameState<S>& child, AxisDerivatives<S>& z) {
  static_assert(K >= 0 && K <= kMaxDerivativeOrder);
  constexpr JointType type = JointModel::type;
  // R_child = (R_parent R_placement) Rot(a, q); for axis-aligned joints the
  // second factor is 12 products on two columns.
  if constexpr (type == JointType::revolute) {
    S c, s;
    sincos(qd[0], s, c);
    Matrix3<S> M;
    joint.rotate(apply_rotation(parent.pose.R, placement.R, rotation, M), c, s, child.pose.R);
  } else {
    Matrix3<S> M;
    const Matrix3<S>& Rm = apply_rotation(parent.pose.R, placement.R, rotation, M);
    child.pose.R = Rm;
  }
  std::array<Vector3<S>, K + 1> r;
  r[0] = mul(parent.pose.R, placement.p);
  rotating_derivatives<K>(parent.w, r);
  if constexpr (type != JointType::fixed) {
    z[0] = joint.world_axis(child.pose.R);  // Rot(a, q) a = a: z = R_child a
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

/// A frame rigidly attached to `base` by `offset` (base_T_frame), up to K.
template <int K, class S>
PREDIK_ALWAYS_INLINE void offset_step(const Transform<S>& offset, const RotationPattern& rotation,
                                      const FrameState<S>& base, FrameState<S>& out) {
  std::array<Vector3<S>, K + 1> r;
  r[0] = mul(base.pose.R, offset.p);
  rotating_derivatives<K>(base.w, r);
  Matrix3<S> M;
  out.pose.R = apply_rotation(base.pose.R, offset.R, rotation, M);
  out.pose.p = base.pose.p + r[0];
  for (int k = 1; k <= K; ++k) out.dp[k - 1] = base.dp[k - 1] + r[k];
  for (int k = 0; k < K; ++k) out.w[k] = base.w[k];
}

/// Column `col` of J^{(k)}, k = 0..Order, for a joint with axis derivatives z
/// and origin state `joint`, at the origin of `frame` (the structured form of
/// Eq. 32 in docs/corrections.md, with the Leibniz rule for k > 2):
///   revolute  J^{(k)} = [z^{(k)}; sum_i binom(k, i) z^{(i)} x r^{(k-i)}],  r = p_frame - p_joint
///   prismatic J^{(k)} = [0; z^{(k)}].
/// Accumulate: add factor * column (mimic joints) instead of assigning.
template <int Order, bool Accumulate, JointType Type, class S, class Jac, std::size_t N>
PREDIK_ALWAYS_INLINE void jacobian_column(const AxisDerivatives<S>& z, const FrameState<S>& joint,
                                          const FrameState<S>& frame, const S& factor, std::array<Jac, N>& out,
                                          Eigen::Index col) {
  static_assert(Order + 1 <= static_cast<int>(N));
  if constexpr (Type == JointType::revolute) {
    std::array<Vector3<S>, Order + 1> r;
    r[0] = frame.pose.p - joint.pose.p;
    for (int k = 1; k <= Order; ++k) r[k] = frame.dp[k - 1] - joint.dp[k - 1];
    for (std::size_t k = 0; k <= static_cast<std::size_t>(Order); ++k) {
      const Vector3<S> lin = leibniz_cross(z, r, k);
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
