// The ActiveSetSolver as it was before the dual method on the Gram matrix of the
// active constraints (dense Q R Givens form), kept only so that bench_qp measures both
// in one run. Not used by the library.
#pragma once
/// \file
/// PreviousActiveSetSolver: a dense dual active-set QP solver (Goldfarb-Idnani family)
/// for the small QPs of inverse kinematics (10-200 variables).
///
///   minimize 1/2 x^T H x + g^T x   s.t.  lb <= x <= ub,  lA <= A x <= uA
///
/// Every finite side of a bound or row is a constraint n^T x >= b (n = +-e_i or
/// +-a_j). The method keeps x the minimizer of the objective over the working
/// set W (as equalities) with multipliers u >= 0 on its inequalities, and adds
/// the most violated constraint until none is violated (dual feasibility is an
/// invariant, primal feasibility is reached at the end).
///
/// Factorizations (no explicit inverse is formed):
///   H (+ rho I) = L L^T  (Cholesky, once per solve, skipped when H is unchanged),
///   L^{-1} N_W = Q [R; 0] with Q orthogonal (n x n) and R upper triangular,
///   updated by Givens rotations when a constraint enters or leaves W (O(n^2)).
///
/// Positive semi-definite H: proximal-point outer iterations
///   x_{k+1} = argmin 1/2 x^T H x + g^T x + rho/2 |x - x_k|^2  (same constraints),
/// each inner problem strictly convex, warm-started from the previous working
/// set; the Cholesky factor of H + rho I is computed once. The iteration stops
/// when rho |x_{k+1} - x_k| (the stationarity residual of the original problem)
/// is below tolerance; unboundedness is certified by a recession direction.
///
/// Warm start: the previous working set is first tried directly ("guess and
/// verify", verify_guess): its equality-constrained QP is solved over the free
/// variables (bounds of W fix theirs) with a Schur complement, and accepted with 0
/// iterations only if the KKT conditions hold; otherwise the dual method starts
/// from that working set.
///
/// See docs/qp.md for the anti-cycling rule, tolerances and results.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"
#include "predik/qp/solver_concept.hpp"

namespace predik {

/// Extra diagnostics of the last PreviousActiveSetSolver::solve (not part of the concept).
struct PreviousActiveSetInfo {
  int outer_iterations = 0;     ///< proximal-point passes (1 when H is positive definite)
  double rho = 0.0;             ///< proximal weight used (0 when H is positive definite)
  bool factor_reused = false;   ///< Cholesky factor reused from the previous solve
  bool guess_verified = false;  ///< warm start: the previous working set satisfied KKT directly (0 iterations)
};

template <class Scalar_ = double, int N_ = Eigen::Dynamic, int M_ = Eigen::Dynamic>
class PreviousActiveSetSolver {
 public:
  using Scalar = Scalar_;
  static constexpr int N = N_;
  static constexpr int M = M_;
  using Problem = QpProblem<Scalar, N, M>;
  using Result = QpResult<Scalar, N, M>;

  PreviousActiveSetSolver() {
    if constexpr (N != Eigen::Dynamic && M != Eigen::Dynamic) reserve(N, M);
  }
  PreviousActiveSetSolver(Eigen::Index n, Eigen::Index m) { reserve(n, m); }

  QpSettings& settings() { return settings_; }
  const QpSettings& settings() const { return settings_; }
  const PreviousActiveSetInfo& info() const { return info_; }

  /// Sizes the workspace for n variables and m rows; afterwards solve() does not
  /// allocate for problems of at most this size.
  void reserve(Eigen::Index n, Eigen::Index m) {
    if (n <= cap_n_ && m <= cap_m_) return;
    const Eigen::Index nn = n > cap_n_ ? n : cap_n_;
    const Eigen::Index mm = m > cap_m_ ? m : cap_m_;
    cap_n_ = nn;
    cap_m_ = mm;
    L_.resize(nn, nn);
    Q_.resize(nn, nn);
    R_.resize(nn, nn);
    Hc_.resize(nn, nn);
    v_.resize(nn);
    d_.resize(nn);
    z_.resize(nn);
    r_.resize(nn);
    u_.resize(nn);
    x_.resize(nn);
    xc_.resize(nn);
    bw_.resize(nn);
    e1_.resize(nn);
    dx_.resize(nn);
    du_.resize(nn);
    gk_.resize(nn);
    w_.resize(nn);
    act_id_.resize(nn);
    act_side_.resize(nn);
    act_eq_.resize(nn);
    fix_.resize(nn);
    free_.resize(nn);
    fixed_.resize(nn);
    wrow_.resize(nn);
    dinv_.resize(nn);
    Kf_.resize(nn, nn);
    V_.resize(nn, nn);
    S_.resize(nn, nn);
    Ax_.resize(mm);
    row_norm_.resize(mm);
    have_factor_ = false;
  }

