#pragma once
// Checks shared by the Jacobian test translation units (Jets, finite
// differences, input kinds) and the mixed compile-time chain.
#include <ceres/jet.h>
#include <doctest/doctest.h>

#include "kinematics_test_utils.hpp"

namespace predik::test {
using Jet = ceres::Jet<double, 1>;

template <class S>
using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;

/// {J, ..., J^{(K)}} at `frame` after forward_kinematics<K> with qd[0..K].
template <int K, class Model>
std::array<typename Model::Jacobian, K + 1> jacobians_at(const Model& model,
                                                         const std::vector<VecX<typename Model::Scalar>>& qd,
                                                         std::size_t frame) {
  typename Model::Data data(model);
  std::array<typename Model::Vector, K + 1> a;
  for (int i = 0; i <= K; ++i) a[static_cast<std::size_t>(i)] = qd[static_cast<std::size_t>(i)];
  forward_kinematics<K>(model, data, a);
  std::array<typename Model::Jacobian, K + 1> J;
  frame_jacobians<K>(model, data, frame, J);
  return J;
}

template <int... K, class F>
void for_orders(std::integer_sequence<int, K...>, F&& f) {
  (f(std::integral_constant<int, K>{}), ...);
}

/// Each J^{(k+1)} (analytic, k = 0..2: J-dot, J-ddot, J-dddot) equals the Jet
/// derivative of the analytic J^{(k)} along (q, dq, ...)(t); J equals the Jet
/// derivative of the frame placement.
template <class Model>
void check_against_jets(const Model& model, const std::vector<Eigen::VectorXd>& qd, std::size_t frame) {
  const auto J = jacobians_at<3>(model, qd, frame);
  const auto model_jet = model.template cast<Jet>();
  for_orders(std::make_integer_sequence<int, 3>{}, [&](auto order) {
    constexpr int k = decltype(order)::value;
    std::vector<VecX<Jet>> qj(k + 1);
    for (int i = 0; i <= k; ++i) {
      qj[static_cast<std::size_t>(i)].resize(model.nv());
      // q_i + eps * q_{i+1}
      for (Eigen::Index c = 0; c < model.nv(); ++c) {
        Jet x(qd[static_cast<std::size_t>(i)][c]);
        x.v[0] = qd[static_cast<std::size_t>(i + 1)][c];
        qj[static_cast<std::size_t>(i)][c] = x;
      }
    }
    const auto Jj = jacobians_at<k>(model_jet, qj, frame);
    Eigen::MatrixXd value(6, model.nv()), deriv(6, model.nv());
    for (int r = 0; r < 6; ++r)
      for (Eigen::Index c = 0; c < model.nv(); ++c) {
        value(r, c) = Jj[k](r, c).a;
        deriv(r, c) = Jj[k](r, c).v[0];
      }
    CAPTURE(k);
    CHECK(rel_err(value, Eigen::MatrixXd(J[k])) <= 1e-12);
    CHECK(rel_err(deriv, Eigen::MatrixXd(J[k + 1])) <= 1e-10);
  });
  // J from the FK: dp/dq_i and (dR/dq_i) R^T = [omega_i]
  for (Eigen::Index i = 0; i < model.nv(); ++i) {
    VecX<Jet> q(model.nv());
    for (Eigen::Index c = 0; c < model.nv(); ++c) q[c] = Jet(qd[0][c]);
    q[i].v[0] = 1.0;
    typename decltype(model_jet)::Data data(model_jet);
    forward_kinematics(model_jet, data, q);
    const Transform<Jet>& T = frame_placement(model_jet, data, frame);
    Eigen::Matrix3d R, dR;
    Eigen::Vector3d dp;
    for (int a = 0; a < 3; ++a) {
      dp[a] = T.p[a].v[0];
      for (int b = 0; b < 3; ++b) {
        R(a, b) = T.R(a, b).a;
        dR(a, b) = T.R(a, b).v[0];
      }
    }
    Eigen::Matrix<double, 6, 1> col;
    col << unskew(Eigen::Matrix3d(dR * R.transpose())), dp;
    CAPTURE(i);
    CHECK(rel_err(col, Eigen::Matrix<double, 6, 1>(J[0].col(i))) <= 1e-12);
    CHECK((dR * R.transpose() + (dR * R.transpose()).transpose()).cwiseAbs().maxCoeff() <= 1e-12);
  }
}

/// J^{(k+1)} against central differences of J^{(k)} along the polynomial
/// trajectory q(t) = sum qd[i] t^i / i!.
template <class Model>
void check_against_finite_differences(const Model& model, const std::vector<Eigen::VectorXd>& qd, std::size_t frame) {
  const double h = 1e-4;
  const auto J = jacobians_at<4>(model, qd, frame);
  const auto Jp = jacobians_at<3>(model, shift_trajectory(qd, h), frame);
  const auto Jm = jacobians_at<3>(model, shift_trajectory(qd, -h), frame);
  for (int k = 0; k < 4; ++k) {
    CAPTURE(k);
    const Eigen::MatrixXd fd = (Jp[k] - Jm[k]) / (2 * h);
    CHECK(rel_err(fd, Eigen::MatrixXd(J[k + 1])) <= 1e-6);
  }
  // and the FK itself: frame velocity = J dq, acceleration = J ddq + Jdot dq
  typename Model::Data data(model);
  forward_kinematics(model, data, typename Model::Vector(qd[0]), typename Model::Vector(qd[1]),
                     typename Model::Vector(qd[2]));
  const FrameState<double>& f = frame_state(model, data, frame);
  CHECK(rel_err(f.velocity(), Eigen::Matrix<double, 6, 1>(J[0] * qd[1])) <= 1e-12);
  CHECK(rel_err(f.acceleration(), Eigen::Matrix<double, 6, 1>(J[0] * qd[2] + J[1] * qd[1])) <= 1e-12);
}

// A compile-time chain mixing every joint kind and axis.
using Mixed = SerialChain<double, RevoluteX, Revolute, PrismaticY, Fixed, RevoluteZ, Prismatic, RevoluteY>;

inline Mixed random_mixed_chain(Rng& rng) {
  Mixed::Placements pl;
  for (auto& p : pl) p = random_transform(rng);
  pl[2].R = quarter_turns(rng);  // the signed-permutation and identity fast paths
  pl[4].R = quarter_turns(rng);
  pl[5].R.setIdentity();
  Mixed::JointTuple joints;
  std::get<1>(joints).axis = random_unit(rng) * 1.7;  // normalized by the constructor
  std::get<5>(joints).axis = random_unit(rng);
  Mixed chain(pl, joints);
  chain.add_frame("tip", Mixed::num_joints - 1, random_transform(rng));
  chain.add_frame("mid", 3, random_transform(rng));
  return chain;
}

enum class InputKind { zero, tiny, random };

inline std::vector<Eigen::VectorXd> inputs(Rng& rng, Eigen::Index nv, InputKind kind) {
  switch (kind) {
    case InputKind::zero:
      return std::vector<Eigen::VectorXd>(5, Eigen::VectorXd::Zero(nv));
    case InputKind::tiny:
      return random_derivatives(rng, nv, 5, 1e-7);
    default:
      return random_derivatives(rng, nv, 5, 1.0);
  }
}

}  // namespace predik::test
