#pragma once
/// \file
/// Joint models: revolute, prismatic and fixed, with a compile-time axis
/// (`RevoluteX/Y/Z`, `PrismaticX/Y/Z`) or a run-time axis (`Revolute`,
/// `Prismatic`, whose `axis` member is a unit vector in the joint frame).
/// URDF `continuous` is a revolute joint without position limits.
///
/// A joint maps its parent-side frame M (world orientation of the joint frame
/// at q = 0) to the child orientation: revolute `M * Rot(a, q)`, prismatic and
/// fixed `M`; the world axis is `z = M a` (the K_j of Eq. 29 expressed in the
/// world).

#include <Eigen/Core>

#include "predik/spatial/skew.hpp"

namespace predik {

enum class JointType { revolute, prismatic, fixed };

/// Revolute joint about the compile-time axis `Axis` (0 = x, 1 = y, 2 = z).
template <int Axis>
struct RevoluteAxis {
  static_assert(Axis >= 0 && Axis < 3);
  static constexpr JointType type = JointType::revolute;
  static constexpr int nv = 1;
  /// unit axis in the joint frame
  template <class S>
  static Vector3<S> local_axis() {
    return Vector3<S>::Unit(Axis);
  }
  /// world axis z = M e_Axis
  template <class S>
  Vector3<S> world_axis(const Matrix3<S>& M) const {
    return M.col(Axis);
  }
  /// out = M * Rot(e_Axis, q) from (cos q, sin q), in structured form (12
  /// products); out must not alias M.
  template <class S>
  void rotate(const Matrix3<S>& M, const S& c, const S& s, Matrix3<S>& out) const {
    constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
    out.col(Axis) = M.col(Axis);
    out.col(i) = c * M.col(i) + s * M.col(j);
    out.col(j) = c * M.col(j) - s * M.col(i);
  }
};

/// Prismatic joint along the compile-time axis `Axis`.
template <int Axis>
struct PrismaticAxis {
  static_assert(Axis >= 0 && Axis < 3);
  static constexpr JointType type = JointType::prismatic;
  static constexpr int nv = 1;
  template <class S>
  static Vector3<S> local_axis() {
    return Vector3<S>::Unit(Axis);
  }
  template <class S>
  Vector3<S> world_axis(const Matrix3<S>& M) const {
    return M.col(Axis);
  }
};

using RevoluteX = RevoluteAxis<0>;
using RevoluteY = RevoluteAxis<1>;
using RevoluteZ = RevoluteAxis<2>;
using PrismaticX = PrismaticAxis<0>;
using PrismaticY = PrismaticAxis<1>;
using PrismaticZ = PrismaticAxis<2>;

/// Revolute joint about a run-time unit axis (joint frame).
struct Revolute {
  static constexpr JointType type = JointType::revolute;
  static constexpr int nv = 1;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  template <class S>
  Vector3<S> world_axis(const Matrix3<S>& M) const {
    return M * axis.cast<S>();
  }
  template <class S>
  void rotate(const Matrix3<S>& M, const S& c, const S& s, Matrix3<S>& out) const {
    detail_rotate(M, Vector3<S>(axis.cast<S>()), c, s, out);
  }
  /// out = M * Rot(a, q), Rot = c I + s [a] + (1 - c) a a^T (Rodrigues); out must not alias M.
  template <class S>
  static void detail_rotate(const Matrix3<S>& M, const Vector3<S>& a, const S& c, const S& s, Matrix3<S>& out) {
    const S t = S(1) - c;
    Matrix3<S> rot;
    rot(0, 0) = c + t * a[0] * a[0];
    rot(1, 1) = c + t * a[1] * a[1];
    rot(2, 2) = c + t * a[2] * a[2];
    const S xy = t * a[0] * a[1], xz = t * a[0] * a[2], yz = t * a[1] * a[2];
    const S sx = s * a[0], sy = s * a[1], sz = s * a[2];
    rot(0, 1) = xy - sz;
    rot(1, 0) = xy + sz;
    rot(0, 2) = xz + sy;
    rot(2, 0) = xz - sy;
    rot(1, 2) = yz - sx;
    rot(2, 1) = yz + sx;
    out.noalias() = M * rot;
  }
};

/// Prismatic joint along a run-time unit axis (joint frame).
struct Prismatic {
  static constexpr JointType type = JointType::prismatic;
  static constexpr int nv = 1;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  template <class S>
  Vector3<S> world_axis(const Matrix3<S>& M) const {
    return M * axis.cast<S>();
  }
};

/// Rigid connection: no coordinate.
struct Fixed {
  static constexpr JointType type = JointType::fixed;
  static constexpr int nv = 0;
};

namespace detail {

/// Run-time joint used by KinematicTree: references the tree joint's Scalar axis.
template <class S>
struct RuntimeRevolute {
  static constexpr JointType type = JointType::revolute;
  const Vector3<S>* axis;
  Vector3<S> world_axis(const Matrix3<S>& M) const { return M * (*axis); }
  void rotate(const Matrix3<S>& M, const S& c, const S& s, Matrix3<S>& out) const {
    Revolute::detail_rotate(M, *axis, c, s, out);
  }
};
template <class S>
struct RuntimePrismatic {
  static constexpr JointType type = JointType::prismatic;
  const Vector3<S>* axis;
  Vector3<S> world_axis(const Matrix3<S>& M) const { return M * (*axis); }
};

/// Run-time joint of KinematicTree whose axis is +-e_Axis (URDF `axis xyz="0 0 1"`,
/// the common case): the structured rotation of RevoluteAxis, with
/// Rot(-e, q) = Rot(e, -q). `sign` is +1 or -1.
template <int Axis, class S>
struct AlignedRevolute {
  static constexpr JointType type = JointType::revolute;
  S sign;
  Vector3<S> world_axis(const Matrix3<S>& M) const { return sign * M.col(Axis); }
  void rotate(const Matrix3<S>& M, const S& c, const S& s, Matrix3<S>& out) const {
    RevoluteAxis<Axis>{}.rotate(M, c, S(sign * s), out);
  }
};
template <int Axis, class S>
struct AlignedPrismatic {
  static constexpr JointType type = JointType::prismatic;
  S sign;
  Vector3<S> world_axis(const Matrix3<S>& M) const { return sign * M.col(Axis); }
};

}  // namespace detail
}  // namespace predik