  /// Solves `p` into `res` (see the file comment). Returns res.status.
  QpStatus solve(const Problem& p, Result& res) {
    info_ = PreviousActiveSetInfo{};
    res.iterations = 0;
    const Eigen::Index n = p.num_variables();
    const Eigen::Index m = p.num_rows();
    if (!valid_sizes(p)) return fail(res, QpStatus::invalid_input, n, m);
    reserve(n, m);
    // H equal to the H of the stored factor (validated when it was factored): reuse
    const bool reuse = have_factor_ && fact_n_ == n && same_h(p.H);
    if (!valid_values(p, !reuse)) return fail(res, QpStatus::invalid_input, n, m);
    n_ = n;
    m_ = m;
    if (res.x.size() != n || res.y_bounds.size() != n || res.y_rows.size() != m || res.active_bounds.size() != n ||
        res.active_rows.size() != m) {
      res.resize(n, m);
    }

    // --- factor H (+ rho I) --------------------------------------------------
    rho_ = Scalar(0);
    if (reuse) {
      rho_ = fact_rho_;
    } else {
      Scalar hmax(0);
      for (Eigen::Index i = 0; i < n; ++i) hmax = std::max(hmax, Scalar(std::abs(p.H(i, i))));
      const Scalar scale = std::max(Scalar(1), hmax);
      have_factor_ = false;
      if (!cholesky(p.H, Scalar(0), Scalar(1e-11) * scale)) {
        rho_ = Scalar(1e-7) * scale;
        if (!cholesky(p.H, rho_, Scalar(0.5) * rho_)) return fail(res, QpStatus::unbounded_or_nonconvex, n, m);
      }
      Hc_.topLeftCorner(n, n) = p.H;
      fact_n_ = n;
      fact_rho_ = rho_;
      have_factor_ = true;
      diag_ = true;
      for (Eigen::Index i = 0; i < n && diag_; ++i)
        for (Eigen::Index j = 0; j < i; ++j)
          if (p.H(i, j) != Scalar(0)) {
            diag_ = false;
            break;
          }
      if (diag_)
        for (Eigen::Index i = 0; i < n; ++i) dinv_(i) = Scalar(1) / L_(i, i);
      Scalar lmin = std::numeric_limits<Scalar>::infinity(), lmax(0);
      for (Eigen::Index i = 0; i < n; ++i) {
        lmin = std::min(lmin, Scalar(L_(i, i)));
        lmax = std::max(lmax, Scalar(L_(i, i)));
      }
      // refine only when H is ill-conditioned (cond(H) ~ (max L_ii / min L_ii)^2 as an estimate)
      refinements_ = (rho_ > Scalar(0) || lmax > Scalar(1e3) * lmin) ? 2 : 0;
    }
    info_.factor_reused = reuse;
    info_.rho = double(rho_);

    const bool warm = settings_.warm_start && ws_valid(res, n, m);
    if (warm && rho_ == Scalar(0) && verify_guess(p, res)) {
      info_.guess_verified = true;
      info_.outer_iterations = 1;
      return res.status;
    }
    for (Eigen::Index j = 0; j < m; ++j) row_norm_(j) = p.A.row(j).norm();
    int iters = 0;
    QpStatus st;
    if (rho_ == Scalar(0)) {
      gk_.head(n) = p.g;
      st = dual_solve(p, res, warm, iters);
      info_.outer_iterations = 1;
    } else {
      // proximal-point outer loop
      if (warm && res.x.allFinite())
        xc_.head(n) = res.x;
      else
        xc_.head(n).setZero();
      bool inner_warm = warm;
      Scalar prev_step = std::numeric_limits<Scalar>::infinity();
      int slow = 0;
      st = QpStatus::max_iterations;
      const Scalar gscale = std::max(Scalar(1), p.g.template lpNorm<Eigen::Infinity>());
      for (int outer = 0; outer < 400; ++outer) {
        info_.outer_iterations = outer + 1;
        gk_.head(n) = p.g - rho_ * xc_.head(n);
        const QpStatus ist = dual_solve(p, res, inner_warm, iters);
        if (ist != QpStatus::optimal) {
          st = ist;
          break;
        }
        store_working_set(p, res);
        inner_warm = true;
        v_.head(n) = x_.head(n) - xc_.head(n);
        const Scalar step = v_.head(n).template lpNorm<Eigen::Infinity>();
        const Scalar xs = std::max(Scalar(1), x_.head(n).template lpNorm<Eigen::Infinity>());
        xc_.head(n) = x_.head(n);
        if (rho_ * step <= Scalar(0.01) * settings_.tolerance * gscale && step <= Scalar(1e-6) * xs) {
          st = QpStatus::optimal;
          break;
        }
        if (step > Scalar(0.7) * prev_step)
          ++slow;
        else
          slow = 0;
        prev_step = step;
        if ((slow >= 3 && recession(p, v_.head(n))) || !(xs < Scalar(1e15))) {
          st = QpStatus::unbounded_or_nonconvex;
          break;
        }
        if (iters > settings_.max_iterations) {
          st = QpStatus::max_iterations;
          break;
        }
      }
    }
    res.iterations = iters;
    if (st != QpStatus::optimal) {
      res.status = st;
      res.x = x_.head(n);
      res.objective = objective(p);
      return st;
    }
    // --- write the result ------------------------------------------------------
    res.x = x_.head(n);
    store_working_set(p, res);
    res.objective = objective(p);
    res.status = QpStatus::optimal;
    return res.status;
  }

