// The warm guess with a diagonal H (the IK's slack form): every length around the vector width
// (n = 1 .. 23, so that the four-wide sweeps have every remainder), odd and even numbers of rows
// in the working set, bounds and inequality rows in it, declared and detected diagonal H. Each
// warm solve from the cold solve's working set must take the fast path and reproduce the cold
// x; a guess that violates a bound of magnitude beyond 1e15 by more than the tolerance (there
// the tolerance is absolute) must be refused and the bound found active.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "predik/qp/active_set.hpp"
#include "qp_test_support.hpp"

using predik::ActiveSetSolver;
using predik::ActiveSide;
using predik::QpProblem;
using predik::QpResult;
using predik::QpStatus;

#ifdef PREDIK_EXPECT_QP_AVX2
TEST_CASE("warm guess: the build has the kernels it was built for (AVX2 + FMA or portable)") {
  CHECK(PREDIK_QP_AVX2 == PREDIK_EXPECT_QP_AVX2);
}
#endif

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// nj joints with a box, ns slacks, ns task equalities J qd - s = b and ni inequality rows
/// c^T qd <= d on the joints, diagonal H with seeded weights.
QpProblem<double> slack_qp(std::mt19937_64& rng, int nj, int ns, int ni, bool declared) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  QpProblem<double> p(nj + ns, ns + ni);
  for (int i = 0; i < nj + ns; ++i) p.H(i, i) = i < nj ? 1e-2 + unit(rng) : 1.0 + unit(rng);
  p.hessian_diagonal = declared;
  for (int i = 0; i < nj; ++i) p.g(i) = 0.1 * gauss(rng);
  for (int r = 0; r < ns + ni; ++r)
    for (int c = 0; c < nj; ++c) p.A(r, c) = gauss(rng);
  for (int r = 0; r < ns; ++r) {
    p.A(r, nj + r) = -1.0;
    p.lA(r) = p.uA(r) = 2.0 * gauss(rng);
  }
  for (int r = ns; r < ns + ni; ++r) p.uA(r) = 0.02 + 0.2 * unit(rng);  // q = 0 feasible; some active
  for (int i = 0; i < nj; ++i) {
    p.lb(i) = -0.2 - 0.3 * unit(rng);
    p.ub(i) = 0.2 + 0.3 * unit(rng);
  }
  return p;
}

}  // namespace

TEST_CASE("warm guess, diagonal H: every remainder of the vector width, rows and bounds in W") {
  std::mt19937_64 rng(0x5eed0d1a);
  int verified = 0, solved = 0, with_bounds = 0, with_rows = 0;
  for (int nj = 1; nj <= 17; ++nj)
    for (int ns = 0; ns <= 6; ns += 1 + nj % 2) {
      const int ni = (nj + ns) % 3;
      for (bool declared : {true, false}) {
        CAPTURE(nj);
        CAPTURE(ns);
        CAPTURE(ni);
        CAPTURE(declared);
        const QpProblem<double> p = slack_qp(rng, nj, ns, ni, declared);
        ActiveSetSolver<double> cold;
        cold.set_cold_guess(false);
        QpResult<double> rc;
        REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
        CHECK(predik::test::kkt_residuals(p, rc).max() <= 1e-9);
        ActiveSetSolver<double> warm;
        warm.settings().warm_start = true;
        QpResult<double> rw = rc;
        REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
        ++solved;
        if (!warm.info().guess_verified) continue;  // (a dependent W is left to the dual method)
        ++verified;
        CHECK(rw.iterations == 0);
        CHECK(predik::test::kkt_residuals(p, rw).max() <= 1e-9);
        CHECK((rw.x - rc.x).lpNorm<Eigen::Infinity>() <= 1e-9 * (1.0 + rc.x.lpNorm<Eigen::Infinity>()));
        CHECK(std::abs(rw.objective - p.objective(rw.x)) <= 1e-12 * (1.0 + std::abs(rw.objective)));
        for (Eigen::Index i = 0; i < rw.x.size(); ++i) {
          if (rw.active_bounds(i) == ActiveSide::inactive) {
            CHECK(rw.y_bounds(i) == 0.0);
          } else {
            ++with_bounds;
            CHECK(rw.y_bounds(i) == doctest::Approx(rc.y_bounds(i)).epsilon(1e-6).scale(1.0));
          }
        }
        for (Eigen::Index j = ns; j < rw.y_rows.size(); ++j)
          if (rw.active_rows(j) != ActiveSide::inactive) ++with_rows;
        // a second warm solve of a slightly moved problem (H unchanged: the factor is reused)
        QpProblem<double> q = p;
        for (Eigen::Index j = 0; j < q.A.rows(); ++j)
          if (q.lA(j) == q.uA(j)) q.lA(j) = q.uA(j) = q.lA(j) + 1e-3;
        QpResult<double> r2 = rw;
        REQUIRE(warm.solve(q, r2) == QpStatus::optimal);
        CHECK(warm.info().factor_reused);
        CHECK(predik::test::kkt_residuals(q, r2).max() <= 1e-9);
      }
    }
  CHECK(verified >= solved * 9 / 10);
  CHECK(with_bounds > 50);
  CHECK(with_rows > 10);
}

TEST_CASE("warm guess, diagonal H: a bound beyond 1e15 violated by more than the absolute tolerance") {
  for (int n : {3, 4, 5, 9}) {
    CAPTURE(n);
    // minimize 1/2 sum (x_i - c_i)^2 with c_0 = L - 1 and L = 2e15 the lower bound of x_0: the
    // minimizer with the bound inactive misses it by 1, far above the tolerance 1e-9 (absolute
    // beyond 1e15) and far below tol (1 + |L|) = 2e6
    const double L = 2e15;
    QpProblem<double> p(n, 0);
    p.hessian_diagonal = true;
    for (int i = 0; i < n; ++i) {
      p.H(i, i) = 1.0;
      p.g(i) = -0.5 * i;
    }
    p.g(0) = -(L - 1.0);
    p.lb(0) = L;
    p.ub(0) = kInf;
    ActiveSetSolver<double> s;
    s.settings().warm_start = true;
    QpResult<double> r(n, 0);
    r.active_bounds.setConstant(ActiveSide::inactive);
    REQUIRE(s.solve(p, r) == QpStatus::optimal);
    CHECK_FALSE(s.info().guess_verified);
    CHECK(r.x(0) - L >= -1e-9 * L);  // not the guess's L - 1
    CHECK(r.active_bounds(0) == ActiveSide::lower);
    for (int i = 1; i < n; ++i) CHECK(r.x(i) == doctest::Approx(0.5 * i));
  }
}
