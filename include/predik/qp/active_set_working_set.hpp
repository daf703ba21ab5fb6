#pragma once
/// \file
/// The working set of the Gram dual method and its factor: the constraints of W (index,
/// side, equality flag, multiplier) and the Cholesky factor C C^T = G_W of their Gram
/// matrix in the metric of H^{-1}, G_ij = n_i^T H^{-1} n_j. Entering a constraint appends
/// one row of C (O(k^2) with the column of G), leaving one is a Givens downdate of the
/// rows after it (O(k^2)): the cost follows the number k of active constraints, not n.

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "predik/qp/active_set_tuning.hpp"

namespace predik::detail {

/// The rows of A with a finite side (rows with both sides infinite never bind: the IK keeps its
/// limits that became bounds as such rows), in order, into `live`; returns their number.
template <class VecL, class VecI>
Eigen::Index live_rows(const VecL& lA, const VecL& uA, VecI& live) {
  using Scalar = typename VecL::Scalar;
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < lA.size(); ++j) {
    live(k) = int(j);
    k += lA(j) > -inf || uA(j) < inf ? 1 : 0;
  }
  return k;
}

template <class Scalar, int N>
class GramWorkingSet {
 public:
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using MatC = Eigen::Matrix<Scalar, N, N, (N == 1) ? Eigen::ColMajor : Eigen::RowMajor>;

  void reserve(Eigen::Index n) {
    C_.resize(n, n);
    cinv_.resize(n);
    id_.resize(n);
    side_.resize(n);
    eq_.resize(n);
    lambda.resize(n);
    k_ = 0;
  }

  Eigen::Index size() const { return k_; }
  void clear() { k_ = 0; }
  int id(Eigen::Index i) const { return id_(i); }
  int side(Eigen::Index i) const { return side_(i); }
  bool equality(Eigen::Index i) const { return eq_(i); }
  Scalar pivot(Eigen::Index i) const { return C_(i, i); }
  bool contains(Eigen::Index c) const {
    for (Eigen::Index i = 0; i < k_; ++i)
      if (id_(i) == c) return true;
    return false;
  }

  /// w = C^{-1} g (first k entries); may alias. Short rows (the IK's working sets) in plain
  /// loops, where the set-up of a vectorized segment costs more than its arithmetic (four
  /// accumulators break the dependency chain of the dot product); long rows vectorized.
  void forward(const VecN& g, VecN& w) const {
    for (Eigen::Index i = 0; i < k_; ++i) {
      const Scalar* ci = &C_(i, 0);
      Scalar s0(0), s1(0), s2(0), s3(0);
      if (i > kShort) {
        s0 = Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>(ci, i).dot(w.head(i));
      } else {
        Eigen::Index l = 0;
        for (; l + 4 <= i; l += 4) {
          s0 += ci[l] * w(l);
          s1 += ci[l + 1] * w(l + 1);
          s2 += ci[l + 2] * w(l + 2);
          s3 += ci[l + 3] * w(l + 3);
        }
        for (; l < i; ++l) s0 += ci[l] * w(l);
      }
      w(i) = (g(i) - ((s0 + s1) + (s2 + s3))) * cinv_(i);
    }
  }
  /// r = C^{-T} w (first k entries); destroys w.
  void backward(VecN& w, VecN& r) const {
    for (Eigen::Index i = k_ - 1; i >= 0; --i) {
      const Scalar* ci = &C_(i, 0);
      const Scalar ri = w(i) * cinv_(i);
      r(i) = ri;
      if (i > kShort)
        w.head(i) -= ri * Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>(ci, i);
      else
        for (Eigen::Index l = 0; l < i; ++l) w(l) -= ri * ci[l];
    }
  }

  /// Appends constraint c with w = C^{-1} g_Wc and the Schur complement delta > 0 of g_cc.
  void append(int c, int side, bool eq, const VecN& w, Scalar delta, Scalar lam) {
    const Eigen::Index k = k_;
    Scalar* ck = &C_(k, 0);
    for (Eigen::Index l = 0; l < k; ++l) ck[l] = w(l);
    C_(k, k) = std::sqrt(delta);
    cinv_(k) = Scalar(1) / C_(k, k);
    id_(k) = c;
    side_(k) = side;
    eq_(k) = eq;
    lambda(k) = lam;
    k_ = k + 1;
  }

  /// Removes position j: rows after j move up one (each then has one entry right of its
  /// diagonal), and Givens rotations of neighbouring columns restore the triangle.
  void remove(Eigen::Index j) {
    const Eigen::Index k = k_;
    for (Eigen::Index r = j; r + 1 < k; ++r) {
      Scalar* dst = &C_(r, 0);
      const Scalar* src = &C_(r + 1, 0);
      for (Eigen::Index l = 0; l <= r + 1; ++l) dst[l] = src[l];
      id_(r) = id_(r + 1);
      side_(r) = side_(r + 1);
      eq_(r) = eq_(r + 1);
      lambda(r) = lambda(r + 1);
    }
    for (Eigen::Index q = j; q + 1 < k; ++q) {
      const Scalar a = C_(q, q), b = C_(q, q + 1);
      const Scalar h = std::sqrt(a * a + b * b);
      const Scalar cs = a / h, sn = b / h;
      C_(q, q) = h;
      C_(q, q + 1) = Scalar(0);
      for (Eigen::Index r = q + 1; r + 1 < k; ++r) {
        const Scalar t1 = C_(r, q), t2 = C_(r, q + 1);
        C_(r, q) = cs * t1 + sn * t2;
        C_(r, q + 1) = -sn * t1 + cs * t2;
      }
    }
    for (Eigen::Index r = j; r + 1 < k; ++r) cinv_(r) = Scalar(1) / C_(r, r);
    k_ = k - 1;
  }

  VecN lambda;  ///< multipliers u >= 0 (free on equalities), in the order of W

 private:
  static constexpr Eigen::Index kShort = active_set_tuning::short_row;  ///< rows up to this length in plain loops

  MatC C_;
  VecN cinv_;  ///< 1 / C_ii: the triangular solves are chains of dependent steps, where a product is
               ///< several times shorter than a division
  Eigen::Matrix<int, N, 1> id_, side_;
  Eigen::Matrix<bool, N, 1> eq_;
  Eigen::Index k_ = 0;
};

}  // namespace predik::detail
