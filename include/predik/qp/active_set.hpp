#pragma once
/// \file
/// ActiveSetSolver: a dense dual active-set QP solver (Goldfarb-Idnani family) for the
/// small QPs of inverse kinematics (10-250 variables).
///
///   minimize 1/2 x^T H x + g^T x   s.t.  lb <= x <= ub,  lA <= A x <= uA
///
/// Every finite side of a bound or row is a constraint n^T x >= b (n = +-e_i or +-a_j).
/// The method keeps x the minimizer of the objective over the working set W (as
/// equalities) with multipliers u >= 0 on its inequalities, and adds the most violated
/// constraint until none is violated (dual feasibility is the invariant, primal
/// feasibility is reached at the end). The parts, one file each:
///
///   active_set_factor.hpp       H (+ rho I) = L L^T, once per H; a diagonal H in O(n)
///   active_set_guess.hpp        warm start: the previous working set solved directly and
///                               accepted only when KKT holds (0 iterations)
///   active_set_gram.hpp         the method for a positive definite H, in the space of the
///                               active constraints (Gram matrix N_W^T H^{-1} N_W = C C^T)
///   active_set_working_set.hpp  W and the Cholesky factor C, appended / downdated in O(k^2)
///   active_set_qr.hpp           the Q R form (L^{-1} N_W = Q R, Givens): the proximal path
///                               for a singular H and the fallback when the Gram method does
///                               not end optimal (infeasible problems are decided there)
///   active_set_tuning.hpp       every tolerance and constant
///
/// See docs/qp.md for the algorithm, the anti-cycling rule, tolerances and results.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>

#include "predik/qp/active_set_factor.hpp"
#include "predik/qp/active_set_gram.hpp"
#include "predik/qp/active_set_guess.hpp"
#include "predik/qp/active_set_qr.hpp"
#include "predik/qp/active_set_tuning.hpp"
#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"
#include "predik/qp/solver_concept.hpp"

namespace predik {

/// Extra diagnostics of the last ActiveSetSolver::solve (not part of the concept).
struct ActiveSetInfo {
  int outer_iterations = 0;     ///< proximal-point passes (1 when H is positive definite)
  double rho = 0.0;             ///< proximal weight used (0 when H is positive definite)
  bool factor_reused = false;   ///< Cholesky factor reused from the previous solve
  bool guess_verified = false;  ///< warm start: the previous working set satisfied KKT directly (0 iterations)
  /// cold start: the equalities, or the sides the equality-constrained minimizer violates, satisfied KKT
  /// directly (0 iterations; ActiveSetSolver::set_cold_guess)
  bool cold_guess_verified = false;
  bool qr_method = false;     ///< the Q R form decided (proximal path, or the Gram method was not optimal)
  bool equilibrated = false;  ///< H's diagonal spread over equilibrate_ratio: solved as D H D (D = diag(H)^{-1/2})
  /// Why the solve ended numerical_issue (empty otherwise); a string literal.
  const char* reason = "";
};

template <class Scalar_ = double, int N_ = Eigen::Dynamic, int M_ = Eigen::Dynamic>
class ActiveSetSolver {
 public:
  using Scalar = Scalar_;
  static constexpr int N = N_;
  static constexpr int M = M_;
  using Problem = QpProblem<Scalar, N, M>;
  using Result = QpResult<Scalar, N, M>;

  ActiveSetSolver() {
    if constexpr (N != Eigen::Dynamic && M != Eigen::Dynamic) reserve(N, M);
  }
  ActiveSetSolver(Eigen::Index n, Eigen::Index m) { reserve(n, m); }

  QpSettings& settings() { return settings_; }
  const QpSettings& settings() const { return settings_; }
  const ActiveSetInfo& info() const { return info_; }
  /// Cold starts (no warm start, H positive definite) first try the working set of the equalities and
  /// then the sides that its minimizer violates, each accepted only when KKT holds (docs/qp.md, "Cold
  /// guess"); otherwise the dual method decides from an empty working set. On by default.
  void set_cold_guess(bool on) { cold_guess_ = on; }
  bool cold_guess() const { return cold_guess_; }

  /// Sizes the workspace for n variables and m rows; afterwards solve() does not
  /// allocate for problems of at most this size.
  void reserve(Eigen::Index n, Eigen::Index m);

  /// Solves `p` into `res` (see the file comment). Returns res.status.
  QpStatus solve(const Problem& p, Result& res);

 private:
  using VecM = Eigen::Matrix<Scalar, M, 1>;
  using VecN = Eigen::Matrix<Scalar, N, 1>;

  /// The positive diagonal entries of H span more than equilibrate_ratio (only finite
  /// diagonals are looked at; invalid values are reported by solve_core).
  bool badly_scaled(const Problem& p) const;