 private:
  /// Warm-start fast path ("guess and verify"). Takes the working set W of `res`
  /// (plus every equality of p), fixes the variables of its bounds, and solves the
  /// equality-constrained QP of W over the free variables F directly:
  ///   H_FF x_F + A_WF^T y = c := -(g_F + H_FB x_B),   A_WF x_F = e := t_W - A_WB x_B,
  /// with H_FF = K K^T (Cholesky; K = the diagonal of L when H is diagonal),
  /// V = K^{-1} A_WF^T, the Schur complement S = V^T V = C C^T (Cholesky),
  ///   S y = V^T K^{-1} c - e,   K^T x_F = K^{-1} c - V y,
  /// and the bound multipliers from stationarity, y_B = -(H x + g + A^T y)_B.
  /// The point is accepted only if it satisfies the KKT conditions: every bound and
  /// row feasible (feas_tol), the sides of W held, the multipliers of the
  /// inequalities of W of the right sign, and the stationarity residual on F
  /// small; H is positive definite here (rho_ == 0), so KKT means optimal. Then
  /// res is written (0 iterations) and true returned; otherwise false and nothing
  /// of res is changed (the dual method then starts from the same working set).
  /// O(n m + |W|^2 n) for diagonal H, plus O(|F|^3) for the Cholesky of H_FF otherwise.
  bool verify_guess(const Problem& p, Result& res) {
    using std::abs;
    using std::sqrt;
    const Eigen::Index n = n_, m = m_;
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    // Plain loops over elements: at these sizes (n ~ 13) the set-up of small dynamic
    // Eigen blocks costs more than the arithmetic.
    // --- W: fixed variables (fix_: 0 free, 1 lower, -1 upper, 2 equality) and rows ---
    Eigen::Index f = 0, nb = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const ActiveSide as = res.active_bounds(i);
      const Scalar l = p.lb(i), u = p.ub(i);
      int st = 0;
      if (l == u)
        st = 2;
      else if (as == ActiveSide::lower && l > -inf)
        st = 1;
      else if (as == ActiveSide::upper && u < inf)
        st = -1;
      fix_(i) = st;
      if (st == 0) {
        free_(f++) = int(i);
        x_(i) = Scalar(0);
      } else {
        fixed_(nb++) = int(i);
        x_(i) = st == -1 ? u : l;
      }
    }
    // rows of W: act_side_ holds 1 (lower), -1 (upper), 2 (equality) for wrow_
    Eigen::Index kr = 0;
    for (Eigen::Index j = 0; j < m; ++j) {
      const ActiveSide as = res.active_rows(j);
      const Scalar l = p.lA(j), u = p.uA(j);
      int st = 0;
      if (l == u)
        st = 2;
      else if (as == ActiveSide::lower && l > -inf)
        st = 1;
      else if (as == ActiveSide::upper && u < inf)
        st = -1;
      if (st == 0) continue;
      // more rows than free variables: dependent, left to the dual method (a zero
      // row is caught below by the pivot test of the Schur complement)
      if (kr >= f) return false;
      wrow_(kr) = int(j);
      act_side_(kr) = st;
      bw_(kr) = st == -1 ? u : l;  // t_j
      ++kr;
    }
    // --- right-hand sides: c on F (in d_), e = t - A_WB x_B on the rows of W (in bw_) ---
    if (diag_) {
      for (Eigen::Index a = 0; a < f; ++a) d_(a) = -p.g(free_(a));
    } else {
      for (Eigen::Index a = 0; a < f; ++a) {
        const Eigen::Index i = free_(a);
        Scalar t = p.g(i);
        for (Eigen::Index b = 0; b < nb; ++b) t += p.H(i, fixed_(b)) * x_(fixed_(b));
        d_(a) = -t;
      }
    }
    for (Eigen::Index r = 0; r < kr; ++r) {
      const Eigen::Index j = wrow_(r);
      Scalar t = bw_(r);
      for (Eigen::Index b = 0; b < nb; ++b) t -= p.A(j, fixed_(b)) * x_(fixed_(b));
      bw_(r) = t;
    }
    // --- K K^T = H_FF; v = K^{-1} c; V = K^{-1} A_WF^T (column r of V_ for row r of W) ---
    if (diag_) {
      for (Eigen::Index a = 0; a < f; ++a) {
        const Scalar ki = dinv_(free_(a));  // 1 / L_ii
        v_(a) = d_(a) * ki;
      }
      for (Eigen::Index r = 0; r < kr; ++r) {
        const Eigen::Index j = wrow_(r);
        for (Eigen::Index a = 0; a < f; ++a) V_(a, r) = p.A(j, free_(a)) * dinv_(free_(a));
      }
    } else {
      for (Eigen::Index b = 0; b < f; ++b) {
        const Eigen::Index ib = free_(b);
        Scalar s = p.H(ib, ib) - Kf_.row(b).head(b).squaredNorm();
        if (!(s > Scalar(0))) return false;
        const Scalar kbb = sqrt(s);
        Kf_(b, b) = kbb;
        for (Eigen::Index a = b + 1; a < f; ++a)
          Kf_(a, b) = (p.H(free_(a), ib) - Kf_.row(a).head(b).dot(Kf_.row(b).head(b))) / kbb;
      }
      for (Eigen::Index a = 0; a < f; ++a) {
        const Eigen::Index i = free_(a);
        const Scalar kaa = Kf_(a, a);
        v_(a) = (d_(a) - Kf_.row(a).head(a).dot(v_.head(a))) / kaa;
        for (Eigen::Index r = 0; r < kr; ++r)
          V_(a, r) = (p.A(wrow_(r), i) - Kf_.row(a).head(a).dot(V_.col(r).head(a))) / kaa;
      }
    }
    // --- S = V^T V = C C^T (C in the lower triangle of S_); y = S^{-1}(V^T v - e) in r_ ---
    for (Eigen::Index r = 0; r < kr; ++r) {
      const Scalar* vr = &V_(0, r);
      for (Eigen::Index q = r; q < kr; ++q) S_(q, r) = dot_n(&V_(0, q), vr, f);
      r_(r) = dot_n(vr, v_.data(), f) - bw_(r);
    }
    for (Eigen::Index r = 0; r < kr; ++r) {
      const Scalar srr = S_(r, r);
      Scalar s = srr;
      for (Eigen::Index q = 0; q < r; ++q) s -= S_(r, q) * S_(r, q);
      // a (nearly) dependent row of W: left to the dual method
      if (!(s > Scalar(1e-12) * srr)) return false;
      const Scalar crr = sqrt(s);
      S_(r, r) = crr;
      for (Eigen::Index q = r + 1; q < kr; ++q) {
        Scalar t = S_(q, r);
        for (Eigen::Index l = 0; l < r; ++l) t -= S_(q, l) * S_(r, l);
        S_(q, r) = t / crr;
      }
    }
    for (Eigen::Index r = 0; r < kr; ++r) {
      Scalar t = r_(r);
      for (Eigen::Index l = 0; l < r; ++l) t -= S_(r, l) * r_(l);
      r_(r) = t / S_(r, r);
    }
    for (Eigen::Index r = kr - 1; r >= 0; --r) {
      Scalar t = r_(r);
      for (Eigen::Index l = r + 1; l < kr; ++l) t -= S_(l, r) * r_(l);
      r_(r) = t / S_(r, r);
    }
    // --- x_F: K^T x_F = v - V y ---
    for (Eigen::Index a = 0; a < f; ++a) z_(a) = v_(a);
    for (Eigen::Index r = 0; r < kr; ++r) {
      const Scalar yr = r_(r);
      for (Eigen::Index a = 0; a < f; ++a) z_(a) -= V_(a, r) * yr;
    }
    if (diag_) {
      for (Eigen::Index a = 0; a < f; ++a) x_(free_(a)) = z_(a) * dinv_(free_(a));
    } else {
      for (Eigen::Index a = f - 1; a >= 0; --a) {
        Scalar t = z_(a);
        for (Eigen::Index b = a + 1; b < f; ++b) t -= Kf_(b, a) * z_(b);
        z_(a) = t / Kf_(a, a);
        x_(free_(a)) = z_(a);
      }
    }
    // --- verify: finite, primal feasibility of every bound and row, W held ---
    // (x * 0 is 0 for finite x, NaN otherwise)
    Scalar nanchk(0);
    for (Eigen::Index a = 0; a < f; ++a) nanchk += x_(free_(a)) * Scalar(0);
    for (Eigen::Index r = 0; r < kr; ++r) nanchk += r_(r) * Scalar(0);
    if (!(nanchk == Scalar(0))) return false;
    for (Eigen::Index a = 0; a < f; ++a) {
      const Eigen::Index i = free_(a);
      if (x_(i) - p.lb(i) < -feas_tol(p.lb(i)) || p.ub(i) - x_(i) < -feas_tol(p.ub(i))) return false;
    }
    {
      const Eigen::Index sa = Problem::MatrixMN::IsRowMajor ? 1 : p.A.outerStride();
      Eigen::Index r = 0;
      for (Eigen::Index j = 0; j < m; ++j) {
        const Scalar ax = n > 0 ? dot_n(&p.A(j, 0), x_.data(), n, sa) : Scalar(0);
        if (r < kr && wrow_(r) == j) {
          const Scalar t = act_side_(r) == -1 ? p.uA(j) : p.lA(j);
          if (abs(ax - t) > feas_tol(t)) return false;
          ++r;
          continue;
        }
        if (ax - p.lA(j) < -feas_tol(p.lA(j)) || p.uA(j) - ax < -feas_tol(p.uA(j))) return false;
      }
    }
    // --- stationarity: w = H x + g + A_W^T y (in w_; A_W^T y in e1_, H x in dx_);
    //     y_B = -w_B, the residual is w_F ---
    for (Eigen::Index i = 0; i < n; ++i) e1_(i) = Scalar(0);
    for (Eigen::Index r = 0; r < kr; ++r) {
      const Eigen::Index j = wrow_(r);
      const Scalar yr = r_(r);
      for (Eigen::Index i = 0; i < n; ++i) e1_(i) += p.A(j, i) * yr;
    }
    if (diag_) {
      for (Eigen::Index i = 0; i < n; ++i) dx_(i) = p.H(i, i) * x_(i);
    } else {
      dx_.head(n).noalias() = p.H * x_.head(n);
    }
    Scalar hx(0), gm(0), aty(0);
    for (Eigen::Index i = 0; i < n; ++i) {
      hx = std::max(hx, Scalar(abs(dx_(i))));
      gm = std::max(gm, Scalar(abs(p.g(i))));
      aty = std::max(aty, Scalar(abs(e1_(i))));
      w_(i) = dx_(i) + p.g(i) + e1_(i);
    }
    const Scalar sc = Scalar(1) + std::max({hx, gm, aty});
    Scalar res_f(0);
    for (Eigen::Index a = 0; a < f; ++a) res_f = std::max(res_f, Scalar(abs(w_(free_(a)))));
    if (!(res_f <= Scalar(0.1) * Scalar(settings_.tolerance) * sc)) return false;
    // --- dual feasibility: u >= 0 on the inequalities of W (y < 0 at lower, > 0 at upper) ---
    Scalar umax(0);
    for (Eigen::Index b = 0; b < nb; ++b) umax = std::max(umax, Scalar(abs(w_(fixed_(b)))));
    for (Eigen::Index r = 0; r < kr; ++r) umax = std::max(umax, Scalar(abs(r_(r))));
    const Scalar utol = Scalar(1e-13) * (Scalar(1) + umax);
    for (Eigen::Index b = 0; b < nb; ++b) {
      const Eigen::Index i = fixed_(b);
      if ((fix_(i) == 1 && w_(i) < -utol) || (fix_(i) == -1 && w_(i) > utol)) return false;
    }
    for (Eigen::Index r = 0; r < kr; ++r)
      if ((act_side_(r) == 1 && r_(r) > utol) || (act_side_(r) == -1 && r_(r) < -utol)) return false;
    // --- KKT holds: write the result ---
    Scalar obj(0);
    for (Eigen::Index i = 0; i < n; ++i) {
      const int st = fix_(i);
      res.x(i) = x_(i);
      obj += (Scalar(0.5) * dx_(i) + p.g(i)) * x_(i);
      res.y_bounds(i) = st == 0 ? Scalar(0) : -w_(i);
      res.active_bounds(i) = st == 0   ? ActiveSide::inactive
                             : st == 2 ? ActiveSide::equality
                                       : (st == 1 ? ActiveSide::lower : ActiveSide::upper);
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      res.y_rows(j) = Scalar(0);
      res.active_rows(j) = ActiveSide::inactive;
    }
    for (Eigen::Index r = 0; r < kr; ++r) {
      const int st = act_side_(r);
      res.y_rows(wrow_(r)) = r_(r);
      res.active_rows(wrow_(r)) = st == 2 ? ActiveSide::equality : (st == 1 ? ActiveSide::lower : ActiveSide::upper);
    }
    res.objective = obj;
    res.iterations = 0;
    res.status = QpStatus::optimal;
    return true;
  }

