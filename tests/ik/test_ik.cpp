// PredictiveIK and its pieces: error dynamics, future Jacobian orders along a
// real trajectory, the Newmark QP against Eq. 23 written out by hand, limits
// and tracking equation, setup errors. Failed QPs are in test_ik_failures.cpp,
// the mock model in test_ik_mock.cpp, slack elimination and task convergence
// in test_ik_elimination.cpp (one file each, so that each compiles quickly).
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <random>

#include "predik/ik/ik.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/trajectory.hpp"
#include "ik_test_chain.hpp"

using namespace predik;
using namespace predik_test;

TEST_CASE("rotation_log inverts the exponential map, including near pi") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    CAPTURE(trial);
    std::normal_distribution<double> n(0, 1);
    Eigen::Vector3d axis(n(rng), n(rng), n(rng));
    axis.normalize();
    const double angles[] = {0.0, 1e-9, 1e-4, 0.3, 2.0, 3.1, 3.14159265, M_PI - 1e-7};
    const double angle = angles[trial % 8];
    CAPTURE(angle);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Eigen::Vector3d w = rotation_log(R);
    const Eigen::Matrix3d back =
        Eigen::AngleAxisd(w.norm(), w.norm() > 0 ? Eigen::Vector3d(w.normalized()) : Eigen::Vector3d::UnitX())
            .toRotationMatrix();
    CHECK((back - R).norm() < 1e-7);
    CHECK(w.norm() == doctest::Approx(angle).epsilon(1e-6).scale(1e-6));
  }
}

TEST_CASE("pose_error is desired minus actual for both parts (corrected Eq. 8)") {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 50; ++trial) {
    CAPTURE(trial);
    Transform<double> actual{random_rotation(rng), Eigen::Vector3d::Random()};
    const Eigen::Vector3d w = 0.2 * Eigen::Vector3d::Random();
    const Eigen::Vector3d dp = Eigen::Vector3d::Random();
    // R_hat = exp(w) R (a world-frame rotation w away from the actual): e_rot = w.
    Transform<double> desired{Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * actual.R, actual.p + dp};
    const auto e = pose_error(desired, actual);
    CHECK((e.head<3>() - w).norm() < 1e-12);
    CHECK((e.tail<3>() - dp).norm() < 1e-14);
  }
  const Eigen::Matrix<double, 6, 1> e0 = Eigen::Matrix<double, 6, 1>::Ones();
  CHECK(predicted_error(10.0, 0.1, e0)[0] == doctest::Approx(std::exp(-1.0)));
}

TEST_CASE("future Jacobian error shrinks as tau, tau^2, tau^3 for frozen, first, second order") {
  const Chain6 chain = make_chain6();
  const auto tool = chain.frame_index("tool");
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    CAPTURE(trial);
    // A smooth joint trajectory q(t) = q0 + a sin(w t + phi).
    Eigen::Matrix<double, 6, 1> q0, a, w, phi;
    for (int i = 0; i < 6; ++i) {
      q0[i] = u(rng);
      a[i] = 0.5 * u(rng);
      w[i] = 1.0 + 2.0 * std::abs(u(rng));
      phi[i] = 3 * u(rng);
    }
    auto q_at = [&](double t) {
      return Eigen::Matrix<double, 6, 1>(q0 + a.cwiseProduct((w * t + phi).array().sin().matrix()));
    };
    const Eigen::Matrix<double, 6, 1> dq = a.cwiseProduct(w).cwiseProduct(phi.array().cos().matrix());
    const Eigen::Matrix<double, 6, 1> ddq = -a.cwiseProduct(w).cwiseProduct(w).cwiseProduct(phi.array().sin().matrix());
    Chain6::Data d0(chain), d1(chain);
    forward_kinematics(chain, d0, q_at(0), dq, ddq);
    std::array<Chain6::Jacobian, 3> J0;
    frame_jacobians<2>(chain, d0, tool, J0);
    auto err = [&](JacobianPrediction p, double tau) {
      forward_kinematics(chain, d1, q_at(tau));
      std::array<Chain6::Jacobian, 1> J1;
      frame_jacobians<0>(chain, d1, tool, J1);
      Chain6::Jacobian Jh;
      predict_jacobian(p, tau, J0[0], J0[1], J0[2], Jh);
      return (Jh - J1[0]).norm();
    };
    const JacobianPrediction ps[] = {JacobianPrediction::frozen, JacobianPrediction::first_order,
                                     JacobianPrediction::second_order};
    for (int order = 0; order < 3; ++order) {
      CAPTURE(order);
      const double e1 = err(ps[order], 0.02), e2 = err(ps[order], 0.01);
      const double slope = std::log(e1 / e2) / std::log(2.0);
      CHECK(slope == doctest::Approx(order + 1.0).epsilon(0.15));
    }
    CHECK(err(JacobianPrediction::second_order, 0.01) < err(JacobianPrediction::first_order, 0.01));
    CHECK(err(JacobianPrediction::first_order, 0.01) < err(JacobianPrediction::frozen, 0.01));
  }
}

