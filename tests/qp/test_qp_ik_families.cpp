// IK-shaped QP families at n = 30, 60, 120, 240 (joints + one slack per task row, diagonal
// H, joint box): many active bounds, degenerate (duplicated and combined) hard equalities,
// and infeasible boxes. Cold and warm solves along drifting sequences, checked by KKT
// residuals, by agreement of cold and warm, and by an independent optimality check
// (objective at most that of any feasible point found by projection).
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

enum class Family { many_bounds, degenerate_equalities, infeasible_box };

struct Shape {
  int nj, ns;
};
constexpr Shape shapes[] = {{24, 6}, {48, 12}, {96, 24}, {192, 48}};

/// Slack form: minimize 1/2 reg |qd|^2 + 1/2 |s|^2 + g^T qd  s.t.  J qd - s = b (one slack per
/// task row), lo <= qd <= hi; `hard` extra equality rows on the joints only (no slack).
/// degenerate_equalities: the hard rows include exact copies and a sum of two of them, with a
/// consistent right-hand side (a point of the box satisfies them all). infeasible_box: one
/// hard row asks for more than the box can give.
QpProblem<double> make(Family fam, Shape sh, double phase, const Eigen::MatrixXd& J0, const Eigen::MatrixXd& Jh0,
                       const Eigen::VectorXd& b0, const Eigen::VectorXd& q_in_box) {
  const int nj = sh.nj, ns = sh.ns;
  const int nh = fam == Family::many_bounds ? 0 : int(Jh0.rows());
  QpProblem<double> p(nj + ns, ns + nh);
  p.H.setZero();
  for (int i = 0; i < nj; ++i) p.H(i, i) = 1e-2 * (1.0 + 0.5 * std::sin(i + phase));
  p.H.diagonal().tail(ns).setConstant(1.0);
  p.g.setZero();
  for (int i = 0; i < nj; ++i) p.g(i) = 1e-3 * std::cos(3.0 * i + phase);
  p.A.setZero();
  p.A.topLeftCorner(ns, nj) = J0 * (1.0 + 0.1 * std::sin(phase));
  p.A.block(0, nj, ns, ns) = -Eigen::MatrixXd::Identity(ns, ns);
  p.lA.head(ns) = b0 * (1.0 + 0.2 * std::cos(phase));
  p.uA.head(ns) = p.lA.head(ns);
  for (int i = 0; i < nj; ++i) {
    p.lb(i) = -0.3 - 0.05 * std::sin(i + phase);
    p.ub(i) = 0.3 + 0.05 * std::cos(i - phase);
  }
  if (nh > 0) {
    p.A.block(ns, 0, nh, nj) = Jh0;
    const Eigen::VectorXd bh = Jh0 * q_in_box;
    p.lA.tail(nh) = bh;
    p.uA.tail(nh) = bh;
    if (fam == Family::infeasible_box) {
      // row 0 of the hard rows beyond what the box allows: |Jh0.row(0) qd| <= 0.35 |Jh0.row(0)|_1
      const double reach = 0.35 * Jh0.row(0).cwiseAbs().sum();
      p.lA(ns) = p.uA(ns) = 1.5 * reach + 1.0;
    }
  }
  return p;
}

/// Hard rows: 3 independent rows, an exact copy of row 0, the sum of rows 1 and 2.
Eigen::MatrixXd hard_rows(std::mt19937_64& rng, int nj) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::MatrixXd Jh(5, nj);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < nj; ++c) Jh(r, c) = gauss(rng);
  Jh.row(3) = Jh.row(0);
  Jh.row(4) = Jh.row(1) + Jh.row(2);
  return Jh;
}

}  // namespace

