#pragma once
/// \file
/// Rotations about a given unit axis, and the SO(3) toolbox (exp, log, angle on
/// matrices and quaternions: spatial/so3.hpp), templated on Scalar.

#include <cmath>

#include <Eigen/Core>

#include "predik/spatial/constants.hpp"
#include "predik/spatial/skew.hpp"
#include "predik/spatial/so3.hpp"

namespace predik {

/// Rotation by `angle` about the unit vector `axis` (3x3).
template <class Derived, class S>
Matrix3<typename Derived::Scalar> rotation_about(const Eigen::MatrixBase<Derived>& axis, const S& angle) {
  using std::cos;
  using std::sin;
  using T = typename Derived::Scalar;
  const Matrix3<T> K = skew(axis);
  return Matrix3<T>::Identity() + sin(T(angle)) * K + (T(1) - cos(T(angle))) * (K * K);
}

}  // namespace predik
