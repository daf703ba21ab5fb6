// The static path of PredictiveIK gives the same steps as the run-time path on
// the same problem, for every parameterization and both slack forms.
#include <doctest/doctest.h>

#include <algorithm>

#include "ik_static_common.hpp"
#include "predik/trajectory/trajectory.hpp"

using namespace predik;
using namespace predik_test;

namespace {

/// Runs both paths side by side for `steps` steps; returns the largest state difference.
/// `Eliminated`: both in the slack-eliminated form (the static one by eliminate_slack(tasks(...))).
template <bool Eliminated = false, class Param>
double static_vs_dynamic(const Param& param, int steps, int& engaged) {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  using Dynamic = PredictiveIK<Chain6, Param, ActiveSetSolver<double>>;
  auto dyn_settings = settings_for<Param>();
  dyn_settings.eliminate_slack = Eliminated;
  Dynamic dyn(chain, param, {Task<double>("tool", TaskKind::pose, c, 10.0, 1000.0)}, dyn_settings);
  auto set = [&] {
    if constexpr (Eliminated)
      return eliminate_slack(tasks(PoseTask{.frame = "tool", .reference = c}));
    else
      return tasks(PoseTask{.frame = "tool", .reference = c});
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

}  // namespace

TEST_CASE("static path: the same steps as the run-time path (all four parameterizations)") {
  int engaged = 0;
  // q, dq and dt ddq after one step from the same state agree to 1e-12 on every step
  CHECK(static_vs_dynamic(Euler<>(0.005), 300, engaged) < 1e-12);
  CHECK(static_vs_dynamic(ExplicitNextStep<>(0.005), 300, engaged) < 1e-12);
  CHECK(static_vs_dynamic(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), 300, engaged) < 1e-12);
  CHECK(engaged > 0);  // the velocity limit was active on some steps
  CHECK(static_vs_dynamic(CubicBSpline<5, 8>(0.005, 0.02), 300, engaged) < 1e-12);
  // the slack-eliminated form (a box-only QP for the one-step maps)
  CHECK(static_vs_dynamic<true>(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), 300, engaged) < 1e-12);
  CHECK(engaged > 0);
  CHECK(static_vs_dynamic<true>(Euler<>(0.005), 300, engaged) < 1e-12);
  CHECK(static_vs_dynamic<true>(CubicBSpline<5, 8>(0.005, 0.02), 300, engaged) < 1e-12);
}