  /// Solves D H D xs + D g with the bounds lb / D, ub / D and rows A D (D_ii = H_ii^{-1/2} where
  /// H_ii > 0, else 1), then x = D xs, y_bounds = ys / D (rows and objective unchanged). The
  /// scaled copy is sized by reserve() (fixed sizes: no allocation; dynamic: it is resized
  /// when the problem's size differs from the last equilibrated one).
  QpStatus solve_equilibrated(const Problem& p, Result& res);

  /// `same_h`: p.H is the H of the stored factor (HessianFactor::same).
  QpStatus solve_core(const Problem& p, Result& res, bool same_h);

  /// The inequality sides of the final working set (and the equalities) hold at res.x to the
  /// feasibility tolerance: an x that is optimal for W but not on W (rounding, cancellation
  /// in x = x0 + H^{-1} N_W u) is not reported optimal.
  bool working_set_holds(const Problem& p, const Result& res) const;

  QpStatus fail(Result& res, QpStatus st, Eigen::Index n, Eigen::Index m);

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
  /// The same for a plain matrix or vector (contiguous storage), with four independent vector sums,
  /// since one sum is a chain of dependent additions (A has m n entries).
  template <class Mat>
  static bool all_finite_dense(const Mat& x) {
    using Pk = Eigen::Array<Scalar, 4, 1>;
    using Mp = Eigen::Map<const Pk, Eigen::Unaligned>;
    const Scalar* d = x.data();
    const Eigen::Index sz = x.size(), s16 = sz & ~Eigen::Index(15);
    Pk a0 = Pk::Zero(), a1 = Pk::Zero(), a2 = Pk::Zero(), a3 = Pk::Zero();
    for (Eigen::Index i = 0; i < s16; i += 16) {
      a0 += Mp(d + i) * Scalar(0);
      a1 += Mp(d + i + 4) * Scalar(0);
      a2 += Mp(d + i + 8) * Scalar(0);
      a3 += Mp(d + i + 12) * Scalar(0);
    }
    Scalar t = ((a0 + a1) + (a2 + a3)).sum();
    for (Eigen::Index i = s16; i < sz; ++i) t += d[i] * Scalar(0);
    return t == Scalar(0);
  }

  /// Values of a problem with valid sizes; H (finite, symmetric) only when check_h.
  bool valid_values(const Problem& p, bool check_h) const;

  bool ws_valid(const Result& res, Eigen::Index n, Eigen::Index m) const {
    return res.active_bounds.size() == n && res.active_rows.size() == m;
  }

