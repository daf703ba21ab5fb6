#pragma once
/// \file
/// The SO(3) toolbox: exponential and logarithm on rotation matrices and on
/// unit quaternions, and the rotation angle. Every other part of predik (the
/// IK's orientation error, the retargeting's slerp and metrics) calls these.
/// Templated on Scalar with unqualified math, so ceres::Jet works; the
/// branches test the scalar part only, and the small-angle branches are
/// Taylor series, so Jet derivatives are right at (and near) the identity.
///
/// Conventions: w = theta * n (rotation vector, angle theta about the unit
/// axis n, right-handed, active); R = exp([w]) acts on column vectors;
/// q = (cos(theta/2), sin(theta/2) n), Eigen's (w, x, y, z) order. log returns
/// theta in [0, pi]; quaternion_log picks the sign of q with q.w() >= 0 (the
/// shorter arc). At theta = pi exactly, w and -w are the same rotation: the
/// log returns the one whose axis has a positive largest component.
///
/// Thresholds (the only ones; see docs/architecture.md, "SO(3) toolbox"):
/// - kSo3SeriesAngleSquared = 1e-6: below theta^2 = 1e-6 (theta < 1e-3 rad)
///   exp, log and the quaternion maps use Taylor series. The first omitted
///   term is below theta^6 / 5040 < 2e-22 relative, and above the threshold
///   the closed forms lose at most ~3 eps / theta^2 < 7e-10 relative in the
///   Jet derivative of a coefficient that multiplies a term of size theta, so
///   values and first derivatives are correct to rounding on both sides.
/// - kSo3NearPiCos = -0.5: for cos(theta) below -0.5 (theta > 2 pi / 3) the
///   matrix log takes the axis from the symmetric part of R, whose error is
///   ~eps / (1 - cos(theta)), instead of sin(theta) n = vee(R - R^T) / 2,
///   whose error grows like eps / sin(theta) as theta -> pi. At 2 pi / 3 both
///   are within 2 eps, so the switch is invisible; the angle is
///   atan2(sin, cos) on both sides (never acos, which loses half the digits
///   near 0 and pi).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/spatial/constants.hpp"
#include "predik/spatial/skew.hpp"

