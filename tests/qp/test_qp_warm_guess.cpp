// The warm-start fast path of ActiveSetSolver ("guess and verify", verify_guess):
// the equality-constrained QP of the previous working set is solved directly and
// accepted only if it satisfies KKT. Every warm solve here is compared with a cold
// solve of the same problem (strictly convex: the solution is unique) and checked
// by its KKT residuals; the fast path must be taken when the guess is right and
// must be rejected when the guess is wrong in a way that changes the solution.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/QR>

#include "predik/qp/active_set.hpp"
#include "test_solvers.hpp"
#include "qp_test_support.hpp"

using predik::ActiveSetSolver;
using predik::ActiveSide;
using predik::QpProblem;
using predik::QpResult;
using predik::QpStatus;
using predik::test::QpKind;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Warm solve (from rw's working set) agrees with the cold solve rc: same x (unique
/// for a strictly convex QP), same objective, KKT to 1e-9.
/// A side of W holds exactly on the fast path (x_B is set to the bound), to 1e-9 otherwise.
template <class P, class R>
void check_same(const P& p, const R& rw, const R& rc, bool verified) {
  REQUIRE(rw.status == QpStatus::optimal);
  const auto k = predik::test::kkt_residuals(p, rw);
  CAPTURE(k.primal);
  CAPTURE(k.stationarity);
  CAPTURE(k.dual_sign);
  CAPTURE(k.complementarity);
  CHECK(k.max() <= 1e-9);
  const double xs = 1.0 + rc.x.template lpNorm<Eigen::Infinity>();
  CHECK((rw.x - rc.x).template lpNorm<Eigen::Infinity>() <= 1e-7 * xs);
  CHECK(std::abs(rw.objective - rc.objective) <= 1e-9 * (1.0 + std::abs(rc.objective)));
  CHECK(std::abs(rw.objective - p.objective(rw.x)) <= 1e-12 * (1.0 + std::abs(rw.objective)));
  // the reported working set is consistent with x and the multipliers
  const double tol = verified ? 0.0 : 1e-9;
  for (Eigen::Index i = 0; i < rw.x.size(); ++i) {
    if (rw.active_bounds(i) == ActiveSide::inactive) CHECK(rw.y_bounds(i) == 0.0);
    if (rw.active_bounds(i) == ActiveSide::lower) CHECK(std::abs(rw.x(i) - p.lb(i)) <= tol * (1 + std::abs(p.lb(i))));
    if (rw.active_bounds(i) == ActiveSide::upper) CHECK(std::abs(rw.x(i) - p.ub(i)) <= tol * (1 + std::abs(p.ub(i))));
  }
  for (Eigen::Index j = 0; j < rw.y_rows.size(); ++j)
    if (rw.active_rows(j) == ActiveSide::inactive) CHECK(rw.y_rows(j) == 0.0);
}

/// Slack of bound i / row j of the cold solution (distance to the nearer finite side).
template <class P, class R>
double bound_slack(const P& p, const R& r, Eigen::Index i) {
  return std::min(r.x(i) - p.lb(i), p.ub(i) - r.x(i));
}
template <class P, class R>
double row_slack(const P& p, const R& r, Eigen::Index j) {
  const double ax = p.A.row(j).dot(r.x);
  return std::min(ax - p.lA(j), p.uA(j) - ax);
}

/// A side of [l, u] other than `cur` that exists (finite), picked at random; inactive allowed.
ActiveSide other_side(std::mt19937_64& rng, ActiveSide cur, double l, double u) {
  ActiveSide opts[3];
  int k = 0;
  if (cur != ActiveSide::inactive) opts[k++] = ActiveSide::inactive;
  if (cur != ActiveSide::lower && std::isfinite(l)) opts[k++] = ActiveSide::lower;
  if (cur != ActiveSide::upper && std::isfinite(u)) opts[k++] = ActiveSide::upper;
  if (k == 0) return cur;
  return opts[std::uniform_int_distribution<int>(0, k - 1)(rng)];
}

/// Are the normals of the working set of `r` (its bounds and rows marked lower, upper or
/// equality, and every equality of p) linearly dependent (column-pivoted QR, 1e-4)?
template <class P, class R>
bool working_set_dependent(const P& p, const R& r) {
  const Eigen::Index n = p.num_variables(), m = p.num_rows();
  Eigen::MatrixXd N(n, n + m);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (r.active_bounds(i) != ActiveSide::inactive || p.lb(i) == p.ub(i)) N.col(k++) = Eigen::VectorXd::Unit(n, i);
  for (Eigen::Index j = 0; j < m; ++j)
    if (r.active_rows(j) != ActiveSide::inactive || p.lA(j) == p.uA(j)) {
      const double nr = p.A.row(j).norm();
      if (nr == 0.0) return true;
      N.col(k++) = p.A.row(j).transpose() / nr;
    }
  if (k == 0) return false;
  if (k > n) return true;
  const Eigen::MatrixXd Nk = N.leftCols(k);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Nk.rows(), Nk.cols());
  qr.setThreshold(1e-4);
  qr.compute(Nk);
  return qr.rank() < k;
}