  QpSettings settings_{};
  bool cold_guess_ = true;
  ActiveSetInfo info_{};
  Eigen::Index cap_n_ = -1, cap_m_ = -1;
  detail::HessianFactor<Scalar, N> factor_;
  detail::WarmGuess<Scalar, N, M> guess_;
  detail::GramDualMethod<Scalar, N, M> gram_;
  detail::QrDualMethod<Scalar, N, M> qr_;
  VecM row_norm_;
  VecN dscale_;     // equilibration D
  Problem scaled_;  // the equilibrated problem (badly scaled H only)
};

// Members with a body of any size are defined here, outside the class (not inline): g++ at -O2 compiles an
// inline member in every file that calls it, even for a class declared `extern template` (end of this
// file); defined here, the instantiations libpredik holds are compiled once, there.
template <class Scalar_, int N_, int M_>
void ActiveSetSolver<Scalar_, N_, M_>::reserve(Eigen::Index n, Eigen::Index m) {
  if (n <= cap_n_ && m <= cap_m_) return;
  const Eigen::Index nn = n > cap_n_ ? n : cap_n_;
  const Eigen::Index mm = m > cap_m_ ? m : cap_m_;
  cap_n_ = nn;
  cap_m_ = mm;
  factor_.reserve(nn);
  guess_.reserve(nn, mm);
  gram_.reserve(nn, mm);
  qr_.reserve(nn, mm);
  row_norm_.resize(mm);
  dscale_.resize(nn);
  scaled_.resize(nn, mm);
}

template <class Scalar_, int N_, int M_>
QpStatus ActiveSetSolver<Scalar_, N_, M_>::solve(const Problem& p, Result& res) {
  info_ = ActiveSetInfo{};
  res.iterations = 0;
  const Eigen::Index n = p.num_variables();
  const Eigen::Index m = p.num_rows();
  if (!valid_sizes(p)) return fail(res, QpStatus::invalid_input, n, m);
  reserve(n, m);
  // H bitwise the H of the stored factor is not badly scaled: that H was checked before it was factored,
  // or is an equilibrated D H D (its positive diagonal entries are 1 to rounding)
  const bool same_h = factor_.same(p.H, p.hessian_diagonal);
  if (!same_h && badly_scaled(p)) return solve_equilibrated(p, res);
  return solve_core(p, res, same_h);
}

template <class Scalar_, int N_, int M_>
bool ActiveSetSolver<Scalar_, N_, M_>::badly_scaled(const Problem& p) const {
  Scalar lo = std::numeric_limits<Scalar>::infinity(), hi(0);
  for (Eigen::Index i = 0; i < p.H.rows(); ++i) {
    const Scalar h = p.H(i, i);
    if (h > Scalar(0) && h < std::numeric_limits<Scalar>::infinity()) {
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  }
  return hi > Scalar(active_set_tuning::equilibrate_ratio) * lo;
}

template <class Scalar_, int N_, int M_>
QpStatus ActiveSetSolver<Scalar_, N_, M_>::solve_equilibrated(const Problem& p, Result& res) {
  const Eigen::Index n = p.num_variables(), m = p.num_rows();
  info_.equilibrated = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Scalar h = p.H(i, i);
    dscale_(i) = h > Scalar(0) && h < std::numeric_limits<Scalar>::infinity() ? Scalar(1) / std::sqrt(h) : Scalar(1);
  }
  if (scaled_.H.rows() != n || scaled_.A.rows() != m) scaled_.resize(n, m);
  const auto d = dscale_.head(n);
  scaled_.H = d.asDiagonal() * p.H * d.asDiagonal();
  scaled_.g = p.g.cwiseProduct(d);
  scaled_.lb = p.lb.cwiseQuotient(d);
  scaled_.ub = p.ub.cwiseQuotient(d);
  scaled_.A = p.A * d.asDiagonal();
  scaled_.lA = p.lA;
  scaled_.uA = p.uA;
  scaled_.hessian_diagonal = p.hessian_diagonal;
  if (settings_.warm_start && res.x.size() == n) res.x = res.x.cwiseQuotient(d);
  const QpStatus st = solve_core(scaled_, res, factor_.same(scaled_.H, scaled_.hessian_diagonal));
  info_.equilibrated = true;
  if (res.x.size() == n) {
    res.x = res.x.cwiseProduct(d);
    res.y_bounds = res.y_bounds.cwiseQuotient(d);
  }
  return st;
}

template <class Scalar_, int N_, int M_>
QpStatus ActiveSetSolver<Scalar_, N_, M_>::solve_core(const Problem& p, Result& res, bool same_h) {
  const Eigen::Index n = p.num_variables();
  const Eigen::Index m = p.num_rows();
  // H equal to the H of the stored factor (validated when it was factored): reuse
  const bool reuse = same_h;
  if (!valid_values(p, !reuse)) return fail(res, QpStatus::invalid_input, n, m);
  if (res.x.size() != n || res.y_bounds.size() != n || res.y_rows.size() != m || res.active_bounds.size() != n ||
      res.active_rows.size() != m) {
    res.resize(n, m);
  }
  if (!reuse && !factor_.factor(p.H, p.hessian_diagonal)) return fail(res, QpStatus::unbounded_or_nonconvex, n, m);
  const bool definite = factor_.rho == Scalar(0);
  info_.factor_reused = reuse;
  info_.rho = double(factor_.rho);

  const bool warm = settings_.warm_start && ws_valid(res, n, m);
  if (warm && definite && guess_.verify(p, factor_, settings_, res)) {
    info_.guess_verified = true;
    info_.outer_iterations = 1;
    return res.status;
  }
  if (!warm && definite && cold_guess_ && guess_.cold(p, factor_, settings_, res)) {
    info_.cold_guess_verified = true;
    info_.outer_iterations = 1;
    return res.status;
  }
  // (a row with both sides infinite never enters W: its norm is not needed)
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  for (Eigen::Index j = 0; j < m; ++j)
    row_norm_(j) = p.lA(j) > -inf || p.uA(j) < inf ? Scalar(p.A.row(j).norm()) : Scalar(0);
  int iters = 0;
  bool warm_off = false;
  if (definite) {
    const QpStatus st = gram_.solve(p, factor_.L, factor_.diag, factor_.stamp, row_norm_, res, warm, settings_, iters);
    if (st == QpStatus::optimal) {
      info_.outer_iterations = 1;
      gram_.write(p, factor_.L, res);
      res.iterations = iters;
      res.status = QpStatus::optimal;
      if (working_set_holds(p, res)) return res.status;
      iters = 0;  // rounding left a side of W off: the Q R method decides from a cold start
      warm_off = true;
    }
    // not optimal (infeasible, a numerical issue, the iteration limit): the Q R method
    // decides, from the same start
  }
  info_.qr_method = true;
  if (warm_off) {
    res.active_bounds.setConstant(ActiveSide::inactive);
    res.active_rows.setConstant(ActiveSide::inactive);
  }
  QpStatus st = qr_.solve(p, factor_, row_norm_, settings_, res, warm && !warm_off, iters, info_.outer_iterations);
  res.iterations = iters;
  if (st == QpStatus::optimal && !working_set_holds(p, res)) {
    st = res.status = QpStatus::numerical_issue;
    info_.reason =
        "rounding: a constraint of the final working set does not hold at x (the unconstrained minimizer is "
        "too far from the solution for the precision: a badly scaled problem)";
  } else if (st == QpStatus::numerical_issue && info_.reason[0] == '\0') {
    info_.reason = "rounding: a constraint of the working set drifted off and recomputing did not restore it";
  }
  return st;
}

template <class Scalar_, int N_, int M_>
bool ActiveSetSolver<Scalar_, N_, M_>::working_set_holds(const Problem& p, const Result& res) const {
  const Scalar tol = Scalar(settings_.tolerance);
  auto off = [tol](Scalar v, Scalar b) {
    const Scalar ab = std::abs(b);
    return !(std::abs(v - b) <= tol * (Scalar(1) + (ab < Scalar(1e15) ? ab : Scalar(0))));
  };
  const Eigen::Index n = p.num_variables(), m = p.num_rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    const ActiveSide as = res.active_bounds(i);
    if ((as == ActiveSide::lower || as == ActiveSide::equality) && off(res.x(i), p.lb(i))) return false;
    if (as == ActiveSide::upper && off(res.x(i), p.ub(i))) return false;
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    const ActiveSide as = res.active_rows(j);
    if (as == ActiveSide::inactive) continue;
    const Scalar ax = p.A.row(j).dot(res.x);
    if ((as == ActiveSide::lower || as == ActiveSide::equality) && off(ax, p.lA(j))) return false;
    if (as == ActiveSide::upper && off(ax, p.uA(j))) return false;
  }
  return true;
}

