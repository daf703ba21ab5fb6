#pragma once
/// \file
/// The dense convex QP that every solver in predik accepts:
///
///   minimize    1/2 x^T H x + g^T x
///   subject to  lb <= x <= ub,   lA <= A x <= uA
///
/// A row with lA == uA is an equality. Infinite bounds (+-infinity) are allowed.
/// Sizes are compile-time where the caller knows them (N variables, M rows),
/// Eigen::Dynamic otherwise. No member allocates after resize().

#include <Eigen/Core>
#include <limits>

namespace predik {

template <class Scalar_ = double, int N_ = Eigen::Dynamic, int M_ = Eigen::Dynamic>
struct QpProblem {
  using Scalar = Scalar_;
  static constexpr int N = N_;  ///< variables (compile-time, or Eigen::Dynamic)
  static constexpr int M = M_;  ///< general rows (compile-time, or Eigen::Dynamic)
  using VectorN = Eigen::Matrix<Scalar, N, 1>;
  using VectorM = Eigen::Matrix<Scalar, M, 1>;
  using MatrixNN = Eigen::Matrix<Scalar, N, N>;
  using MatrixMN = Eigen::Matrix<Scalar, M, N, (N == 1 && M != 1) ? Eigen::ColMajor : Eigen::RowMajor>;

  MatrixNN H;  ///< n x n, symmetric positive semi-definite
  VectorN g;   ///< n
  VectorN lb;  ///< n, may hold -infinity
  VectorN ub;  ///< n, may hold +infinity
  MatrixMN A;  ///< m x n
  VectorM lA;  ///< m, may hold -infinity
  VectorM uA;  ///< m, may hold +infinity
  /// The caller's promise that H is diagonal (its off-diagonal entries are zero). The
  /// active-set solver then reads only the diagonal of H: its checks and the test for an
  /// unchanged H cost O(n) instead of O(n^2). Off by default (H is then inspected and a
  /// diagonal H is still detected, in O(n^2)).
  bool hessian_diagonal = false;

  QpProblem() {
    if constexpr (N != Eigen::Dynamic && M != Eigen::Dynamic) resize(N, M);
  }
  QpProblem(Eigen::Index n, Eigen::Index m) { resize(n, m); }

  /// Sizes every member and resets it: H = 0, g = 0, unbounded bounds and rows.
  void resize(Eigen::Index n, Eigen::Index m) {
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    H.setZero(n, n);
    g.setZero(n);
    lb.setConstant(n, -inf);
    ub.setConstant(n, inf);
    A.setZero(m, n);
    lA.setConstant(m, -inf);
    uA.setConstant(m, inf);
    hessian_diagonal = false;
  }

  Eigen::Index num_variables() const { return H.rows(); }
  Eigen::Index num_rows() const { return A.rows(); }

  /// 1/2 x^T H x + g^T x
  template <class Derived>
  Scalar objective(const Eigen::MatrixBase<Derived>& x) const {
    return Scalar(0.5) * x.dot(H * x) + g.dot(x);
  }
};

}  // namespace predik