/// The strictly convex kinds of random_qp (PSD ones take the proximal path, not the fast one).
QpKind strict_kind(int t) {
  static const QpKind kinds[4] = {QpKind::feasible, QpKind::many_active, QpKind::equality, QpKind::degenerate};
  return kinds[t % 4];
}

}  // namespace

TEST_CASE("guess and verify: the right working set is accepted with 0 iterations") {
  std::mt19937_64 rng(31337);
  ActiveSetSolver<double> cold, warm;
  warm.settings().warm_start = true;
  int tried = 0, verified = 0, dense = 0, diagonal = 0, dependent_sets = 0;
  for (int t = 0; t < 800; ++t) {
    std::uniform_int_distribution<int> dn(2, 14), dm(0, 12);
    const int n = dn(rng), m = dm(rng);
    const auto p = predik::test::random_qp(rng, strict_kind(t), n, m);
    QpResult<double> rc;
    CAPTURE(t);
    REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
    REQUIRE(cold.info().rho == 0.0);
    CHECK_FALSE(cold.info().guess_verified);  // never on a cold start
    QpResult<double> rw = rc;
    rw.x.setConstant(std::numeric_limits<double>::quiet_NaN());  // the fast path does not use x
    REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
    check_same(p, rw, rc, warm.info().guess_verified);
    ++tried;
    const bool dependent = working_set_dependent(p, rc);
    if (dependent) {
      // e.g. duplicated or more equalities than variables: handed over to the dual method
      ++dependent_sets;
      continue;
    }
    if (warm.info().guess_verified) {
      ++verified;
      CHECK(rw.iterations == 0);
      bool is_diag = p.H.isDiagonal(0.0);
      (is_diag ? diagonal : dense) += 1;
    }
  }
  MESSAGE("right working set: verified " << verified << " of " << tried - dependent_sets << " (diagonal H " << diagonal
                                         << ", dense H " << dense << "); " << dependent_sets
                                         << " with dependent equalities handed over");
  // a right and independent working set satisfies KKT: it must be accepted
  CHECK(verified == tried - dependent_sets);
  CHECK(dependent_sets < tried / 5);
  CHECK(diagonal > 20);
  CHECK(dense > 300);
}

