#pragma once
/// \file
/// Rigid transform `a_T_b` stored as (R, p): a point x_b in frame b is
/// R * x_b + p in frame a. Applied in structured form; `matrix6()` gives the
/// 6x6 motion transform A of Eq. 26 (angular first) for tests.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/spatial/skew.hpp"

namespace predik {

template <class Scalar>
struct Transform {
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();

  static Transform Identity() { return Transform{}; }
  /// Pure translation.
  static Transform Translation(const Vector3& t) { return Transform{Matrix3::Identity(), t}; }

  Transform operator*(const Transform& b) const { return Transform{R * b.R, R * b.p + p}; }
  /// Eq. 27 in (R, p) form: (R^T, -R^T p).
  Transform inverse() const { return Transform{R.transpose(), -(R.transpose() * p)}; }
  Vector3 act(const Vector3& x) const { return R * x + p; }

  /// A v for a motion vector v = [w; nu] in frame b (Eq. 26, structured):
  /// [R w; p x (R w) + R nu].
  Vector6 act_motion(const Vector6& v) const {
    Vector6 out;
    const Vector3 w = R * v.template head<3>();
    out.template head<3>() = w;
    out.template tail<3>() = p.cross(w) + R * v.template tail<3>();
    return out;
  }
  /// A^{-1} v (Eq. 27, structured): [R^T w; R^T (nu - p x w)].
  Vector6 inverse_act_motion(const Vector6& v) const {
    Vector6 out;
    const Vector3 w = v.template head<3>();
    out.template head<3>() = R.transpose() * w;
    out.template tail<3>() = R.transpose() * (v.template tail<3>() - p.cross(w));
    return out;
  }

  /// A = [[R, 0], [[p] R, R]] (Eq. 26), 6x6, for tests and the dense CMTM.
  Matrix6 matrix6() const {
    Matrix6 A = Matrix6::Zero();
    A.template topLeftCorner<3, 3>() = R;
    A.template bottomRightCorner<3, 3>() = R;
    A.template bottomLeftCorner<3, 3>() = skew(p) * R;
    return A;
  }

  template <class Other>
  Transform<Other> cast() const {
    return Transform<Other>{R.template cast<Other>(), p.template cast<Other>()};
  }
};

}  // namespace predik