  /// sum_i a[i s] b[i] with four accumulators
  static Scalar dot_n(const Scalar* a, const Scalar* b, Eigen::Index len, Eigen::Index sa = 1) {
    Scalar s0(0), s1(0), s2(0), s3(0);
    Eigen::Index i = 0;
    for (; i + 4 <= len; i += 4) {
      s0 += a[i * sa] * b[i];
      s1 += a[(i + 1) * sa] * b[i + 1];
      s2 += a[(i + 2) * sa] * b[i + 2];
      s3 += a[(i + 3) * sa] * b[i + 3];
    }
    for (; i < len; ++i) s0 += a[i * sa] * b[i];
    return (s0 + s1) + (s2 + s3);
  }

  /// 1/2 x^T H x + g^T x at x_ (no temporaries)
  Scalar objective(const Problem& p) {
    const Eigen::Index n = n_;
    w_.head(n).noalias() = p.H * x_.head(n);
    return Scalar(0.5) * x_.head(n).dot(w_.head(n)) + p.g.dot(x_.head(n));
  }

  /// Writes W (sides, multipliers) into res.
  void store_working_set(const Problem& p, Result& res) const {
    const Eigen::Index n = n_;
    res.y_bounds.setZero();
    res.y_rows.setZero();
    res.active_bounds.setConstant(ActiveSide::inactive);
    res.active_rows.setConstant(ActiveSide::inactive);
    for (Eigen::Index j = 0; j < k_; ++j) {
      const Eigen::Index c = act_id_(j);
      const int side = act_side_(j);
      // stationarity: H x + g + y_bounds + A^T y_rows = 0, y < 0 at lower, > 0 at upper
      const Scalar y = side > 0 ? -u_(j) : u_(j);
      const ActiveSide as = act_eq_(j) ? ActiveSide::equality : (side > 0 ? ActiveSide::lower : ActiveSide::upper);
      if (c < n) {
        res.y_bounds(c) = y;
        res.active_bounds(c) = as;
      } else {
        res.y_rows(c - n) = y;
        res.active_rows(c - n) = as;
      }
    }
    // equalities dependent on others (left out of W) are still equalities
    for (Eigen::Index i = 0; i < n; ++i)
      if (p.lb(i) == p.ub(i)) res.active_bounds(i) = ActiveSide::equality;
    for (Eigen::Index j = 0; j < m_; ++j)
      if (p.lA(j) == p.uA(j)) res.active_rows(j) = ActiveSide::equality;
  }
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using VecM = Eigen::Matrix<Scalar, M, 1>;
  using MatL = Eigen::Matrix<Scalar, N, N, (N == 1) ? Eigen::ColMajor : Eigen::RowMajor>;
  using MatNN = Eigen::Matrix<Scalar, N, N>;

