#pragma once
/// \file
/// The warm-start fast path of ActiveSetSolver ("guess and verify"): the previous working
/// set is solved directly as an equality-constrained QP over the free variables (the bounds
/// of W fix theirs), with a Schur complement on its rows, and accepted only when the KKT
/// conditions hold. See docs/qp.md.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "predik/qp/active_set_factor.hpp"
#include "predik/qp/active_set_tuning.hpp"
#include "predik/qp/active_set_working_set.hpp"
#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"

#if (defined(__GNUC__) || defined(__clang__)) && defined(__AVX2__) && defined(__FMA__) && !defined(PREDIK_NO_SIMD)
#define PREDIK_QP_AVX2 1
#include <immintrin.h>
#else
#define PREDIK_QP_AVX2 0
#endif

namespace predik::detail {

namespace tn = active_set_tuning;

/// How a constraint with sides l <= . <= u enters the guessed working set from the
/// previous result's side `as`: 2 an equality (l == u), 1 its lower side, -1 its
/// upper side, 0 not (inactive, or the side is infinite).
template <class Scalar>
inline int working_side(ActiveSide as, Scalar l, Scalar u) {
  if (l == u) return 2;
  if (as == ActiveSide::lower && l > -std::numeric_limits<Scalar>::infinity()) return 1;
  if (as == ActiveSide::upper && u < std::numeric_limits<Scalar>::infinity()) return -1;
  return 0;
}

template <class Scalar, int N, int M>
class WarmGuess {
 public:
  using Problem = QpProblem<Scalar, N, M>;
  using Result = QpResult<Scalar, N, M>;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using MatNN = Eigen::Matrix<Scalar, N, N>;
  /// Rows of padding after the n rows of S_ and the n entries of r_ (schur: whole packets of four).
  static constexpr int kPad = 4;
  static constexpr int NP = N == Eigen::Dynamic ? Eigen::Dynamic : N + kPad;
  using VecP = Eigen::Matrix<Scalar, NP, 1>;
  using MatP = Eigen::Matrix<Scalar, NP, N>;
  using MatL = Eigen::Matrix<Scalar, N, N, (N == 1) ? Eigen::ColMajor : Eigen::RowMajor>;
  /// The rows of A are contiguous (every shape but a single variable): the diagonal path reads them in place.
  static constexpr bool kRowMajorA = bool(Problem::MatrixMN::IsRowMajor);

  void reserve(Eigen::Index nn, Eigen::Index mm) {
    ax_.resize(mm);
    live_.resize(mm);
    dm_.resize(nn);
    fm_.resize(nn);
    x_.resize(nn);
    d_.resize(nn);
    v_.resize(nn);
    r_.setZero(nn + kPad);
    z_.resize(nn);
    bw_.resize(nn);
    e1_.resize(nn);
    dx_.resize(nn);
    w_.resize(nn);
    kinv_.resize(nn);
    sd_.resize(nn);
    sinv_.resize(nn);
    sd0_.resize(nn);
    act_side_.resize(nn);
    fix_.resize(nn);
    free_.resize(nn);
    fixed_.resize(nn);
    wrow_.resize(nn);
    Kf_.resize(nn, nn);
    V_.resize(nn, nn);
    S_.setZero(nn + kPad, nn);
  }

  /// Warm-start fast path ("guess and verify"). Takes the working set W of `res`
  /// (plus every equality of p), fixes the variables of its bounds, and solves the
  /// equality-constrained QP of W over the free variables F directly:
  ///   H_FF x_F + A_WF^T y = c := -(g_F + H_FB x_B),   A_WF x_F = e := t_W - A_WB x_B,
  /// with H_FF = K K^T (Cholesky; K = the diagonal of L when H is diagonal),
  /// V = K^{-1} A_WF^T, the Schur complement S = V^T V = C D C^T (unit lower C),
  ///   S y = V^T K^{-1} c - e,   K^T x_F = K^{-1} c - V y,
  /// and the bound multipliers from stationarity, y_B = -(H x + g + A^T y)_B.
  /// The point is accepted only if it satisfies the KKT conditions: every bound and
  /// row feasible (feas_tol), the sides of W held, the multipliers of the
  /// inequalities of W of the right sign, and the stationarity residual on F
  /// small; H is positive definite here (rho == 0), so KKT means optimal. Then
  /// res is written (0 iterations) and true returned; otherwise false and nothing
  /// of res is changed (the dual method then starts from the same working set).
  /// O(n m + |W|^2 n) for diagonal H (on full-length, masked vectors: vectorized, no gather),
  /// plus O(|F|^3) for the Cholesky of H_FF otherwise.
  bool verify(const Problem& p, const HessianFactor<Scalar, N>& hf, const QpSettings& s, Result& res) {
    tol_ = Scalar(s.tolerance);
    point_ = false;
    n_ = p.num_variables();
    m_ = p.num_rows();
    using std::abs;
    using std::sqrt;
    const Eigen::Index n = n_, m = m_;
    // --- W: fixed variables (fix_: 0 free, 1 lower, -1 upper, 2 equality) and rows ---
    Eigen::Index f = 0, nb = 0;
    const bool dpath = kRowMajorA && hf.diag;  // verify_diagonal: its masks dm_ and fm_ here too
    if (no_bound_in_w(p, res)) {
      // every variable free (the common warm IK step): the masks in whole-vector copies
      f = n;
      fix_.head(n).setZero();
      x_.head(n).setZero();
      if (dpath) {
        dm_.head(n) = hf.hinv.head(n);
        fm_.head(n).setOnes();
      } else {
        for (Eigen::Index i = 0; i < n; ++i) free_(i) = int(i);
      }
    } else {
      classify_bounds(p, hf, res, dpath, f, nb);
    }
    // rows of W: act_side_ holds 1 (lower), -1 (upper), 2 (equality) for wrow_
    Eigen::Index kr = 0;
    for (Eigen::Index j = 0; j < m; ++j) {
      const Scalar l = p.lA(j), u = p.uA(j);
      const int st = working_side(res.active_rows(j), l, u);
      if (st == 0) continue;
      // more rows than free variables: dependent, left to the dual method (a zero
      // row is caught below by the pivot test of the Schur complement)
      if (kr >= f) return false;
      wrow_(kr) = int(j);
      act_side_(kr) = st;
      bw_(kr) = st == -1 ? u : l;  // t_j
      ++kr;
    }
    kr_ = kr;
    if constexpr (kRowMajorA) {
      if (hf.diag) return verify_diagonal(p, hf, res, nb, kr);
    }
    if (hf.diag) {
      solve_diagonal(p, hf, nb, kr);
    } else if (!solve_dense(p, hf, f, nb, kr)) {
      return false;
    }
    if (!schur(kr)) return false;
    point_ = true;  // x_ below is the minimizer over W
    if (hf.diag) {
      // x_F = K^{-T} (v - V y) with K^{-1} = diag(dm): x_ is zero on F, dm zero on B
      z_.head(n) = v_.head(n);
      if (kr > 0) z_.head(n).noalias() -= V_.topLeftCorner(n, kr) * r_.head(kr);
      x_.head(n) += z_.head(n).cwiseProduct(dm_.head(n));
    } else {
      for (Eigen::Index a = 0; a < f; ++a) z_(a) = v_(a);
      for (Eigen::Index r = 0; r < kr; ++r) {
        const Scalar yr = r_(r);
        for (Eigen::Index a = 0; a < f; ++a) z_(a) -= V_(a, r) * yr;
      }
      const MatL& K = k_is_l_ ? hf.L : Kf_;
      const VecN& kinv = k_is_l_ ? hf.dinv : kinv_;
      for (Eigen::Index a = f - 1; a >= 0; --a) {
        Scalar t = z_(a);
        for (Eigen::Index b = a + 1; b < f; ++b) t -= K(b, a) * z_(b);
        z_(a) = t * kinv(a);
        x_(free_(a)) = z_(a);
      }
    }
    // --- verify: finite, primal feasibility of every bound and row, W held ---
    // (x * 0 is 0 for finite x, NaN otherwise)
    if (!((x_.head(n).array() * Scalar(0)).sum() + (r_.head(kr).array() * Scalar(0)).sum() == Scalar(0))) return false;
    // every variable (a fixed one sits exactly on its bound): branch-free, so it vectorizes
    bool off = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar xi = x_(i), l = p.lb(i), u = p.ub(i);
      off |= bool(int(xi - l < -feas_tol(l)) | int(u - xi < -feas_tol(u)));
    }
    if (off) return false;
    if (m > 0 && !rows_hold(p, kr)) return false;
    // --- stationarity: w = H x + g + A_W^T y (in w_; A_W^T y in e1_, H x in dx_);
    //     y_B = -w_B, the residual is w_F ---
    stationarity(p, hf, kr);
    const Scalar hx = n > 0 ? Scalar(dx_.head(n).cwiseAbs().maxCoeff()) : Scalar(0);
    const Scalar gm = n > 0 ? Scalar(p.g.cwiseAbs().maxCoeff()) : Scalar(0);
    const Scalar aty = n > 0 ? Scalar(e1_.head(n).cwiseAbs().maxCoeff()) : Scalar(0);
    const Scalar sc = Scalar(1) + std::max({hx, gm, aty});
    Scalar res_f(0);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar wi = fix_(i) == 0 ? Scalar(abs(w_(i))) : Scalar(0);
      res_f = wi > res_f ? wi : res_f;
    }
    if (!(res_f <= Scalar(tn::guess_stationarity) * tol_ * sc)) return false;
    // --- dual feasibility: u >= 0 on the inequalities of W (y < 0 at lower, > 0 at upper) ---
    Scalar umax(0);
    for (Eigen::Index b = 0; b < nb; ++b) umax = std::max(umax, Scalar(abs(w_(fixed_(b)))));
    for (Eigen::Index r = 0; r < kr; ++r) umax = std::max(umax, Scalar(abs(r_(r))));
    const Scalar utol = Scalar(tn::guess_sign) * (Scalar(1) + umax);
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

