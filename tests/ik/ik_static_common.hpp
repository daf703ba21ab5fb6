#pragma once
// Shared by the static-path test files: a moving 6-D target for the test chain and the settings.
#include <cmath>

#include "ik_test_chain.hpp"
#include "predik/ik/ik.hpp"

namespace predik_test {

/// A moving 6-D target around the chain's tool pose at q = 0.2: a 5 cm circle and a slow roll.
struct Circle {
  Transform<double> start;
  void operator()(const double& t, TaskReference<double>& out) const {
    const double w = 2.0, r = 0.05;
    out.pose.p = start.p + Eigen::Vector3d(0, r * std::sin(w * t), r * (std::cos(w * t) - 1));
    out.pose.R = Eigen::AngleAxisd(0.3 * std::sin(t), Eigen::Vector3d::UnitZ()).toRotationMatrix() * start.R;
    out.velocity << 0, 0, 0.3 * std::cos(t), 0, r * w * std::cos(w * t), -r * w * std::sin(w * t);
  }
};

inline Circle circle(const Chain6& chain) {
  return Circle{placement_at(chain, Eigen::VectorXd::Constant(6, 0.2), "tool")};
}

template <class Param>
IkSettings<double, 6> settings_for() {
  IkSettings<double, 6> s;
  s.velocity_weight = 1e-3;
  s.acceleration_weight = 1e-4;
  s.posture_weight = 1e-6;
  s.velocity_limit = 0.8;  // engages on the fast part of the circle
  s.acceleration_limit = 30.0;
  return s;
}

}  // namespace predik_test
