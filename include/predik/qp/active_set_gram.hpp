#pragma once
/// \file
/// The dual active-set method of ActiveSetSolver for a positive definite H (Goldfarb-Idnani
/// steps carried out in the space of the active constraints).
///
/// Constraints are n_c^T x >= b_c (n = +-e_i for a bound, +-a_j for a row). With
/// x0 = -H^{-1} g and the working set W, the iterate is the minimizer over W,
///   x = x0 + H^{-1} N_W u,   G_W u = b_W - N_W^T x0,   G_W = N_W^T H^{-1} N_W = C C^T,
/// with u >= 0 on the inequalities of W. A violated p is entered by the usual dual steps:
/// with g_Wp = N_W^T H^{-1} n_p, r = G_W^{-1} g_Wp and delta = g_pp - g_Wp^T r (the Schur
/// complement, > 0 unless n_p depends on W), the full step is t2 = -s_p / delta and the
/// partial step t1 = min u_j / r_j over r_j > 0; u_W -= t r, u_p += t, x is re-formed from
/// u. Nothing of size n x n is touched: H^{-1} n_c is a scaled unit vector for a bound when H
/// is diagonal (a column of the cached H^{-1} otherwise) and a cached column H^{-1} a_j for
/// a row, so a Gram entry costs O(1) between bounds and O(n) with a row, and a working-set
/// change O(k^2 + k n). See docs/qp.md.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "predik/qp/active_set_tuning.hpp"
#include "predik/qp/active_set_working_set.hpp"
#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"

namespace predik::detail {

template <class Scalar, int N, int M>
class GramDualMethod {
 public:
  using Problem = QpProblem<Scalar, N, M>;
  using Result = QpResult<Scalar, N, M>;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using VecM = Eigen::Matrix<Scalar, M, 1>;
  using MatL = Eigen::Matrix<Scalar, N, N, (N == 1) ? Eigen::ColMajor : Eigen::RowMajor>;
  using MatNN = Eigen::Matrix<Scalar, N, N>;
  using MatW = Eigen::Matrix<Scalar, N, M>;

  void reserve(Eigen::Index n, Eigen::Index m) {
    ws_.reserve(n);
    Hinv_.resize(n, n);
    Kinv_.resize(n, n);
    nzi_.resize(n);
    hinv_.resize(n);
    linv_.resize(n);
    Wc_.resize(n, m);
    wok_.resize(m);
    x0_.resize(n);
    x_.resize(n);
    g_.resize(n);
    w_.resize(n);
    r_.resize(n);
    t_.resize(n);
    Ax_.resize(m);
    live_.resize(m);
    inv_stamp_ = 0;
  }

  const VecN& x() const { return x_; }