template <class Scalar_, int N_, int M_>
QpStatus ActiveSetSolver<Scalar_, N_, M_>::fail(Result& res, QpStatus st, Eigen::Index n, Eigen::Index m) {
  if (res.x.size() != n || res.y_rows.size() != m) {
    if (n >= 0 && m >= 0 && (N == Eigen::Dynamic || n == N) && (M == Eigen::Dynamic || m == M)) res.resize(n, m);
  }
  res.status = st;
  res.iterations = 0;
  res.objective = std::numeric_limits<Scalar>::quiet_NaN();
  return st;
}

template <class Scalar_, int N_, int M_>
bool ActiveSetSolver<Scalar_, N_, M_>::valid_values(const Problem& p, bool check_h) const {
  using std::abs;
  const Eigen::Index n = p.H.rows();
  if (!all_finite(p.g) || !all_finite_dense(p.A)) return false;
  if (check_h && p.hessian_diagonal) {
    if (!all_finite(p.H.diagonal())) return false;  // off-diagonal entries are not read
  } else if (check_h) {
    if (!all_finite(p.H)) return false;
    const Scalar hmax = n > 0 ? Scalar(p.H.cwiseAbs().maxCoeff()) : Scalar(0);
    const Scalar sym_tol = Scalar(active_set_tuning::symmetry) * std::max(Scalar(1), hmax);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < i; ++j)
        if (abs(p.H(i, j) - p.H(j, i)) > sym_tol) return false;
  }
  // l <= u with l < inf and u > -inf, false for NaN: all in u - l >= 0 (NaN for a NaN side, for
  // l = u = inf and for l = u = -inf; -inf for l = inf or u = -inf otherwise), which vectorizes
  // (short vectors entry by entry; longer ones by a minimum that propagates NaN, in packets)
  auto sides_ok = [](const auto& l, const auto& u) {
    const Eigen::Index k = l.size();
    if (k < 16) {
      bool ok = true;
      for (Eigen::Index i = 0; i < k; ++i) ok &= u(i) - l(i) >= Scalar(0);
      return ok;
    }
    return (u - l).template minCoeff<Eigen::PropagateNaN>() >= Scalar(0);
  };
  return sides_ok(p.lb, p.ub) && sides_ok(p.lA, p.uA);
}

static_assert(QpSolver<ActiveSetSolver<double, 13, 6>>);
static_assert(QpSolver<ActiveSetSolver<double>>);

}  // namespace predik

#include "predik/config.hpp"
#if PREDIK_EXTERN_TEMPLATES  // compiled once in libpredik (src/lib/active_set.cpp, active_set_13_6.cpp)
namespace predik {
extern template class ActiveSetSolver<double>;
/// the static path's QP for a 7-joint arm with one 6-D task in a single-step method (7 joints + 6 slacks)
extern template class ActiveSetSolver<double, 13, 6>;
}  // namespace predik
#endif
