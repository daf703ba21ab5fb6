#pragma once
/// \file
/// World-frame motion of one frame, as filled by forward_kinematics: the
/// placement world_T_frame and the time derivatives of its origin position and
/// of its angular velocity, all in world coordinates (the frame `n†` of the
/// paper: origin of the frame, orientation of the world; docs/corrections.md).

#include <array>

#include <Eigen/Core>

#include "predik/spatial/skew.hpp"
#include "predik/spatial/transform.hpp"

namespace predik {

/// Highest time-derivative order of the Jacobian that the kinematics supports
/// (forward_kinematics takes q and up to this many derivatives of it).
inline constexpr int kMaxDerivativeOrder = 4;

template <class Scalar>
struct FrameState {
  Transform<Scalar> pose;  ///< world_T_frame
  /// dp[k] = d^{k+1} p / dt^{k+1} of the frame origin (world), k = 0..kMax-1
  std::array<Vector3<Scalar>, kMaxDerivativeOrder> dp;
  /// w[k] = d^k omega / dt^k of the frame's world angular velocity, k = 0..kMax-1
  std::array<Vector3<Scalar>, kMaxDerivativeOrder> w;

  FrameState() { set_identity(); }
  void set_identity() {
    pose = Transform<Scalar>::Identity();
    for (auto& x : dp) x.setZero();
    for (auto& x : w) x.setZero();
  }
  /// k-th derivative of the origin position (k = 0 is the position).
  const Vector3<Scalar>& position_derivative(int k) const {
    return k == 0 ? pose.p : dp[static_cast<std::size_t>(k - 1)];
  }
  /// [omega; pdot] (world-aligned at the origin), the twist that J maps dq to.
  Vector6<Scalar> velocity() const {
    Vector6<Scalar> v;
    v << w[0], dp[0];
    return v;
  }
  /// [omegadot; pddot] (world), = J ddq + Jdot dq.
  Vector6<Scalar> acceleration() const {
    Vector6<Scalar> v;
    v << w[1], dp[1];
    return v;
  }
};

/// z^{(k)} of a joint's world axis, k = 0..kMax.
template <class Scalar>
using AxisDerivatives = std::array<Vector3<Scalar>, kMaxDerivativeOrder + 1>;

}  // namespace predik
