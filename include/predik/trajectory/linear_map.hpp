#pragma once
/// \file
/// Trajectory parameterizations as linear maps (Eq. 6), in Kronecker form.
///
/// Every parameterization in predik has the same structure: the free parameter
/// vector alpha is made of `num_blocks` blocks of nv entries (alpha_0 ..
/// alpha_{B-1}), and the joint position, velocity and acceleration at each of
/// the `num_instants` predicted instants t_1 .. t_P are
///
///   x_j = sum_i C(j, i) alpha_i + E(j, 0) q_0 + E(j, 1) qdot_0 + E(j, 2) qddot_0
///
/// for x in {q, qdot, qddot, qdddot}, with scalar matrices C (P x B) and E (P x 3).
/// In the notation of Eq. 6, D_x = C (x) I_nv and d_x = (E (x) I_nv) [q_0; qdot_0;
/// qddot_0]: the boundary conditions of Eq. 11 are eliminated exactly, and the
/// maps do not depend on the number of joints. The jerk map is the third
/// derivative where the parameterization has one (B-splines: the left limit at
/// a knot, where a cubic's third derivative jumps); for the one-step maps it is
/// the difference of successive accelerations over dt, (qddot_1 - qddot_0) / dt. `map(Derivative)` gives
/// one order. Instant 0 is always t_0 + dt, so the state of the next control step is the sample at instant 0.
///
/// Each instant also says at which time (relative to now) the IK evaluates the
/// reference velocity, the future Jacobian (Eq. 7) and the predicted error (Eq. 9).

#include <Eigen/Core>
#include <array>
#include <concepts>
#include <stdexcept>
#include <string>

namespace predik {

/// Times, relative to the current instant t_0, at which one constraint of Eq. 11 is evaluated.
template <class Scalar>
struct InstantTimes {
  Scalar reference{0};  ///< rdot_hat(t_0 + reference)
  Scalar jacobian{0};   ///< J_hat(jacobian) of Eq. 7
  Scalar error{0};      ///< e_hat(error) = exp(-K error) e(t_0) (Eq. 9, corrected)
};

/// The derivative orders a map provides (the `kind` of a weight, a limit or a sample).
enum class Derivative : int { position = 0, velocity = 1, acceleration = 2, jerk = 3 };
inline constexpr int kNumDerivatives = 4;
/// The name of a derivative order ("position", ...), for messages.
constexpr const char* derivative_name(Derivative d) {
  switch (d) {
    case Derivative::position:
      return "position";
    case Derivative::velocity:
      return "velocity";
    case Derivative::acceleration:
      return "acceleration";
    case Derivative::jerk:
      return "jerk";
  }
  return "?";
}

/// One derivative order of Eq. 6: x_j = C.row(j) (x) I alpha + E.row(j) (x) I [q0; dq0; ddq0].
template <class Scalar, int P, int B>
struct DerivativeMap {
  Eigen::Matrix<Scalar, P, B> C = Eigen::Matrix<Scalar, P, B>::Zero();
  Eigen::Matrix<Scalar, P, 3> E = Eigen::Matrix<Scalar, P, 3>::Zero();
};

/// The data every parameterization provides (Euler, ExplicitNextStep, NewmarkBeta, CubicBSpline derive from it).
template <class Scalar_, int P_, int B_>
struct LinearMap {
  using Scalar = Scalar_;
  static constexpr int num_instants = P_;  ///< P: predicted instants t_0 + tau_j, j = 1..P
  static constexpr int num_blocks = B_;    ///< B: alpha has B * nv entries
  static_assert(P_ >= 1 && B_ >= 1, "a parameterization needs at least one instant and one block");

  DerivativeMap<Scalar, P_, B_> position;      ///< q_j
  DerivativeMap<Scalar, P_, B_> velocity;      ///< qdot_j
  DerivativeMap<Scalar, P_, B_> acceleration;  ///< qddot_j
  DerivativeMap<Scalar, P_, B_> jerk;          ///< qdddot_j
  std::array<InstantTimes<Scalar>, P_> times{};
  Scalar dt{0};  ///< control period: instant 0 is t_0 + dt

