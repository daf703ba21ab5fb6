#pragma once
/// \file
/// Checks that a QpProblem is one the QP layer is meant for, and says why not:
///
///   - sizes agree (H n x n, g, lb, ub of n, A m x n, lA, uA of m);
///   - H, g and A are finite, no bound is NaN, no lower bound is +inf and no
///     upper bound -inf, lb_i <= ub_i and lA_j <= uA_j;
///   - H is symmetric: |H_ij - H_ji| <= 1e-12 max(1, |H_ij|, |H_ji|);
///   - H is positive semi-definite (the problem is convex): H + delta I has a
///     Cholesky factor, delta = 1e-9 max(1, max |H_ij|); when it has none, the
///     smallest eigenvalue is computed for the message.
///
/// The solvers of predik are for convex QPs; on a nonconvex one a local method
/// may stop at a saddle point and call it optimal. The check costs one
/// Cholesky factorization (n^3 / 3 flops): call it once per problem at input
/// (the `predik qp` command does), not in a control loop, where the IK builds
/// convex problems by construction.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "predik/qp/problem.hpp"

namespace predik {

/// The first defect of `p` as one line naming the entry (e.g. "H is not
/// symmetric: H[0][1] = 1 but H[1][0] = 2"), or an empty string when `p` is a
/// valid convex QP. `H`, `g`, `A`, `lb`, `ub`, `lA`, `uA` are the names used.
template <class Scalar, int N, int M>
std::string qp_problem_defect(const QpProblem<Scalar, N, M>& p) {
  using std::abs;
  std::ostringstream out;
  out.precision(17);
  const Eigen::Index n = p.H.rows(), m = p.A.rows();
  if (p.H.cols() != n || p.g.size() != n || p.lb.size() != n || p.ub.size() != n || (m > 0 && p.A.cols() != n) ||
      p.lA.size() != m || p.uA.size() != m) {
    out << "inconsistent sizes: H " << p.H.rows() << " x " << p.H.cols() << ", g " << p.g.size() << ", lb "
        << p.lb.size() << ", ub " << p.ub.size() << ", A " << p.A.rows() << " x " << p.A.cols() << ", lA "
        << p.lA.size() << ", uA " << p.uA.size();
    return out.str();
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k)
      if (!std::isfinite(double(p.H(i, k)))) {
        out << "H[" << i << "][" << k << "] = " << double(p.H(i, k)) << " is not finite";
        return out.str();
      }
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(double(p.g(i)))) {
      out << "g[" << i << "] = " << double(p.g(i)) << " is not finite";
      return out.str();
    }
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index k = 0; k < n; ++k)
      if (!std::isfinite(double(p.A(j, k)))) {
        out << "A[" << j << "][" << k << "] = " << double(p.A(j, k)) << " is not finite";
        return out.str();
      }
  const auto bounds = [&](const auto& lo, const auto& hi, const char* lo_name, const char* hi_name, const char* what,
                          Eigen::Index count) -> bool {
    for (Eigen::Index i = 0; i < count; ++i) {
      const double l = double(lo(i)), u = double(hi(i));
      if (std::isnan(l) || std::isnan(u)) {
        out << what << " " << i << ": a bound is NaN (" << lo_name << " = " << l << ", " << hi_name << " = " << u
            << ")";
        return false;
      }
      if (l == inf || u == -inf) {
        out << what << " " << i << ": " << (l == inf ? lo_name : hi_name) << " = " << (l == inf ? l : u)
            << " is an empty bound";
        return false;
      }
      if (l > u) {
        out << what << " " << i << ": " << lo_name << " = " << l << " > " << hi_name << " = " << u
            << " (no feasible point)";
        return false;
      }
    }
    return true;
  };
  if (!bounds(p.lb, p.ub, "lb", "ub", "variable", n)) return out.str();
  if (!bounds(p.lA, p.uA, "lA", "uA", "row", m)) return out.str();

  double scale = 1.0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k) {
      const double a = double(p.H(i, k)), b = double(p.H(k, i));
      scale = std::max(scale, abs(a));
      if (k > i && abs(a - b) > 1e-12 * std::max({1.0, abs(a), abs(b)})) {
        out << "H is not symmetric: H[" << i << "][" << k << "] = " << a << " but H[" << k << "][" << i << "] = " << b;
        return out.str();
      }
    }
  if (n == 0) return {};
  // Convexity: H + delta I = L L^T exists iff the smallest eigenvalue of H is above -delta.
  const Eigen::MatrixXd H = p.H.template cast<double>();
  const double delta = 1e-9 * scale;
  Eigen::LLT<Eigen::MatrixXd> llt(H + delta * Eigen::MatrixXd::Identity(n, n));
  if (llt.info() == Eigen::Success) return {};
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H, Eigen::EigenvaluesOnly);
  out.precision(6);
  out << "H is not positive semi-definite (the QP is not convex): its smallest eigenvalue is "
      << (eig.info() == Eigen::Success ? eig.eigenvalues()(0) : std::nan("")) << " (tolerance " << -delta
      << "); the solvers of predik are for convex QPs";
  return out.str();
}

}  // namespace predik
