// The static path with the limit kinds known at compile time
// (limit_kinds<...>(tasks(...))): its QP has rows only for those kinds, it
// gives the same steps as the run-time path (which has rows only for the
// limited kinds) and as the static path with every kind, it allocates nothing
// from construction on (global operator new is counted here), and a finite
// limit of an excluded kind is refused by name.
#define EIGEN_RUNTIME_NO_MALLOC
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "alloc_counter.hpp"
#include "ik_static_common.hpp"
#include "predik/ik/ik.hpp"
#include "predik/trajectory/trajectory.hpp"

using namespace predik;
using namespace predik_test;

namespace {

constexpr unsigned kVelAcc = limit::velocity | limit::acceleration;

/// The settings of the other static-path tests, or, with `jerk`, a velocity and a jerk limit (no acceleration limit).
template <class Param>
IkSettings<double, 6> settings_with(bool jerk) {
  auto s = settings_for<Param>();
  if (jerk) {
    s.acceleration_limit = std::numeric_limits<double>::infinity();
    s.jerk_limit = 400.0;
  }
  return s;
}

struct Worst {
  double dynamic = 0;  ///< largest state difference with the run-time path
  double all = 0;      ///< with the static path that has rows for every kind
  int engaged = 0;     ///< steps on which the velocity limit was active
};

/// Steps the run-time path and both static paths from the same state (each cold-started), `steps` times.
template <unsigned Kinds, bool Eliminated, class Param>
Worst compare(const Param& param, int steps, bool jerk) {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  const auto s = settings_with<Param>(jerk);
  auto dyn_settings = s;
  dyn_settings.eliminate_slack = Eliminated;
  PredictiveIK<Chain6, Param, ActiveSetSolver<double>> dyn(
      chain, param, {Task<double>("tool", TaskKind::pose, c, 10.0, 1000.0)}, dyn_settings);
  auto set = [&] {
    if constexpr (Eliminated)
      return eliminate_slack(tasks(PoseTask{.frame = "tool", .reference = c}));
    else
      return tasks(PoseTask{.frame = "tool", .reference = c});
  }();
  PredictiveIK all(chain, param, set, s);
  PredictiveIK lim(chain, param, limit_kinds<Kinds>(set), s);
  using Lim = decltype(lim);
  static_assert(Lim::kStatic && Lim::kEliminate == Eliminated && Lim::kLimitKinds == Kinds);
  constexpr int P = Param::num_instants, B = Param::num_blocks;
  constexpr bool box = P == 1 && B == 1;
  constexpr int task_rows = Eliminated ? 0 : 6 * P;
  // rows: the task rows and, for several instants or blocks, nv rows per allowed kind and instant
  static_assert(Lim::MR == std::max(1, task_rows + (box ? 0 : std::popcount(Kinds) * P * 6)));
  static_assert(decltype(all)::MR == std::max(1, task_rows + (box ? 0 : 4 * P * 6)));
  CHECK(lim.num_rows() == (box ? task_rows : Lim::MR));
  const Eigen::Matrix<double, 6, 1> q0 = Eigen::Matrix<double, 6, 1>::Constant(0.2);
  dyn.reset(0.0, q0);
  Worst w;
  auto diff = [&](const auto& a, const auto& b) {
    return std::max({(a.state().q - b.state().q).cwiseAbs().maxCoeff(),
                     (a.state().dq - b.state().dq).cwiseAbs().maxCoeff(),
                     (a.state().ddq - b.state().ddq).cwiseAbs().maxCoeff() * param.dt});
  };
  for (int k = 0; k < steps; ++k) {
    const auto s0 = dyn.state();
    all.reset(s0.t, s0.q, s0.dq, s0.ddq);
    lim.reset(s0.t, s0.q, s0.dq, s0.ddq);
    dyn.reset(s0.t, Eigen::VectorXd(s0.q), Eigen::VectorXd(s0.dq), Eigen::VectorXd(s0.ddq));
    REQUIRE(dyn.step().status == QpStatus::optimal);
    REQUIRE(all.step().status == QpStatus::optimal);
    REQUIRE(lim.step().status == QpStatus::optimal);
    w.dynamic = std::max(w.dynamic, diff(dyn, lim));
    w.all = std::max(w.all, diff(all, lim));
    if (lim.state().dq.cwiseAbs().maxCoeff() > 0.8 - 1e-9) ++w.engaged;
  }
  return w;
}

}  // namespace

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
  check(compare<limit::velocity | limit::jerk, true>(bs, 300, true));
  check(compare<kVelAcc, false>(nb, 300, false));
  check(compare<kVelAcc, true>(nb, 300, false));
  // a kind allowed but unlimited keeps its rows, with infinite bounds: the same steps
  check(compare<limit::position | kVelAcc, false>(bs, 100, false));
}

TEST_CASE("static path with limit kinds: eliminate_slack and limit_kinds combine in either order") {
  using Set = decltype(tasks(PoseTask{.frame = "tool", .reference = std::declval<Circle>()}));
  using A = decltype(eliminate_slack(limit_kinds<limit::velocity>(std::declval<Set>())));
  using B = decltype(limit_kinds<limit::velocity>(eliminate_slack(std::declval<Set>())));
  static_assert(std::is_same_v<A, B>);
  static_assert(detail::is_slack_eliminated<A> && detail::limit_kinds_of<A> == limit::velocity);
  static_assert(detail::limit_kinds_of<Set> == limit::all && !detail::is_slack_eliminated<Set>);
}

TEST_CASE("static path with limit kinds: no allocation at all, from construction on") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  auto set = tasks(PoseTask{.frame = "tool", .reference = c});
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

TEST_CASE("static path with limit kinds: a finite limit of an excluded kind is refused by name") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  auto set = tasks(PoseTask{.frame = "tool", .reference = c});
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
