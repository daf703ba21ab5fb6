#pragma once
/// \file
/// The Hessian factor of ActiveSetSolver: H (+ rho I) = L L^T, computed once per H and
/// reused while H is bitwise unchanged. A diagonal H is detected (every off-diagonal entry
/// exactly zero) or declared by the problem (QpProblem::hessian_diagonal: only the diagonal is
/// read, and compared for reuse) and factored in O(n); its triangular solves are then O(n) too.
/// Positive semi-definite H: when a pivot is <= min_pivot max(1, max H_ii), the factor is of
/// H + rho I with rho = proximal_rho max(1, max H_ii) (the proximal path); if that fails
/// too, H is indefinite.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "predik/qp/active_set_tuning.hpp"

namespace predik::detail {

template <class Scalar, int N>
struct HessianFactor {
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using MatNN = Eigen::Matrix<Scalar, N, N>;
  using MatL = Eigen::Matrix<Scalar, N, N, (N == 1) ? Eigen::ColMajor : Eigen::RowMajor>;

  MatL L;                   ///< lower triangle (only the diagonal when `diag`)
  MatNN Hc;                 ///< the H of the factor (for the bitwise reuse test)
  VecN dinv;                ///< 1 / L_ii
  VecN hinv;                ///< 1 / L_ii^2 = 1 / (H_ii + rho) (only when `diag`)
  VecN hd;                  ///< Hc's diagonal, contiguous for the warm guess's sweep (only when `diag`)
  bool diag = false;        ///< H diagonal
  bool declared = false;    ///< the factor is of an H declared diagonal (only its diagonal read)
  bool valid = false;       ///< a factor is stored
  int refinements = 0;      ///< iterative-refinement steps of the Q R method (ill-conditioned H)
  Eigen::Index n = -1;      ///< size of the stored factor
  Scalar rho = Scalar(0);   ///< proximal weight (0: H positive definite)
  std::uint64_t stamp = 0;  ///< changes with every new factor

  void reserve(Eigen::Index nn) {
    L.resize(nn, nn);
    Hc.resize(nn, nn);
    dinv.resize(nn);
    hinv.resize(nn);
    hd.resize(nn);
    valid = false;
  }

  /// H bitwise equal to the H of the stored factor (which never holds NaN); for an H
  /// declared diagonal, its diagonal equal to the stored one (O(n)).
  bool same(const MatNN& H, bool declared_diagonal) const {
    const Eigen::Index nh = H.rows();
    if (!valid || n != nh || declared != declared_diagonal) return false;
    if (declared_diagonal) {
      if constexpr (std::is_floating_point_v<Scalar> && sizeof(Scalar) == sizeof(std::uint64_t)) {
        // bitwise, as the dense test (memcmp), against the contiguous copy hd: the xor of the bit patterns
        // or-ed together, without a branch per entry
        const Scalar* const h = H.data();
        const Eigen::Index step = H.outerStride() + 1;
        std::uint64_t diff = 0;
        for (Eigen::Index i = 0; i < nh; ++i) {
          std::uint64_t a, b;
          std::memcpy(&a, hd.data() + i, sizeof a);
          std::memcpy(&b, h + i * step, sizeof b);
          diff |= a ^ b;
        }
        return diff == 0;
      }
      bool eq = true;  // against the contiguous copy hd, without a branch per entry
      for (Eigen::Index i = 0; i < nh; ++i) eq &= hd(i) == H(i, i);
      return eq;
    }
    if constexpr (std::is_floating_point_v<Scalar>) {
      if (Hc.rows() == nh) return std::memcmp(Hc.data(), H.data(), sizeof(Scalar) * std::size_t(nh * nh)) == 0;
    }
    return Hc.topLeftCorner(nh, nh) == H;
  }

