#pragma once
/// \file
/// SO(3) helpers templated on Scalar (unqualified math, so ceres::Jet works):
/// the exponential (axis-angle, Rodrigues) and the logarithm. The IK's
/// orientation error (the `f_alpha` of Eq. 8) does not call `log_so3`: it uses
/// `rotation_log` of ik/error_dynamics.hpp, through `pose_error`.

#include <cmath>

#include <Eigen/Core>

#include "predik/spatial/constants.hpp"
#include "predik/spatial/skew.hpp"

namespace predik {

/// exp([w]): rotation by |w| about w/|w| (3x3). Series near 0.
template <class Derived>
Matrix3<typename Derived::Scalar> exp_so3(const Eigen::MatrixBase<Derived>& w) {
  using S = typename Derived::Scalar;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t2 = w.squaredNorm();
  S a, b;  // R = I + a [w] + b [w]^2
  if (detail::scalar_value(t2) < 1e-8) {
    a = S(1) - t2 / S(6);
    b = S(0.5) - t2 / S(24);
  } else {
    const S t = sqrt(t2);
    a = sin(t) / t;
    b = (S(1) - cos(t)) / t2;
  }
  const Matrix3<S> K = skew(w);
  return Matrix3<S>::Identity() + a * K + b * (K * K);
}

/// Rotation by `angle` about the unit vector `axis` (3x3).
template <class Derived, class S>
Matrix3<typename Derived::Scalar> rotation_about(const Eigen::MatrixBase<Derived>& axis, const S& angle) {
  using std::cos;
  using std::sin;
  using T = typename Derived::Scalar;
  const Matrix3<T> K = skew(axis);
  return Matrix3<T>::Identity() + sin(T(angle)) * K + (T(1) - cos(T(angle))) * (K * K);
}

/// log(R)^vee in [0, pi] * unit axis (3-vector), robust near 0 and near pi.
/// exp_so3(log_so3(R)) == R for every rotation R.
template <class Derived>
Vector3<typename Derived::Scalar> log_so3(const Eigen::MatrixBase<Derived>& R) {
  using S = typename Derived::Scalar;
  using std::atan2;
  using std::sqrt;
  const Vector3<S> v = unskew(R);                           // sin(theta) * n
  const S s2 = v.squaredNorm();                             // sin^2(theta)
  const S c = (R(0, 0) + R(1, 1) + R(2, 2) - S(1)) / S(2);  // cos(theta)
  const double cv = detail::scalar_value(c);
  if (cv >= 0.0) {
    if (detail::scalar_value(s2) < 1e-10) {
      // theta / sin(theta) = 1 + s^2/6 + 3 s^4/40 + O(s^6), theta < pi/2
      return (S(1) + s2 / S(6) + S(3) * s2 * s2 / S(40)) * v;
    }
    const S s = sqrt(s2);
    return (atan2(s, c) / s) * v;
  }
  if (cv > -0.9) {
    const S s = sqrt(s2);
    return (atan2(s, c) / s) * v;
  }
  // Near pi: (R + R^T)/2 - c I = (1 - c) n n^T; take the largest diagonal.
  Matrix3<S> B = (R + R.transpose()) / S(2);
  for (int i = 0; i < 3; ++i) B(i, i) -= c;
  int i = 0;
  for (int k = 1; k < 3; ++k)
    if (detail::scalar_value(B(k, k)) > detail::scalar_value(B(i, i))) i = k;
  Vector3<S> n = B.col(i) / sqrt(B(i, i) * (S(1) - c));
  n /= sqrt(n.squaredNorm());
  if (detail::scalar_value(n.dot(v)) < 0.0) n = -n;
  const S theta = atan2(sqrt(s2), c);
  return theta * n;
}

}  // namespace predik