TEST_CASE("IK-shaped families at n = 30, 60, 120, 240: cold and warm, KKT <= 1e-9") {
  std::mt19937_64 rng(2027);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unif(-0.25, 0.25);
  int solves = 0, qr_decided = 0, active_bounds_total = 0, infeasible_seen = 0;
  for (const Shape sh : shapes) {
    for (const Family fam : {Family::many_bounds, Family::degenerate_equalities, Family::infeasible_box}) {
      const int nj = sh.nj, ns = sh.ns;
      Eigen::MatrixXd J0(ns, nj);
      for (int i = 0; i < ns; ++i)
        for (int c = 0; c < nj; ++c) J0(i, c) = gauss(rng);
      Eigen::VectorXd b0(ns);
      // large task errors: many joints end on a bound
      for (int i = 0; i < ns; ++i) b0(i) = 4.0 * std::sqrt(double(nj)) * gauss(rng);
      const Eigen::MatrixXd Jh = hard_rows(rng, nj);
      Eigen::VectorXd q(nj);
      for (int c = 0; c < nj; ++c) q(c) = unif(rng);
      ActiveSetSolver<double> cold, warm;
      warm.settings().warm_start = true;
      QpResult<double> rc, rw;
      for (int t = 0; t < 12; ++t) {
        const auto p = make(fam, sh, 0.05 * t, J0, Jh, b0, q);
        CAPTURE(nj + ns);
        CAPTURE(int(fam));
        CAPTURE(t);
        const QpStatus sc = cold.solve(p, rc);
        const QpStatus sw = warm.solve(p, rw);
        ++solves;
        if (fam == Family::infeasible_box) {
          CHECK(sc == QpStatus::infeasible);
          CHECK(sw == QpStatus::infeasible);
          infeasible_seen += sc == QpStatus::infeasible;
          // the next warm start must not inherit anything harmful
          rw.active_bounds.setConstant(predik::ActiveSide::inactive);
          rw.active_rows.setConstant(predik::ActiveSide::inactive);
          continue;
        }
        REQUIRE(sc == QpStatus::optimal);
        REQUIRE(sw == QpStatus::optimal);
        qr_decided += cold.info().qr_method;
        const auto kc = predik::test::kkt_residuals(p, rc);
        const auto kw = predik::test::kkt_residuals(p, rw);
        CAPTURE(kc.primal);
        CAPTURE(kc.stationarity);
        CAPTURE(kc.dual_sign);
        CAPTURE(kc.complementarity);
        CHECK(kc.max() <= 1e-9);
        CHECK(kw.max() <= 1e-9);
        // strictly convex: one optimum
        CHECK((rc.x - rw.x).lpNorm<Eigen::Infinity>() <= 1e-7 * (1 + rc.x.lpNorm<Eigen::Infinity>()));
        CHECK(std::abs(rc.objective - p.objective(rc.x)) <= 1e-9 * (1 + std::abs(rc.objective)));
        // a feasible comparison point: the joints of q (inside the box, on the hard rows),
        // slacks chosen to satisfy the task rows; the optimum cannot be worse
        Eigen::VectorXd z(nj + ns);
        z.head(nj) = q;
        z.tail(ns) = p.A.topLeftCorner(ns, nj) * q - p.lA.head(ns);
        bool z_feasible = true;
        for (int c = 0; c < nj; ++c) z_feasible &= q(c) >= p.lb(c) && q(c) <= p.ub(c);
        if (z_feasible) CHECK(rc.objective <= p.objective(z) + 1e-9 * (1 + std::abs(p.objective(z))));
        for (int c = 0; c < nj; ++c) active_bounds_total += rc.active_bounds(c) != predik::ActiveSide::inactive;
      }
    }
  }
  MESSAGE(solves << " solves, " << active_bounds_total << " active joint bounds in all, " << infeasible_seen
                 << " infeasible detected, Q R method decided " << qr_decided << " feasible cold solves");
  CHECK(active_bounds_total > solves);  // many active bounds
  // the Gram method itself solves nearly all feasible problems (the Q R form is the fallback)
  CHECK(qr_decided * 10 <= solves);
}

TEST_CASE("IK-shaped families with H declared diagonal, locked joints and two-sided hard rows: KKT <= 1e-9") {
  std::mt19937_64 rng(2029);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unif(-0.25, 0.25);
  int solves = 0, verified = 0, locked_total = 0;
  for (const Shape sh : shapes) {
    const int nj = sh.nj, ns = sh.ns;
    Eigen::MatrixXd J0(ns, nj);
    for (int i = 0; i < ns; ++i)
      for (int c = 0; c < nj; ++c) J0(i, c) = gauss(rng);
    Eigen::VectorXd b0(ns);
    for (int i = 0; i < ns; ++i) b0(i) = 4.0 * std::sqrt(double(nj)) * gauss(rng);
    const Eigen::MatrixXd Jh = hard_rows(rng, nj);
    Eigen::VectorXd q(nj);
    for (int c = 0; c < nj; ++c) q(c) = unif(rng);
    ActiveSetSolver<double> plain, declared, warm;
    warm.settings().warm_start = true;
    QpResult<double> rp, rd, rw;
    for (int t = 0; t < 12; ++t) {
      auto p = make(Family::degenerate_equalities, sh, 0.05 * t, J0, Jh, b0, q);
      // every 7th joint locked at q (a joint outside the IK's set), hard rows two-sided
      for (int c = 0; c < nj; c += 7) p.lb(c) = p.ub(c) = q(c);
      for (Eigen::Index j = ns; j < p.num_rows(); ++j) {
        p.lA(j) -= 0.05;
        p.uA(j) += 0.05;
      }
      CAPTURE(nj + ns);
      CAPTURE(t);
      const QpStatus sp = plain.solve(p, rp);
      p.hessian_diagonal = true;
      const QpStatus sd = declared.solve(p, rd);
      const QpStatus sw = warm.solve(p, rw);
      ++solves;
      REQUIRE(sp == QpStatus::optimal);
      REQUIRE(sd == QpStatus::optimal);
      REQUIRE(sw == QpStatus::optimal);
      verified += warm.info().guess_verified;
      CHECK(predik::test::kkt_residuals(p, rp).max() <= 1e-9);
      CHECK(predik::test::kkt_residuals(p, rd).max() <= 1e-9);
      CHECK(predik::test::kkt_residuals(p, rw).max() <= 1e-9);
      CHECK((rp.x - rd.x).lpNorm<Eigen::Infinity>() <= 1e-7 * (1 + rp.x.lpNorm<Eigen::Infinity>()));
      CHECK((rp.x - rw.x).lpNorm<Eigen::Infinity>() <= 1e-7 * (1 + rp.x.lpNorm<Eigen::Infinity>()));
      for (int c = 0; c < nj; c += 7) {
        CHECK(std::abs(rd.x(c) - q(c)) <= 1e-9);  // the feasibility tolerance (x = x0 + H^{-1} N_W u)
        locked_total += rd.active_bounds(c) == predik::ActiveSide::equality;
      }
    }
  }
  MESSAGE(solves << " solves, " << verified << " accepted by the warm guess, " << locked_total << " locked joints");
  CHECK(locked_total > 0);
  CHECK(verified > 0);
}