  /// Cold start ("clip and verify"): the working set of the equalities alone is verified
  /// first (the equality-constrained minimizer is optimal when it violates nothing); then, in
  /// the manner of block principal pivoting, the sides the last minimizer violates join W and
  /// the inequalities of W whose multipliers have the wrong sign leave it, and that working
  /// set is verified (at most cold_guess_rounds working sets). True when one satisfies KKT
  /// (res written as by verify); otherwise false with every side of res inactive (the dual
  /// method then starts cold). Costs at most cold_guess_rounds verify passes and products A x.
  bool cold(const Problem& p, const HessianFactor<Scalar, N>& hf, const QpSettings& s, Result& res) {
    res.active_bounds.setConstant(ActiveSide::inactive);
    res.active_rows.setConstant(ActiveSide::inactive);
    // the working sets of the last two rounds: an exchange that returns to one of them cycles
    std::uint64_t seen[2] = {signature(res), signature(res)};
    for (int round = 0; round < tn::cold_guess_rounds; ++round) {
      if (verify(p, hf, s, res)) return true;
      if (!point_) break;
      // with a dense H every later working set factors its H_FF anew (O(|F|^3)): small n only
      if (!hf.diag && n_ > Eigen::Index(tn::cold_guess_dense_n)) break;
      // block pivoting: the violated sides join W and the sides of W with a multiplier of the
      // wrong sign leave it, in one exchange
      const bool added = add_violated(p, res);
      const bool dropped = drop_wrong_sign(p, hf, res);
      if (!added && !dropped) break;
      const std::uint64_t sig = signature(res);
      if (sig == seen[0] || sig == seen[1]) break;
      seen[round & 1] = sig;
    }
    res.active_bounds.setConstant(ActiveSide::inactive);
    res.active_rows.setConstant(ActiveSide::inactive);
    return false;
  }

