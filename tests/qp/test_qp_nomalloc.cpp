// The active-set solve does not allocate: fixed sizes always, dynamic sizes after reserve().
#include <doctest/doctest.h>

#include <random>

#include "test_solvers.hpp"
#include "qp_test_support.hpp"

using predik::QpStatus;

namespace {

/// IK-shaped: 7 joints + 6 slacks, J qd - s = b, joint box, some rows (the 6 equalities).
template <class P>
void fill_ik(P& p, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  p.H.setZero();
  p.H.diagonal().head(7).setConstant(1e-2);
  p.H.diagonal().tail(6).setConstant(1.0);
  p.g.setZero();
  for (int i = 0; i < 6; ++i) {
    for (int c = 0; c < 7; ++c) p.A(i, c) = gauss(rng);
    for (int c = 0; c < 6; ++c) p.A(i, 7 + c) = i == c ? -1.0 : 0.0;
    p.lA(i) = p.uA(i) = 2 * gauss(rng);
  }
  for (int c = 0; c < 7; ++c) {
    p.lb(c) = -0.3;
    p.ub(c) = 0.3;
  }
  for (int c = 7; c < 13; ++c) {
    p.lb(c) = -std::numeric_limits<double>::infinity();
    p.ub(c) = std::numeric_limits<double>::infinity();
  }
}

}  // namespace

TEST_CASE("fixed-size QpProblem<double, 13, 6>: solve does not allocate, cold and warm") {
  std::mt19937_64 rng(1);
  predik::QpProblem<double, 13, 6> p;
  predik::QpResult<double, 13, 6> r;
  predik::ActiveSetSolver<double, 13, 6> s;
  s.settings().warm_start = true;
  int optimal = 0;
  for (int t = 0; t < 50; ++t) {
    fill_ik(p, rng);
    if (t % 5 == 4) p.H(0, 0) = 0.0;  // PSD: the proximal path must not allocate either
    Eigen::internal::set_is_malloc_allowed(false);
    const QpStatus st = s.solve(p, r);
    Eigen::internal::set_is_malloc_allowed(true);
    CAPTURE(t);
    REQUIRE(st == QpStatus::optimal);
    CHECK(predik::test::kkt_residuals(p, r).max() <= 1e-9);
    ++optimal;
  }
  CHECK(optimal == 50);
}

TEST_CASE("the warm-start fast path (guess and verify) does not allocate") {
  std::mt19937_64 rng(3);
  predik::QpProblem<double, 13, 6> p;
  predik::QpResult<double, 13, 6> r;
  predik::ActiveSetSolver<double, 13, 6> s;
  predik::ActiveSetSolver<double> sd;
  sd.reserve(13, 6);
  predik::QpProblem<double> pd(13, 6);
  predik::QpResult<double> rd(13, 6);
  s.settings().warm_start = true;
  sd.settings().warm_start = true;
  int verified = 0;
  for (int t = 0; t < 40; ++t) {
    fill_ik(p, rng);
    if (t % 2) p.H(0, 1) = p.H(1, 0) = 1e-3;  // dense H: the Cholesky of H_FF
    pd.H = p.H;
    pd.g = p.g;
    pd.lb = p.lb;
    pd.ub = p.ub;
    pd.A = p.A;
    pd.lA = p.lA;
    pd.uA = p.uA;
    REQUIRE(s.solve(p, r) == QpStatus::optimal);  // the working set of p
    REQUIRE(sd.solve(pd, rd) == QpStatus::optimal);
    Eigen::internal::set_is_malloc_allowed(false);
    const QpStatus st = s.solve(p, r);  // again: the guess is right
    const QpStatus std_ = sd.solve(pd, rd);
    Eigen::internal::set_is_malloc_allowed(true);
    CAPTURE(t);
    REQUIRE(st == QpStatus::optimal);
    REQUIRE(std_ == QpStatus::optimal);
    verified += s.info().guess_verified && sd.info().guess_verified;
    CHECK(predik::test::kkt_residuals(p, r).max() <= 1e-9);
    CHECK(predik::test::kkt_residuals(pd, rd).max() <= 1e-9);
  }
  CHECK(verified == 40);
}

TEST_CASE("dynamic sizes: solve does not allocate after reserve()") {
  std::mt19937_64 rng(2);
  predik::ActiveSetSolver<double> s;
  s.reserve(13, 6);
  predik::QpProblem<double> p(13, 6);
  predik::QpResult<double> r(13, 6);
  for (int t = 0; t < 30; ++t) {
    fill_ik(p, rng);
    s.settings().warm_start = t % 2 == 1;
    Eigen::internal::set_is_malloc_allowed(false);
    const QpStatus st = s.solve(p, r);
    Eigen::internal::set_is_malloc_allowed(true);
    CAPTURE(t);
    REQUIRE(st == QpStatus::optimal);
    CHECK(predik::test::kkt_residuals(p, r).max() <= 1e-9);
  }
  // general random problems of at most the reserved size (infeasible ones included)
  s.reserve(12, 16);
  for (int t = 0; t < 200; ++t) {
    const auto kind = static_cast<predik::test::QpKind>(t % predik::test::qp_kind_count);
    const auto q = predik::test::random_qp(rng, kind, 10, 8);
    predik::QpResult<double> rq(q.num_variables(), q.num_rows());
    Eigen::internal::set_is_malloc_allowed(false);
    const QpStatus st = s.solve(q, rq);
    Eigen::internal::set_is_malloc_allowed(true);
    CAPTURE(t);
    CHECK(st != QpStatus::invalid_input);
    CHECK(st != QpStatus::numerical_issue);
  }
}

TEST_CASE("the no-malloc guard is active in this translation unit") {
  // a dynamic allocation with the guard on must be caught (else the tests above prove nothing)
  Eigen::internal::set_is_malloc_allowed(false);
  const bool allowed = Eigen::internal::is_malloc_allowed();
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK_FALSE(allowed);
}
