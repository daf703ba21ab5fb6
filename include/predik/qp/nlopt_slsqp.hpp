#pragma once
/// \file
/// NloptSlsqpSolver: the QP solved by NLopt's SLSQP (nlopt::LD_SLSQP), behind
/// the QpSolver concept. It is the reference for tests and benchmarks, not the
/// fast path: it allocates, and it is much slower than ActiveSetSolver.
///
/// Equality rows (lA == uA) are equality constraints, finite row sides are
/// inequality constraints, variable bounds are NLopt bounds; gradients are exact
/// (H x + g, and the rows of A).
///
/// NLopt 2.7.1 (Debian 12) can report success at infeasible points, so the
/// status is ours, never NLopt's: after the run the point is checked for
/// feasibility, and for optimality with multipliers estimated by least squares
/// on the near-active constraints (stationarity, signs). Only a point passing
/// both checks is `optimal`. SLSQP cannot certify infeasibility, so any other
/// final point (infeasible, or feasible but not KKT) is `max_iterations` when the
/// evaluation limit was hit and `numerical_issue` otherwise; nlopt_result()
/// gives NLopt's own code.
///
/// Only code that links NLopt (meson dependency `predik-nlopt`, which defines
/// PREDIK_HAS_NLOPT=1) may include this header.

#if !defined(PREDIK_HAS_NLOPT) || !PREDIK_HAS_NLOPT
#error "predik/qp/nlopt_slsqp.hpp needs NLopt: use the predik-nlopt dependency (defines PREDIK_HAS_NLOPT=1)"
#endif

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <vector>

#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"
#include "predik/qp/solver_concept.hpp"

namespace predik {

/// Tolerances of the a-posteriori check of an SLSQP result.
struct SlsqpCheck {
  double feasibility = 1e-7;   ///< scaled primal violation accepted
  double stationarity = 1e-6;  ///< scaled |H x + g + y_b + A^T y_r| accepted
  double active = 1e-6;        ///< scaled slack below which a constraint counts as active
};

template <class Scalar_ = double, int N_ = Eigen::Dynamic, int M_ = Eigen::Dynamic>
class NloptSlsqpSolver {
 public:
  using Scalar = Scalar_;
  static constexpr int N = N_;
  static constexpr int M = M_;
  using Problem = QpProblem<Scalar, N, M>;
  using Result = QpResult<Scalar, N, M>;

  NloptSlsqpSolver() = default;
  NloptSlsqpSolver(Eigen::Index n, Eigen::Index m) { reserve(n, m); }

  QpSettings& settings() { return settings_; }
  const QpSettings& settings() const { return settings_; }
  SlsqpCheck& check() { return check_; }
  /// NLopt's own return code of the last solve (for diagnostics).
  nlopt::result nlopt_result() const { return last_; }

  void reserve(Eigen::Index n, Eigen::Index m) {
    H_.resize(n, n);
    A_.resize(m, n);
  }

  QpStatus solve(const Problem& p, Result& res);

 private:
  QpStatus run(const Problem& p, Result& res);

  bool valid(const Problem& p) const;

  /// Our status of the final SLSQP point (never trusts NLopt's code).
  QpStatus classify(const Problem& p, const Eigen::VectorXd& x, Result& res) const;

