// The static path with the limit kinds known at compile time
// (limit_kinds<...>(tasks(...))): its QP has rows only for those kinds, it
// gives the same steps as the run-time path (which has rows only for the
// limited kinds) and as the static path with every kind, it allocates nothing
// from construction on (global operator new is counted here), and a finite
// limit of an excluded kind is refused by name
// (test_ik_static_limits_refused.cpp). Each compared IK type is compiled in a file of its own
// (ik_static_limits_compare.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "alloc_counter.hpp"
#include "ik_static_limits_compare.hpp"
#include "predik/ik/ik.hpp"
#include "predik/trajectory/trajectory.hpp"

using namespace predik;
using namespace predik_test;

TEST_CASE("static path with limit kinds: the same steps as the run-time path and as every kind") {
  const CubicBSpline<5, 8> bs(0.005, 0.02);
  const NewmarkBeta<> nb(0.005, 0.5, 11.0 / 12.0);
  auto check = [](const Worst& w) {
    CHECK(w.dynamic < 1e-12);
    CHECK(w.all < 1e-12);
    CHECK(w.engaged > 0);  // the velocity limit was active on some steps
  };
  check(compare<kVelAcc, false>(bs, 300, false));
  check(compare<kVelAcc, true>(bs, 300, false));
  check(compare<kVelJerk, true>(bs, 300, true));
  check(compare<kVelAcc, false>(nb, 300, false));
  check(compare<kVelAcc, true>(nb, 300, false));
  // a kind allowed but unlimited keeps its rows, with infinite bounds: the same steps
  check(compare<kPosVelAcc, false>(bs, 100, false));
}

TEST_CASE("static path with limit kinds: eliminate_slack and limit_kinds combine in either order") {
  using Set = decltype(tasks(PoseTask<Circle>{.frame = "tool", .reference = std::declval<Circle>()}));
  using A = decltype(eliminate_slack(limit_kinds<limit::velocity>(std::declval<Set>())));
  using B = decltype(limit_kinds<limit::velocity>(eliminate_slack(std::declval<Set>())));
  static_assert(std::is_same_v<A, B>);
  static_assert(detail::is_slack_eliminated<A> && detail::limit_kinds_of<A> == limit::velocity);
  static_assert(detail::limit_kinds_of<Set> == limit::all && !detail::is_slack_eliminated<Set>);
}

TEST_CASE("static path with limit kinds: no allocation at all, from construction on") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  auto set = tasks(PoseTask<Circle>{.frame = "tool", .reference = c});
  const Eigen::Matrix<double, 6, 1> q0 = Eigen::Matrix<double, 6, 1>::Constant(0.2);
  auto run = [&](auto param, auto make) {
    const auto s = settings_for<decltype(param)>();
    int optimal = 0;
    const long allocations = allocation_counter().during([&] {
      Eigen::internal::set_is_malloc_allowed(false);
      {
        PredictiveIK ik(chain, param, make(), s);
        static_assert(decltype(ik)::kStatic);
        ik.reset(0.0, q0);
        for (int k = 0; k < 200; ++k) optimal += ik.step().advanced ? 1 : 0;
      }
      Eigen::internal::set_is_malloc_allowed(true);
    });
    CHECK(optimal == 200);
    CHECK(allocations == 0);
  };
  run(CubicBSpline<5, 8>(0.005, 0.02), [&] { return limit_kinds<kVelAcc>(set); });
  run(CubicBSpline<5, 8>(0.005, 0.02), [&] { return eliminate_slack(limit_kinds<kVelAcc>(set)); });
  run(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), [&] { return limit_kinds<kVelAcc>(set); });
  // the counter works (the pointer goes through a volatile, so the compiler cannot drop the new/delete pair)
  CHECK(allocation_counter().during([] {
    int* volatile p = new int[100];
    delete[] p;
  }) > 0);
}
