#pragma once
/// \file
/// Cross-product operators: `[x]` (3x3 skew, paper's `[x x3]`) and the motion
/// cross `[v x6]` of a spatial motion vector `v = [omega; nu]` (angular first,
/// Section III-B).

#include <Eigen/Core>

namespace predik {

template <class Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
template <class Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <class Scalar>
using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

/// `[x]`: skew(x) * y == x.cross(y).
template <class Derived>
Matrix3<typename Derived::Scalar> skew(const Eigen::MatrixBase<Derived>& x) {
  using S = typename Derived::Scalar;
  Matrix3<S> m;
  m << S(0), -x[2], x[1],  //
      x[2], S(0), -x[0],   //
      -x[1], x[0], S(0);
  return m;
}

/// Inverse of skew (the vee map), reading the antisymmetric part.
template <class Derived>
Vector3<typename Derived::Scalar> unskew(const Eigen::MatrixBase<Derived>& m) {
  using S = typename Derived::Scalar;
  return Vector3<S>((m(2, 1) - m(1, 2)) / S(2), (m(0, 2) - m(2, 0)) / S(2), (m(1, 0) - m(0, 1)) / S(2));
}

/// `[v x6] = [[ [w], 0 ], [ [nu], [w] ]]` for v = [w; nu] (6x6, tests and CMTM).
template <class Derived>
Matrix6<typename Derived::Scalar> cross6(const Eigen::MatrixBase<Derived>& v) {
  using S = typename Derived::Scalar;
  Matrix6<S> m = Matrix6<S>::Zero();
  const Matrix3<S> w = skew(v.template head<3>());
  m.template topLeftCorner<3, 3>() = w;
  m.template bottomRightCorner<3, 3>() = w;
  m.template bottomLeftCorner<3, 3>() = skew(v.template tail<3>());
  return m;
}

/// `[v x6] u` in structured form: [w x uw; nu x uw + w x unu].
template <class D1, class D2>
Vector6<typename D1::Scalar> motion_cross(const Eigen::MatrixBase<D1>& v, const Eigen::MatrixBase<D2>& u) {
  using S = typename D1::Scalar;
  const Vector3<S> w = v.template head<3>(), nu = v.template tail<3>();
  const Vector3<S> uw = u.template head<3>(), un = u.template tail<3>();
  Vector6<S> out;
  out.template head<3>() = w.cross(uw);
  out.template tail<3>() = nu.cross(uw) + w.cross(un);
  return out;
}

}  // namespace predik
