#pragma once
/// \file
/// The baseline of [10] (Sec. IV-B) as a parameterization: alpha = a, the
/// acceleration over the next period, with explicit integration
///   qdot_1 = qdot_0 + dt a,   q_1 = q_0 + dt qdot_0,   qddot_1 = a.
/// The constraint asks the velocity qdot_1 to track rdot(t_0 + dt) + K e(t_0)
/// (the error is not propagated); the Jacobian time is dt, so with
/// JacobianPrediction::frozen it is the current Jacobian, as in [10].

#include "predik/trajectory/linear_map.hpp"

namespace predik {

template <class Scalar = double>
struct ExplicitNextStep : LinearMap<Scalar, 1, 1> {
  /// dt > 0: control period (s).
  explicit ExplicitNextStep(Scalar dt_) {
    this->dt = dt_;
    this->position.E(0, 0) = Scalar(1);
    this->position.E(0, 1) = dt_;
    this->velocity.C(0, 0) = dt_;
    this->velocity.E(0, 1) = Scalar(1);
    this->acceleration.C(0, 0) = Scalar(1);
    this->times[0] = InstantTimes<Scalar>{dt_, dt_, Scalar(0)};
    this->set_jerk_from_acceleration_difference();
  }
};

}  // namespace predik