  // ---------------------------------------------------------------------------
  QpStatus fail(Result& res, QpStatus st, Eigen::Index n, Eigen::Index m) {
    if (res.x.size() != n || res.y_rows.size() != m) {
      if (n >= 0 && m >= 0 && (N == Eigen::Dynamic || n == N) && (M == Eigen::Dynamic || m == M)) res.resize(n, m);
    }
    res.status = st;
    res.iterations = 0;
    res.objective = std::numeric_limits<Scalar>::quiet_NaN();
    return st;
  }

  static bool valid_sizes(const Problem& p) {
    const Eigen::Index n = p.H.rows();
    const Eigen::Index m = p.A.rows();
    if (p.H.cols() != n || p.g.size() != n || p.lb.size() != n || p.ub.size() != n) return false;
    return p.A.cols() == n && p.lA.size() == m && p.uA.size() == m;
  }

  /// Every entry finite: x * 0 is 0 for a finite x and NaN otherwise (a vectorized sum).
  template <class D>
  static bool all_finite(const Eigen::DenseBase<D>& x) {
    return x.size() == 0 || (x.derived().array() * Scalar(0)).sum() == Scalar(0);
  }

  /// H bitwise equal to the stored Hc_ (which never holds NaN).
  bool same_h(const MatNN& H) const {
    const Eigen::Index n = H.rows();
    if constexpr (std::is_floating_point_v<Scalar>) {
      if (Hc_.rows() == n) return std::memcmp(Hc_.data(), H.data(), sizeof(Scalar) * std::size_t(n * n)) == 0;
    }
    return Hc_.topLeftCorner(n, n) == H;
  }

