#pragma once
/// \file
/// Settings, statuses and results shared by every QP solver (Ruckig/DAQP style:
/// numerical outcomes are statuses, never exceptions).

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

#include "predik/qp/problem.hpp"

namespace predik {

/// Outcome of a QP solve. The numeric values are fixed (they appear in logs and JSON).
enum class QpStatus : int {
  optimal = 0,
  infeasible = 1,
  unbounded_or_nonconvex = 2,
  max_iterations = 3,
  invalid_input = 4,
  numerical_issue = 5,
};

constexpr std::string_view to_string(QpStatus s) {
  switch (s) {
    case QpStatus::optimal:
      return "optimal";
    case QpStatus::infeasible:
      return "infeasible";
    case QpStatus::unbounded_or_nonconvex:
      return "unbounded_or_nonconvex";
    case QpStatus::max_iterations:
      return "max_iterations";
    case QpStatus::invalid_input:
      return "invalid_input";
    case QpStatus::numerical_issue:
      return "numerical_issue";
  }
  return "unknown";
}

/// State of one bound or one row in a working set.
enum class ActiveSide : std::int8_t {
  inactive = 0,
  lower = -1,    ///< held at its lower bound
  upper = 1,     ///< held at its upper bound
  equality = 2,  ///< lower == upper, always active
};

struct QpSettings {
  double tolerance = 1e-9;    ///< feasibility / optimality tolerance (scaled)
  int max_iterations = 1000;  ///< working-set changes (active set) or SQP iterations
  bool warm_start = false;    ///< start from result.active_bounds / active_rows (and result.x where used)
};

template <class Scalar_ = double, int N_ = Eigen::Dynamic, int M_ = Eigen::Dynamic>
struct QpResult {
  using Scalar = Scalar_;
  static constexpr int N = N_;
  static constexpr int M = M_;

  QpStatus status = QpStatus::invalid_input;
  Eigen::Matrix<Scalar, N, 1> x;         ///< solution (n)
  Eigen::Matrix<Scalar, N, 1> y_bounds;  ///< bound multipliers (n): < 0 at lower, > 0 at upper
  Eigen::Matrix<Scalar, M, 1> y_rows;    ///< row multipliers (m): same sign convention
  Scalar objective = Scalar(0);          ///< 1/2 x^T H x + g^T x
  int iterations = 0;
  Eigen::Matrix<ActiveSide, N, 1> active_bounds;  ///< final working set, bounds
  Eigen::Matrix<ActiveSide, M, 1> active_rows;    ///< final working set, rows

  QpResult() {
    if constexpr (N != Eigen::Dynamic && M != Eigen::Dynamic) resize(N, M);
  }
  QpResult(Eigen::Index n, Eigen::Index m) { resize(n, m); }

  void resize(Eigen::Index n, Eigen::Index m) {
    x.setZero(n);
    y_bounds.setZero(n);
    y_rows.setZero(m);
    active_bounds.setConstant(n, ActiveSide::inactive);
    active_rows.setConstant(m, ActiveSide::inactive);
  }
};

}  // namespace predik

namespace Eigen {
template <>
struct NumTraits<predik::ActiveSide> : GenericNumTraits<std::int8_t> {};
}  // namespace Eigen