  /// The map of one derivative order.
  const DerivativeMap<Scalar, P_, B_>& map(Derivative d) const {
    switch (d) {
      case Derivative::position:
        return position;
      case Derivative::velocity:
        return velocity;
      case Derivative::acceleration:
        return acceleration;
      default:
        return jerk;
    }
  }

  /// The part of x_j fixed by the state: out = E(j, 0) q0 + E(j, 1) dq0 + E(j, 2) ddq0.
  template <class V0, class V1, class V2, class Out>
  void offset(Derivative d, int j, const Eigen::MatrixBase<V0>& q0, const Eigen::MatrixBase<V1>& dq0,
              const Eigen::MatrixBase<V2>& ddq0, const Eigen::MatrixBase<Out>& out_) const {
    auto& out = const_cast<Eigen::MatrixBase<Out>&>(out_);  // Eigen's idiom for writable block arguments
    const auto& E = map(d).E;
    out = E(j, 0) * q0 + E(j, 1) * dq0 + E(j, 2) * ddq0;
  }

  /// x_j = sum_i C(j, i) alpha_i + offset, with alpha stacked (B nv: alpha_0, ..., alpha_{B-1}) and
  /// `offset` from offset(). Used for the slacks, the next state and the predicted trajectory.
  template <class Alpha, class Off, class Out>
  void evaluate(Derivative d, int j, const Eigen::MatrixBase<Alpha>& alpha, const Eigen::MatrixBase<Off>& off,
                const Eigen::MatrixBase<Out>& out_) const {
    auto& out = const_cast<Eigen::MatrixBase<Out>&>(out_);
    const auto& C = map(d).C;
    const Eigen::Index n = off.size();
    out = off;
    for (int i = 0; i < B_; ++i)
      out += C(j, i) * alpha.template segment<Off::RowsAtCompileTime>(Eigen::Index(i) * n, n);
  }

 protected:
  /// The one-step maps' jerk: (qddot_1 - qddot_0) / dt.
  void set_jerk_from_acceleration_difference() {
    jerk.C = acceleration.C / dt;
    jerk.E = acceleration.E / dt;
    for (int j = 0; j < P_; ++j) jerk.E(j, 2) -= Scalar(1) / dt;
  }
};

/// What PredictiveIK needs from a parameterization.
template <class T>
concept TrajectoryParameterization = requires(const T& p) {
  typename T::Scalar;
  { T::num_instants } -> std::convertible_to<int>;
  { T::num_blocks } -> std::convertible_to<int>;
  requires std::derived_from<T, LinearMap<typename T::Scalar, T::num_instants, T::num_blocks>>;
};

/// The dense matrices of Eq. 6 for nv joints (tests, docs): D = C (x) I_nv (P nv x B nv) and
/// d = (E (x) I_nv) [q0; dq0; ddq0] (P nv). Allocates; not for control loops.
template <class Scalar, int P, int B>
struct DenseLinearMap {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> D_q, D_dq, D_ddq, D_dddq;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> d_q, d_dq, d_ddq, d_dddq;
};

template <class Map, class V0, class V1, class V2>
auto dense_linear_map(const Map& map, const Eigen::MatrixBase<V0>& q0, const Eigen::MatrixBase<V1>& dq0,
                      const Eigen::MatrixBase<V2>& ddq0) {
  using Scalar = typename Map::Scalar;
  constexpr int P = Map::num_instants;
  constexpr int B = Map::num_blocks;
  const Eigen::Index n = q0.size();
  DenseLinearMap<Scalar, P, B> out;
  auto fill = [&](const DerivativeMap<Scalar, P, B>& m, auto& D, auto& d) {
    D.setZero(P * n, B * n);
    d.setZero(P * n);
    for (int j = 0; j < P; ++j) {
      for (int i = 0; i < B; ++i) D.block(j * n, i * n, n, n).diagonal().setConstant(m.C(j, i));
      d.segment(j * n, n) = m.E(j, 0) * q0 + m.E(j, 1) * dq0 + m.E(j, 2) * ddq0;
    }
  };
  fill(map.position, out.D_q, out.d_q);
  fill(map.velocity, out.D_dq, out.d_dq);
  fill(map.acceleration, out.D_ddq, out.d_ddq);
  fill(map.jerk, out.D_dddq, out.d_dddq);
  return out;
}

}  // namespace predik