  /// Solves p for H = L L^T (L from the caller, `diag` when H is diagonal; `stamp` changes
  /// whenever L does). Warm: the sides marked in `res` join the initial working set.
  /// `iters` counts working-set changes after the initial working set.
  QpStatus solve(const Problem& p, const MatL& L, bool diag, std::uint64_t stamp, const VecM& row_norm,
                 const Result& res, bool warm, const QpSettings& settings, int& iters) {
    namespace tn = active_set_tuning;
    const Eigen::Index n = p.num_variables(), m = p.num_rows();
    n_ = n;
    m_ = m;
    diag_ = diag;
    tol_ = Scalar(settings.tolerance);
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    dep_tol_ = std::max(Scalar(tn::gram_dependent), Scalar(1000) * std::numeric_limits<Scalar>::epsilon());
    if (inv_stamp_ != stamp) {
      inverse(L, n);
      inv_stamp_ = stamp;
    }
    for (Eigen::Index j = 0; j < m; ++j) wok_(j) = false;
    nlive_ = live_rows(p.lA, p.uA, live_);
    // x0 = -H^{-1} g
    if (diag_) {
      for (Eigen::Index i = 0; i < n; ++i) x0_(i) = -p.g(i) * hinv_(i);
    } else {
      for (Eigen::Index i = 0; i < n; ++i) {
        Scalar t = p.g(i);
        for (Eigen::Index l = 0; l < i; ++l) t -= L(i, l) * w_(l);
        w_(i) = t * linv_(i);
      }
      for (Eigen::Index i = n - 1; i >= 0; --i) {
        const Scalar xi = w_(i) * linv_(i);
        x0_(i) = -xi;
        for (Eigen::Index l = 0; l < i; ++l) w_(l) -= xi * L(i, l);
      }
    }
    // --- initial working set: equalities, then (warm) the marked bounds and rows ---
    ws_.clear();
    bool dep_eq = false;
    auto push = [&](Eigen::Index c, int side, bool eq) {
      if (ws_.size() >= n) return false;
      Scalar delta;
      if (!column(p, c, side, delta)) return false;
      ws_.append(int(c), side, eq, w_, delta, Scalar(0));
      return true;
    };
    for (Eigen::Index i = 0; i < n; ++i)
      if (p.lb(i) == p.ub(i) && !push(i, 1, true)) dep_eq = true;
    for (Eigen::Index j = 0; j < m; ++j)
      if (p.lA(j) == p.uA(j) && row_norm(j) > Scalar(0) && !push(n + j, 1, true)) dep_eq = true;
    if (warm) {
      auto warm_side = [&](Eigen::Index c) {
        const ActiveSide as = c < n ? res.active_bounds(c) : res.active_rows(c - n);
        if (as != ActiveSide::lower && as != ActiveSide::upper) return 0;
        const int side = as == ActiveSide::lower ? 1 : -1;
        const Scalar l = c < n ? p.lb(c) : p.lA(c - n), u = c < n ? p.ub(c) : p.uA(c - n);
        if (l == u || !(std::abs(side > 0 ? l : u) < inf)) return 0;
        return side;
      };
      for (Eigen::Index c = 0; c < n + m; ++c)
        if (const int side = warm_side(c)) push(c, side, false);
    }
    recompute(p, true);
    if (dep_eq) {
      // skipped equalities must hold at x, or the equalities are inconsistent
      form_ax(p);
      for (Eigen::Index i = 0; i < n; ++i)
        if (p.lb(i) == p.ub(i) && std::abs(x_(i) - p.lb(i)) > feas_tol(p.lb(i))) return QpStatus::infeasible;
      for (Eigen::Index j = 0; j < m; ++j)
        if (p.lA(j) == p.uA(j) && row_norm(j) > Scalar(0) && std::abs(Ax_(j) - p.lA(j)) > feas_tol(p.lA(j)))
          return QpStatus::infeasible;
    }
    // x, u were just computed from W (and refined): a first scan that finds nothing
    // violated ends the solve without a second recompute
    bool fresh = true;
    if (warm) {
      const int before = iters;
      const QpStatus st = restore_dual(p, iters, Scalar(0), settings.max_iterations);
      if (st != QpStatus::optimal) return st;
      fresh = iters == before;
    }
    // --- main loop ---
    for (;;) {
      // most violated constraint, scaled by its normal; ties -> smallest index
      Eigen::Index pc = -1;
      int pside = 0;
      Scalar worst(0);
      for (Eigen::Index i = 0; i < n; ++i) {
        const Scalar xi = x_(i), l = p.lb(i), u = p.ub(i);
        if (l == u) continue;
        const Scalar sl = xi - l;
        if (sl < -feas_tol(l) && -sl > worst) {
          worst = -sl;
          pc = i;
          pside = 1;
        }
        const Scalar su = u - xi;
        if (su < -feas_tol(u) && -su > worst) {
          worst = -su;
          pc = i;
          pside = -1;
        }
      }
      form_ax(p);
      for (Eigen::Index t = 0; t < nlive_; ++t) {
        const Eigen::Index j = live_(t);
        const Scalar l = p.lA(j), u = p.uA(j), nr0 = row_norm(j);
        if (l == u && nr0 > Scalar(0)) continue;
        const Scalar nr = nr0 > Scalar(0) ? nr0 : Scalar(1);
        const Scalar sl = Ax_(j) - l;
        if (sl < -feas_tol(l) && -sl / nr > worst) {
          worst = -sl / nr;
          pc = n + j;
          pside = 1;
        }
        const Scalar su = u - Ax_(j);
        if (su < -feas_tol(u) && -su / nr > worst) {
          worst = -su / nr;
          pc = n + j;
          pside = -1;
        }
      }
      if (pc < 0 || ws_.contains(pc)) {
        // done, or a constraint of W drifted off (rounding): recompute x, u from W and rescan
        if (fresh) return pc < 0 ? QpStatus::optimal : QpStatus::numerical_issue;
        recompute(p, true);
        const QpStatus st = restore_dual(p, iters, Scalar(tn::dual_drop), settings.max_iterations);
        if (st != QpStatus::optimal) return st;
        fresh = true;
        continue;
      }
      const bool was_fresh = fresh;
      fresh = false;
      Scalar up(0);  // multiplier of p while it is not yet in W
      bool moved = false, retry = false;
      for (;;) {
        if (++iters > settings.max_iterations) return QpStatus::max_iterations;
        Scalar delta;
        const Eigen::Index k = ws_.size();
        const bool indep = column(p, pc, pside, delta) && k < n;
        t_.head(k) = w_.head(k);
        ws_.backward(t_, r_);  // r = G_W^{-1} g_Wp
        Scalar rmax(0);
        for (Eigen::Index j = 0; j < k; ++j) rmax = std::max(rmax, Scalar(std::abs(r_(j))));
        const Scalar rtol = Scalar(tn::ratio_floor) * std::max(Scalar(1), rmax);
        Scalar t1 = inf;
        Eigen::Index l = -1;
        for (Eigen::Index j = 0; j < k; ++j) {
          if (ws_.equality(j) || !(r_(j) > rtol)) continue;
          const Scalar ratio = std::max(Scalar(0), ws_.lambda(j)) / r_(j);
          if (ratio < t1 || (ratio == t1 && l >= 0 && ws_.id(j) < ws_.id(l))) {
            t1 = ratio;
            l = j;
          }
        }
        const Scalar s = slack(p, pc, pside);
        const Scalar t2 = indep ? -s / delta : inf;
        if (!indep && l < 0) {
          // n_p = N_W r with r <= 0 on the inequalities: infeasible, unless the violation is
          // drift; then recompute x, u from W (dropping p's partial steps) and rescan
          if (was_fresh && !moved) return QpStatus::infeasible;
          retry = true;
          break;
        }
        moved = true;
        const Scalar t = t2 <= t1 ? t2 : t1;
        for (Eigen::Index j = 0; j < k; ++j) ws_.lambda(j) -= t * r_(j);
        up += t;
        if (t2 <= t1) {
          ws_.append(int(pc), pside, false, w_, delta, up);
          form_x(p, -1, 0, Scalar(0));
          break;
        }
        ws_.remove(l);
        form_x(p, pc, pside, up);
      }
      if (retry) {
        recompute(p, true);
        const QpStatus st = restore_dual(p, iters, Scalar(tn::dual_drop), settings.max_iterations);
        if (st != QpStatus::optimal) return st;
        fresh = true;
      }
    }
  }

