#pragma once
// Test support for the QP layer: scaled KKT residuals and seeded random QPs.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"

namespace predik::test {

/// Scaled KKT residuals of (x, y) for the QP (convention of result.hpp:
/// H x + g + y_bounds + A^T y_rows = 0, y < 0 at a lower side, y > 0 at an upper side).
struct Kkt {
  double primal = 0;           ///< max violation / (1 + |bound|)
  double stationarity = 0;     ///< |H x + g + y_b + A^T y_r|_inf / (1 + max of the terms)
  double dual_sign = 0;        ///< |y| on a side that is infinite, / (1 + |y|_inf)
  double complementarity = 0;  ///< |y| * slack / ((1 + |y|_inf) (1 + |bound| + |value|))
  double max() const { return std::max({primal, stationarity, dual_sign, complementarity}); }
};

template <class P, class R>
Kkt kkt_residuals(const P& p, const R& r) {
  Kkt k;
  const Eigen::VectorXd x = r.x.template cast<double>();
  const Eigen::VectorXd yb = r.y_bounds.template cast<double>();
  const Eigen::VectorXd yr = r.y_rows.template cast<double>();
  const Eigen::MatrixXd H = p.H.template cast<double>();
  const Eigen::MatrixXd A = p.A.template cast<double>();
  const Eigen::VectorXd g = p.g.template cast<double>();
  const Eigen::VectorXd hx = H * x, aty = A.transpose() * yr, ax = A * x;
  const Eigen::VectorXd st = hx + g + yb + aty;
  auto inf_norm = [](const Eigen::VectorXd& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0; };
  const double scale = 1.0 + std::max({inf_norm(hx), inf_norm(g), inf_norm(yb), inf_norm(aty)});
  k.stationarity = inf_norm(st) / scale;
  const double ymax = 1.0 + std::max(inf_norm(yb), inf_norm(yr));
  auto side = [&](double val, double l, double u, double y) {
    if (std::isfinite(l)) k.primal = std::max(k.primal, (l - val) / (1.0 + std::abs(l)));
    if (std::isfinite(u)) k.primal = std::max(k.primal, (val - u) / (1.0 + std::abs(u)));
    if (y < 0) {
      if (!std::isfinite(l))
        k.dual_sign = std::max(k.dual_sign, -y / ymax);
      else
        k.complementarity =
            std::max(k.complementarity, -y * std::abs(val - l) / (ymax * (1 + std::abs(l) + std::abs(val))));
    } else if (y > 0) {
      if (!std::isfinite(u))
        k.dual_sign = std::max(k.dual_sign, y / ymax);
      else
        k.complementarity =
            std::max(k.complementarity, y * std::abs(u - val) / (ymax * (1 + std::abs(u) + std::abs(val))));
    }
  };
  for (Eigen::Index i = 0; i < x.size(); ++i) side(x(i), double(p.lb(i)), double(p.ub(i)), yb(i));
  for (Eigen::Index j = 0; j < ax.size(); ++j) side(ax(j), double(p.lA(j)), double(p.uA(j)), yr(j));
  return k;
}

/// Kinds of random problems.
enum class QpKind { feasible, degenerate, psd, many_active, equality, infeasible, unbounded };
constexpr int qp_kind_count = 7;

inline const char* kind_name(QpKind k) {
  switch (k) {
    case QpKind::feasible:
      return "feasible";
    case QpKind::degenerate:
      return "degenerate";
    case QpKind::psd:
      return "psd";
    case QpKind::many_active:
      return "many_active";
    case QpKind::equality:
      return "equality";
    case QpKind::infeasible:
      return "infeasible";
    case QpKind::unbounded:
      return "unbounded";
  }
  return "?";
}

/// A seeded random QP of the given kind with n variables and about m rows
/// (degenerate and infeasible kinds append rows). Feasible kinds contain a known
/// feasible point x0 by construction; infeasible ones contain a contradiction.
inline QpProblem<double> random_qp(std::mt19937_64& rng, QpKind kind, int n, int m) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unif(0.0, 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  auto coin = [&](double prob) { return unif(rng) < prob; };
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0(i) = 2 * unif(rng) - 1;

  // rows of the base problem
  int extra = 0;
  if (kind == QpKind::degenerate) extra = 2 + int(unif(rng) * 5);
  if (kind == QpKind::infeasible) extra = 2;
  const int mt = m + extra;
  QpProblem<double> p(n, mt);
  // Hessian
  const bool psd = kind == QpKind::psd || kind == QpKind::unbounded;
  if (psd) {
    const int rank = kind == QpKind::unbounded ? std::max(0, n - 1 - int(unif(rng) * 2)) : int(unif(rng) * n);
    Eigen::MatrixXd B(n, std::max(rank, 1));
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < B.cols(); ++c) B(i, c) = gauss(rng);
    if (rank == 0) B.setZero();
    p.H = B * B.transpose();
    if (kind == QpKind::unbounded) {
      // the last variable is outside the range of H and of every row: free, with a linear term
      p.H.row(n - 1).setZero();
      p.H.col(n - 1).setZero();
    }
  } else if (kind == QpKind::degenerate && coin(0.5)) {
    p.H.setIdentity();  // ties: many equal curvatures
  } else {
    Eigen::MatrixXd B(n, n);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < n; ++c) B(i, c) = gauss(rng);
    p.H = B * B.transpose() / n + 0.05 * Eigen::MatrixXd::Identity(n, n);
  }
  p.H = 0.5 * (p.H + p.H.transpose()).eval();
  for (int i = 0; i < n; ++i) p.g(i) = gauss(rng) * (kind == QpKind::many_active ? 50.0 : 2.0);
  if (kind == QpKind::degenerate && coin(0.5)) {
    // push the unconstrained minimizer to a lattice point outside the box: ties in violations
    for (int i = 0; i < n; ++i) p.g(i) = -(p.H.row(i).sum()) * 3.0;
  }

  // variable bounds around x0
  for (int i = 0; i < n; ++i) {
    const bool box = psd || kind == QpKind::many_active || coin(0.7);
    if (kind == QpKind::unbounded && i == n - 1) continue;
    if (!box) continue;
    p.lb(i) = x0(i) - (coin(0.1) ? 0.0 : 2 * unif(rng));
    p.ub(i) = x0(i) + (coin(0.1) ? 0.0 : 2 * unif(rng));
    if (!psd && kind != QpKind::many_active && coin(0.15))
      p.lb(i) = -inf;
    else if (!psd && kind != QpKind::many_active && coin(0.15))
      p.ub(i) = inf;
  }
  if (kind == QpKind::unbounded) p.g(n - 1) = -1.0 - unif(rng);

  // general rows
  for (int j = 0; j < m; ++j) {
    for (int c = 0; c < n; ++c) p.A(j, c) = gauss(rng);
    if (kind == QpKind::unbounded) p.A(j, n - 1) = 0.0;
    const double ax = p.A.row(j).dot(x0);
    const double u = unif(rng);
    const bool eq = kind == QpKind::equality ? coin(0.6) : coin(0.15);
    if (eq) {
      p.lA(j) = p.uA(j) = ax;
    } else if (u < 0.3) {
      p.lA(j) = ax - unif(rng);
      p.uA(j) = ax + unif(rng);
    } else if (u < 0.55) {
      p.lA(j) = ax - (coin(0.2) ? 0.0 : unif(rng));
    } else if (u < 0.8) {
      p.uA(j) = ax + (coin(0.2) ? 0.0 : unif(rng));
    } else {
      p.lA(j) = ax - 3 * unif(rng);
      p.uA(j) = ax + 3 * unif(rng);
    }
  }

  if (kind == QpKind::degenerate) {
    // duplicated, scaled, negated and combined rows, and duplicated equalities
    for (int j = m; j < mt; ++j) {
      const double u = unif(rng);
      if (m == 0 || u < 0.2) {
        // a bound written as a row
        const int i = int(unif(rng) * n) % n;
        p.A.row(j).setZero();
        p.A(j, i) = 1.0;
        p.lA(j) = p.lb(i);
        p.uA(j) = p.ub(i);
        if (p.lA(j) == -inf && p.uA(j) == inf) p.lA(j) = x0(i) - 1;
        continue;
      }
      const int src = int(unif(rng) * m) % m;
      if (u < 0.5) {
        p.A.row(j) = p.A.row(src);
        p.lA(j) = p.lA(src);
        p.uA(j) = p.uA(src);
      } else if (u < 0.7) {
        const double s = coin(0.5) ? 2.0 : -3.0;
        p.A.row(j) = s * p.A.row(src);
        p.lA(j) = s > 0 ? s * p.lA(src) : s * p.uA(src);
        p.uA(j) = s > 0 ? s * p.uA(src) : s * p.lA(src);
      } else {
        const int src2 = int(unif(rng) * m) % m;
        p.A.row(j) = p.A.row(src) + p.A.row(src2);
        // implied bounds (exactly the sum: active together with its sources)
        p.lA(j) = p.lA(src) + p.lA(src2);
        p.uA(j) = p.uA(src) + p.uA(src2);
        if (std::isnan(p.lA(j))) p.lA(j) = -inf;
        if (std::isnan(p.uA(j))) p.uA(j) = inf;
        if (src == src2) {
          p.lA(j) = 2 * p.lA(src);
          p.uA(j) = 2 * p.uA(src);
        }
      }
    }
  }
  if (kind == QpKind::infeasible) {
    Eigen::RowVectorXd a(n);
    for (int c = 0; c < n; ++c) a(c) = gauss(rng);
    const int variant = int(unif(rng) * 3);
    const double gap = 0.05 + unif(rng);
    const double c0 = a.dot(x0);
    p.A.row(m) = a;
    if (variant == 0) {
      // a x <= c and a x >= c + gap
      p.A.row(m + 1) = a;
      p.uA(m) = c0;
      p.lA(m + 1) = c0 + gap;
    } else if (variant == 1) {
      // a x = c and 2 a x = 2 c + gap
      p.A.row(m + 1) = 2 * a;
      p.lA(m) = p.uA(m) = c0;
      p.lA(m + 1) = p.uA(m + 1) = 2 * c0 + gap;
    } else {
      // a box and a row beyond its reach
      for (int i = 0; i < n; ++i) {
        if (p.lb(i) == -inf) p.lb(i) = x0(i) - 1;
        if (p.ub(i) == inf) p.ub(i) = x0(i) + 1;
      }
      double hi = 0;
      for (int i = 0; i < n; ++i) hi += std::max(a(i) * p.lb(i), a(i) * p.ub(i));
      p.lA(m) = hi + gap;
      p.A.row(m + 1) = a;
      p.uA(m + 1) = hi + 2 * gap + 1;
    }
  }
  return p;
}

}  // namespace predik::test
