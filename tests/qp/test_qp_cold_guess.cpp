// The cold guess of ActiveSetSolver (docs/qp.md, "Cold guess"): a cold solve with it and one
// without (the dual method alone, set_cold_guess(false)) must end with the same status and,
// when optimal, the same solution and objective, with KKT residuals <= 1e-9, on every random
// family of qp_test_support.hpp and on IK-shaped problems (joint box, task rows with one slack
// each, diagonal H) whose optimum has many bounds active. Both outcomes of the guess must
// occur (accepted and handed over to the dual method), so that the test exercises both.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "predik/qp/active_set.hpp"
#include "qp_test_support.hpp"

using predik::ActiveSetSolver;
using predik::QpProblem;
using predik::QpResult;
using predik::QpStatus;

namespace {

struct Tally {
  int solves = 0, accepted = 0, handed_over = 0;
};

/// Solves p cold with and without the guess; checks that both agree.
void check_pair(const QpProblem<double>& p, Tally& tally) {
  ActiveSetSolver<double> with, without;
  without.set_cold_guess(false);
  REQUIRE(with.cold_guess());
  QpResult<double> rw, ro;
  const QpStatus sw = with.solve(p, rw);
  const QpStatus so = without.solve(p, ro);
  ++tally.solves;
  CHECK_FALSE(without.info().cold_guess_verified);
  CHECK_FALSE(with.info().guess_verified);  // the warm guess never runs on a cold start
  if (with.info().cold_guess_verified) {
    ++tally.accepted;
    CHECK(sw == QpStatus::optimal);  // the guess only ever ends a solve as optimal
    CHECK(rw.iterations == 0);
  } else {
    ++tally.handed_over;
  }
  CHECK(sw == so);
  if (sw != QpStatus::optimal || so != QpStatus::optimal) return;
  const auto kw = predik::test::kkt_residuals(p, rw);
  CHECK(kw.max() <= 1e-9);
  const double scale = 1.0 + ro.x.lpNorm<Eigen::Infinity>();
  CHECK((rw.x - ro.x).lpNorm<Eigen::Infinity>() <= 1e-7 * scale);
  CHECK(std::abs(rw.objective - ro.objective) <= 1e-8 * (1.0 + std::abs(ro.objective)));
}

/// An IK-shaped QP: nj joints in a box of about +-0.3, ns task rows J qd - s = b with one slack
/// each, H = diag(reg, 1); large task errors put many joints on a bound.
QpProblem<double> ik_qp(std::mt19937_64& rng, int nj, int ns, double error_scale) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  QpProblem<double> p(nj + ns, ns);
  p.H.setZero();
  for (int i = 0; i < nj; ++i) p.H(i, i) = 1e-2 * (1.0 + 0.5 * std::abs(gauss(rng)));
  p.H.diagonal().tail(ns).setConstant(1.0);
  p.hessian_diagonal = true;
  p.g.setZero();
  for (int i = 0; i < nj; ++i) p.g(i) = 1e-3 * gauss(rng);
  p.A.setZero();
  for (int r = 0; r < ns; ++r)
    for (int c = 0; c < nj; ++c) p.A(r, c) = gauss(rng);
  p.A.rightCols(ns) = -Eigen::MatrixXd::Identity(ns, ns);
  for (int r = 0; r < ns; ++r) p.lA(r) = p.uA(r) = error_scale * gauss(rng);
  for (int i = 0; i < nj; ++i) {
    p.lb(i) = -0.3 - 0.05 * std::abs(gauss(rng));
    p.ub(i) = 0.3 + 0.05 * std::abs(gauss(rng));
  }
  return p;
}

}  // namespace

TEST_CASE("cold guess: the same outcome as the dual method alone on every random family") {
  std::mt19937_64 rng(4711);
  Tally tally;
  for (int k = 0; k < predik::test::qp_kind_count; ++k) {
    const auto kind = static_cast<predik::test::QpKind>(k);
    for (int trial = 0; trial < 40; ++trial) {
      const int n = 2 + trial % 12, m = trial % 9;
      const auto p = predik::test::random_qp(rng, kind, n, m);
      CAPTURE(predik::test::kind_name(kind));
      CAPTURE(trial);
      check_pair(p, tally);
    }
  }
  MESSAGE("random families: ", tally.solves, " solves, guess accepted ", tally.accepted, ", handed over ",
          tally.handed_over);
  CHECK(tally.accepted > 0);
  CHECK(tally.handed_over > 0);
}

TEST_CASE("cold guess: IK-shaped problems with many active bounds, n = 13 to 240") {
  std::mt19937_64 rng(2029);
  Tally tally;
  const int shapes[][2] = {{7, 6}, {24, 6}, {48, 12}, {96, 24}, {192, 48}};
  for (const auto& sh : shapes)
    for (const double error_scale : {0.1, 1.0, 10.0})
      for (int trial = 0; trial < 6; ++trial) {
        const auto p = ik_qp(rng, sh[0], sh[1], error_scale);
        CAPTURE(sh[0] + sh[1]);
        CAPTURE(error_scale);
        CAPTURE(trial);
        check_pair(p, tally);
      }
  MESSAGE("IK-shaped: ", tally.solves, " solves, guess accepted ", tally.accepted, ", handed over ", tally.handed_over);
  CHECK(tally.accepted > 0);
  CHECK(tally.handed_over > 0);
}

TEST_CASE("cold guess: an infeasible box is not reported optimal, and a guess rejected leaves no trace") {
  // x0 + x1 = 3 with both in [0, 1]: the equality-constrained minimizer (1.5, 1.5) violates both
  // upper bounds; fixing them gives x0 + x1 = 2 != 3, so no guess can hold
  QpProblem<double> p(2, 1);
  p.H.setIdentity();
  p.g.setZero();
  p.lb.setZero();
  p.ub.setOnes();
  p.A << 1, 1;
  p.lA(0) = p.uA(0) = 3;
  ActiveSetSolver<double> s;
  QpResult<double> r;
  CHECK(s.solve(p, r) == QpStatus::infeasible);
  CHECK_FALSE(s.info().cold_guess_verified);
  // then a feasible problem on the same solver and result: the rejected guess must not leak
  p.lA(0) = p.uA(0) = 1.5;
  CHECK(s.solve(p, r) == QpStatus::optimal);
  CHECK(std::abs(r.x(0) - 0.75) <= 1e-12);
  CHECK(std::abs(r.x(1) - 0.75) <= 1e-12);
  CHECK(s.info().cold_guess_verified);  // no bound active: the equality-constrained minimizer
  // the minimizer of 1/2 |x - (2, 0)|^2 over the box with x0 + x1 = 1.5 is (1, 0.5): x0 on its upper bound
  p.g << -2, 0;
  CHECK(s.solve(p, r) == QpStatus::optimal);
  CHECK(std::abs(r.x(0) - 1.0) <= 1e-12);
  CHECK(std::abs(r.x(1) - 0.5) <= 1e-12);
  CHECK(r.active_bounds(0) == predik::ActiveSide::upper);
}
