#pragma once
/// \file
/// Comprehensive motion transformation matrix of any order (Section III-B,
/// Eq. 30, 33, 34, generalized to any order as in docs/corrections.md): `Cmtm<Scalar, Order>` is
/// the block lower-triangular Toeplitz matrix T(A) of the truncated Taylor
/// series of the motion transform A(t) (Eq. 26), with Order + 1 block rows of
/// 6 x 6; Order = 2 is the paper's 18 x 18 matrix. Its k-th sub-diagonal block
/// is A^{(k)} / k!, where
///   A^{(p+1)} = sum_{k=0..p} binom(p, k) A^{(p-k)} [v^{(k)} x6]
/// and v is the body velocity (in the moving frame, angular first).
///
/// This dense class is the reference the structured kinematics is tested
/// against; the hot paths never build it.

#include <array>

#include <Eigen/Core>

#include "predik/spatial/constants.hpp"
#include "predik/spatial/skew.hpp"
#include "predik/spatial/transform.hpp"

namespace predik {

template <class Scalar, int Order>
class Cmtm {
  static_assert(Order >= 0);

 public:
  static constexpr int order = Order;
  static constexpr int size = 6 * (Order + 1);
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  using Dense = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;  ///< size x size
  /// body velocity and its derivatives: v[k] = v^{(k)}, k = 0..Order-1 (local frame)
  using BodyVelocities = std::array<Vector6, static_cast<std::size_t>(Order > 0 ? Order : 1)>;

  /// Identity (A = I, v = 0).
  Cmtm() {
    blocks_[0].setIdentity();
    for (int k = 1; k <= Order; ++k) blocks_[k].setZero();
  }

  /// T(A) from a transform and its local body velocity derivatives (Eq. 30
  /// for Order = 2).
  Cmtm(const Transform<Scalar>& A, const BodyVelocities& v) {
    std::array<Matrix6, Order + 1> D;  // A^{(k)}
    D[0] = A.matrix6();
    std::array<Matrix6, Order> X;
    for (int k = 0; k < Order; ++k) X[k] = cross6(v[static_cast<std::size_t>(k)]);
    for (int p = 0; p < Order; ++p) {
      Matrix6 acc = Matrix6::Zero();
      for (int k = 0; k <= p; ++k) acc += Scalar(detail::binomial(p, k)) * (D[p - k] * X[k]);
      D[p + 1] = acc;
    }
    for (int k = 0; k <= Order; ++k) blocks_[k] = D[k] / Scalar(detail::factorial(k));
  }

  /// From blocks B_k = A^{(k)} / k! directly.
  static Cmtm from_blocks(const std::array<Matrix6, Order + 1>& blocks) {
    Cmtm c;
    c.blocks_ = blocks;
    return c;
  }

  /// The k-th sub-diagonal block, A^{(k)} / k!.
  const Matrix6& block(int k) const { return blocks_[static_cast<std::size_t>(k)]; }
  /// A^{(k)} (the k-th time derivative of the 6x6 transform).
  Matrix6 derivative(int k) const { return Scalar(detail::factorial(k)) * blocks_[static_cast<std::size_t>(k)]; }

  /// Toeplitz product: block k of T(A) T(B) is sum_{i+j=k} A_i B_j (= T(AB) by
  /// the Leibniz rule).
  Cmtm operator*(const Cmtm& b) const {
    Cmtm c;
    for (int k = 0; k <= Order; ++k) {
      Matrix6 acc = Matrix6::Zero();
      for (int i = 0; i <= k; ++i) acc += blocks_[i] * b.blocks_[k - i];
      c.blocks_[k] = acc;
    }
    return c;
  }

  /// T(A)^{-1} = T(A^{-1}) (Eq. 34 and its higher-order form), by block
  /// forward substitution: C_0 = A_0^{-1}, C_k = -A_0^{-1} sum_{i=1..k} A_i C_{k-i}.
  /// A_0^{-1} uses Eq. 27 (no general matrix inverse).
  Cmtm inverse() const {
    Cmtm c;
    Matrix6 A0inv;
    const auto R = blocks_[0].template topLeftCorner<3, 3>();
    const Eigen::Matrix<Scalar, 3, 3> pxR = blocks_[0].template bottomLeftCorner<3, 3>();
    A0inv.setZero();
    A0inv.template topLeftCorner<3, 3>() = R.transpose();
    A0inv.template bottomRightCorner<3, 3>() = R.transpose();
    // -R^T [p] = -R^T ([p] R) R^T
    A0inv.template bottomLeftCorner<3, 3>() = -(R.transpose() * pxR * R.transpose());
    c.blocks_[0] = A0inv;
    for (int k = 1; k <= Order; ++k) {
      Matrix6 acc = Matrix6::Zero();
      for (int i = 1; i <= k; ++i) acc += blocks_[i] * c.blocks_[k - i];
      c.blocks_[k] = -(A0inv * acc);
    }
    return c;
  }

  /// The 6(Order+1) x 6(Order+1) matrix.
  Dense dense() const {
    Dense m = Dense::Zero(size, size);
    for (int r = 0; r <= Order; ++r)
      for (int c = 0; c <= r; ++c) m.template block<6, 6>(6 * r, 6 * c) = blocks_[r - c];
    return m;
  }

 private:
  std::array<Matrix6, Order + 1> blocks_;
};

}  // namespace predik