 private:
  /// No variable is fixed by W: every bound side of res inactive and no lb_i == ub_i (u - l > 0 for
  /// valid sides; an exact difference, zero only for equal finite values). Reads the sides eight at a time.
  static bool no_bound_in_w(const Problem& p, const Result& res) {
    const Eigen::Index n = p.num_variables();
    if (n == 0) return true;
    const unsigned char* sides = reinterpret_cast<const unsigned char*>(res.active_bounds.data());
    std::uint64_t any = 0;
    Eigen::Index i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, sides + i, 8);
      any |= w;
    }
    for (; i < n; ++i) any |= sides[i];
    return any == 0 && (p.ub - p.lb).minCoeff() > Scalar(0);
  }

  /// The bounds of W, one variable at a time: fix_ (0 free, 1 lower, -1 upper, 2 equality), the
  /// free and fixed lists, x_ on the fixed variables (zero on the free ones) and, for the diagonal
  /// path (dpath), its masks dm_ and fm_.
  void classify_bounds(const Problem& p, const HessianFactor<Scalar, N>& hf, const Result& res, bool dpath,
                       Eigen::Index& f, Eigen::Index& nb) {
    for (Eigen::Index i = 0; i < n_; ++i) {
      const Scalar l = p.lb(i), u = p.ub(i);
      const int st = working_side(res.active_bounds(i), l, u);
      fix_(i) = st;
      if (st == 0) {
        free_(f++) = int(i);
        x_(i) = Scalar(0);
      } else {
        fixed_(nb++) = int(i);
        x_(i) = st == -1 ? u : l;
      }
      if (dpath) {
        dm_(i) = st == 0 ? hf.hinv(i) : Scalar(0);
        fm_(i) = st == 0 ? Scalar(1) : Scalar(0);
      }
    }
  }

  /// A hash of the working set marked in res (FNV-1a over the active sides).
  static std::uint64_t signature(const Result& res) {
    std::uint64_t h = 14695981039346656037ull;
    auto mix = [&h](std::uint64_t v) {
      h ^= v;
      h *= 1099511628211ull;
    };
    for (Eigen::Index i = 0; i < res.active_bounds.size(); ++i)
      if (res.active_bounds(i) != ActiveSide::inactive) mix(std::uint64_t(i) * 4 + std::uint64_t(res.active_bounds(i)));
    for (Eigen::Index j = 0; j < res.active_rows.size(); ++j)
      if (res.active_rows(j) != ActiveSide::inactive)
        mix((std::uint64_t(j) * 4 + std::uint64_t(res.active_rows(j))) ^ 0x9e3779b97f4a7c15ull);
    return h;
  }

  /// Marks inactive in res the inequality sides of the last W whose multiplier at its minimizer has
  /// the wrong sign (as verify's test); false when none.
  bool drop_wrong_sign(const Problem& p, const HessianFactor<Scalar, N>& hf, Result& res) {
    const Eigen::Index n = n_;
    const Eigen::Index kr = kr_;
    stationarity(p, hf, kr);
    Scalar umax(0);
    for (Eigen::Index i = 0; i < n; ++i)
      if (fix_(i) == 1 || fix_(i) == -1) umax = std::max(umax, Scalar(std::abs(w_(i))));
    for (Eigen::Index r = 0; r < kr; ++r) umax = std::max(umax, Scalar(std::abs(r_(r))));
    const Scalar utol = Scalar(tn::guess_sign) * (Scalar(1) + umax);
    bool any = false;
    for (Eigen::Index i = 0; i < n; ++i)
      if ((fix_(i) == 1 && w_(i) < -utol) || (fix_(i) == -1 && w_(i) > utol)) {
        res.active_bounds(i) = ActiveSide::inactive;
        any = true;
      }
    for (Eigen::Index r = 0; r < kr; ++r)
      if ((act_side_(r) == 1 && r_(r) > utol) || (act_side_(r) == -1 && r_(r) < -utol)) {
        res.active_rows(wrow_(r)) = ActiveSide::inactive;
        any = true;
      }
    return any;
  }

  /// e1_ = A_W^T y over the kr rows of W with the multipliers r_.
  void aty(const Problem& p, Eigen::Index kr) {
    const Eigen::Index n = n_;
    if constexpr (!kRowMajorA) {
      e1_.head(n).setZero();
      for (Eigen::Index r = 0; r < kr; ++r) e1_.head(n) += r_(r) * p.A.row(wrow_(r)).transpose();
    } else {
      aty_rows(p, kr);
    }
  }

  /// aty for a row-major A: four rows per pass over the rows in place (two for the last one or two),
  /// in vector accumulators.
  void aty_rows(const Problem& p, Eigen::Index kr) {
    const Eigen::Index n = n_;
    using Pk = Eigen::Array<Scalar, 4, 1>;
    using Mp = Eigen::Map<const Pk, Eigen::Unaligned>;
    using Mo = Eigen::Map<Pk, Eigen::Unaligned>;
    Scalar* const t = e1_.data();
    const Scalar* const abase = p.A.data();
    const Eigen::Index as = p.A.outerStride(), n4 = n & ~Eigen::Index(3);
    if (kr == 0) e1_.head(n).setZero();
    for (Eigen::Index r = 0; r < kr; r += 4) {
      const Scalar* a[4];
      Scalar y[4];
      for (Eigen::Index c = 0; c < 4; ++c) {  // (a block's rows past the last: the first, times 0)
        a[c] = abase + Eigen::Index(wrow_(r + c < kr ? r + c : r)) * as;
        y[c] = r + c < kr ? Scalar(r_(r + c)) : Scalar(0);
      }
      const bool first = r == 0;
      if (r + 2 < kr) {
        for (Eigen::Index i = 0; i < n4; i += 4) {
          Pk v = (y[0] * Mp(a[0] + i) + y[1] * Mp(a[1] + i)) + (y[2] * Mp(a[2] + i) + y[3] * Mp(a[3] + i));
          if (!first) v += Mp(t + i);
          Mo(t + i) = v;
        }
        for (Eigen::Index i = n4; i < n; ++i) {
          const Scalar v = (y[0] * a[0][i] + y[1] * a[1][i]) + (y[2] * a[2][i] + y[3] * a[3][i]);
          t[i] = first ? v : t[i] + v;
        }
      } else {
        for (Eigen::Index i = 0; i < n4; i += 4) {
          Pk v = y[0] * Mp(a[0] + i) + y[1] * Mp(a[1] + i);
          if (!first) v += Mp(t + i);
          Mo(t + i) = v;
        }
        for (Eigen::Index i = n4; i < n; ++i) {
          const Scalar v = y[0] * a[0][i] + y[1] * a[1][i];
          t[i] = first ? v : t[i] + v;
        }
      }
    }
  }

  /// w = H x + g + A_W^T y at the last minimizer x_ (in w_; A_W^T y in e1_, H x in dx_), with y
  /// the multipliers r_ of the kr rows of W.
  void stationarity(const Problem& p, const HessianFactor<Scalar, N>& hf, Eigen::Index kr) {
    const Eigen::Index n = n_;
    aty(p, kr);
    if (hf.diag)
      dx_.head(n) = p.H.diagonal().cwiseProduct(x_.head(n));
    else
      dx_.head(n).noalias() = p.H * x_.head(n);
    w_.head(n) = dx_.head(n) + p.g + e1_.head(n);
  }

  /// Marks in res the bound and row sides that x_ (the last minimizer) violates; false when none.
  bool add_violated(const Problem& p, Result& res) {
    const Eigen::Index n = n_;
    bool any = false;
    // an inequality side not yet in W that v violates joins it
    auto mark = [&](Scalar v, Scalar l, Scalar u, ActiveSide& side) {
      if (l == u || side != ActiveSide::inactive) return;
      if (v - l < -feas_tol(l))
        side = ActiveSide::lower;
      else if (u - v < -feas_tol(u))
        side = ActiveSide::upper;
      else
        return;
      any = true;
    };
    for (Eigen::Index i = 0; i < n; ++i) mark(x_(i), p.lb(i), p.ub(i), res.active_bounds(i));
    const Eigen::Index m = m_, nl = live_rows(p.lA, p.uA, live_);
    if (nl == m && m > 0) {
      ax_.head(m).noalias() = p.A * x_.head(n);
      for (Eigen::Index j = 0; j < m; ++j) mark(ax_(j), p.lA(j), p.uA(j), res.active_rows(j));
    } else {
      for (Eigen::Index t = 0; t < nl; ++t) {
        const Eigen::Index j = live_(t);
        mark(p.A.row(j).dot(x_.head(n)), p.lA(j), p.uA(j), res.active_rows(j));
      }
    }
    return any;
  }

  /// verify for a diagonal H, on full-length vectors masked by dm = 1 / H_ii on F and 0 on B (and
  /// fm = 1 on F, 0 on B):
  /// S = A_W diag(dm) A_W^T and r = -A_W diag(dm) g - e in one pass over the rows of W (read in
  /// place, no scaled copy), y = S^{-1} r, t = A_W^T y, x_F = -dm (g + t)_F; then x, H x, the
  /// stationarity vector w = H x + g + t, the bound checks, the maxima of the scale and the
  /// objective in one vectorized sweep over the variables. The same tests as the general path.
  bool verify_diagonal(const Problem& p, const HessianFactor<Scalar, N>& hf, Result& res, Eigen::Index nb,
                       Eigen::Index kr) {
    using std::abs;
    const Eigen::Index n = n_, m = m_;  // (dm_ and fm_ are set by verify)
    if (nb > 0)                         // e = t_W - A_WB x_B (x_ is zero on F)
      for (Eigen::Index r = 0; r < kr; ++r) bw_(r) -= p.A.row(wrow_(r)).dot(x_.head(n).transpose());
    {  // S = A_W diag(dm) A_W^T, r = -A_W diag(dm) g - e over the rows of W in place (no g: r = -e)
      const Scalar* abase = p.A.data();
      const Eigen::Index as = p.A.outerStride();
      const bool g0 = kr == 0 || p.g.cwiseAbs().maxCoeff() == Scalar(0);
      const auto row = [this, abase, as](Eigen::Index q) { return abase + Eigen::Index(wrow_(q)) * as; };
      gram(kr, n, row, dm_.data(), g0 ? nullptr : p.g.data(), Scalar(-1), kr > 1 ? single_tail(kr, n, row) : n);
    }
    if (!schur(kr)) return false;
    using Pk = Eigen::Array<Scalar, 4, 1>;
    using Mp = Eigen::Map<const Pk, Eigen::Unaligned>;
    using Mo = Eigen::Map<Pk, Eigen::Unaligned>;
    aty(p, kr);  // t = A_W^T y (in e1_)
    // x, H x (dx_), w (w_), bounds, maxima, objective: four variables per step
    const Scalar* pg = p.g.data();
    const Scalar* pl = p.lb.data();
    const Scalar* pu = p.ub.data();
    const Scalar* ph = hf.hd.data();
    const Scalar* pt = e1_.data();
    const Scalar* pd = dm_.data();
    const Scalar* pf = fm_.data();
    Scalar* px = x_.data();
    Scalar* phx = dx_.data();
    Scalar* pw = w_.data();
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    const Pk zero = Pk::Zero(), one = Pk::Ones(), tol = Pk::Constant(tol_);
    // bounds: feas_tol(b) lies between tol and tol (1 + |b|); the loose side (slack) rejects, the strict
    // one (dist, the distance to the nearest bound) accepts, and the exact test decides in between
    Pk slack = Pk::Constant(inf), dist = Pk::Constant(inf), nanv = zero, hxm = zero, gm = zero, atm = zero, rfm = zero,
       umm = zero, objv = zero;
    const Eigen::Index n4 = n & ~Eigen::Index(3);
    for (Eigen::Index i = 0; i < n4; i += 4) {
      const Pk g = Mp(pg + i), t = Mp(pt + i), l = Mp(pl + i), u = Mp(pu + i), fr = Mp(pf + i);
      const Pk x = Mp(px + i) - Mp(pd + i) * (g + t);
      const Pk hx = Mp(ph + i) * x;
      const Pk w = hx + g + t;
      Mo(px + i) = x;
      Mo(phx + i) = hx;
      Mo(pw + i) = w;
      const Pk xl = x - l, ux = u - x;
      dist = dist.min(xl.min(ux));
      slack = slack.min((xl + tol * (one + l.abs())).min(ux + tol * (one + u.abs())));
      nanv += x * Scalar(0);
      hxm = hxm.max(hx.abs());
      gm = gm.max(g.abs());
      atm = atm.max(t.abs());
      const Pk aw = w.abs();
      rfm = rfm.max(aw * fr);
      umm = umm.max(aw - aw * fr);
      objv += (Scalar(0.5) * hx + g) * x;
    }
    Scalar sl = slack.minCoeff(), dl = dist.minCoeff(), nn0 = nanv.sum(), hxs = hxm.maxCoeff(), gms = gm.maxCoeff(),
           ats = atm.maxCoeff();
    Scalar res_f = rfm.maxCoeff(), umax = umm.maxCoeff(), obj = objv.sum();
    for (Eigen::Index i = n4; i < n; ++i) {
      const Scalar g = pg[i], t = pt[i], l = pl[i], u = pu[i];
      const Scalar x = px[i] - pd[i] * (g + t);
      const Scalar hx = ph[i] * x;
      const Scalar w = hx + g + t;
      px[i] = x;
      phx[i] = hx;
      pw[i] = w;
      sl = std::min(sl, std::min(x - l + tol_ * (Scalar(1) + abs(l)), u - x + tol_ * (Scalar(1) + abs(u))));
      dl = std::min(dl, std::min(x - l, u - x));
      nn0 += x * Scalar(0);
      hxs = std::max(hxs, Scalar(abs(hx)));
      gms = std::max(gms, Scalar(abs(g)));
      ats = std::max(ats, Scalar(abs(t)));
      if (pf[i] != Scalar(0))
        res_f = std::max(res_f, Scalar(abs(w)));
      else
        umax = std::max(umax, Scalar(abs(w)));
      obj += (Scalar(0.5) * hx + g) * x;
    }
    point_ = true;  // x_ is the minimizer over W
    // --- verify: finite, every bound feasible (a fixed variable sits on its bound) ---
    if (!(nn0 + (r_.head(kr).array() * Scalar(0)).sum() == Scalar(0))) return false;
    if (sl < Scalar(0)) return false;
    if (dl < -tol_) {
      for (Eigen::Index i = 0; i < n; ++i)
        if (px[i] - pl[i] < -feas_tol(pl[i]) || pu[i] - px[i] < -feas_tol(pu[i])) return false;
    }
    // --- every row feasible, the rows of W held ---
    if (m > 0 && !rows_hold(p, kr)) return false;
    // --- stationarity on F, then the signs of the multipliers of the inequalities of W ---
    const Scalar sc = Scalar(1) + std::max({hxs, gms, ats});
    if (!(res_f <= Scalar(tn::guess_stationarity) * tol_ * sc)) return false;
    for (Eigen::Index r = 0; r < kr; ++r) umax = std::max(umax, Scalar(abs(r_(r))));
    const Scalar utol = Scalar(tn::guess_sign) * (Scalar(1) + umax);
    for (Eigen::Index b = 0; b < nb; ++b) {
      const Eigen::Index i = fixed_(b);
      if ((fix_(i) == 1 && w_(i) < -utol) || (fix_(i) == -1 && w_(i) > utol)) return false;
    }
    for (Eigen::Index r = 0; r < kr; ++r)
      if ((act_side_(r) == 1 && r_(r) > utol) || (act_side_(r) == -1 && r_(r) < -utol)) return false;
    // --- KKT holds: write the result ---
    res.x.head(n) = x_.head(n);
    res.y_bounds.head(n) = (fm_.head(n).array() - Scalar(1)) * w_.head(n).array();
    if (nb == 0) {
      res.active_bounds.head(n).setConstant(ActiveSide::inactive);
    } else {
      for (Eigen::Index i = 0; i < n; ++i) {
        const int st = fix_(i);
        res.active_bounds(i) = st == 0   ? ActiveSide::inactive
                               : st == 2 ? ActiveSide::equality
                                         : (st == 1 ? ActiveSide::lower : ActiveSide::upper);
      }
    }
    write_rows(res, kr);
    res.objective = obj;
    res.iterations = 0;
    res.status = QpStatus::optimal;
    return true;
  }

  /// Every row with a finite side feasible at x_ and the kr rows of W held (the rows of W, in order, are
  /// among them); A x on those rows only (all of A in one product when every row has a finite side).
  bool rows_hold(const Problem& p, Eigen::Index kr) {
    using std::abs;
    const Eigen::Index n = n_, m = m_;
    const Eigen::Index nl = live_rows(p.lA, p.uA, live_);
    if constexpr (kRowMajorA) {
      row_dots(p, nl);
    } else {
      if (nl == m)
        ax_.head(m).noalias() = p.A * x_.head(n);
      else
        for (Eigen::Index t = 0; t < nl; ++t) ax_(live_(t)) = p.A.row(live_(t)).dot(x_.head(n));
    }
    Eigen::Index r = 0;
    for (Eigen::Index t = 0; t < nl; ++t) {
      const Eigen::Index j = live_(t);
      const Scalar ax = ax_(j);
      if (r < kr && wrow_(r) == j) {
        const Scalar b = act_side_(r) == -1 ? p.uA(j) : p.lA(j);
        if (abs(ax - b) > feas_tol(b)) return false;
        ++r;
        continue;
      }
      if (ax - p.lA(j) < -feas_tol(p.lA(j)) || p.uA(j) - ax < -feas_tol(p.uA(j))) return false;
    }
    return true;
  }

  /// ax_(j) = a_j . x_ for the nl rows j in live_ (row-major A: each row in place), four rows at a time
  /// in vector accumulators (two for the last one or two).
  void row_dots(const Problem& p, Eigen::Index nl) {
    using Pk = Eigen::Array<Scalar, 4, 1>;
    using Mp = Eigen::Map<const Pk, Eigen::Unaligned>;
    const Eigen::Index n = n_, n4 = n & ~Eigen::Index(3);
    const Scalar* const abase = p.A.data();
    const Scalar* const x = x_.data();
    const Eigen::Index as = p.A.outerStride();
    for (Eigen::Index t = 0; t < nl; t += 4) {
      const Scalar* a[4];
      for (Eigen::Index c = 0; c < 4; ++c) a[c] = abase + Eigen::Index(live_(t + c < nl ? t + c : t)) * as;
      Pk s0 = Pk::Zero(), s1 = Pk::Zero(), s2 = Pk::Zero(), s3 = Pk::Zero();
      Scalar d[4];
      if (t + 2 < nl) {
        for (Eigen::Index i = 0; i < n4; i += 4) {
          const Pk xv = Mp(x + i);
          s0 += Mp(a[0] + i) * xv;
          s1 += Mp(a[1] + i) * xv;
          s2 += Mp(a[2] + i) * xv;
          s3 += Mp(a[3] + i) * xv;
        }
        d[2] = s2.sum();
        d[3] = s3.sum();
      } else {  // the last one or two rows
        for (Eigen::Index i = 0; i < n4; i += 4) {
          const Pk xv = Mp(x + i);
          s0 += Mp(a[0] + i) * xv;
          s1 += Mp(a[1] + i) * xv;
        }
        d[2] = d[3] = Scalar(0);
      }
      d[0] = s0.sum();
      d[1] = s1.sum();
      for (Eigen::Index i = n4; i < n; ++i)
        for (int c = 0; c < 4; ++c) d[c] += a[c][i] * x[i];
      for (Eigen::Index c = 0; c < 4 && t + c < nl; ++c) ax_(live_(t + c)) = d[c];
    }
  }

  /// The rows' part of the result: the multipliers and sides of the kr rows of W, zero elsewhere.
  void write_rows(Result& res, Eigen::Index kr) const {
    for (Eigen::Index j = 0; j < m_; ++j) {
      res.y_rows(j) = Scalar(0);
      res.active_rows(j) = ActiveSide::inactive;
    }
    for (Eigen::Index r = 0; r < kr; ++r) {
      const int st = act_side_(r);
      res.y_rows(wrow_(r)) = r_(r);
      res.active_rows(wrow_(r)) = st == 2 ? ActiveSide::equality : (st == 1 ? ActiveSide::lower : ActiveSide::upper);
    }
  }

  /// Diagonal H on full-length vectors, masked by dm = 1 / L_ii on F and 0 on B (no gather):
  /// v = K^{-1} c with c = -g on F (H_FB = 0), e = t_W - A_WB x_B (x_ is zero on F), and
  /// V = K^{-1} A_WF^T (column r of V_ for row r of W, zero on B).
  void solve_diagonal(const Problem& p, const HessianFactor<Scalar, N>& hf, Eigen::Index nb, Eigen::Index kr) {
    const Eigen::Index n = n_;
    for (Eigen::Index i = 0; i < n; ++i) dm_(i) = fix_(i) == 0 ? hf.dinv(i) : Scalar(0);
    v_.head(n) = -p.g.cwiseProduct(dm_.head(n));
    for (Eigen::Index r = 0; r < kr; ++r) {
      const Eigen::Index j = wrow_(r);
      if (nb > 0) bw_(r) -= p.A.row(j).dot(x_.head(n).transpose());  // x_ is zero when no variable is fixed
      V_.col(r).head(n) = p.A.row(j).transpose().cwiseProduct(dm_.head(n));
    }
    gram_lower(kr, n);
  }

  /// The first entry s of the trailing entries [s, len) in which at most one of the kr vectors
  /// row(q) is nonzero (the slack columns of an IK task: one -1 each), a multiple of four or len.
  /// Those entries add nothing to a product of two different vectors. Four entries at a time from
  /// the last whole packet back (masks of the entries seen nonzero once and twice), the entries
  /// past it one by one; a packet with an entry nonzero in two vectors ends the scan.
  template <class RowFn>
  static Eigen::Index single_tail(Eigen::Index kr, Eigen::Index len, RowFn row) {
    const Eigen::Index l4 = len & ~Eigen::Index(3);
    for (Eigen::Index i = l4; i < len; ++i) {
      int nz = 0;
      for (Eigen::Index q = 0; q < kr; ++q) nz += row(q)[i] != Scalar(0) ? 1 : 0;
      if (nz > 1) return len;
    }
    Eigen::Index s = l4;
#if PREDIK_QP_AVX2
    if constexpr (std::is_same_v<Scalar, double>) {
      const __m256d zero = _mm256_setzero_pd();
      while (s > 0) {
        const Eigen::Index i = s - 4;
        __m256d seen = zero, twice = zero;
        for (Eigen::Index q = 0; q < kr; ++q) {
          const __m256d nz = _mm256_cmp_pd(_mm256_loadu_pd(row(q) + i), zero, _CMP_NEQ_UQ);
          twice = _mm256_or_pd(twice, _mm256_and_pd(seen, nz));
          seen = _mm256_or_pd(seen, nz);
        }
        if (_mm256_movemask_pd(twice) != 0) break;
        s = i;
      }
      return s;
    }
#endif
    while (s > 0) {
      const Eigen::Index i = s - 4;
      unsigned seen = 0, twice = 0;
      for (Eigen::Index q = 0; q < kr; ++q) {
        const Scalar* a = row(q) + i;
        for (unsigned c = 0; c < 4; ++c) {
          const unsigned nz = unsigned(a[c] != Scalar(0)) << c;
          twice |= seen & nz;
          seen |= nz;
        }
      }
      if (twice != 0) break;
      s = i;
    }
    return s;
  }

  /// S_(q, r) = sum_i a_q[i] w_i a_r[i] for q >= r over the first len entries of the kr vectors
  /// a_q = row(q), and r_(r) = sign sum_i a_r[i] w_i h_i - bw_(r) (-bw_(r) when h is null), with w = 1
  /// when w is null (the weights scale the two vectors a_r as they are loaded). Blocks of four vectors q
  /// against two r;
  /// the blocks below the diagonal run over the first pair_len entries only (the entries after them are
  /// nonzero in at most one a_q: single_tail), the blocks on it over all len. Only the lower triangle
  /// of S_ is meant: the vector path also writes entries above the diagonal and in the kPad rows after
  /// row kr (schur clears those).
  template <class RowFn>
  void gram(Eigen::Index kr, Eigen::Index len, RowFn row, const Scalar* w, const Scalar* h, Scalar sign,
            Eigen::Index pair_len) {
#if PREDIK_QP_AVX2
    if constexpr (std::is_same_v<Scalar, double>) {
      if (w != nullptr)
        gram_avx2<true>(kr, len, row, w, h, sign, pair_len);
      else
        gram_avx2<false>(kr, len, row, w, h, sign, pair_len);
      return;
    }
#endif
    // in fixed-size arrays of four (a plain loop would not vectorize a reduction); a block's vectors
    // past the last repeat a_r
    using Pk = Eigen::Array<Scalar, 4, 1>;
    using Mp = Eigen::Map<const Pk, Eigen::Unaligned>;
    auto wt = [w](const Scalar* v, Eigen::Index i) -> Pk {
      return w != nullptr ? Pk(Mp(v + i) * Mp(w + i)) : Pk(Mp(v + i));
    };
    auto wt1 = [w](const Scalar* v, Eigen::Index i) { return w != nullptr ? v[i] * w[i] : v[i]; };
    for (Eigen::Index r = 0; r < kr; r += 2) {
      const bool two = r + 1 < kr;
      const Scalar* v0 = row(r);
      const Scalar* v1 = two ? row(r + 1) : v0;
      for (Eigen::Index q = r; q < kr; q += 4) {
        const Eigen::Index to = q == r ? len : pair_len, t4 = to & ~Eigen::Index(3);
        const Scalar* ac[4];
        for (int c = 0; c < 4; ++c) ac[c] = q + c < kr ? row(q + c) : v0;
        Pk s[4], t[4];
        for (int c = 0; c < 4; ++c) s[c] = t[c] = Pk::Zero();
        for (Eigen::Index i = 0; i < t4; i += 4) {
          const Pk b0 = wt(v0, i), b1 = wt(v1, i);
          for (int c = 0; c < 4; ++c) {
            s[c] += Mp(ac[c] + i) * b0;
            t[c] += Mp(ac[c] + i) * b1;
          }
        }
        for (Eigen::Index c = 0; c < 4 && q + c < kr; ++c) {
          Scalar d0 = s[c].sum(), d1 = t[c].sum();
          for (Eigen::Index i = t4; i < to; ++i) {
            d0 += ac[c][i] * wt1(v0, i);
            d1 += ac[c][i] * wt1(v1, i);
          }
          S_(q + c, r) = d0;
          if (two && q + c > r) S_(q + c, r + 1) = d1;
        }
      }
    }
    const Eigen::Index l4 = len & ~Eigen::Index(3);
    for (Eigen::Index r = 0; r < kr; ++r) {
      Scalar d(0);
      if (h != nullptr) {
        const Scalar* b = row(r);
        Pk s0 = Pk::Zero();
        for (Eigen::Index i = 0; i < l4; i += 4) s0 += Mp(b + i) * wt(h, i);
        d = s0.sum();
        for (Eigen::Index i = l4; i < len; ++i) d += b[i] * wt1(h, i);
      }
      r_(r) = sign * d - bw_(r);
    }
  }

