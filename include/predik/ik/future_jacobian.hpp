#pragma once
/// \file
/// Future Jacobians (Eq. 7): J_hat(tau) = J_0 + tau Jdot_0 + tau^2/2 Jddot_0, truncated
/// to the selected order. J, Jdot, Jddot are 6 x nv, world-aligned at the frame
/// origin (rows wx wy wz vx vy vz), as returned by frame_jacobians<2>.

#include <Eigen/Core>

namespace predik {

/// How far the Taylor series of Eq. 7 is taken.
enum class JacobianPrediction : int {
  frozen = 0,        ///< J_hat(tau) = J_0 (the current Jacobian, as in [10])
  first_order = 1,   ///< J_0 + tau Jdot_0
  second_order = 2,  ///< J_0 + tau Jdot_0 + tau^2/2 Jddot_0 (Eq. 7)
};

/// out = J_hat(tau) for the given order; tau is the prediction time (s) relative to now.
template <class Scalar, class DJ, class DJd, class DJdd, class Out>
void predict_jacobian(JacobianPrediction order, const Scalar& tau, const Eigen::MatrixBase<DJ>& J,
                      const Eigen::MatrixBase<DJd>& J_dot, const Eigen::MatrixBase<DJdd>& J_ddot,
                      Eigen::MatrixBase<Out>& out) {
  out = J;
  if (order == JacobianPrediction::frozen) return;
  out += tau * J_dot;
  if (order == JacobianPrediction::first_order) return;
  out += (Scalar(0.5) * tau * tau) * J_ddot;
}

}  // namespace predik