  static double objective_cb(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<NloptSlsqpSolver*>(data);
    ++self->evals_;
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    const Eigen::VectorXd hx = self->H_ * xv;
    if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = hx + self->g_;
    return 0.5 * xv.dot(hx) + self->g_.dot(xv);
  }
  /// a_j x - lA_j = 0
  static void eq_cb(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<NloptSlsqpSolver*>(data);
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    for (unsigned k = 0; k < m; ++k) {
      const Eigen::Index j = self->eq_[k];
      result[k] = self->A_.row(j).dot(xv) - self->lA_(j);
      if (grad)
        for (unsigned i = 0; i < n; ++i) grad[k * n + i] = self->A_(j, i);
    }
  }
  /// lA_j - a_j x <= 0 (finite lower sides), then a_j x - uA_j <= 0 (finite upper sides)
  static void ineq_cb(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<NloptSlsqpSolver*>(data);
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    const std::size_t nl = self->lo_.size();
    for (unsigned k = 0; k < m; ++k) {
      const bool lower = k < nl;
      const Eigen::Index j = lower ? self->lo_[k] : self->hi_[k - nl];
      const double ax = self->A_.row(j).dot(xv);
      result[k] = lower ? self->lA_(j) - ax : ax - self->uA_(j);
      if (grad)
        for (unsigned i = 0; i < n; ++i) grad[k * n + i] = lower ? -self->A_(j, i) : self->A_(j, i);
    }
  }

  QpSettings settings_{};
  SlsqpCheck check_{};
  nlopt::result last_ = nlopt::FAILURE;
  int evals_ = 0;
  Eigen::MatrixXd H_, A_;
  Eigen::VectorXd g_, lA_, uA_;
  std::vector<Eigen::Index> eq_, lo_, hi_;
};

// Members with a body of any size are defined here, outside the class (not inline): g++ at -O2 compiles an
// inline member in every file that calls it, even for a class declared `extern template` (end of this
// file); defined here, the instantiations libpredik holds are compiled once, there.
template <class Scalar_, int N_, int M_>
QpStatus NloptSlsqpSolver<Scalar_, N_, M_>::solve(const Problem& p, Result& res) {
  const Eigen::Index n = p.num_variables(), m = p.num_rows();
  if (!valid(p)) {
    if ((N == Eigen::Dynamic || n == N) && (M == Eigen::Dynamic || m == M) && p.g.size() == n) res.resize(n, m);
    res.status = QpStatus::invalid_input;
    res.iterations = 0;
    res.objective = std::numeric_limits<Scalar>::quiet_NaN();
    return res.status;
  }
  if (res.x.size() != n || res.y_rows.size() != m) res.resize(n, m);
  H_ = p.H.template cast<double>();
  g_ = p.g.template cast<double>();
  A_ = p.A.template cast<double>();
  const double inf = std::numeric_limits<double>::infinity();
  eq_.clear();
  lo_.clear();
  hi_.clear();
  for (Eigen::Index j = 0; j < m; ++j) {
    const double l = double(p.lA(j)), u = double(p.uA(j));
    if (l == u)
      eq_.push_back(j);
    else {
      if (l > -inf) lo_.push_back(j);
      if (u < inf) hi_.push_back(j);
    }
  }
  lA_ = p.lA.template cast<double>();
  uA_ = p.uA.template cast<double>();
  if (!eq_.empty()) {
    // SLSQP needs independent equalities (at most n): keep a maximal independent
    // subset (column-pivoted QR); the final check still tests every row
    Eigen::MatrixXd Aeq_t(n, Eigen::Index(eq_.size()));
    for (std::size_t k = 0; k < eq_.size(); ++k) Aeq_t.col(Eigen::Index(k)) = A_.row(eq_[k]).transpose();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Aeq_t);
    qr.setThreshold(1e-10);
    const Eigen::Index rank = qr.rank();
    std::vector<Eigen::Index> keep;
    for (Eigen::Index k = 0; k < rank; ++k) keep.push_back(eq_[std::size_t(qr.colsPermutation().indices()(k))]);
    std::sort(keep.begin(), keep.end());
    eq_ = keep;
  }

  try {
    return run(p, res);
  } catch (const std::exception&) {  // NLopt refused the problem (e.g. out of memory)
    res.status = QpStatus::numerical_issue;
    return res.status;
  }
}

