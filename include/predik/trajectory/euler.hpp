#pragma once
/// \file
/// The standard IK of Eq. 1-2 as a parameterization: alpha = qdot (the velocity
/// applied over the next period), q_1 = q_0 + dt qdot, qdot_1 = qdot,
/// qddot_1 = (qdot - qdot_0) / dt. The constraint uses the current Jacobian,
/// the current error and the current reference velocity (all times 0).

#include "predik/trajectory/linear_map.hpp"

namespace predik {

template <class Scalar = double>
struct Euler : LinearMap<Scalar, 1, 1> {
  /// dt > 0: control period (s).
  explicit Euler(Scalar dt_) {
    this->dt = dt_;
    this->position.C(0, 0) = dt_;
    this->position.E(0, 0) = Scalar(1);
    this->velocity.C(0, 0) = Scalar(1);
    this->acceleration.C(0, 0) = Scalar(1) / dt_;
    this->acceleration.E(0, 1) = Scalar(-1) / dt_;
    this->times[0] = InstantTimes<Scalar>{Scalar(0), Scalar(0), Scalar(0)};
    this->set_jerk_from_acceleration_difference();
  }
};

}  // namespace predik
