#pragma once
// The Franka Emika Panda arm as a compile-time chain, from its published
// modified Denavit-Hartenberg parameters (Franka Control Interface docs:
// a = 0, 0, 0, 0.0825, -0.0825, 0, 0.088; d = 0.333, 0, 0.316, 0, 0.384, 0, 0;
// alpha = 0, -pi/2, pi/2, pi/2, -pi/2, pi/2, pi/2; flange 0.107 along z7).
#include <cmath>

#include "predik/multibody/multibody.hpp"
#include "predik/spatial/spatial.hpp"

namespace examples {

using Panda = predik::SerialChain<double, predik::RevoluteZ, predik::RevoluteZ, predik::RevoluteZ, predik::RevoluteZ,
                                  predik::RevoluteZ, predik::RevoluteZ, predik::RevoluteZ>;

/// Craig's T = RotX(alpha) TransX(a) RotZ(q) TransZ(d) = placement * RotZ(q),
/// with placement = (RotX(alpha), (a, -sin(alpha) d, cos(alpha) d)).
inline predik::Transform<double> mdh(double a, double d, double alpha) {
  predik::Transform<double> t;
  t.R = predik::rotation_about(Eigen::Vector3d::UnitX(), alpha);
  t.p = Eigen::Vector3d(a, -std::sin(alpha) * d, std::cos(alpha) * d);
  return t;
}

inline Panda make_panda() {
  const double h = M_PI / 2;
  Panda panda(Panda::Placements{mdh(0, 0.333, 0), mdh(0, 0, -h), mdh(0, 0.316, h), mdh(0.0825, 0, h),
                                mdh(-0.0825, 0.384, -h), mdh(0, 0, h), mdh(0.088, 0, h)});
  panda.add_frame("flange", 6, predik::Transform<double>::Translation({0, 0, 0.107}));
  panda.set_position_limits(
      (Eigen::Matrix<double, 7, 1>() << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973).finished(),
      (Eigen::Matrix<double, 7, 1>() << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973).finished());
  panda.set_velocity_limit((Eigen::Matrix<double, 7, 1>() << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished());
  return panda;
}

}  // namespace examples

namespace examples {

/// world_T_frame of a chain at q (for setting up a target).
template <class Chain, class Q>
predik::Transform<double> placement(const Chain& chain, const Q& q, const char* frame) {
  typename Chain::Data data(chain);
  predik::forward_kinematics(chain, data, typename Chain::Vector(q));
  return predik::frame_placement(chain, data, chain.frame_index(frame));
}

}  // namespace examples
