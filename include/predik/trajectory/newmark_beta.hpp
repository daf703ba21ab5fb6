#pragma once
/// \file
/// Newmark-beta implicit integration as a parameterization (Eq. 22 with the
/// corrections of docs/corrections.md): alpha = qddot_1 and
///   q_1    = beta dt^2 qddot_1 + d_beta,   d_beta  = q_0 + dt qdot_0 + (1/2 - beta) dt^2 qddot_0
///   qdot_1 = gamma dt qddot_1 + d_gamma,   d_gamma = qdot_0 + (1 - gamma) dt qddot_0
/// The constraint of Eq. 23 is evaluated at t_0 + dt (reference, Jacobian and error).

#include <stdexcept>
#include <string>

#include "predik/trajectory/linear_map.hpp"

namespace predik {

template <class Scalar = double>
struct NewmarkBeta : LinearMap<Scalar, 1, 1> {
  Scalar beta;
  Scalar gamma;

  /// dt > 0: control period (s); beta, gamma: Newmark parameters (the paper uses 1/2, 11/12).
  NewmarkBeta(Scalar dt_, Scalar beta_, Scalar gamma_) : beta(beta_), gamma(gamma_) {
    if (!(gamma_ != Scalar(0)))
      throw std::invalid_argument("NewmarkBeta: gamma must be non-zero (qdot_1 = gamma dt qddot_1 + d_gamma)");
    this->dt = dt_;
    this->position.C(0, 0) = beta_ * dt_ * dt_;
    this->position.E(0, 0) = Scalar(1);
    this->position.E(0, 1) = dt_;
    this->position.E(0, 2) = (Scalar(0.5) - beta_) * dt_ * dt_;
    this->velocity.C(0, 0) = gamma_ * dt_;
    this->velocity.E(0, 1) = Scalar(1);
    this->velocity.E(0, 2) = (Scalar(1) - gamma_) * dt_;
    this->acceleration.C(0, 0) = Scalar(1);
    this->times[0] = InstantTimes<Scalar>{dt_, dt_, dt_};
    this->set_jerk_from_acceleration_difference();
  }
};

}  // namespace predik
