#pragma once
/// \file
/// The Q R form of the dual active-set method (Goldfarb-Idnani): the normals of the working
/// set in the metric of H, L^{-1} N_W = Q [R; 0] with Q orthogonal (n x n) and R upper
/// triangular, updated by Givens rotations (O(n^2) per working-set change). No Gram matrix is
/// formed, so no conditioning is squared: ActiveSetSolver uses it on the proximal path (a
/// singular H, H + rho I with a condition number up to ~1e14) and to decide every
/// positive-definite problem on which the Gram method (active_set_gram.hpp) does not end
/// optimal (infeasible, a numerical issue, the iteration limit). Also the proximal-point
/// outer loop and the unboundedness certificate. See docs/qp.md.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "predik/qp/active_set_factor.hpp"
#include "predik/qp/active_set_tuning.hpp"
#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"

namespace predik::detail {

namespace tn = active_set_tuning;

template <class Scalar, int N, int M>
class QrDualMethod {
 public:
  using Problem = QpProblem<Scalar, N, M>;
  using Result = QpResult<Scalar, N, M>;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using VecM = Eigen::Matrix<Scalar, M, 1>;
  using MatNN = Eigen::Matrix<Scalar, N, N>;

  void reserve(Eigen::Index nn, Eigen::Index mm) {
    Q_.resize(nn, nn);
    R_.resize(nn, nn);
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
    Ax_.resize(mm);
  }

  /// Solves p with the factor f of H (+ rho I): one dual solve when f.rho == 0, proximal
  /// outer iterations otherwise. Writes res (the working set and multipliers only when
  /// optimal; x and the objective always). `iters` accumulates working-set changes,
  /// `outer` is set to the number of proximal passes.
  QpStatus solve(const Problem& p, const HessianFactor<Scalar, N>& f, const VecM& row_norm, const QpSettings& s,
                 Result& res, bool warm, int& iters, int& outer) {
    f_ = &f;
    set_ = &s;
    rn_ = &row_norm;
    const Eigen::Index n = p.num_variables();
    n_ = n;
    m_ = p.num_rows();
    QpStatus st;
    if (f.rho == Scalar(0)) {
      gk_.head(n) = p.g;
      st = dual_solve(p, res, warm, iters);
      outer = 1;
    } else {
      if (warm && res.x.allFinite())
        xc_.head(n) = res.x;
      else
        xc_.head(n).setZero();
      bool inner_warm = warm;
      Scalar prev_step = std::numeric_limits<Scalar>::infinity();
      int slow = 0;
      st = QpStatus::max_iterations;
      const Scalar gscale = std::max(Scalar(1), p.g.template lpNorm<Eigen::Infinity>());
      for (int pass = 0; pass < tn::proximal_max_passes; ++pass) {
        outer = pass + 1;
        gk_.head(n) = p.g - f.rho * xc_.head(n);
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
        if (f.rho * step <= Scalar(tn::proximal_stationarity) * s.tolerance * gscale &&
            step <= Scalar(tn::proximal_step) * xs) {
          st = QpStatus::optimal;
          break;
        }
        if (step > Scalar(tn::proximal_slow) * prev_step)
          ++slow;
        else
          slow = 0;
        prev_step = step;
        if ((slow >= tn::proximal_slow_count && recession(p, v_.head(n))) || !(xs < Scalar(tn::unbounded_x))) {
          st = QpStatus::unbounded_or_nonconvex;
          break;
        }
        if (iters > s.max_iterations) {
          st = QpStatus::max_iterations;
          break;
        }
      }
    }
    res.x = x_.head(n);
    if (st == QpStatus::optimal) store_working_set(p, res);
    res.objective = objective(p);
    res.status = st;
    return st;
  }