TEST_CASE("guess and verify: a working set wrong by one bound or one row still gives the optimum") {
  std::mt19937_64 rng(4711);
  ActiveSetSolver<double> cold, warm;
  warm.settings().warm_start = true;
  int changed = 0, must_reject = 0, verified = 0;
  for (int t = 0; t < 1600; ++t) {
    std::uniform_int_distribution<int> dn(2, 12), dm(1, 12);
    const int n = dn(rng), m = dm(rng);
    const auto p = predik::test::random_qp(rng, strict_kind(t), n, m);
    QpResult<double> rc;
    CAPTURE(t);
    REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
    QpResult<double> rw = rc;
    const bool on_bound = t % 2 == 0;
    const Eigen::Index idx = std::uniform_int_distribution<Eigen::Index>(0, (on_bound ? n : p.num_rows()) - 1)(rng);
    const double l = on_bound ? p.lb(idx) : p.lA(idx), u = on_bound ? p.ub(idx) : p.uA(idx);
    if (l == u) continue;  // an equality is always in W, whatever the guess says
    ActiveSide& s = on_bound ? rw.active_bounds(idx) : rw.active_rows(idx);
    const ActiveSide before = s;
    s = other_side(rng, before, l, u);
    if (s == before) continue;
    ++changed;
    CAPTURE(on_bound);
    CAPTURE(idx);
    REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
    check_same(p, rw, rc, warm.info().guess_verified);
    if (warm.info().guess_verified) ++verified;
    // the change moves the equality-QP solution away from the optimum when the
    // constraint was strictly active (nonzero multiplier) and is dropped or moved,
    // or was strictly inactive and is forced active: then KKT cannot hold
    const double y = on_bound ? rc.y_bounds(idx) : rc.y_rows(idx);
    const double slack = on_bound ? bound_slack(p, rc, idx) : row_slack(p, rc, idx);
    const bool strictly_active = before != ActiveSide::inactive && std::abs(y) > 1e-6;
    const bool strictly_inactive = before == ActiveSide::inactive && slack > 1e-6;
    if (strictly_active || strictly_inactive) {
      ++must_reject;
      CHECK_FALSE(warm.info().guess_verified);
    }
  }
  MESSAGE("wrong by one: " << changed << " changed working sets, " << must_reject << " had to be rejected, " << verified
                           << " verified (harmless changes)");
  CHECK(changed > 1000);
  CHECK(must_reject > changed / 2);
}

TEST_CASE("guess and verify: stale working sets along receding-horizon IK sequences (fixed size)") {
  // 7 joints + 6 slacks, J qd - s = b, joint box; J, b and the box drift fast
  // enough that the working set changes along the sequence
  std::mt19937_64 rng(99991);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int verified = 0, rejected = 0, total = 0;
  for (int seq = 0; seq < 12; ++seq) {
    Eigen::MatrixXd J0(6, 7), dJ(6, 7);
    Eigen::VectorXd b0(6), db(6);
    for (int i = 0; i < 6; ++i) {
      for (int c = 0; c < 7; ++c) {
        J0(i, c) = gauss(rng);
        dJ(i, c) = gauss(rng);
      }
      b0(i) = 2 * gauss(rng);
      db(i) = 2 * gauss(rng);
    }
    Eigen::Matrix<double, 7, 7> B;
    for (int i = 0; i < 7; ++i)
      for (int c = 0; c < 7; ++c) B(i, c) = 0.1 * gauss(rng);
    const Eigen::Matrix<double, 7, 7> W = B * B.transpose();
    ActiveSetSolver<double, 13, 6> cold, warm;
    warm.settings().warm_start = true;
    QpResult<double, 13, 6> rc, rw;
    for (int t = 0; t < 120; ++t) {
      const double s = 0.05 * t;
      QpProblem<double, 13, 6> p;
      p.H.setZero();
      p.H.diagonal().head(7).setConstant(seq % 2 ? 1e-2 : 1e-4);
      p.H.diagonal().tail(6).setConstant(1.0);
      if (seq % 3 == 2) p.H.topLeftCorner(7, 7) += W;  // dense: the Cholesky path of H_FF
      p.g.setZero();
      p.A.leftCols(7) = J0 + std::sin(s) * dJ;
      p.A.rightCols(6) = -Eigen::MatrixXd::Identity(6, 6);
      p.lA = b0 + std::cos(1.3 * s) * db;
      p.uA = p.lA;
      p.lb.head(7).setConstant(-0.3 - 0.1 * std::sin(2 * s));
      p.ub.head(7).setConstant(0.3 + 0.1 * std::cos(3 * s));
      if (t % 17 == 5) p.lb(3) = p.ub(3) = 0.05;  // a locked joint now and then
      CAPTURE(seq);
      CAPTURE(t);
      REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
      REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
      check_same(p, rw, rc, warm.info().guess_verified);
      ++total;
      (warm.info().guess_verified ? verified : rejected) += 1;
    }
  }
  MESSAGE("stale IK sequences: verified " << verified << ", rejected " << rejected << " of " << total);
  CHECK(verified > total / 2);  // the working set mostly carries over
  CHECK(rejected > 20);         // and sometimes it is stale
}