namespace predik {

/// theta^2 below which the series branches are taken.
inline constexpr double kSo3SeriesAngleSquared = 1e-6;
/// cos(theta) below which the matrix log reads the axis from the symmetric part.
inline constexpr double kSo3NearPiCos = -0.5;

/// exp([w]) (3x3): rotation by |w| about w / |w| (Rodrigues).
template <class Derived>
Matrix3<typename Derived::Scalar> exp_so3(const Eigen::MatrixBase<Derived>& w) {
  using S = typename Derived::Scalar;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t2 = w.squaredNorm();
  S a, b;  // R = I + a [w] + b [w]^2, a = sin(t) / t, b = (1 - cos(t)) / t^2
  if (detail::scalar_value(t2) < kSo3SeriesAngleSquared) {
    a = S(1) - t2 / S(6) * (S(1) - t2 / S(20));
    b = S(0.5) - t2 / S(24) * (S(1) - t2 / S(30));
  } else {
    const S t = sqrt(t2);
    a = sin(t) / t;
    const S h = sin(t / S(2)) / t;  // (1 - cos(t)) / t^2 = 2 sin^2(t/2) / t^2, no cancellation
    b = S(2) * h * h;
  }
  const Matrix3<S> K = skew(w);
  return Matrix3<S>::Identity() + a * K + b * (K * K);
}

/// log(R)^vee (3-vector): theta * n with theta in [0, pi]. Robust at 0, near pi
/// and at pi, and for an R that is orthonormal only to rounding;
/// exp_so3(log_so3(R)) == R and log_so3(exp_so3(w)) == w for |w| < pi.
template <class Derived>
Vector3<typename Derived::Scalar> log_so3(const Eigen::MatrixBase<Derived>& R) {
  using S = typename Derived::Scalar;
  using std::atan2;
  using std::sqrt;
  const Vector3<S> v = unskew(R);                           // sin(theta) n
  const S c = (R(0, 0) + R(1, 1) + R(2, 2) - S(1)) / S(2);  // cos(theta)
  const double cv = detail::scalar_value(c);
  if (cv >= kSo3NearPiCos) {
    const S s2 = v.squaredNorm();  // sin^2(theta)
    if (cv > 0.0 && detail::scalar_value(s2) < kSo3SeriesAngleSquared) {
      // theta / sin(theta) = 1 + s^2/6 + 3 s^4/40 + 5 s^6/112 + O(s^8) for theta < pi/2
      return (S(1) + s2 * (S(1) / S(6) + s2 * (S(3) / S(40) + s2 * (S(5) / S(112))))) * v;
    }
    const S s = sqrt(s2);
    return (atan2(s, c) / s) * v;
  }
  // Near pi: (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) n n^T; the column of
  // its largest diagonal entry is the best-conditioned multiple of n.
  Matrix3<S> B = (R + R.transpose()) / S(2);
  for (int i = 0; i < 3; ++i) B(i, i) -= c;
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (detail::scalar_value(B(i, i)) > detail::scalar_value(B(k, k))) k = i;
  Vector3<S> n = B.col(k) / sqrt(B.col(k).squaredNorm());
  S s = n.dot(v);  // sin(theta) >= 0 picks the sign of n; at pi (s = 0) n(k) > 0 stays
  if (detail::scalar_value(s) < 0.0) {
    n = -n;
    s = -s;
  }
  return atan2(s, c) * n;  // s = n . v, not |v|: smooth (and Jet-differentiable) at pi
}

/// The rotation angle of R, in [0, pi] (atan2 of |vee(R - R^T)| / 2 and
/// (tr R - 1) / 2: accurate at 0 and pi). Not differentiable at 0.
template <class Derived>
typename Derived::Scalar rotation_angle(const Eigen::MatrixBase<Derived>& R) {
  using S = typename Derived::Scalar;
  using std::atan2;
  using std::sqrt;
  const S c = (R(0, 0) + R(1, 1) + R(2, 2) - S(1)) / S(2);
  if (detail::scalar_value(c) >= kSo3NearPiCos) return atan2(sqrt(unskew(R).squaredNorm()), c);
  return sqrt(log_so3(R).squaredNorm());
}

/// exp of w as a unit quaternion: (cos(theta/2), sin(theta/2) / theta * w);
/// q.w() >= 0 for |w| <= pi.
template <class Derived>
Eigen::Quaternion<typename Derived::Scalar> quaternion_exp(const Eigen::MatrixBase<Derived>& w) {
  using S = typename Derived::Scalar;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t2 = w.squaredNorm();
  S c, h;  // c = cos(t/2), h = sin(t/2) / t
  if (detail::scalar_value(t2) < kSo3SeriesAngleSquared) {
    c = S(1) - t2 / S(8) * (S(1) - t2 / S(48));
    h = S(0.5) - t2 / S(48) * (S(1) - t2 / S(80));
  } else {
    const S t = sqrt(t2);
    c = cos(t / S(2));
    h = sin(t / S(2)) / t;
  }
  return Eigen::Quaternion<S>(c, h * w[0], h * w[1], h * w[2]);
}

/// log of a quaternion as a rotation vector theta * n, theta in [0, pi] (the
/// sign of q with q.w() >= 0). Scale-invariant: q need not be exactly unit.
template <class Derived>
Vector3<typename Derived::Scalar> quaternion_log(const Eigen::QuaternionBase<Derived>& q) {
  using S = typename Derived::Scalar;
  using std::atan2;
  using std::sqrt;
  const bool flip = detail::scalar_value(q.w()) < 0.0;
  const S qw = flip ? S(-q.w()) : S(q.w());
  const Vector3<S> u = flip ? Vector3<S>(-q.vec()) : Vector3<S>(q.vec());  // sin(theta/2) n (times |q|)
  const S n2 = u.squaredNorm();
  if (detail::scalar_value(n2) < kSo3SeriesAngleSquared * detail::scalar_value(qw * qw)) {
    // 2 atan(x) / x with x = |u| / qw: 2 (1 - x^2/3 + x^4/5 - x^6/7) / qw
    const S x2 = n2 / (qw * qw);
    return (S(2) / qw * (S(1) - x2 * (S(1) / S(3) - x2 * (S(1) / S(5) - x2 / S(7))))) * u;
  }
  const S n = sqrt(n2);
  return (S(2) * atan2(n, qw) / n) * u;
}

/// The rotation angle of a quaternion, in [0, pi]. Not differentiable at 0.
template <class Derived>
typename Derived::Scalar rotation_angle(const Eigen::QuaternionBase<Derived>& q) {
  using std::abs;
  using std::atan2;
  using std::sqrt;
  return typename Derived::Scalar(2) * atan2(sqrt(q.vec().squaredNorm()), abs(q.w()));
}

}  // namespace predik