#if PREDIK_QP_AVX2
  /// The four sums of the packets s0, s1, s2, s3, in order, in one packet.
  static __m256d sum4(__m256d s0, __m256d s1, __m256d s2, __m256d s3) {
    const __m256d h01 = _mm256_hadd_pd(s0, s1), h23 = _mm256_hadd_pd(s2, s3);  // pairs, per 128-bit half
    return _mm256_add_pd(_mm256_permute2f128_pd(h01, h23, 0x20), _mm256_permute2f128_pd(h01, h23, 0x31));
  }

  /// gram for double with AVX2 and FMA: blocks of four (or, for the last two, two) vectors a_q against
  /// two a_r (weighted by w when kWeighted), the entries past the last whole packet as one masked packet, the four
  /// (two) sums of a column of the block reduced together and stored as one packet into S_'s column r (contiguous).
  template <bool kWeighted, class RowFn>
  void gram_avx2(Eigen::Index kr, Eigen::Index len, RowFn row, const double* w, const double* h, double sign,
                 Eigen::Index pair_len) {
    double* const S = S_.data();
    const Eigen::Index ld = S_.outerStride();
    const __m256d zero = _mm256_setzero_pd();
    const __m256i lanes = _mm256_setr_epi64x(0, 1, 2, 3);
    auto tail_mask = [&lanes](Eigen::Index rem) { return _mm256_cmpgt_epi64(_mm256_set1_epi64x(rem), lanes); };
    // the weighted b = a w, loaded whole or masked
    auto ld_w = [=](const double* v, Eigen::Index i) {
      if constexpr (kWeighted)
        return _mm256_mul_pd(_mm256_loadu_pd(v + i), _mm256_loadu_pd(w + i));
      else
        return _mm256_loadu_pd(v + i);
    };
    auto ld_wm = [=](const double* v, Eigen::Index i, __m256i m) {
      if constexpr (kWeighted)
        return _mm256_mul_pd(_mm256_maskload_pd(v + i, m), _mm256_maskload_pd(w + i, m));
      else
        return _mm256_maskload_pd(v + i, m);
    };
    for (Eigen::Index r = 0; r < kr; r += 2) {
      const bool two = r + 1 < kr;
      const double* v0 = row(r);
      const double* v1 = two ? row(r + 1) : v0;
      for (Eigen::Index q = r; q < kr; q += 4) {
        const Eigen::Index to = q == r ? len : pair_len, t4 = to & ~Eigen::Index(3);
        const bool tail = t4 < to;
        const __m256i mask = tail_mask(to - t4);
        const double* a0 = row(q);
        const double* a1 = q + 1 < kr ? row(q + 1) : a0;
        if (q + 2 < kr) {
          const double* a2 = row(q + 2);
          const double* a3 = q + 3 < kr ? row(q + 3) : a0;
          __m256d s0 = zero, s1 = zero, s2 = zero, s3 = zero, t0 = zero, t1 = zero, t2 = zero, t3 = zero;
          auto step = [&](__m256d b0, __m256d b1, __m256d c0, __m256d c1, __m256d c2, __m256d c3) {
            s0 = _mm256_fmadd_pd(c0, b0, s0);
            s1 = _mm256_fmadd_pd(c1, b0, s1);
            s2 = _mm256_fmadd_pd(c2, b0, s2);
            s3 = _mm256_fmadd_pd(c3, b0, s3);
            t0 = _mm256_fmadd_pd(c0, b1, t0);
            t1 = _mm256_fmadd_pd(c1, b1, t1);
            t2 = _mm256_fmadd_pd(c2, b1, t2);
            t3 = _mm256_fmadd_pd(c3, b1, t3);
          };
          for (Eigen::Index i = 0; i < t4; i += 4)
            step(ld_w(v0, i), ld_w(v1, i), _mm256_loadu_pd(a0 + i), _mm256_loadu_pd(a1 + i), _mm256_loadu_pd(a2 + i),
                 _mm256_loadu_pd(a3 + i));
          if (tail)
            step(ld_wm(v0, t4, mask), ld_wm(v1, t4, mask), _mm256_maskload_pd(a0 + t4, mask),
                 _mm256_maskload_pd(a1 + t4, mask), _mm256_maskload_pd(a2 + t4, mask),
                 _mm256_maskload_pd(a3 + t4, mask));
          _mm256_storeu_pd(S + r * ld + q, sum4(s0, s1, s2, s3));
          if (two) _mm256_storeu_pd(S + (r + 1) * ld + q, sum4(t0, t1, t2, t3));
        } else {
          __m256d s0 = zero, s1 = zero, t0 = zero, t1 = zero;
          auto step = [&](__m256d b0, __m256d b1, __m256d c0, __m256d c1) {
            s0 = _mm256_fmadd_pd(c0, b0, s0);
            s1 = _mm256_fmadd_pd(c1, b0, s1);
            t0 = _mm256_fmadd_pd(c0, b1, t0);
            t1 = _mm256_fmadd_pd(c1, b1, t1);
          };
          for (Eigen::Index i = 0; i < t4; i += 4)
            step(ld_w(v0, i), ld_w(v1, i), _mm256_loadu_pd(a0 + i), _mm256_loadu_pd(a1 + i));
          if (tail)
            step(ld_wm(v0, t4, mask), ld_wm(v1, t4, mask), _mm256_maskload_pd(a0 + t4, mask),
                 _mm256_maskload_pd(a1 + t4, mask));
          const __m256d d = sum4(s0, s1, t0, t1);  // (q, r), (q + 1, r), (q, r + 1), (q + 1, r + 1)
          _mm_storeu_pd(S + r * ld + q, _mm256_castpd256_pd128(d));
          if (two) _mm_storeu_pd(S + (r + 1) * ld + q, _mm256_extractf128_pd(d, 1));
        }
      }
    }
    // the right-hand side, four vectors b_r against h at a time
    alignas(32) double d[4] = {0.0, 0.0, 0.0, 0.0};
    const Eigen::Index l4 = len & ~Eigen::Index(3);
    const bool ltail = l4 < len;
    const __m256i lmask = tail_mask(len - l4);
    for (Eigen::Index r = 0; r < kr; r += 4) {
      if (h != nullptr) {
        const double* x[4];
        for (int c = 0; c < 4; ++c) x[c] = row(r + c < kr ? r + c : r);
        __m256d s[4] = {zero, zero, zero, zero};
        for (Eigen::Index i = 0; i < l4; i += 4) {
          const __m256d hv = ld_w(h, i);
          for (int c = 0; c < 4; ++c) s[c] = _mm256_fmadd_pd(_mm256_loadu_pd(x[c] + i), hv, s[c]);
        }
        if (ltail) {
          const __m256d hv = ld_wm(h, l4, lmask);
          for (int c = 0; c < 4; ++c) s[c] = _mm256_fmadd_pd(_mm256_maskload_pd(x[c] + l4, lmask), hv, s[c]);
        }
        _mm256_store_pd(d, sum4(s[0], s[1], s[2], s[3]));
      }
      for (Eigen::Index c = 0; c < 4 && r + c < kr; ++c) r_(r + c) = sign * d[c] - bw_(r + c);
    }
  }
