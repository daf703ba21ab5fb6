// test_ik_static_limits: a finite limit of a kind that limit_kinds<...> excludes is refused by name, and
// limit::none gives a QP with the task rows only.
#include <doctest/doctest.h>

#include <string>

#include "ik_static_limits_compare.hpp"

using namespace predik;
using namespace predik_test;

TEST_CASE("static path with limit kinds: a finite limit of an excluded kind is refused by name") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  auto set = tasks(PoseTask<Circle>{.frame = "tool", .reference = c});
  const CubicBSpline<5, 8> bs(0.005, 0.02);
  // settings_for limits velocities and accelerations
  CHECK(invalid_argument_message([&] {
          PredictiveIK(chain, bs, limit_kinds<limit::velocity>(set), settings_for<CubicBSpline<5, 8>>());
        }).find("finite acceleration limit") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          PredictiveIK(chain, bs, limit_kinds<limit::acceleration>(set), settings_for<CubicBSpline<5, 8>>());
        }).find("finite velocity limit") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          PredictiveIK(chain, NewmarkBeta<>(0.005, 0.5, 0.9), limit_kinds<kVelAcc>(set),
                       {.position_lower = -1.0, .position_upper = 1.0});
        }).find("finite position limit") != std::string::npos);
  // no limit at all: limit::none gives the task rows only
  PredictiveIK none(chain, bs, limit_kinds<limit::none>(set), {.velocity_weight = 1e-3});
  static_assert(decltype(none)::MR == 6 * 8);
  none.reset(0.0, Eigen::Matrix<double, 6, 1>::Constant(0.2));
  for (int k = 0; k < 20; ++k) REQUIRE(none.step().advanced);
}
