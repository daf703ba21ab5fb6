#pragma once
/// \file
/// Rigid transform `a_T_b` stored as (R, p): a point x_b in frame b is
/// R * x_b + p in frame a. Applied in structured form; `matrix6()` gives the
/// 6x6 motion transform A of Eq. 26 (angular first) for tests.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace predik {

template <class Scalar>
struct Transform {
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;

  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();

  static Transform Identity() { return Transform{}; }

  Transform operator*(const Transform& b) const { return Transform{R * b.R, R * b.p + p}; }
  Transform inverse() const { return Transform{R.transpose(), -(R.transpose() * p)}; }
  Vector3 act(const Vector3& x) const { return R * x + p; }

  template <class Other>
  Transform<Other> cast() const {
    return Transform<Other>{R.template cast<Other>(), p.template cast<Other>()};
  }
};

}  // namespace predik