  /// Factors H (a checked, symmetric H); false when H is not positive semi-definite.
  /// `declared_diagonal`: only the diagonal of H is read.
  bool factor(const MatNN& H, bool declared_diagonal = false) {
    namespace tn = active_set_tuning;
    const Eigen::Index nh = H.rows();
    valid = false;
    n = nh;
    declared = declared_diagonal;
    Scalar hmax(0);
    for (Eigen::Index i = 0; i < nh; ++i) hmax = std::max(hmax, Scalar(std::abs(H(i, i))));
    const Scalar scale = std::max(Scalar(1), hmax);
    diag = true;
    for (Eigen::Index j = 0; j < nh && diag && !declared_diagonal; ++j)
      for (Eigen::Index i = 0; i < nh; ++i)
        if (i != j && H(i, j) != Scalar(0)) {
          diag = false;
          break;
        }
    rho = Scalar(0);
    if (!cholesky(H, Scalar(0), Scalar(tn::min_pivot) * scale)) {
      rho = Scalar(tn::proximal_rho) * scale;
      if (!cholesky(H, rho, Scalar(0.5) * rho)) return false;
    }
    if (declared_diagonal)
      for (Eigen::Index i = 0; i < nh; ++i) Hc(i, i) = H(i, i);
    else
      Hc.topLeftCorner(nh, nh) = H;
    valid = true;
    ++stamp;
    if (diag)
      for (Eigen::Index i = 0; i < nh; ++i) {
        dinv(i) = Scalar(1) / L(i, i);  // (the dense case sets it as it goes)
        hinv(i) = dinv(i) * dinv(i);
        hd(i) = H(i, i);
      }
    Scalar lmin = std::numeric_limits<Scalar>::infinity(), lmax(0);
    for (Eigen::Index i = 0; i < nh; ++i) {
      lmin = std::min(lmin, Scalar(L(i, i)));
      lmax = std::max(lmax, Scalar(L(i, i)));
    }
    // refine only when H is ill-conditioned (cond(H) ~ (max L_ii / min L_ii)^2 as an estimate)
    refinements = (rho > Scalar(0) || lmax > Scalar(tn::ill_conditioned) * lmin) ? 2 : 0;
    return true;
  }

  /// out = L^{-1} in (in and out may alias); entries before `from` of in are zero.
  template <class In, class Out>
  void lsolve(const In& in, Out& out, Eigen::Index from = 0) const {
    for (Eigen::Index i = 0; i < from; ++i) out(i) = Scalar(0);
    if (diag) {
      for (Eigen::Index i = from; i < n; ++i) out(i) = in(i) / L(i, i);
      return;
    }
    for (Eigen::Index i = from; i < n; ++i)
      out(i) = (in(i)-L.row(i).segment(from, i - from).dot(out.segment(from, i - from))) / L(i, i);
  }

  /// out = L^{-T} w; destroys w.
  template <class Out>
  void ltsolve(VecN& w, Out& out) const {
    if (diag) {
      for (Eigen::Index i = 0; i < n; ++i) out(i) = w(i) / L(i, i);
      return;
    }
    for (Eigen::Index i = n - 1; i >= 0; --i) {
      const Scalar xi = w(i) / L(i, i);
      out(i) = xi;
      w.head(i) -= xi * L.row(i).head(i).transpose();
    }
  }

 private:
  /// L L^T = H + rho I; false when a pivot is <= min_pivot. O(n) for a diagonal H.
  bool cholesky(const MatNN& H, Scalar r, Scalar min_pivot) {
    const Eigen::Index nh = H.rows();
    if (diag) {
      for (Eigen::Index j = 0; j < nh; ++j) {
        const Scalar s = H(j, j) + r;
        if (!(s > min_pivot)) return false;
        L(j, j) = std::sqrt(s);
      }
      return true;
    }
    for (Eigen::Index j = 0; j < nh; ++j) {
      Scalar s = H(j, j) + r - L.row(j).head(j).squaredNorm();
      if (!(s > min_pivot)) return false;
      const Scalar ljj = std::sqrt(s);
      L(j, j) = ljj;
      // one division per column: the next columns wait on this one, and a product is several
      // times shorter than a division on that path
      const Scalar inv = Scalar(1) / ljj;
      dinv(j) = inv;
      for (Eigen::Index i = j + 1; i < nh; ++i) L(i, j) = (H(i, j) - L.row(i).head(j).dot(L.row(j).head(j))) * inv;
    }
    return true;
  }
};

}  // namespace predik::detail