TEST_CASE("guess and verify: degenerate working sets (zero multipliers, ties, dependent rows)") {
  std::mt19937_64 rng(8086);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unif(0.0, 1.0);
  ActiveSetSolver<double> cold, warm;
  warm.settings().warm_start = true;
  int zero_mult_verified = 0, zero_mult_total = 0, dependent_total = 0;
  for (int t = 0; t < 300; ++t) {
    const int n = 3 + t % 9, m = 1 + t % 5;
    CAPTURE(t);
    // x* the unconstrained minimizer, sitting exactly on some bounds and rows:
    // active constraints with zero multipliers
    QpProblem<double> p(n, m + 1);
    Eigen::MatrixXd B(n, n);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < n; ++c) B(i, c) = gauss(rng);
    p.H = t % 3 == 0 ? Eigen::MatrixXd(Eigen::MatrixXd::Identity(n, n))
                     : Eigen::MatrixXd(B * B.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n));
    Eigen::VectorXd xs(n);
    for (int i = 0; i < n; ++i) xs(i) = t % 3 == 0 ? double(int(3 * gauss(rng))) : gauss(rng);  // ties: lattice
    p.g = -(p.H * xs);
    for (int i = 0; i < n; ++i) {
      p.lb(i) = unif(rng) < 0.4 ? xs(i) : xs(i) - 1 - unif(rng);
      p.ub(i) = unif(rng) < 0.4 ? xs(i) + (p.lb(i) == xs(i) ? 1.0 : 0.0) : xs(i) + 1 + unif(rng);
    }
    for (int j = 0; j < m; ++j) {
      for (int c = 0; c < n; ++c) p.A(j, c) = t % 3 == 0 ? double(int(2 * gauss(rng))) : gauss(rng);
      const double ax = p.A.row(j).dot(xs);
      if (unif(rng) < 0.5) {
        p.lA(j) = ax;
        p.uA(j) = ax + 1;
      } else {
        p.lA(j) = -kInf;
        p.uA(j) = ax;
      }
    }
    // a duplicate of row 0 (dependent when both are in W)
    p.A.row(m) = p.A.row(0);
    p.lA(m) = p.lA(0);
    p.uA(m) = p.uA(0);
    QpResult<double> rc;
    REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
    // guess: every side that holds at x* (all with zero multiplier), or a random subset of them
    for (int variant = 0; variant < 3; ++variant) {
      QpResult<double> rw(n, m + 1);
      for (int i = 0; i < n; ++i) {
        const bool pick = variant == 0 || (variant == 2 && unif(rng) < 0.5);
        if (!pick) continue;
        if (p.lb(i) == xs(i))
          rw.active_bounds(i) = ActiveSide::lower;
        else if (p.ub(i) == xs(i))
          rw.active_bounds(i) = ActiveSide::upper;
      }
      for (int j = 0; j <= m; ++j) {
        const bool pick = variant == 0 || (variant == 2 && unif(rng) < 0.5);
        if (!pick) continue;
        rw.active_rows(j) = p.lA(j) > -kInf ? ActiveSide::lower : ActiveSide::upper;
      }
      const bool guess_dependent = working_set_dependent(p, rw);
      CAPTURE(variant);
      REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
      check_same(p, rw, rc, warm.info().guess_verified);
      CHECK((rw.x - xs).lpNorm<Eigen::Infinity>() <= 1e-9 * (1 + xs.lpNorm<Eigen::Infinity>()));
      if (variant == 0) {
        // rows 0 and m are both in W: dependent, so the fast path must hand over
        ++dependent_total;
        CHECK_FALSE(warm.info().guess_verified);
      } else {
        ++zero_mult_total;
        if (warm.info().guess_verified)
          ++zero_mult_verified;
        else
          CHECK(guess_dependent);  // x* satisfies KKT for every independent subset of its active sides
      }
    }
  }
  MESSAGE("degenerate: " << zero_mult_verified << " of " << zero_mult_total << " zero-multiplier guesses verified, "
                         << dependent_total << " dependent guesses handed over");
  CHECK(zero_mult_verified > zero_mult_total / 2);
}

