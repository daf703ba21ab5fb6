// PredictiveIK, second TU (kept apart for compile time): the slack-eliminated QP
// has the same solution as the slack form on random states, for every
// parameterization; pose and orientation tasks converge to reachable targets.
#include <doctest/doctest.h>

#include <random>

#include "predik/ik/ik.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/trajectory.hpp"
#include "ik_test_chain.hpp"

using namespace predik;
using namespace predik_test;

namespace {

template <class Param>
PredictiveIK<Chain6, Param, Solver> make_ik6(const Chain6& chain, const Param& param, bool eliminate,
                                             const Transform<double>& target, double vlim) {
  typename PredictiveIK<Chain6, Param, Solver>::Settings s;
  s.eliminate_slack = eliminate;
  s.velocity_weight = Eigen::VectorXd::Constant(6, 1e-3);
  s.acceleration_weight = Eigen::VectorXd::Constant(6, 1e-4);
  s.posture_weight = Eigen::VectorXd::Constant(6, 1e-5);
  s.velocity_limit = Eigen::VectorXd::Constant(6, vlim);
  std::vector<Task<double>> tasks;
  tasks.emplace_back("tool", TaskKind::pose, fixed_target(target), 10.0, 1000.0);
  tasks.emplace_back("link3", TaskKind::position, fixed_target(target), 2.0, 10.0);
  return PredictiveIK<Chain6, Param, Solver>(chain, param, tasks, s);
}

template <class Param>
void check_elimination(const Param& param, std::uint32_t seed) {
  const Chain6 chain = make_chain6();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int active_seen = 0;
  for (int trial = 0; trial < 25; ++trial) {
    CAPTURE(trial);
    Eigen::VectorXd qt(6), q(6), dq(6), ddq(6);
    for (int i = 0; i < 6; ++i) {
      qt[i] = u(rng);
      q[i] = u(rng);
      dq[i] = 0.3 * u(rng);
      ddq[i] = 2 * u(rng);
    }
    const Transform<double> target = placement_at(chain, qt, "tool");
    auto ik_s = make_ik6(chain, param, false, target, 0.4);
    auto ik_e = make_ik6(chain, param, true, target, 0.4);
    ik_s.reset(0.0, q, dq, ddq);
    ik_e.reset(0.0, q, dq, ddq);
    const auto rs = ik_s.step();
    const auto re = ik_e.step();
    REQUIRE(rs.status == QpStatus::optimal);
    REQUIRE(re.status == QpStatus::optimal);
    CHECK(ik_e.num_variables() < ik_s.num_variables());
    const double scale = 1 + ik_s.alpha().norm();
    CHECK((ik_s.alpha() - ik_e.alpha()).norm() < 1e-6 * scale);
    CHECK((ik_s.slack() - ik_e.slack()).norm() < 1e-6 * (1 + ik_s.slack().norm()));
    CHECK((ik_s.state().q - ik_e.state().q).norm() < 1e-9 * scale);
    CHECK((ik_s.state().dq - ik_e.state().dq).norm() < 1e-7 * scale);
    // In the slack form, the slack variables equal J_hat qdot - b (the tracking equation holds up to slack).
    const auto& x = ik_s.result().x;
    CHECK((x.tail(ik_s.slack().size()) - ik_s.slack()).norm() < 1e-7 * (1 + ik_s.slack().norm()));
    for (int k = 0; k < ik_s.result().active_rows.size(); ++k)
      if (ik_s.result().active_rows[k] == ActiveSide::lower || ik_s.result().active_rows[k] == ActiveSide::upper)
        ++active_seen;
    for (int k = 0; k < ik_e.result().active_bounds.size(); ++k)
      if (ik_e.result().active_bounds[k] != ActiveSide::inactive) ++active_seen;
  }
  CHECK(active_seen > 0);  // some limits were active, so the comparison covered the inequality case
}

}  // namespace

TEST_CASE("the slack-eliminated QP has the same solution as the slack form (random states)") {
  SUBCASE("Newmark") { check_elimination(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), 31); }
  SUBCASE("B-spline NB = 5, N = 8") { check_elimination(CubicBSpline<5, 8>(0.005, 0.02), 32); }
  SUBCASE("Euler") { check_elimination(Euler<>(0.005), 33); }
  SUBCASE("explicit") { check_elimination(ExplicitNextStep<>(0.005), 34); }
}

TEST_CASE("pose and orientation tasks converge to a reachable target (Newmark and B-spline)") {
  const Chain6 chain = make_chain6();
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int trial = 0; trial < 4; ++trial) {
    CAPTURE(trial);
    Eigen::VectorXd q0(6), qt(6);
    for (int i = 0; i < 6; ++i) {
      q0[i] = u(rng);
      qt[i] = q0[i] + 0.5 * u(rng);
    }
    const Transform<double> target = placement_at(chain, qt, "tool");
    auto run = [&](auto param, TaskKind kind) {
      using IK = PredictiveIK<Chain6, decltype(param), Solver>;
      typename IK::Settings s;
      s.velocity_weight = Eigen::VectorXd::Constant(6, 1e-4);
      s.acceleration_weight = Eigen::VectorXd::Constant(6, 1e-5);
      s.velocity_limit = Eigen::VectorXd::Constant(6, 2.0);
      IK ik(chain, param, {Task<double>("tool", kind, fixed_target(target), 10.0, 1000.0)}, s);
      ik.reset(0.0, q0, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
      const double e_start = pose_error(target, placement_at(chain, q0, "tool")).norm();
      for (int k = 0; k < 300; ++k) REQUIRE(ik.step().status == QpStatus::optimal);
      const auto e = pose_error(target, placement_at(chain, ik.state().q, "tool"));
      return std::pair<double, Eigen::Matrix<double, 6, 1>>(e_start, e);
    };
    const auto [s1, e1] = run(NewmarkBeta<>(0.01, 0.5, 11.0 / 12.0), TaskKind::pose);
    CHECK(e1.norm() < 1e-3 * s1);
    const auto [s2, e2] = run(CubicBSpline<5, 4>(0.01, 0.02), TaskKind::pose);
    CHECK(e2.norm() < 1e-3 * s2);
    const auto [s3, e3] = run(NewmarkBeta<>(0.01, 0.5, 11.0 / 12.0), TaskKind::orientation);
    CHECK(e3.head<3>().norm() < 1e-3 * (1 + s3));
  }
}
