#pragma once
/// \file
/// What a QP solver offers, as a C++20 concept (no virtual calls). Solvers are
/// class templates `Solver<Scalar, N, M>` so that a caller with compile-time
/// sizes gets a workspace without heap allocation:
///
///   S solver;                       // or S solver(n, m) for dynamic sizes
///   solver.settings().tolerance = 1e-9;
///   QpStatus st = solver.solve(problem, result);   // warm-starts from result
///                                                  // when settings().warm_start
#include <concepts>

#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"

namespace predik {

template <class S>
concept QpSolver = requires(S s, const S cs, const QpProblem<typename S::Scalar, S::N, S::M>& problem,
                            QpResult<typename S::Scalar, S::N, S::M>& result) {
  typename S::Scalar;
  { S::N } -> std::convertible_to<int>;
  { S::M } -> std::convertible_to<int>;
  { s.settings() } -> std::same_as<QpSettings&>;
  { cs.settings() } -> std::same_as<const QpSettings&>;
  {s.reserve(Eigen::Index{}, Eigen::Index{})};  // size the workspace (no-op for fixed sizes)
  { s.solve(problem, result) } -> std::same_as<QpStatus>;
};

}  // namespace predik