TEST_CASE("guess and verify: sides on infinite bounds, equalities, locked variables") {
  std::mt19937_64 rng(2718);
  ActiveSetSolver<double> cold, warm;
  warm.settings().warm_start = true;
  int verified = 0;
  for (int t = 0; t < 300; ++t) {
    const int n = 4 + t % 8, m = t % 6;
    auto p = predik::test::random_qp(rng, t % 2 ? QpKind::equality : QpKind::feasible, n, m);
    // lock a variable at a feasible value of the cold solution of the unlocked problem
    QpResult<double> r0;
    REQUIRE(cold.solve(p, r0) == QpStatus::optimal);
    const int lock = t % n;
    p.lb(lock) = p.ub(lock) = r0.x(lock);
    QpResult<double> rc;
    CAPTURE(t);
    REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
    CHECK(rc.active_bounds(lock) == ActiveSide::equality);
    QpResult<double> rw = rc;
    // garbage on top of the right working set: a side on an infinite bound, "equality" on a
    // non-equality, "inactive" on a locked variable / equality row: all must be harmless
    for (int i = 0; i < n; ++i) {
      if (p.lb(i) == -kInf && rw.active_bounds(i) == ActiveSide::inactive) rw.active_bounds(i) = ActiveSide::lower;
      if (p.ub(i) == kInf && rw.active_bounds(i) == ActiveSide::inactive) rw.active_bounds(i) = ActiveSide::upper;
    }
    rw.active_bounds(lock) = ActiveSide::inactive;
    for (int j = 0; j < m; ++j)
      if (p.lA(j) == p.uA(j))
        rw.active_rows(j) = ActiveSide::inactive;
      else if (rw.active_rows(j) == ActiveSide::inactive && p.lA(j) == -kInf)
        rw.active_rows(j) = ActiveSide::lower;
    REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
    check_same(p, rw, rc, warm.info().guess_verified);
    CHECK(rw.active_bounds(lock) == ActiveSide::equality);
    CHECK(std::abs(rw.x(lock) - p.lb(lock)) <= (warm.info().guess_verified ? 0.0 : 1e-9) * (1 + std::abs(p.lb(lock))));
    if (warm.info().guess_verified) ++verified;
  }
  MESSAGE("garbage on infinite sides / equalities: verified " << verified << " of 300");
  CHECK(verified > 250);
}

TEST_CASE("guess and verify is not used with a PSD H (proximal path) and never on a cold start") {
  std::mt19937_64 rng(1234);
  ActiveSetSolver<double> cold, warm;
  warm.settings().warm_start = true;
  for (int t = 0; t < 100; ++t) {
    const auto p = predik::test::random_qp(rng, QpKind::psd, 6 + t % 5, 5);
    QpResult<double> rc;
    CAPTURE(t);
    REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
    QpResult<double> rw = rc;
    REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
    CHECK_FALSE(warm.info().guess_verified);
    CHECK(predik::test::kkt_residuals(p, rw).max() <= 1e-9);
    CHECK(std::abs(rw.objective - rc.objective) <= 1e-9 * (1 + std::abs(rc.objective)));
  }
}

