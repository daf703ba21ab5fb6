// Seeded random QPs: KKT of the active-set solution, agreement with SLSQP,
// infeasibility and unboundedness, warm starts (invalid input, nonconvex H and
// float scalars: test_qp_invalid.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "predik/qp/active_set.hpp"
#include "test_solvers.hpp"
#include "predik/qp/nlopt_slsqp.hpp"
#include "qp_test_support.hpp"

using predik::ActiveSetSolver;
using predik::NloptSlsqpSolver;
using predik::QpProblem;
using predik::QpResult;
using predik::QpStatus;
using predik::test::QpKind;

namespace {

double rel_diff(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

}  // namespace

TEST_CASE("active set: random QPs satisfy KKT, infeasible/unbounded ones are reported") {
  std::mt19937_64 rng(20261213);
  ActiveSetSolver<double> solver;
  int counts[predik::test::qp_kind_count] = {};
  const int problems = 2100;
  for (int t = 0; t < problems; ++t) {
    const auto kind = static_cast<QpKind>(t % predik::test::qp_kind_count);
    std::uniform_int_distribution<int> dn(2, 12), dm(0, 14);
    const int n = dn(rng), m = dm(rng);
    const auto p = predik::test::random_qp(rng, kind, n, m);
    QpResult<double> r;
    const QpStatus st = solver.solve(p, r);
    CAPTURE(t);
    CAPTURE(predik::test::kind_name(kind));
    CAPTURE(n);
    CAPTURE(m);
    CAPTURE(predik::to_string(st));
    if (kind == QpKind::infeasible) {
      CHECK(st == QpStatus::infeasible);
    } else if (kind == QpKind::unbounded) {
      CHECK(st == QpStatus::unbounded_or_nonconvex);
    } else {
      REQUIRE(st == QpStatus::optimal);
      const auto k = predik::test::kkt_residuals(p, r);
      CAPTURE(k.primal);
      CAPTURE(k.stationarity);
      CAPTURE(k.dual_sign);
      CAPTURE(k.complementarity);
      CHECK(k.max() <= 1e-9);
      CHECK(std::abs(r.objective - p.objective(r.x)) <= 1e-12 * (1 + std::abs(r.objective)));
      // the working set is consistent with x: every active side holds with equality
      for (Eigen::Index i = 0; i < n; ++i) {
        if (r.active_bounds(i) == predik::ActiveSide::lower)
          CHECK(std::abs(r.x(i) - p.lb(i)) <= 1e-9 * (1 + std::abs(p.lb(i))));
        if (r.active_bounds(i) == predik::ActiveSide::upper)
          CHECK(std::abs(r.x(i) - p.ub(i)) <= 1e-9 * (1 + std::abs(p.ub(i))));
      }
    }
    ++counts[t % predik::test::qp_kind_count];
  }
  for (int c = 0; c < predik::test::qp_kind_count; ++c) CHECK(counts[c] == problems / predik::test::qp_kind_count);
}

TEST_CASE("active set and SLSQP agree on random QPs; SLSQP is never falsely optimal") {
  std::mt19937_64 rng(777);
  ActiveSetSolver<double> as;
  NloptSlsqpSolver<double> sq;
  int slsqp_optimal = 0, slsqp_other = 0, slsqp_false_success_caught = 0;
  const int problems = 420;
  for (int t = 0; t < problems; ++t) {
    const auto kind = static_cast<QpKind>(t % predik::test::qp_kind_count);
    if (kind == QpKind::unbounded) continue;  // SLSQP has no unboundedness test
    std::uniform_int_distribution<int> dn(2, 8), dm(0, 8);
    const int n = dn(rng), m = dm(rng);
    const auto p = predik::test::random_qp(rng, kind, n, m);
    QpResult<double> ra, rs;
    const QpStatus sa = as.solve(p, ra);
    const QpStatus ss = sq.solve(p, rs);
    CAPTURE(t);
    CAPTURE(predik::test::kind_name(kind));
    CAPTURE(predik::to_string(sa));
    CAPTURE(predik::to_string(ss));
    CAPTURE(int(sq.nlopt_result()));
    if (ss == QpStatus::optimal) {
      ++slsqp_optimal;
      REQUIRE(sa == QpStatus::optimal);
      CHECK(rel_diff(rs.objective, ra.objective) <= 1e-6);
      // a point SLSQP calls optimal passes the (looser) KKT test of its own check
      CHECK(predik::test::kkt_residuals(p, rs).primal <= 1e-7);
    } else {
      ++slsqp_other;
      if (sq.nlopt_result() > 0) ++slsqp_false_success_caught;
    }
    if (sa == QpStatus::infeasible) CHECK(ss != QpStatus::optimal);
    if (kind == QpKind::infeasible) CHECK(ss != QpStatus::optimal);
  }
  MESSAGE("SLSQP optimal on " << slsqp_optimal << " problems, other status on " << slsqp_other
                              << " (of which NLopt itself claimed success: " << slsqp_false_success_caught << ")");
  // the reference must work on most feasible problems, or the comparison proves nothing
  CHECK(slsqp_optimal >= problems / 2);
}

TEST_CASE("warm start: same solution, fewer iterations on receding-horizon sequences") {
  // IK-shaped QP: 7 joint velocities + 6 slacks, J qd - s = b, box on the joints
  std::mt19937_64 rng(4242);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int nj = 7, ns = 6;
  Eigen::MatrixXd J0(ns, nj), dJ(ns, nj);
  for (int i = 0; i < ns; ++i)
    for (int c = 0; c < nj; ++c) {
      J0(i, c) = gauss(rng);
      dJ(i, c) = gauss(rng);
    }
  Eigen::VectorXd b0(ns), db(ns);
  for (int i = 0; i < ns; ++i) {
    b0(i) = 3 * gauss(rng);
    db(i) = gauss(rng);
  }
  ActiveSetSolver<double, 13, 6> cold, warm;
  warm.settings().warm_start = true;
  QpResult<double, 13, 6> rc, rw;
  long it_cold = 0, it_warm = 0;
  int warm_not_more = 0;
  const int steps = 300;
  for (int t = 0; t < steps; ++t) {
    const double s = 0.01 * t;
    QpProblem<double, 13, 6> p;
    p.H.setZero();
    p.H.diagonal().head(nj).setConstant(1e-3);
    p.H.diagonal().tail(ns).setConstant(1.0);
    p.g.setZero();
    p.A.leftCols(nj) = J0 + std::sin(s) * 0.3 * dJ;
    p.A.rightCols(ns) = -Eigen::MatrixXd::Identity(ns, ns);
    p.lA = b0 + std::cos(2 * s) * db;
    p.uA = p.lA;
    p.lb.head(nj).setConstant(-0.5 - 0.1 * std::sin(s));
    p.ub.head(nj).setConstant(0.5 + 0.1 * std::cos(s));
    const QpStatus sc = cold.solve(p, rc);
    const QpStatus sw = warm.solve(p, rw);
    CAPTURE(t);
    REQUIRE(sc == QpStatus::optimal);
    REQUIRE(sw == QpStatus::optimal);
    CHECK((rc.x - rw.x).lpNorm<Eigen::Infinity>() <= 1e-9 * (1 + rc.x.lpNorm<Eigen::Infinity>()));
    CHECK(predik::test::kkt_residuals(p, rw).max() <= 1e-9);
    it_cold += rc.iterations;
    it_warm += rw.iterations;
    if (rw.iterations <= rc.iterations) ++warm_not_more;
  }
  MESSAGE("IK-shaped sequence: cold iterations " << it_cold << ", warm " << it_warm);
  CHECK(it_warm * 2 < it_cold);
  CHECK(warm_not_more >= steps * 9 / 10);
}

TEST_CASE("warm start on perturbed random QPs (including PSD)") {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> gauss(0.0, 1.0);
  long it_cold = 0, it_warm = 0;
  for (int seq = 0; seq < 40; ++seq) {
    const auto kind = seq % 4 == 3 ? QpKind::psd : (seq % 2 ? QpKind::many_active : QpKind::feasible);
    auto p = predik::test::random_qp(rng, kind, 10, 8);
    ActiveSetSolver<double> cold, warm;
    warm.settings().warm_start = true;
    QpResult<double> rc, rw;
    Eigen::VectorXd dg(10);
    for (int i = 0; i < 10; ++i) dg(i) = gauss(rng);
    for (int t = 0; t < 20; ++t) {
      p.g += 0.01 * dg;
      CAPTURE(seq);
      CAPTURE(t);
      REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
      REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
      CHECK(rel_diff(rw.objective, rc.objective) <= 1e-9);
      CHECK(predik::test::kkt_residuals(p, rw).max() <= 1e-9);
      if (t > 0) {
        it_cold += rc.iterations;
        it_warm += rw.iterations;
      }
    }
  }
  MESSAGE("perturbed random sequences: cold iterations " << it_cold << ", warm " << it_warm);
  CHECK(it_warm < it_cold);
}

TEST_CASE("warm start from a wrong or stale working set still gives the optimum") {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> side(-1, 2);
  for (int t = 0; t < 200; ++t) {
    const auto kind = static_cast<QpKind>(t % 5);  // the feasible kinds
    auto p = predik::test::random_qp(rng, kind, 8, 10);
    ActiveSetSolver<double> cold, warm;
    warm.settings().warm_start = true;
    QpResult<double> rc, rw(8, 10);
    for (int i = 0; i < 8; ++i) rw.active_bounds(i) = static_cast<predik::ActiveSide>(side(rng));
    for (int j = 0; j < 10; ++j) rw.active_rows(j) = static_cast<predik::ActiveSide>(side(rng));
    rw.x.setConstant(std::numeric_limits<double>::quiet_NaN());  // a garbage point must not hurt
    CAPTURE(t);
    REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
    REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
    CHECK(rel_diff(rw.objective, rc.objective) <= 1e-9);
    CHECK(predik::test::kkt_residuals(p, rw).max() <= 1e-9);
  }
}