TEST_CASE(
    "Newmark: the eliminated QP is Eq. 23 written out by hand, its solution satisfies the limits and is optimal") {
  const Chain6 chain = make_chain6();
  const auto tool = chain.frame_index("tool");
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dt = 0.005, beta = 0.5, gamma = 11.0 / 12.0, K = 10, lambda = 1000, wv = 1e-3, wa = 1e-4, vlim = 0.4;
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    Eigen::Matrix<double, 6, 1> qt, q, dq, ddq;
    for (int i = 0; i < 6; ++i) {
      qt[i] = u(rng);
      q[i] = u(rng);
      dq[i] = 0.35 * u(rng);
      ddq[i] = 3 * u(rng);
    }
    const Transform<double> target = placement_at(chain, qt, "tool");
    using IK = PredictiveIK<Chain6, NewmarkBeta<>, Solver>;
    IK::Settings s;
    s.eliminate_slack = true;
    s.velocity_weight = Eigen::VectorXd::Constant(6, wv);
    s.acceleration_weight = Eigen::VectorXd::Constant(6, wa);
    s.velocity_limit = Eigen::VectorXd::Constant(6, vlim);
    IK ik(chain, NewmarkBeta<>(dt, beta, gamma),
          {Task<double>("tool", TaskKind::pose, fixed_target(target), K, lambda)}, s);
    ik.reset(0.0, q, dq, ddq);
    const auto res = ik.step();
    REQUIRE(res.status == QpStatus::optimal);

    // Eq. 23 by hand: qdot_1 = gamma dt a + d_gamma, J_hat_1 = J + dt Jdot + dt^2/2 Jddot, e_hat_1 = exp(-K dt) e_0.
    Chain6::Data d(chain);
    forward_kinematics(chain, d, q, dq, ddq);
    std::array<Chain6::Jacobian, 3> J;
    frame_jacobians<2>(chain, d, tool, J);
    const Chain6::Jacobian J1 = J[0] + dt * J[1] + 0.5 * dt * dt * J[2];
    const auto e0 = pose_error(target, frame_placement(chain, d, tool));
    const Eigen::Matrix<double, 6, 1> b = K * std::exp(-K * dt) * e0;  // the reference velocity is zero
    const Eigen::Matrix<double, 6, 1> dgam = dq + (1 - gamma) * dt * ddq;
    const double c = gamma * dt;
    const Eigen::Matrix<double, 6, 6> H = wa * Eigen::Matrix<double, 6, 6>::Identity() +
                                          c * c * wv * Eigen::Matrix<double, 6, 6>::Identity() +
                                          lambda * c * c * J1.transpose() * J1;
    const Eigen::Matrix<double, 6, 1> g = c * wv * dgam + lambda * c * J1.transpose() * (J1 * dgam - b);
    CHECK((ik.problem().H - H).norm() < 1e-9 * H.norm());
    CHECK((ik.problem().g - g).norm() < 1e-9 * (1 + g.norm()));
    for (int i = 0; i < 6; ++i) {
      CHECK(ik.problem().lb[i] == doctest::Approx((-vlim - dgam[i]) / c));
      CHECK(ik.problem().ub[i] == doctest::Approx((vlim - dgam[i]) / c));
    }
    // The state advanced by the Newmark update and respects the limits.
    const Eigen::Matrix<double, 6, 1> a = ik.alpha();
    CHECK((ik.state().dq - (dgam + c * a)).norm() < 1e-12);
    CHECK((ik.state().q - (q + dt * dq + dt * dt * ((0.5 - beta) * ddq + beta * a))).norm() < 1e-12);
    CHECK(ik.state().dq.cwiseAbs().maxCoeff() <= vlim + 1e-9);
    CHECK(ik.state().t == doctest::Approx(dt));
    // Optimality, independent of the solver: no feasible perturbation lowers the objective.
    const double f0 = ik.problem().objective(a);
    for (int k = 0; k < 200; ++k) {
      Eigen::Matrix<double, 6, 1> p;
      for (int i = 0; i < 6; ++i) p[i] = u(rng);
      Eigen::Matrix<double, 6, 1> x =
          (a + 1e-2 * std::pow(10.0, -(k % 4)) * p).cwiseMax(ik.problem().lb).cwiseMin(ik.problem().ub);
      CHECK(ik.problem().objective(x) >= f0 - 1e-9 * (1 + std::abs(f0)));
    }
  }
}

TEST_CASE("setup errors throw and name the culprit") {
  const Chain6 chain = make_chain6();
  const Transform<double> target = Transform<double>::Identity();
  using IK = PredictiveIK<Chain6, NewmarkBeta<>, Solver>;
  const NewmarkBeta<> nb(0.005, 0.5, 0.9);
  CHECK(invalid_argument_message([&] {
          IK(chain, nb, {Task<double>("nope", TaskKind::pose, fixed_target(target))});
        }).find("nope") != std::string::npos);
  CHECK(invalid_argument_message([&] { IK(chain, nb, {}); }).find("no task") != std::string::npos);
  IK::Settings s;
  s.velocity_weight = Eigen::VectorXd::Ones(3);
  CHECK(invalid_argument_message([&] {
          IK(chain, nb, {Task<double>("tool", TaskKind::pose, fixed_target(target))}, s);
        }).find("velocity_weight") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          IK(chain, nb, {Task<double>("tool", TaskKind::pose, nullptr)});
        }).find("reference") != std::string::npos);
  CHECK_THROWS_AS(TaskAxes::linear("xw"), std::invalid_argument);
}