template <class Scalar_, int N_, int M_>
QpStatus NloptSlsqpSolver<Scalar_, N_, M_>::run(const Problem& p, Result& res) {
  const Eigen::Index n = p.num_variables();
  nlopt::opt opt(nlopt::LD_SLSQP, unsigned(n));
  std::vector<double> lb(static_cast<std::size_t>(n)), ub(static_cast<std::size_t>(n)), x(static_cast<std::size_t>(n));
  const bool warm = settings_.warm_start && res.x.size() == n && res.x.allFinite();
  for (Eigen::Index i = 0; i < n; ++i) {
    lb[std::size_t(i)] = double(p.lb(i));
    ub[std::size_t(i)] = double(p.ub(i));
    const double x0 = warm ? double(res.x(i)) : 0.0;
    x[std::size_t(i)] = std::clamp(x0, lb[std::size_t(i)], ub[std::size_t(i)]);
  }
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_min_objective(&NloptSlsqpSolver::objective_cb, this);
  if (!eq_.empty())
    opt.add_equality_mconstraint(&NloptSlsqpSolver::eq_cb, this, std::vector<double>(eq_.size(), 1e-10));
  if (!lo_.empty() || !hi_.empty())
    opt.add_inequality_mconstraint(&NloptSlsqpSolver::ineq_cb, this,
                                   std::vector<double>(lo_.size() + hi_.size(), 1e-10));
  opt.set_xtol_rel(1e-12);
  opt.set_ftol_rel(1e-14);
  opt.set_maxeval(std::max(100, 10 * settings_.max_iterations));
  evals_ = 0;
  double f = 0;
  last_ = nlopt::FAILURE;
  try {
    last_ = opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    last_ = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    last_ = nlopt::FORCED_STOP;
  } catch (const std::exception&) {
    last_ = nlopt::FAILURE;
  }
  Eigen::VectorXd xv(n);
  for (Eigen::Index i = 0; i < n; ++i) xv(i) = x[std::size_t(i)];
  res.iterations = evals_;
  res.x = xv.template cast<Scalar>();
  res.objective = Scalar(0.5 * xv.dot(H_ * xv) + g_.dot(xv));
  res.status = classify(p, xv, res);
  return res.status;
}

template <class Scalar_, int N_, int M_>
bool NloptSlsqpSolver<Scalar_, N_, M_>::valid(const Problem& p) const {
  const Eigen::Index n = p.H.rows(), m = p.A.rows();
  if (p.H.cols() != n || p.g.size() != n || p.lb.size() != n || p.ub.size() != n) return false;
  if (p.A.cols() != n || p.lA.size() != m || p.uA.size() != m) return false;
  if (!p.H.allFinite() || !p.g.allFinite() || !p.A.allFinite()) return false;
  const double hmax = n > 0 ? double(p.H.cwiseAbs().maxCoeff()) : 0.0;
  if (n > 0 && double((p.H - p.H.transpose()).cwiseAbs().maxCoeff()) > 1e-9 * std::max(1.0, hmax)) return false;
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double l = double(p.lb(i)), u = double(p.ub(i));
    if (std::isnan(l) || std::isnan(u) || l > u || l == inf || u == -inf) return false;
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    const double l = double(p.lA(j)), u = double(p.uA(j));
    if (std::isnan(l) || std::isnan(u) || l > u || l == inf || u == -inf) return false;
  }
  return true;
}

