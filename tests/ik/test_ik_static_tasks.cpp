// The static path of PredictiveIK with the other task kinds: a position on chosen axes, an orientation
// and a posture task (part of the test program test_ik_static).
#include <doctest/doctest.h>

#include <cmath>

#include "ik_static_common.hpp"
#include "predik/ik/ik.hpp"

using namespace predik;
using namespace predik_test;

TEST_CASE("static path: position on chosen axes, orientation and posture tasks") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  PredictiveIK ik(
      chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0),
      tasks(PositionTask<Circle, axes::xz>{.frame = "tool", .reference = c},
            OrientationTask<Circle>{.frame = "tool", .reference = c, .gain = 5},
            PostureTask<Eigen::Matrix<double, 6, 1>>{.target = Eigen::Matrix<double, 6, 1>::Zero(), .weight = 1e-4}),
      {.velocity_weight = 1e-3});
  static_assert(decltype(ik)::M == 2 + 3 + 6);
  ik.reset(0.0, Eigen::Matrix<double, 6, 1>::Constant(0.2));
  for (int k = 0; k < 400; ++k) REQUIRE(ik.step().advanced);
  TaskReference<double> ref;
  c(ik.state().t, ref);
  const Transform<double> x = placement_at(chain, ik.state().q, "tool");
  CHECK(std::abs(x.p.x() - ref.pose.p.x()) < 2e-3);
  CHECK(std::abs(x.p.z() - ref.pose.p.z()) < 2e-3);
  CHECK(rotation_log(Eigen::Matrix3d(ref.pose.R * x.R.transpose())).norm() < 5e-3);
}
