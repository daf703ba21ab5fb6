#pragma once
/// \file
/// Task errors and their predicted dynamics (the corrected Eq. 8-10, docs/corrections.md):
///   e = [log(R_hat R^T)^vee; p_hat - p]   (desired minus actual, angular first)
///   e_hat(t) = exp(-K (t - t_0)) e(t_0),  from edot = -K e.

#include <Eigen/Core>
#include <cmath>

#include "predik/spatial/transform.hpp"

namespace predik {

/// log(R)^vee: the rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 1> rotation_log(const Eigen::Matrix<Scalar, 3, 3>& R) {
  using std::acos;
  using std::atan2;
  using std::sqrt;
  Eigen::Matrix<Scalar, 3, 1> w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  w *= Scalar(0.5);  // sin(theta) * axis
  const Scalar c = Scalar(0.5) * (R(0, 0) + R(1, 1) + R(2, 2) - Scalar(1));
  const Scalar s = sqrt(w.squaredNorm());
  const Scalar theta = atan2(s, c);
  if (c > Scalar(-0.99)) {
    if (s > Scalar(1e-6)) return (theta / s) * w;
    return (Scalar(1) + s * s / Scalar(6)) * w;  // theta / sin(theta) for a small angle
  }
  // Near pi: the axis from the symmetric part, R + R^T - 2 cos(theta) I = 2 (1 - cos(theta)) a a^T,
  // its sign from the skew part (which vanishes only at theta = pi exactly, where both signs are right).
  Eigen::Matrix<Scalar, 3, 3> S = R + R.transpose();
  S.diagonal().array() -= Scalar(2) * c;
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (S(i, i) > S(k, k)) k = i;
  Eigen::Matrix<Scalar, 3, 1> a = S.col(k) / sqrt(S(k, k));
  a.normalize();
  if (a.dot(w) < Scalar(0)) a = -a;
  return theta * a;
}

/// Full-pose error (6): [log(R_hat R^T)^vee; p_hat - p], both world-aligned, desired minus actual.
template <class Scalar>
Eigen::Matrix<Scalar, 6, 1> pose_error(const Transform<Scalar>& world_T_desired,
                                       const Transform<Scalar>& world_T_frame) {
  Eigen::Matrix<Scalar, 6, 1> e;
  const Eigen::Matrix<Scalar, 3, 3> R_err = world_T_desired.R * world_T_frame.R.transpose();
  e.template head<3>() = rotation_log(R_err);
  e.template tail<3>() = world_T_desired.p - world_T_frame.p;
  return e;
}

/// e_hat(tau) = exp(-K tau) e_0 for a scalar gain K > 0 (Eq. 9, sign corrected).
template <class Scalar, class Derived>
auto predicted_error(const Scalar& K, const Scalar& tau, const Eigen::MatrixBase<Derived>& e0) {
  using std::exp;
  return (exp(-K * tau) * e0).eval();
}

}  // namespace predik