template <class Scalar_, int N_, int M_>
QpStatus NloptSlsqpSolver<Scalar_, N_, M_>::classify(const Problem& p, const Eigen::VectorXd& x, Result& res) const {
  const Eigen::Index n = x.size(), m = A_.rows();
  res.y_bounds.setZero();
  res.y_rows.setZero();
  res.active_bounds.setConstant(ActiveSide::inactive);
  res.active_rows.setConstant(ActiveSide::inactive);
  if (!x.allFinite()) return QpStatus::numerical_issue;
  const Eigen::VectorXd ax = A_ * x;
  // feasibility, and the near-active constraints
  double viol = 0;
  std::vector<Eigen::Index> act;  // column ids: i < n bound i, n + j row j
  std::vector<int> side;          // -1 lower, +1 upper, 0 equality
  auto test = [&](double val, double l, double u, Eigen::Index id) {
    const double sl = std::isfinite(l) ? (l - val) / (1.0 + std::abs(l)) : -1.0;
    const double su = std::isfinite(u) ? (val - u) / (1.0 + std::abs(u)) : -1.0;
    viol = std::max({viol, sl, su});
    if (l == u) {
      act.push_back(id);
      side.push_back(0);
    } else if (sl >= -check_.active) {
      act.push_back(id);
      side.push_back(-1);
    } else if (su >= -check_.active) {
      act.push_back(id);
      side.push_back(1);
    }
  };
  for (Eigen::Index i = 0; i < n; ++i) test(x(i), double(p.lb(i)), double(p.ub(i)), i);
  for (Eigen::Index j = 0; j < m; ++j) test(ax(j), lA_(j), uA_(j), n + j);
  // SLSQP cannot certify infeasibility: an infeasible final point is a failure
  if (viol > check_.feasibility)
    return last_ == nlopt::MAXEVAL_REACHED ? QpStatus::max_iterations : QpStatus::numerical_issue;
  // multipliers: least squares on  H x + g + N y = 0  over the near-active set
  const Eigen::VectorXd grad = H_ * x + g_;
  Eigen::MatrixXd Nm(n, Eigen::Index(act.size()));
  for (std::size_t c = 0; c < act.size(); ++c) {
    if (act[c] < n)
      Nm.col(Eigen::Index(c)) = Eigen::VectorXd::Unit(n, act[c]);
    else
      Nm.col(Eigen::Index(c)) = A_.row(act[c] - n).transpose();
  }
  Eigen::VectorXd y = Eigen::VectorXd::Zero(Eigen::Index(act.size()));
  if (!act.empty()) y = Nm.colPivHouseholderQr().solve(-grad);
  const Eigen::VectorXd resid = grad + Nm * y;
  const double ynorm = y.size() ? y.lpNorm<Eigen::Infinity>() : 0.0;
  const double scale = 1.0 + std::max({grad.lpNorm<Eigen::Infinity>(), (H_ * x).lpNorm<Eigen::Infinity>(),
                                       g_.lpNorm<Eigen::Infinity>(), (Nm * y).lpNorm<Eigen::Infinity>()});
  bool kkt = resid.lpNorm<Eigen::Infinity>() <= check_.stationarity * scale;
  for (std::size_t c = 0; c < act.size(); ++c) {
    const double yc = y(Eigen::Index(c));
    if (side[c] < 0 && yc > check_.stationarity * (1.0 + ynorm)) kkt = false;
    if (side[c] > 0 && yc < -check_.stationarity * (1.0 + ynorm)) kkt = false;
  }
  for (std::size_t c = 0; c < act.size(); ++c) {
    const ActiveSide as = side[c] == 0 ? ActiveSide::equality : (side[c] < 0 ? ActiveSide::lower : ActiveSide::upper);
    const Eigen::Index id = act[c];
    if (id < n) {
      res.y_bounds(id) = Scalar(y(Eigen::Index(c)));
      res.active_bounds(id) = as;
    } else {
      res.y_rows(id - n) = Scalar(y(Eigen::Index(c)));
      res.active_rows(id - n) = as;
    }
  }
  if (kkt) return QpStatus::optimal;
  if (last_ == nlopt::MAXEVAL_REACHED) return QpStatus::max_iterations;
  return QpStatus::numerical_issue;
}

static_assert(QpSolver<NloptSlsqpSolver<double>>);

}  // namespace predik

#include "predik/config.hpp"
#if PREDIK_EXTERN_TEMPLATES  // compiled once in libpredik (src/lib/nlopt_slsqp.cpp)
namespace predik {
extern template class NloptSlsqpSolver<double>;
}  // namespace predik
#endif