  /// Values of a problem with valid sizes; H (finite, symmetric) only when check_h.
  bool valid_values(const Problem& p, bool check_h) const {
    using std::abs;
    const Eigen::Index n = p.H.rows();
    const Eigen::Index m = p.A.rows();
    if (!all_finite(p.g) || !all_finite(p.A)) return false;
    if (check_h) {
      if (!all_finite(p.H)) return false;
      const Scalar hmax = n > 0 ? Scalar(p.H.cwiseAbs().maxCoeff()) : Scalar(0);
      const Scalar sym_tol = Scalar(1e-9) * std::max(Scalar(1), hmax);
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < i; ++j)
          if (abs(p.H(i, j) - p.H(j, i)) > sym_tol) return false;
    }
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar l = p.lb(i), u = p.ub(i);
      if (l != l || u != u || l > u || l == inf || u == -inf) return false;
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      const Scalar l = p.lA(j), u = p.uA(j);
      if (l != l || u != u || l > u || l == inf || u == -inf) return false;
    }
    return true;
  }

  bool ws_valid(const Result& res, Eigen::Index n, Eigen::Index m) const {
    return res.active_bounds.size() == n && res.active_rows.size() == m;
  }

  /// L L^T = H + rho I; false when a pivot is <= min_pivot.
  bool cholesky(const MatNN& H, Scalar rho, Scalar min_pivot) {
    using std::sqrt;
    const Eigen::Index n = H.rows();
    for (Eigen::Index j = 0; j < n; ++j) {
      Scalar s = H(j, j) + rho - L_.row(j).head(j).squaredNorm();
      if (!(s > min_pivot)) return false;
      const Scalar ljj = sqrt(s);
      L_(j, j) = ljj;
      for (Eigen::Index i = j + 1; i < n; ++i) L_(i, j) = (H(i, j) - L_.row(i).head(j).dot(L_.row(j).head(j))) / ljj;
    }
    return true;
  }

  /// out = L^{-1} in (in and out may alias); entries before `from` of in are zero.
  template <class In, class Out>
  void lsolve(const In& in, Out& out, Eigen::Index from = 0) const {
    const Eigen::Index n = n_;
    if (diag_) {
      for (Eigen::Index i = 0; i < from; ++i) out(i) = Scalar(0);
      for (Eigen::Index i = from; i < n; ++i) out(i) = in(i) / L_(i, i);
      return;
    }
    for (Eigen::Index i = 0; i < from; ++i) out(i) = Scalar(0);
    for (Eigen::Index i = from; i < n; ++i)
      out(i) = (in(i)-L_.row(i).segment(from, i - from).dot(out.segment(from, i - from))) / L_(i, i);
  }
  /// out = L^{-T} w; destroys w.
  template <class Out>
  void ltsolve(VecN& w, Out& out) const {
    const Eigen::Index n = n_;
    if (diag_) {
      for (Eigen::Index i = 0; i < n; ++i) out(i) = w(i) / L_(i, i);
      return;
    }
    for (Eigen::Index i = n - 1; i >= 0; --i) {
      const Scalar xi = w(i) / L_(i, i);
      out(i) = xi;
      w.head(i) -= xi * L_.row(i).head(i).transpose();
    }
  }

  /// slack n_c^T x - b_c of constraint c on side (+1: lower, -1: upper)
  Scalar slack(const Problem& p, Eigen::Index c, int side) const {
    if (c < n_) {
      return side > 0 ? x_(c) - p.lb(c) : p.ub(c) - x_(c);
    }
    const Eigen::Index j = c - n_;
    const Scalar ax = p.A.row(j).dot(x_.head(n_));
    return side > 0 ? ax - p.lA(j) : p.uA(j) - ax;
  }

  /// v = L^{-1} n_c and d = Q^T v (sparse for a bound: v starts at its index);
  /// `dep` is set when n_c (in the L-metric) lies in the span of the working set.
  void project(const Problem& p, Eigen::Index c, int side, bool& dep) {
    const Eigen::Index n = n_, k = k_;
    const Scalar sgn = side > 0 ? Scalar(1) : Scalar(-1);
    if (c < n) {
      if (diag_) {
        d_.head(n).noalias() = (sgn / L_(c, c)) * Q_.row(c).head(n).transpose();
      } else {
        w_.head(n).setZero();
        w_(c) = sgn;
        lsolve(w_, v_, c);
        d_.head(n).noalias() = Q_.block(c, 0, n - c, n).transpose() * v_.segment(c, n - c);
      }
    } else {
      const auto a = p.A.row(c - n);
      if (sgn > 0)
        lsolve(a, v_);
      else {
        w_.head(n) = -a.transpose();
        lsolve(w_, v_);
      }
      d_.head(n).noalias() = Q_.topLeftCorner(n, n).transpose() * v_.head(n);
    }
    const Scalar d2 = d_.segment(k, n - k).squaredNorm();
    const Scalar dall = d2 + d_.head(k).squaredNorm();
    dep = !(d2 > Scalar(1e-20) * dall) || dall == Scalar(0);
  }

  /// v = L^{-1} n_c, d = Q^T v; z = L^{-T} Q_2 d_2, r = R^{-1} d_1; returns |d_2|^2.
  /// `dep` is set when n_c (in the L-metric) lies in the span of the working set.
  Scalar step(const Problem& p, Eigen::Index c, int side, bool& dep) {
    project(p, c, side, dep);
    const Eigen::Index n = n_, k = k_;
    const Scalar d2 = d_.segment(k, n - k).squaredNorm();
    // z = L^{-T} Q2 d2
    if (!dep) {
      w_.head(n).noalias() = Q_.block(0, k, n, n - k) * d_.segment(k, n - k);
      ltsolve(w_, z_);
    } else {
      z_.head(n).setZero();
    }
    // r = R^{-1} d1
    w_.head(k) = d_.head(k);
    for (Eigen::Index i = k - 1; i >= 0; --i) {
      const Scalar ri = w_(i) / R_(i, i);
      r_(i) = ri;
      w_.head(i) -= ri * R_.col(i).head(i);
    }
    return d2;
  }

  static void givens(Scalar a, Scalar b, Scalar& c, Scalar& s, Scalar& h) {
    using std::abs;
    using std::sqrt;
    if (b == Scalar(0)) {
      c = Scalar(1);
      s = Scalar(0);
      h = a;
      return;
    }
    const Scalar aa = abs(a), ab = abs(b);
    if (aa > ab) {
      const Scalar t = b / a, q = sqrt(Scalar(1) + t * t);
      h = a * q;
      c = Scalar(1) / q;
      s = t * c;
    } else {
      const Scalar t = a / b, q = sqrt(Scalar(1) + t * t);
      h = b * q;
      s = Scalar(1) / q;
      c = t * s;
    }
  }

  /// Adds constraint (c, side) to W using d_ from the last step() call.
  void add(Eigen::Index c, int side, bool eq, Scalar u) {
    const Eigen::Index n = n_;
    const Eigen::Index k = k_;
    // a single nonzero in d_2 (a bound while Q_2 holds unit vectors): a column swap is enough
    Eigen::Index nz = 0, last = -1;
    for (Eigen::Index i = k; i < n && nz < 2; ++i)
      if (d_(i) != Scalar(0)) {
        ++nz;
        last = i;
      }
    if (nz == 1 && last > k) {
      Q_.col(k).head(n).swap(Q_.col(last).head(n));
      std::swap(d_(k), d_(last));
    }
    for (Eigen::Index i = n - 1; i > k; --i) {
      if (d_(i) == Scalar(0)) continue;
      Scalar cs, sn, h;
      givens(d_(i - 1), d_(i), cs, sn, h);
      d_(i - 1) = h;
      d_(i) = Scalar(0);
      for (Eigen::Index row = 0; row < n; ++row) {
        const Scalar q1 = Q_(row, i - 1), q2 = Q_(row, i);
        Q_(row, i - 1) = cs * q1 + sn * q2;
        Q_(row, i) = -sn * q1 + cs * q2;
      }
    }
    R_.col(k).head(k + 1) = d_.head(k + 1);
    act_id_(k) = int(c);
    act_side_(k) = side;
    act_eq_(k) = eq;
    u_(k) = u;
    k_ = k + 1;
  }

  /// Removes the constraint at position j of W.
  void drop(Eigen::Index j) {
    const Eigen::Index n = n_;
    const Eigen::Index k = k_;
    for (Eigen::Index l = j; l + 1 < k; ++l) {
      R_.col(l).head(l + 2) = R_.col(l + 1).head(l + 2);
      act_id_(l) = act_id_(l + 1);
      act_side_(l) = act_side_(l + 1);
      act_eq_(l) = act_eq_(l + 1);
      u_(l) = u_(l + 1);
      r_(l) = r_(l + 1);
    }
    for (Eigen::Index l = j; l + 1 < k; ++l) {
      Scalar cs, sn, h;
      givens(R_(l, l), R_(l + 1, l), cs, sn, h);
      R_(l, l) = h;
      R_(l + 1, l) = Scalar(0);
      for (Eigen::Index col = l + 1; col + 1 < k; ++col) {
        const Scalar r1 = R_(l, col), r2 = R_(l + 1, col);
        R_(l, col) = cs * r1 + sn * r2;
        R_(l + 1, col) = -sn * r1 + cs * r2;
      }
      for (Eigen::Index row = 0; row < n; ++row) {
        const Scalar q1 = Q_(row, l), q2 = Q_(row, l + 1);
        Q_(row, l) = cs * q1 + sn * q2;
        Q_(row, l + 1) = -sn * q1 + cs * q2;
      }
    }
    k_ = k - 1;
  }

  bool is_active(Eigen::Index c) const {
    for (Eigen::Index j = 0; j < k_; ++j)
      if (act_id_(j) == c) return true;
    return false;
  }

  Scalar feas_tol(Scalar b) const {
    using std::abs;
    const Scalar ab = abs(b);
    return Scalar(settings_.tolerance) * (Scalar(1) + (ab < Scalar(1e15) ? ab : Scalar(0)));
  }

  /// Drops inequalities of W with u < -tol (most negative first, ties: first in W),
  /// moving x to the minimizer over the reduced W: x' = x - u_j z, u' = u + u_j r
  /// (keeps H x + gk = N u). Used after a warm start and after recompute().
  QpStatus restore_dual(const Problem& p, int& iters, Scalar rel_tol) {
    for (;;) {
      Scalar umax(0);
      for (Eigen::Index j = 0; j < k_; ++j) umax = std::max(umax, Scalar(std::abs(u_(j))));
      const Scalar tol = rel_tol * (Scalar(1) + umax);
      Eigen::Index jmin = -1;
      Scalar umin = -tol;
      for (Eigen::Index j = 0; j < k_; ++j)
        if (!act_eq_(j) && u_(j) < umin) {
          umin = u_(j);
          jmin = j;
        }
      if (jmin < 0) return QpStatus::optimal;
      const Eigen::Index c = act_id_(jmin);
      const int side = act_side_(jmin);
      drop(jmin);
      ++iters;
      bool dep;
      step(p, c, side, dep);
      x_.head(n_) -= umin * z_.head(n_);
      u_.head(k_) += umin * r_.head(k_);
      if (iters > settings_.max_iterations) return QpStatus::max_iterations;
    }
  }

  /// Solves the KKT system of W with the factors:  (H + rho I) xo - N_W uo = -gl,
  /// N_W^T xo = bw.  With gh = L^{-1} gl and w = R^{-T} bw:
  /// L^T xo = Q [w; -Q_2^T gh],  uo = R^{-1} (w + Q_1^T gh).  O(n^2).
  void eqp(const VecN& gl, const VecN& bw, VecN& xo, VecN& uo) {
    const Eigen::Index n = n_, k = k_;
    lsolve(gl, v_);
    d_.head(n).noalias() = Q_.topLeftCorner(n, n).transpose() * v_.head(n);
    for (Eigen::Index i = 0; i < k; ++i) r_(i) = (bw(i) - R_.col(i).head(i).dot(r_.head(i))) / R_(i, i);
    z_.head(k) = r_.head(k);
    z_.segment(k, n - k) = -d_.segment(k, n - k);
    w_.head(n).noalias() = Q_.topLeftCorner(n, n) * z_.head(n);
    ltsolve(w_, xo);
    w_.head(k) = r_.head(k) + d_.head(k);
    for (Eigen::Index i = k - 1; i >= 0; --i) {
      const Scalar ui = w_(i) / R_(i, i);
      uo(i) = ui;
      w_.head(i) -= ui * R_.col(i).head(i);
    }
  }

  /// b of constraint (c, side) in the form n^T x >= b
  Scalar rhs(const Problem& p, Eigen::Index c, int side) const {
    return c < n_ ? (side > 0 ? p.lb(c) : -p.ub(c)) : (side > 0 ? p.lA(c - n_) : -p.uA(c - n_));
  }

  /// x, u of the minimizer over W computed afresh from the factors (no drift from
  /// the accumulated steps), then `refinements` steps of iterative refinement on
  /// the KKT residuals (which removes most of the error of an ill-conditioned H).
  void recompute(const Problem& p, int refinements) {
    const Eigen::Index n = n_, k = k_;
    for (Eigen::Index j = 0; j < k; ++j) bw_(j) = rhs(p, act_id_(j), act_side_(j));
    eqp(gk_, bw_, x_, u_);
    for (int it = 0; it < refinements; ++it) {
      // e1 = (H + rho I) x + gk - N u,  e2 = b - N^T x
      e1_.head(n).noalias() = p.H * x_.head(n);
      e1_.head(n) += rho_ * x_.head(n) + gk_.head(n);
      for (Eigen::Index j = 0; j < k; ++j) {
        const Eigen::Index c = act_id_(j);
        const Scalar sg = act_side_(j) > 0 ? Scalar(1) : Scalar(-1);
        Scalar nx;
        if (c < n) {
          e1_(c) -= sg * u_(j);
          nx = sg * x_(c);
        } else {
          const auto a = p.A.row(c - n);
          e1_.head(n) -= (sg * u_(j)) * a.transpose();
          nx = sg * a.dot(x_.head(n));
        }
        bw_(j) = rhs(p, c, act_side_(j)) - nx;
      }
      // (H + rho I) dx - N du = -e1,  N^T dx = e2
      eqp(e1_, bw_, dx_, du_);
      x_.head(n) += dx_.head(n);
      u_.head(k) += du_.head(k);
    }
  }

  /// One strictly convex QP with linear term gk_ (Goldfarb-Idnani dual method).
  QpStatus dual_solve(const Problem& p, Result& res, bool warm, int& iters) {
    const Eigen::Index n = n_, m = m_;
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    // Initial working set, put into the factors without moving x: fixed variables and
    // (warm) bounds first (column swaps while Q_2 still holds unit vectors), then
    // equality rows and (warm) rows. Dependent constraints are skipped.
    bool dep_eq = false;
    auto push = [&](Eigen::Index c, int side, bool eq) {
      if (k_ >= n) return false;
      bool dep;
      project(p, c, side, dep);
      if (!dep) add(c, side, eq, Scalar(0));
      return !dep;
    };
    auto warm_side = [&](Eigen::Index c) {
      const ActiveSide as = c < n ? res.active_bounds(c) : res.active_rows(c - n);
      if (as != ActiveSide::lower && as != ActiveSide::upper) return 0;
      const int side = as == ActiveSide::lower ? 1 : -1;
      const Scalar l = c < n ? p.lb(c) : p.lA(c - n), u = c < n ? p.ub(c) : p.uA(c - n);
      if (l == u || !(std::abs(side > 0 ? l : u) < inf)) return 0;
      return side;
    };
    // Equalities have priority: if one is dependent on warm-started bounds, start over
    // with all equalities first (warm constraints then join only where independent).
    for (int pass = 0; pass < 2; ++pass) {
      const bool eq_first = pass == 1 || !warm;
      Q_.topLeftCorner(n, n).setIdentity();
      k_ = 0;
      dep_eq = false;
      bool warm_in = false;
      for (Eigen::Index i = 0; i < n; ++i)
        if (p.lb(i) == p.ub(i) && !push(i, 1, true)) dep_eq = true;
      if (!eq_first)
        for (Eigen::Index i = 0; i < n; ++i)
          if (const int side = warm_side(i)) warm_in |= push(i, side, false);
      for (Eigen::Index j = 0; j < m; ++j)
        if (p.lA(j) == p.uA(j) && row_norm_(j) > Scalar(0) && !push(n + j, 1, true)) dep_eq = true;
      if (dep_eq && warm_in) continue;
      if (eq_first && warm)
        for (Eigen::Index i = 0; i < n; ++i)
          if (const int side = warm_side(i)) push(i, side, false);
      if (warm)
        for (Eigen::Index j = 0; j < m; ++j)
          if (const int side = warm_side(n + j)) push(n + j, side, false);
      break;
    }
    // x, u: the minimizer over W (the unconstrained minimizer when W is empty)
    recompute(p, k_ > 0 ? refinements_ : 0);
    if (dep_eq) {
      // skipped equalities must hold at x, or the equalities are inconsistent
      for (Eigen::Index i = 0; i < n; ++i)
        if (p.lb(i) == p.ub(i) && std::abs(x_(i) - p.lb(i)) > feas_tol(p.lb(i))) return QpStatus::infeasible;
      for (Eigen::Index j = 0; j < m; ++j)
        if (p.lA(j) == p.uA(j) && row_norm_(j) > Scalar(0) &&
            std::abs(p.A.row(j).dot(x_.head(n)) - p.lA(j)) > feas_tol(p.lA(j)))
          return QpStatus::infeasible;
    }
    if (warm) {
      // dual feasibility: warm constraints with negative multipliers leave
      const QpStatus st = restore_dual(p, iters, Scalar(0));
      if (st != QpStatus::optimal) return st;
    }
    // main loop
    bool fresh = false;  // x, u recomputed from W since the last step
    for (;;) {
      // most violated constraint, scaled by its normal; ties -> smallest index
      Eigen::Index pc = -1;
      int pside = 0;
      Scalar worst(0);
      for (Eigen::Index i = 0; i < n; ++i) {
        const Scalar xi = x_(i);
        if (p.lb(i) == p.ub(i)) continue;
        const Scalar sl = xi - p.lb(i);
        if (sl < -feas_tol(p.lb(i)) && -sl > worst) {
          worst = -sl;
          pc = i;
          pside = 1;
        }
        const Scalar su = p.ub(i) - xi;
        if (su < -feas_tol(p.ub(i)) && -su > worst) {
          worst = -su;
          pc = i;
          pside = -1;
        }
      }
      if (m > 0) Ax_.head(m).noalias() = p.A * x_.head(n);
      for (Eigen::Index j = 0; j < m; ++j) {
        if (p.lA(j) == p.uA(j) && row_norm_(j) > Scalar(0)) continue;
        const Scalar nr = row_norm_(j) > Scalar(0) ? row_norm_(j) : Scalar(1);
        const Scalar sl = Ax_(j) - p.lA(j);
        if (sl < -feas_tol(p.lA(j)) && -sl / nr > worst) {
          worst = -sl / nr;
          pc = n + j;
          pside = 1;
        }
        const Scalar su = p.uA(j) - Ax_(j);
        if (su < -feas_tol(p.uA(j)) && -su / nr > worst) {
          worst = -su / nr;
          pc = n + j;
          pside = -1;
        }
      }
      if (pc < 0 || is_active(pc)) {
        // done, or a constraint of W drifted off (rounding): recompute x, u from W and rescan
        if (fresh) return pc < 0 ? QpStatus::optimal : QpStatus::numerical_issue;
        recompute(p, refinements_);
        const QpStatus st = restore_dual(p, iters, Scalar(1e-13));
        if (st != QpStatus::optimal) return st;
        fresh = true;
        continue;
      }
      const bool was_fresh = fresh;
      fresh = false;
      Scalar up(0);
      bool retry = false, moved = false;
      for (;;) {
        if (++iters > settings_.max_iterations) return QpStatus::max_iterations;
        bool dep;
        const Scalar d2 = step(p, pc, pside, dep);
        // partial step: largest t keeping u >= 0 on the inequalities of W
        Scalar t1 = inf;
        Eigen::Index l = -1;
        Scalar rmax(0);
        for (Eigen::Index j = 0; j < k_; ++j) rmax = std::max(rmax, Scalar(std::abs(r_(j))));
        const Scalar rtol = Scalar(1e-12) * std::max(Scalar(1), rmax);
        for (Eigen::Index j = 0; j < k_; ++j) {
          if (act_eq_(j) || !(r_(j) > rtol)) continue;
          const Scalar ratio = std::max(Scalar(0), u_(j)) / r_(j);
          if (ratio < t1 || (ratio == t1 && l >= 0 && act_id_(j) < act_id_(l))) {
            t1 = ratio;
            l = j;
          }
        }
        const Scalar s = slack(p, pc, pside);
        const Scalar t2 = dep ? inf : -s / d2;
        if (dep && l < 0) {
          // n_p = N r with r <= 0 on the inequalities: infeasible, unless the violation
          // is drift; then recompute x, u from W (dropping p's partial steps) and rescan
          if (was_fresh && !moved) return QpStatus::infeasible;
          retry = true;
          break;
        }
        moved = true;
        if (dep) {
          u_.head(k_) -= t1 * r_.head(k_);
          up += t1;
          drop(l);
          continue;
        }
        const Scalar t = t2 <= t1 ? t2 : t1;
        x_.head(n) += t * z_.head(n);
        u_.head(k_) -= t * r_.head(k_);
        up += t;
        if (t2 <= t1) {
          add(pc, pside, false, up);
          break;
        }
        drop(l);
      }
      if (retry) {
        recompute(p, refinements_);
        const QpStatus st = restore_dual(p, iters, Scalar(1e-13));
        if (st != QpStatus::optimal) return st;
        fresh = true;
      }
    }
  }

  /// Does d certify unboundedness? H d ~ 0, g^T d < 0, d a recession direction.
  template <class D>
  bool recession(const Problem& p, const D& dx) const {
    const Scalar dn = dx.norm();
    if (!(dn > Scalar(0))) return false;
    const Scalar tol = Scalar(1e-7);
    const Scalar hn = std::max(Scalar(1), p.H.template lpNorm<Eigen::Infinity>());
    for (Eigen::Index i = 0; i < n_; ++i)
      if (std::abs(p.H.row(i).dot(dx)) > tol * hn * dn) return false;
    if (!(p.g.dot(dx) < Scalar(0))) return false;
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    for (Eigen::Index i = 0; i < n_; ++i) {
      if (p.lb(i) > -inf && dx(i) < -tol * dn) return false;
      if (p.ub(i) < inf && dx(i) > tol * dn) return false;
    }
    for (Eigen::Index j = 0; j < m_; ++j) {
      const Scalar ad = p.A.row(j).dot(dx);
      const Scalar sc = tol * dn * std::max(Scalar(1), row_norm_(j));
      if (p.lA(j) > -inf && ad < -sc) return false;
      if (p.uA(j) < inf && ad > sc) return false;
    }
    return true;
  }

  QpSettings settings_{};
  PreviousActiveSetInfo info_{};
  Eigen::Index cap_n_ = -1, cap_m_ = -1;
  Eigen::Index n_ = 0, m_ = 0, k_ = 0;
  Scalar rho_ = Scalar(0);
  bool have_factor_ = false;
  bool diag_ = false;    // H (and so L) diagonal: triangular solves are O(n)
  int refinements_ = 0;  // iterative-refinement steps in recompute()
  Eigen::Index fact_n_ = -1;
  Scalar fact_rho_ = Scalar(0);
  MatL L_;
  MatNN Q_, R_, Hc_;
  VecN v_, d_, z_, r_, u_, x_, xc_, gk_, w_, bw_, e1_, dx_, du_;
  Eigen::Matrix<int, N, 1> act_id_, act_side_;
  Eigen::Matrix<bool, N, 1> act_eq_;
  // verify_guess(): state of each variable, free variables, rows of W,
  // Cholesky factor of H_FF, V = K^{-1} A_WF^T, Schur complement factor
  Eigen::Matrix<int, N, 1> fix_, free_, fixed_, wrow_;
  MatL Kf_;
  MatNN V_, S_;
  VecN dinv_;  // 1 / L_ii when H is diagonal
  VecM Ax_, row_norm_;
};

static_assert(QpSolver<PreviousActiveSetSolver<double, 13, 6>>);
static_assert(QpSolver<PreviousActiveSetSolver<double>>);

}  // namespace predik