TEST_CASE("rows with one or two nonzeros and rows with no finite side, dense H: as the QP without those rows") {
  // the B-spline IK's shape: a dense H, limit rows with one or two nonzeros (the sparse columns of
  // H^{-1} a_j), and rows with both sides infinite (skipped by the scans); each problem is solved cold,
  // then warm along a drifting sequence, and compared with the same problem without the infinite rows
  std::mt19937_64 rng(4711);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ActiveSetSolver<double> cold, warm, ref;
  warm.settings().warm_start = true;
  int verified = 0, sparse_active = 0, solves = 0;
  for (int t = 0; t < 40; ++t) {
    const int n = 8 + t % 13, k = n / 2, dense = 2, m = 2 * n + dense + 3;
    Eigen::MatrixXd R = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(rng); });
    QpProblem<double> p;
    p.resize(n, m);
    p.H = R.transpose() * R + 0.5 * Eigen::MatrixXd::Identity(n, n);
    p.A.setZero();
    std::vector<int> dead;
    for (int j = 0; j < m; ++j) {
      if (j < 2 * n) {  // one nonzero (first n rows) or two (next n rows), at i and i + k
        const int i = j % n;
        p.A(j, i) = 0.5 + std::abs(u(rng));
        if (j >= n) p.A(j, (i + k) % n) = u(rng);
      } else {
        for (int i = 0; i < n; ++i) p.A(j, i) = u(rng);
      }
      p.lA(j) = -0.3 - 0.2 * std::abs(u(rng));
      p.uA(j) = 0.3 + 0.2 * std::abs(u(rng));
      if (j % 5 == 3) {  // no finite side: never binds
        p.lA(j) = -kInf;
        p.uA(j) = kInf;
        dead.push_back(j);
      }
    }
    QpProblem<double> q;  // the same without the rows of no finite side
    q.resize(n, m - int(dead.size()));
    q.H = p.H;
    q.lb = p.lb;
    q.ub = p.ub;
    for (int j = 0, r = 0; j < m; ++j)
      if (std::find(dead.begin(), dead.end(), j) == dead.end()) {
        q.A.row(r) = p.A.row(j);
        q.lA(r) = p.lA(j);
        q.uA(r) = p.uA(j);
        ++r;
      }
    QpResult<double> rw;
    const Eigen::VectorXd g0 = Eigen::VectorXd::NullaryExpr(n, [&] { return 3.0 * u(rng); });
    const Eigen::VectorXd dg = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.2 * u(rng); });
    for (int s = 0; s < 6; ++s) {
      p.g = q.g = g0 + s * dg;
      CAPTURE(t);
      CAPTURE(s);
      QpResult<double> rc, rq;
      REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
      REQUIRE(ref.solve(q, rq) == QpStatus::optimal);
      if (s == 0) rw = rc;
      REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
      ++solves;
      if (warm.info().guess_verified) ++verified;
      for (const QpResult<double>* r : {&rc, &rw}) {
        CHECK(predik::test::kkt_residuals(p, *r).max() <= 1e-9);
        CHECK((r->x - rq.x).norm() <= 1e-7 * (1 + rq.x.norm()));
        CHECK(std::abs(r->objective - rq.objective) <= 1e-9 * (1 + std::abs(rq.objective)));
        for (int j : dead) CHECK(r->active_rows(j) == ActiveSide::inactive);
        for (int j = 0; j < 2 * n; ++j) sparse_active += r->active_rows(j) != ActiveSide::inactive;
      }
    }
  }
  MESSAGE("sparse rows: " << sparse_active << " active sides; warm guess verified " << verified << " of " << solves);
  CHECK(sparse_active > 100);  // the sparse rows bind (their columns H^{-1} a_j are used)
  CHECK(verified > 0);
  CHECK(verified < solves);  // and the dual method runs on the warm path too
}