  /// Writes x (for a dense H re-formed by the Cholesky solves of H x = N_W u - g), the
  /// multipliers, the working set and the objective into res.
  void write(const Problem& p, const MatL& L, Result& res) {
    const Eigen::Index n = n_, m = m_;
    if (!diag_) {
      for (Eigen::Index i = 0; i < n; ++i) t_(i) = -p.g(i);
      for (Eigen::Index i = 0; i < ws_.size(); ++i) {
        const Eigen::Index c = ws_.id(i);
        const Scalar lam = ws_.side(i) > 0 ? ws_.lambda(i) : -ws_.lambda(i);
        if (c < n)
          t_(c) += lam;
        else
          for (Eigen::Index a = 0; a < n; ++a) t_(a) += lam * p.A(c - n, a);
      }
      for (Eigen::Index i = 0; i < n; ++i) {
        Scalar t = t_(i);
        for (Eigen::Index l = 0; l < i; ++l) t -= L(i, l) * w_(l);
        w_(i) = t * linv_(i);
      }
      for (Eigen::Index i = n - 1; i >= 0; --i) {
        const Scalar xi = w_(i) * linv_(i);
        x_(i) = xi;
        for (Eigen::Index l = 0; l < i; ++l) w_(l) -= xi * L(i, l);
      }
    }
    res.x = x_.head(n);
    res.y_bounds.setZero();
    res.y_rows.setZero();
    res.active_bounds.setConstant(ActiveSide::inactive);
    res.active_rows.setConstant(ActiveSide::inactive);
    for (Eigen::Index i = 0; i < ws_.size(); ++i) {
      const Eigen::Index c = ws_.id(i);
      const int side = ws_.side(i);
      // stationarity: H x + g + y_bounds + A^T y_rows = 0, y < 0 at lower, > 0 at upper
      const Scalar y = side > 0 ? -ws_.lambda(i) : ws_.lambda(i);
      const ActiveSide as = ws_.equality(i) ? ActiveSide::equality : (side > 0 ? ActiveSide::lower : ActiveSide::upper);
      if (c < n) {
        res.y_bounds(c) = y;
        res.active_bounds(c) = as;
      } else {
        res.y_rows(c - n) = y;
        res.active_rows(c - n) = as;
      }
    }
    for (Eigen::Index i = 0; i < n; ++i)
      if (p.lb(i) == p.ub(i)) res.active_bounds(i) = ActiveSide::equality;
    for (Eigen::Index j = 0; j < m; ++j)
      if (p.lA(j) == p.uA(j)) res.active_rows(j) = ActiveSide::equality;
    Scalar obj(0);
    if (diag_) {
      for (Eigen::Index i = 0; i < n; ++i) obj += (Scalar(0.5) * p.H(i, i) * x_(i) + p.g(i)) * x_(i);
    } else {
      t_.head(n).noalias() = p.H * x_.head(n);
      obj = Scalar(0.5) * x_.head(n).dot(t_.head(n)) + p.g.dot(x_.head(n));
    }
    res.objective = obj;
  }

