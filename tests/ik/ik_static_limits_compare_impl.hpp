#pragma once
// The definition of compare() (ik_static_limits_compare.hpp), for the files that instantiate it.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <limits>

#include "ik_static_limits_compare.hpp"

namespace predik_test {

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
      return eliminate_slack(tasks(PoseTask<Circle>{.frame = "tool", .reference = c}));
    else
      return tasks(PoseTask<Circle>{.frame = "tool", .reference = c});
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

}  // namespace predik_test