 private:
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
      if (f_->diag) {
        d_.head(n).noalias() = (sgn / f_->L(c, c)) * Q_.row(c).head(n).transpose();
      } else {
        w_.head(n).setZero();
        w_(c) = sgn;
        f_->lsolve(w_, v_, c);
        d_.head(n).noalias() = Q_.block(c, 0, n - c, n).transpose() * v_.segment(c, n - c);
      }
    } else {
      const auto a = p.A.row(c - n);
      if (sgn > 0)
        f_->lsolve(a, v_);
      else {
        w_.head(n) = -a.transpose();
        f_->lsolve(w_, v_);
      }
      d_.head(n).noalias() = Q_.topLeftCorner(n, n).transpose() * v_.head(n);
    }
    const Scalar d2 = d_.segment(k, n - k).squaredNorm();
    const Scalar dall = d2 + d_.head(k).squaredNorm();
    dep = !(d2 > Scalar(tn::qr_dependent) * dall) || dall == Scalar(0);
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
      f_->ltsolve(w_, z_);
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
    return Scalar(set_->tolerance) * (Scalar(1) + (ab < Scalar(1e15) ? ab : Scalar(0)));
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
      if (iters > set_->max_iterations) return QpStatus::max_iterations;
    }
  }

  /// Solves the KKT system of W with the factors:  (H + rho I) xo - N_W uo = -gl,
  /// N_W^T xo = bw.  With gh = L^{-1} gl and w = R^{-T} bw:
  /// L^T xo = Q [w; -Q_2^T gh],  uo = R^{-1} (w + Q_1^T gh).  O(n^2).
  void eqp(const VecN& gl, const VecN& bw, VecN& xo, VecN& uo) {
    const Eigen::Index n = n_, k = k_;
    f_->lsolve(gl, v_);
    d_.head(n).noalias() = Q_.topLeftCorner(n, n).transpose() * v_.head(n);
    for (Eigen::Index i = 0; i < k; ++i) r_(i) = (bw(i) - R_.col(i).head(i).dot(r_.head(i))) / R_(i, i);
    z_.head(k) = r_.head(k);
    z_.segment(k, n - k) = -d_.segment(k, n - k);
    w_.head(n).noalias() = Q_.topLeftCorner(n, n) * z_.head(n);
    f_->ltsolve(w_, xo);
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
      e1_.head(n) += f_->rho * x_.head(n) + gk_.head(n);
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
        if (p.lA(j) == p.uA(j) && row_norm(j) > Scalar(0) && !push(n + j, 1, true)) dep_eq = true;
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
    recompute(p, k_ > 0 ? f_->refinements : 0);
    if (dep_eq) {
      // skipped equalities must hold at x, or the equalities are inconsistent
      for (Eigen::Index i = 0; i < n; ++i)
        if (p.lb(i) == p.ub(i) && std::abs(x_(i) - p.lb(i)) > feas_tol(p.lb(i))) return QpStatus::infeasible;
      for (Eigen::Index j = 0; j < m; ++j)
        if (p.lA(j) == p.uA(j) && row_norm(j) > Scalar(0) &&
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
        if (p.lA(j) == p.uA(j) && row_norm(j) > Scalar(0)) continue;
        const Scalar nr = row_norm(j) > Scalar(0) ? row_norm(j) : Scalar(1);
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
        recompute(p, f_->refinements);
        const QpStatus st = restore_dual(p, iters, Scalar(tn::dual_drop));
        if (st != QpStatus::optimal) return st;
        fresh = true;
        continue;
      }
      const bool was_fresh = fresh;
      fresh = false;
      Scalar up(0);
      bool retry = false, moved = false;
      for (;;) {
        if (++iters > set_->max_iterations) return QpStatus::max_iterations;
        bool dep;
        const Scalar d2 = step(p, pc, pside, dep);
        // partial step: largest t keeping u >= 0 on the inequalities of W
        Scalar t1 = inf;
        Eigen::Index l = -1;
        Scalar rmax(0);
        for (Eigen::Index j = 0; j < k_; ++j) rmax = std::max(rmax, Scalar(std::abs(r_(j))));
        const Scalar rtol = Scalar(tn::ratio_floor) * std::max(Scalar(1), rmax);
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
        recompute(p, f_->refinements);
        const QpStatus st = restore_dual(p, iters, Scalar(tn::dual_drop));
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
    const Scalar tol = Scalar(tn::recession);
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
      const Scalar sc = tol * dn * std::max(Scalar(1), row_norm(j));
      if (p.lA(j) > -inf && ad < -sc) return false;
      if (p.uA(j) < inf && ad > sc) return false;
    }
    return true;
  }

  Scalar row_norm(Eigen::Index j) const { return (*rn_)(j); }

  const HessianFactor<Scalar, N>* f_ = nullptr;
  const QpSettings* set_ = nullptr;
  const VecM* rn_ = nullptr;
  Eigen::Index n_ = 0, m_ = 0, k_ = 0;
  MatNN Q_, R_;
  VecN v_, d_, z_, r_, u_, x_, xc_, gk_, w_, bw_, e1_, dx_, du_;
  Eigen::Matrix<int, N, 1> act_id_, act_side_;
  Eigen::Matrix<bool, N, 1> act_eq_;
  VecM Ax_;
};

}  // namespace predik::detail
