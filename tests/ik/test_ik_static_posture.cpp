// The static path of PredictiveIK with a posture task alone (part of the test program test_ik_static;
// a file of its own, so that each of its files compiles one IK type or two).
#include <doctest/doctest.h>

#include "ik_static_common.hpp"
#include "predik/ik/ik.hpp"

using namespace predik;
using namespace predik_test;

TEST_CASE("static path: a posture task alone brings every joint to its target") {
  const Chain6 chain = make_chain6();
  const Eigen::Matrix<double, 6, 1> target = (Eigen::Matrix<double, 6, 1>() << 0.1, -0.2, 0.3, 0, 0.5, -0.4).finished();
  PredictiveIK pose(chain, Euler<>(0.01), tasks(PostureTask<Eigen::Matrix<double, 6, 1>>{.target = target, .gain = 5}));
  pose.reset(0.0, Eigen::Matrix<double, 6, 1>::Zero());
  for (int k = 0; k < 300; ++k) REQUIRE(pose.step().advanced);
  CHECK((pose.state().q - target).norm() < 1e-4);
}
