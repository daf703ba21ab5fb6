#pragma once
// The definitions of the runs declared in ik_static_common.hpp. Only test_ik_static_one_step.cpp and
// test_ik_static_bspline.cpp include this header and instantiate the runs there, so that no IK type is
// compiled twice in the test program.
#include <doctest/doctest.h>

#include <algorithm>
#include <type_traits>

#include "ik_static_common.hpp"
#include "predik/ik/ik.hpp"

namespace predik_test {

template <class Param, class Set>
int run_static(const Chain6& chain, const Param& param, const Set& set, const IkSettings<double, 6>& s) {
  PredictiveIK ik(chain, param, set, s);
  static_assert(decltype(ik)::kStatic);
  static_assert(decltype(ik)::kEliminate == std::is_same_v<Set, EliminatedPoseSet>);
  const Eigen::Matrix<double, 6, 1> q0 = Eigen::Matrix<double, 6, 1>::Constant(0.2);
  ik.reset(0.0, q0);
  int optimal = 0;
  for (int k = 0; k < 200; ++k) optimal += ik.step().advanced ? 1 : 0;
  return optimal;
}

template <bool Eliminated, class Param>
double static_vs_dynamic(const Param& param, int steps, int& engaged) {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  using Dynamic = PredictiveIK<Chain6, Param, ActiveSetSolver<double>>;
  auto dyn_settings = settings_for<Param>();
  dyn_settings.eliminate_slack = Eliminated;
  Dynamic dyn(chain, param, {Task<double>("tool", TaskKind::pose, c, 10.0, 1000.0)}, dyn_settings);
  auto set = [&] {
    if constexpr (Eliminated)
      return eliminate_slack(tasks(PoseTask<Circle>{.frame = "tool", .reference = c}));
    else
      return tasks(PoseTask<Circle>{.frame = "tool", .reference = c});
  }();
  PredictiveIK stat(chain, param, set, settings_for<Param>());
  using Static = decltype(stat);
  static_assert(Static::kStatic, "a SerialChain with a TaskSet must take the static path");
  static_assert(Static::Problem::N == Param::num_blocks * 6 + (Eliminated ? 0 : Param::num_instants * 6));
  static_assert(Static::Solver::N == Static::NX && Static::Solver::M == Static::MR);
  static_assert(!Dynamic::kStatic && Dynamic::Problem::N == Eigen::Dynamic);
  const Eigen::Matrix<double, 6, 1> q0 = Eigen::Matrix<double, 6, 1>::Constant(0.2);
  dyn.reset(0.0, q0);
  double worst = 0;
  engaged = 0;
  for (int k = 0; k < steps; ++k) {
    // one step from the same state on both paths (each cold-started: reset drops the warm start)
    const auto& s0 = dyn.state();
    stat.reset(s0.t, s0.q, s0.dq, s0.ddq);
    dyn.reset(s0.t, Eigen::VectorXd(s0.q), Eigen::VectorXd(s0.dq), Eigen::VectorXd(s0.ddq));
    const auto a = dyn.step(), b = stat.step();
    REQUIRE(a.status == QpStatus::optimal);
    REQUIRE(b.status == QpStatus::optimal);
    worst = std::max({worst, (dyn.state().q - stat.state().q).cwiseAbs().maxCoeff(),
                      (dyn.state().dq - stat.state().dq).cwiseAbs().maxCoeff(),
                      (dyn.state().ddq - stat.state().ddq).cwiseAbs().maxCoeff() * param.dt});
    if (stat.state().dq.cwiseAbs().maxCoeff() > 0.8 - 1e-9) ++engaged;
  }
  CHECK((stat.task_error(0) - dyn.task_error(0)).norm() < 1e-9);
  return worst;
}

}  // namespace predik_test