 private:
  /// hinv_ = 1 / H_ii (diagonal H) or Hinv_ = L^{-T} L^{-1} (dense H, once per factor).
  void inverse(const MatL& L, Eigen::Index n) {
    if (diag_) {
      for (Eigen::Index i = 0; i < n; ++i) hinv_(i) = Scalar(1) / (L(i, i) * L(i, i));
      return;
    }
    // K = L^{-1} by rows (row i of K: -(1 / L_ii) sum_(l < i) L_il K_l, off the diagonal), then
    // H^{-1} = K^T K as the sum over i of the outer products of row i of K with itself; both as
    // axpys over contiguous rows of K and columns of Hinv_, which vectorize (a product of a row of L
    // with a column of K, one dot product per entry, is a chain of dependent additions per entry)
    for (Eigen::Index i = 0; i < n; ++i) linv_(i) = Scalar(1) / L(i, i);
    Scalar* const kd = Kinv_.data();
    const Eigen::Index ld = Kinv_.outerStride();
    for (Eigen::Index i = 0; i < n; ++i) {
      Scalar* const ki = kd + i * ld;
      for (Eigen::Index c = 0; c < i; ++c) ki[c] = Scalar(0);
      for (Eigen::Index l = 0; l < i; ++l) {
        const Scalar a = L(i, l);
        if (a == Scalar(0)) continue;
        const Scalar* const kl = kd + l * ld;
        for (Eigen::Index c = 0; c <= l; ++c) ki[c] += a * kl[c];
      }
      const Scalar d = linv_(i);
      for (Eigen::Index c = 0; c < i; ++c) ki[c] *= -d;
      ki[i] = d;
    }
    Hinv_.topLeftCorner(n, n).setZero();
    Scalar* const hd = Hinv_.data();
    const Eigen::Index hl = Hinv_.outerStride();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar* const ki = kd + i * ld;
      for (Eigen::Index a = 0; a <= i; ++a) {
        const Scalar v = ki[a];
        if (v == Scalar(0)) continue;
        Scalar* const ha = hd + a * hl;  // column a, rows 0..a
        for (Eigen::Index r = 0; r <= a; ++r) ha[r] += v * ki[r];
      }
    }
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = a + 1; b < n; ++b) Hinv_(b, a) = Hinv_(a, b);
  }

  /// H^{-1} a_j (cached per solve).
  const Scalar* wcol(const Problem& p, Eigen::Index j) {
    Scalar* w = &Wc_(0, j);
    if (!wok_(j)) {
      const Eigen::Index n = n_;
      if (diag_) {
        for (Eigen::Index i = 0; i < n; ++i) w[i] = p.A(j, i) * hinv_(i);
      } else {
        // a sparse row (the limit rows of a B-spline: one or two nonzeros among n) as a few axpys of
        // columns of H^{-1}, a dense one as the product
        Eigen::Map<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> wm(w, n);
        Eigen::Index nz = 0;
        for (Eigen::Index i = 0; i < n; ++i) {
          nzi_(nz) = int(i);
          nz += p.A(j, i) != Scalar(0) ? 1 : 0;
        }
        if (4 * nz <= n) {
          wm.setZero();
          for (Eigen::Index t = 0; t < nz; ++t) wm += p.A(j, nzi_(t)) * Hinv_.col(nzi_(t)).head(n);
        } else {
          wm.noalias() = Hinv_.topLeftCorner(n, n) * p.A.row(j).transpose();
        }
      }
      wok_(j) = true;
    }
    return w;
  }

  /// n_c^T H^{-1} n_d for the unsigned normals (e_i or a_j).
  Scalar gram(const Problem& p, Eigen::Index c, Eigen::Index d) {
    const Eigen::Index n = n_;
    if (c < n && d < n) {
      if (diag_) return c == d ? hinv_(c) : Scalar(0);
      return Hinv_(c, d);
    }
    if (diag_) {  // a row and a bound: a_j(i) / H_ii, no column of H^{-1} needed
      if (c < n) return p.A(d - n, c) * hinv_(c);
      if (d < n) return p.A(c - n, d) * hinv_(d);
    }
    if (c < n) return wcol(p, d - n)[c];
    if (d < n) return wcol(p, c - n)[d];
    return p.A.row(c - n).dot(cmap(wcol(p, d - n)));
  }

  /// w_ = C^{-1} g_Wc and delta = g_cc - |w|^2 for constraint (c, side); false when c
  /// depends on W (delta <= dep_tol g_cc).
  bool column(const Problem& p, Eigen::Index c, int side, Scalar& delta) {
    const Eigen::Index k = ws_.size();
    for (Eigen::Index i = 0; i < k; ++i) g_(i) = (ws_.side(i) == side ? Scalar(1) : Scalar(-1)) * gram(p, ws_.id(i), c);
    ws_.forward(g_, w_);
    const Scalar gcc = gram(p, c, c);
    Scalar ww(0);
    for (Eigen::Index i = 0; i < k; ++i) ww += w_(i) * w_(i);
    delta = gcc - ww;
    return gcc > Scalar(0) && delta > dep_tol_ * gcc;
  }

  /// unsigned n_c^T v
  Scalar dot_normal(const Problem& p, Eigen::Index c, const VecN& v) const {
    if (c < n_) return v(c);
    return p.A.row(c - n_).dot(v.head(n_));
  }

  /// an n-vector of the workspace (a column of H^{-1} A^T) as an Eigen expression
  Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> cmap(const Scalar* w) const {
    return Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>(w, n_);
  }

  /// x = x0 + H^{-1} (N_W u + [extra] u_e n_e)
  void form_x(const Problem& p, Eigen::Index extra, int eside, Scalar ue) {
    const Eigen::Index n = n_;
    Scalar* x = x_.data();
    for (Eigen::Index i = 0; i < n; ++i) x[i] = x0_(i);
    // plain axpys for small n (the IK's one-step QPs), where a vectorized segment's set-up
    // dominates; vectorized otherwise
    auto axpy = [this, x, n](Scalar lam, const Scalar* v) {
      if (n > active_set_tuning::short_axpy)
        x_.head(n) += lam * cmap(v);
      else
        for (Eigen::Index i = 0; i < n; ++i) x[i] += lam * v[i];
    };
    auto add = [&](Eigen::Index c, Scalar lam) {
      if (lam == Scalar(0)) return;
      if (c < n) {
        if (diag_)
          x[c] += lam * hinv_(c);
        else
          axpy(lam, &Hinv_(0, c));
      } else {
        axpy(lam, wcol(p, c - n));
      }
    };
    for (Eigen::Index i = 0; i < ws_.size(); ++i) add(ws_.id(i), ws_.side(i) > 0 ? ws_.lambda(i) : -ws_.lambda(i));
    if (extra >= 0) add(extra, eside > 0 ? ue : -ue);
  }

  /// u = G_W^{-1} (b_W - N_W^T x0), x from u; with `refine`, one step of iterative
  /// refinement on the residual b_W - N_W^T x.
  void recompute(const Problem& p, bool refine) {
    const Eigen::Index k = ws_.size();
    for (Eigen::Index i = 0; i < k; ++i) {
      const Eigen::Index c = ws_.id(i);
      const int side = ws_.side(i);
      g_(i) = rhs(p, c, side) - Scalar(side) * dot_normal(p, c, x0_);
    }
    ws_.forward(g_, w_);
    ws_.backward(w_, ws_.lambda);
    form_x(p, -1, 0, Scalar(0));
    if (!refine || k == 0) return;
    Scalar emax(0), bmax(1);
    for (Eigen::Index i = 0; i < k; ++i) {
      const Eigen::Index c = ws_.id(i);
      const int side = ws_.side(i);
      const Scalar b = rhs(p, c, side);
      g_(i) = b - Scalar(side) * dot_normal(p, c, x_);
      emax = std::max(emax, Scalar(std::abs(g_(i))));
      bmax = std::max(bmax, Scalar(std::abs(b)));
    }
    // residual at rounding level: nothing to refine
    if (emax <= Scalar(4) * std::numeric_limits<Scalar>::epsilon() * bmax) return;
    ws_.forward(g_, w_);
    ws_.backward(w_, r_);
    for (Eigen::Index i = 0; i < k; ++i) ws_.lambda(i) += r_(i);
    form_x(p, -1, 0, Scalar(0));
  }

  /// Drops inequalities of W with u < -tol (most negative first), recomputing x, u.
  QpStatus restore_dual(const Problem& p, int& iters, Scalar rel_tol, int max_iterations) {
    for (;;) {
      const Eigen::Index k = ws_.size();
      Scalar umax(0);
      for (Eigen::Index j = 0; j < k; ++j) umax = std::max(umax, Scalar(std::abs(ws_.lambda(j))));
      const Scalar tol = rel_tol * (Scalar(1) + umax);
      Eigen::Index jmin = -1;
      Scalar umin = -tol;
      for (Eigen::Index j = 0; j < k; ++j)
        if (!ws_.equality(j) && ws_.lambda(j) < umin) {
          umin = ws_.lambda(j);
          jmin = j;
        }
      if (jmin < 0) return QpStatus::optimal;
      ws_.remove(jmin);
      ++iters;
      recompute(p, false);
      if (iters > max_iterations) return QpStatus::max_iterations;
    }
  }

  /// A x on the rows with a finite side (all of A in one product when every row has one).
  void form_ax(const Problem& p) {
    if (nlive_ == m_) {
      if (m_ > 0) Ax_.head(m_).noalias() = p.A * x_.head(n_);
      return;
    }
    for (Eigen::Index t = 0; t < nlive_; ++t) Ax_(live_(t)) = p.A.row(live_(t)).dot(x_.head(n_));
  }

  Scalar rhs(const Problem& p, Eigen::Index c, int side) const {
    return c < n_ ? (side > 0 ? p.lb(c) : -p.ub(c)) : (side > 0 ? p.lA(c - n_) : -p.uA(c - n_));
  }

  Scalar slack(const Problem& p, Eigen::Index c, int side) const {
    if (c < n_) return side > 0 ? x_(c) - p.lb(c) : p.ub(c) - x_(c);
    const Scalar ax = dot_normal(p, c, x_);
    return side > 0 ? ax - p.lA(c - n_) : p.uA(c - n_) - ax;
  }

  Scalar feas_tol(Scalar b) const {
    const Scalar ab = std::abs(b);
    return tol_ * (Scalar(1) + (ab < Scalar(1e15) ? ab : Scalar(0)));
  }

  GramWorkingSet<Scalar, N> ws_;
  MatNN Hinv_;
  MatL Kinv_;                                  // L^{-1} (dense H; row-major), on the way to Hinv_
  Eigen::Matrix<int, N, 1> nzi_;               // the nonzero entries of a row of A (wcol)
  VecN hinv_, linv_, x0_, x_, g_, w_, r_, t_;  // linv_ = 1 / L_ii (dense H)
  MatW Wc_;
  Eigen::Matrix<bool, M, 1> wok_;
  VecM Ax_;
  Eigen::Matrix<int, M, 1> live_;  // rows with a finite side (live_rows), nlive_ of them
  Eigen::Index nlive_ = 0;
  Eigen::Index n_ = 0, m_ = 0;
  bool diag_ = false;
  Scalar tol_ = Scalar(1e-9), dep_tol_ = Scalar(1e-12);
  std::uint64_t inv_stamp_ = 0;
};

}  // namespace predik::detail
