#pragma once
/// \file
/// Task errors and their predicted dynamics (the corrected Eq. 8-10, docs/corrections.md):
///   e = [log(R_hat R^T)^vee; p_hat - p]   (desired minus actual, angular first)
///   e_hat(t) = exp(-K (t - t_0)) e(t_0),  from edot = -K e.

#include <Eigen/Core>
#include <cmath>

#include "predik/spatial/so3.hpp"
#include "predik/spatial/transform.hpp"

namespace predik {

/// log(R)^vee: the rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix
/// (log_so3 of the SO(3) toolbox, spatial/so3.hpp).
template <class Scalar>
Eigen::Matrix<Scalar, 3, 1> rotation_log(const Eigen::Matrix<Scalar, 3, 3>& R) {
  return log_so3(R);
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