#endif

  /// gram over the columns of V_ (the first len entries; v_ is the right-hand side's vector).
  void gram_lower(Eigen::Index kr, Eigen::Index len) {
    const Scalar* vbase = V_.data();
    const Eigen::Index ld = V_.outerStride();
    gram(
        kr, len, [vbase, ld](Eigen::Index q) { return vbase + q * ld; }, nullptr, v_.data(), Scalar(1), len);
  }

  /// Dense H over the gathered free variables: c = -(g_F + H_FB x_B), e = t_W - A_WB x_B,
  /// H_FF = K K^T (Cholesky), v = K^{-1} c, V = K^{-1} A_WF^T, S = V^T V. False when H_FF
  /// has a non-positive pivot. With no variable fixed (F is every variable, in order) and H
  /// positive definite, K is the solver's factor L of H itself (the same arithmetic), not
  /// computed again.
  bool solve_dense(const Problem& p, const HessianFactor<Scalar, N>& hf, Eigen::Index f, Eigen::Index nb,
                   Eigen::Index kr) {
    using std::sqrt;
    for (Eigen::Index a = 0; a < f; ++a) {
      const Eigen::Index i = free_(a);
      Scalar t = p.g(i);
      for (Eigen::Index b = 0; b < nb; ++b) t += p.H(i, fixed_(b)) * x_(fixed_(b));
      d_(a) = -t;
    }
    for (Eigen::Index r = 0; r < kr; ++r) {
      const Eigen::Index j = wrow_(r);
      Scalar t = bw_(r);
      for (Eigen::Index b = 0; b < nb; ++b) t -= p.A(j, fixed_(b)) * x_(fixed_(b));
      bw_(r) = t;
    }
    if (nb == 0 && hf.valid && !hf.diag && hf.rho == Scalar(0) && hf.n == f) {
      k_is_l_ = true;
    } else {
      k_is_l_ = false;
      for (Eigen::Index b = 0; b < f; ++b) {
        const Eigen::Index ib = free_(b);
        Scalar s = p.H(ib, ib) - Kf_.row(b).head(b).squaredNorm();
        if (!(s > Scalar(0))) return false;
        const Scalar kbb = sqrt(s);
        const Scalar inv = Scalar(1) / kbb;
        Kf_(b, b) = kbb;
        kinv_(b) = inv;
        for (Eigen::Index a = b + 1; a < f; ++a)
          Kf_(a, b) = (p.H(free_(a), ib) - Kf_.row(a).head(b).dot(Kf_.row(b).head(b))) * inv;
      }
    }
    const MatL& K = k_is_l_ ? hf.L : Kf_;
    const VecN& kinv = k_is_l_ ? hf.dinv : kinv_;
    for (Eigen::Index a = 0; a < f; ++a) {
      const Eigen::Index i = free_(a);
      const Scalar ka = kinv(a);
      v_(a) = (d_(a) - K.row(a).head(a).dot(v_.head(a))) * ka;
      for (Eigen::Index r = 0; r < kr; ++r)
        V_(a, r) = (p.A(wrow_(r), i) - K.row(a).head(a).dot(V_.col(r).head(a))) * ka;
    }
    gram_lower(kr, f);
    return true;
  }

  /// S = C D C^T in place (unit lower C below the diagonal of S_, D on it), then y = S^{-1} r_ in
  /// r_. False when a pivot is <= guess_pivot of its diagonal entry (a dependent row of W).
  bool schur(Eigen::Index kr) {
    using Pk = Eigen::Array<Scalar, 4, 1>;
    using Mp = Eigen::Map<const Pk, Eigen::Unaligned>;
    using Mo = Eigen::Map<Pk, Eigen::Unaligned>;
    Scalar* const S = S_.data();
    const Eigen::Index ld = S_.outerStride();
    Scalar* const y = r_.data();
    Scalar* const sd = sd_.data();
    Scalar* const si = sinv_.data();
    Scalar* const s0 = sd0_.data();
    const Scalar piv = Scalar(tn::guess_pivot);
    // the kPad rows after row kr of every column of S_ and entries of y are zero: the updates below
    // run over whole packets of four from their first row (an update of zeros by zeros keeps them zero)
    for (Eigen::Index j = 0; j < kr; ++j) {
      s0[j] = S[j * ld + j];
      Mo(S + j * ld + kr) = Pk::Zero();
    }
    Mo(y + kr) = Pk::Zero();
    // right-looking, two columns per step (column j of S_ is contiguous, C(i, j) = S[j ld + i] for
    // i >= j): each step updates the columns after it and the forward solve's y, so the next pivots
    // wait on a few products and one division each (kr is small: the rows of W). LDL^T rather than
    // Cholesky: one division is shorter than a square root and a division.
    Eigen::Index j = 0;
    for (; j + 1 < kr; j += 2) {
      Scalar* const c0 = S + j * ld;
      Scalar* const c1 = c0 + ld;
      const Scalar d0 = c0[j];
      if (!(d0 > piv * s0[j])) return false;
      const Scalar i0 = Scalar(1) / d0;
      const Scalar l10 = c0[j + 1] * i0;
      const Scalar d1 = c1[j + 1] - c0[j + 1] * l10;
      if (!(d1 > piv * s0[j + 1])) return false;
      const Scalar i1 = Scalar(1) / d1;
      const Eigen::Index j2 = j + 2;
      for (Eigen::Index i = j2; i < kr; i += 4) Mo(c1 + i) -= Mp(c0 + i) * l10;  // D_(j+1) C(i, j+1)
      sd[j] = d0;
      si[j] = i0;
      sd[j + 1] = d1;
      si[j + 1] = i1;
      const Scalar y0 = y[j];
      const Scalar y1 = y[j + 1] - l10 * y0;
      y[j + 1] = y1;
      for (Eigen::Index k = j2; k < kr; ++k) {
        const Scalar lk0 = c0[k] * i0, lk1 = c1[k] * i1;  // C(k, j), C(k, j + 1)
        Scalar* const ck = S + k * ld;
        for (Eigen::Index i = k; i < kr; i += 4) Mo(ck + i) -= Mp(c0 + i) * lk0 + Mp(c1 + i) * lk1;
      }
      for (Eigen::Index k = j2; k < kr; k += 4) {
        const Pk l0 = Mp(c0 + k) * i0, l1 = Mp(c1 + k) * i1;
        Mo(y + k) -= l0 * y0 + l1 * y1;
        Mo(c0 + k) = l0;
        Mo(c1 + k) = l1;
      }
      c0[j + 1] = l10;
    }
    if (j < kr) {  // the last column (kr odd): nothing after it to update
      const Scalar d0 = S[j * ld + j];
      if (!(d0 > piv * s0[j])) return false;
      sd[j] = d0;
      si[j] = Scalar(1) / d0;
    }
    for (Eigen::Index i = 0; i < kr; ++i) y[i] *= si[i];
    // C^T y: by rows of C (strided), so that y_i is final after one product with y_(i+1)
    for (Eigen::Index i = kr - 1; i > 0; --i) {
      const Scalar yi = y[i];
      for (Eigen::Index l = 0; l < i; ++l) y[l] -= S[l * ld + i] * yi;
    }
    return true;
  }

  Scalar feas_tol(Scalar b) const {
    const Scalar ab = std::abs(b);
    return tol_ * (Scalar(1) + (ab < Scalar(1e15) ? ab : Scalar(0)));
  }

  Scalar tol_ = Scalar(1e-9);
  Eigen::Index n_ = 0, m_ = 0;
  VecN x_, d_, v_, z_, bw_, e1_, dx_, w_, dm_;
  VecP r_;   // right-hand side, then y (padded: schur)
  VecN fm_;  // diagonal path: 1 on F, 0 on B
  Eigen::Matrix<Scalar, M, 1> ax_;
  Eigen::Matrix<int, M, 1> live_;  // rows with a finite side (live_rows)
  // state of each variable, free variables, rows of W, Cholesky factor of H_FF,
  // V = K^{-1} A_WF^T, Schur complement factor
  Eigen::Matrix<int, N, 1> act_side_, fix_, free_, fixed_, wrow_;
  MatL Kf_;
  VecN kinv_;            // 1 / diagonal of Kf_
  VecN sd_, sinv_;       // D of the Schur complement's factor C D C^T, and 1 / D
  VecN sd0_;             // the diagonal of S before the factorization (the pivot test)
  bool k_is_l_ = false;  // the factor of H_FF is the solver's L (no variable fixed), not Kf_
  bool point_ = false;   // the last verify computed x_ (the minimizer over its W) before deciding
  Eigen::Index kr_ = 0;  // rows of the last W
  MatNN V_;
  MatP S_;  // the Schur complement, then its factor (padded rows: schur)
};

}  // namespace predik::detail
