// PredictiveIK and its pieces: error dynamics, future Jacobian orders along a
// real trajectory, the Newmark QP against Eq. 23 written out by hand, limits
// and tracking equation, failed QPs as statuses (state not advanced, QP dumped
// as JSON), setup errors, a mock model through the IkModel concept. The
// slack-elimination and task-convergence tests are in test_ik_elimination.cpp.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>
#include <random>

#include "predik/ik/ik.hpp"
#include "predik/io/qp_json.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/trajectory.hpp"
#include "ik_test_chain.hpp"

using namespace predik;
using namespace predik_test;
using Planar2 = SerialChain<double, RevoluteZ, RevoluteZ>;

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

TEST_CASE("a failed QP is a status: the state is not advanced, the QP can be written as predik qp JSON") {
  const Chain6 chain = make_chain6();
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.2);
  const Transform<double> target = placement_at(chain, Eigen::VectorXd::Constant(6, 0.5), "tool");
  // The joint velocity already exceeds the limit and the acceleration limit cannot bring it back in one step.
  const Eigen::VectorXd dq = Eigen::VectorXd::Constant(6, 0.6);
  auto check_failed = [&](auto& ik, const std::string& name, bool box_infeasible) {
    CAPTURE(name);
    ik.reset(0.0, q, dq, Eigen::VectorXd::Zero(6));
    const auto res = ik.step();
    CHECK(res.status != QpStatus::optimal);
    CHECK_FALSE(res.advanced);
    CHECK(ik.state().t == 0.0);
    CHECK((ik.state().q - q).norm() == 0.0);
    CHECK((ik.state().dq - dq).norm() == 0.0);
    CHECK(ik.state().ddq.allFinite());
    const std::string path = std::string("ik_failed_qp_") + name + ".json";
    ik.write_problem_json(path);
    const auto& p = ik.problem();
    if (box_infeasible) {
      // lb > ub: the IK reports infeasible without calling the solver; read_qp_json rightly
      // refuses such a file (l > u), so check the raw JSON.
      std::ifstream in(path);
      const auto j = nlohmann::json::parse(in);
      CHECK(j.at("P").size() == std::size_t(p.num_variables()));
      CHECK(j.at("q").size() == std::size_t(p.num_variables()));
      CHECK(j.at("A").size() == j.at("l").size());
    } else {
      const QpJsonFile f = read_qp_json(path, false);
      CHECK(f.problem.num_variables() == p.num_variables());
      CHECK((f.problem.H - p.H).norm() == doctest::Approx(0.0));
      CHECK((f.problem.g - p.g).norm() == doctest::Approx(0.0));
      REQUIRE(f.problem.num_rows() >= p.num_rows());
      CHECK((f.problem.A.topRows(p.num_rows()) - p.A).norm() == doctest::Approx(0.0));
      CHECK((f.problem.lA.head(p.num_rows()) - p.lA).norm() == doctest::Approx(0.0));
    }
    std::remove(path.c_str());
    // A later step from a feasible state works again (no stale warm start).
    ik.reset(0.0, q, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
    CHECK(ik.step().status == QpStatus::optimal);
  };
  auto settings = [](auto& s) {
    s.velocity_limit = Eigen::VectorXd::Constant(6, 0.5);
    s.acceleration_limit = Eigen::VectorXd::Constant(6, 1.0);
    s.velocity_weight = Eigen::VectorXd::Constant(6, 1e-3);
    s.acceleration_weight = Eigen::VectorXd::Constant(6, 1e-4);
  };
  {
    using IK = PredictiveIK<Chain6, NewmarkBeta<>, Solver>;
    IK::Settings s;
    settings(s);
    IK ik(chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), {Task<double>("tool", TaskKind::pose, fixed_target(target))},
          s);
    check_failed(ik, "newmark", true);
  }
  {
    using IK = PredictiveIK<Chain6, CubicBSpline<5, 8>, Solver>;
    IK::Settings s;
    settings(s);
    IK ik(chain, CubicBSpline<5, 8>(0.005, 0.02), {Task<double>("tool", TaskKind::pose, fixed_target(target))}, s);
    check_failed(ik, "bspline", false);
  }
  {
    // A non-finite state is invalid input, never a NaN step.
    using IK = PredictiveIK<Chain6, NewmarkBeta<>, Solver>;
    IK ik(chain, NewmarkBeta<>(0.005, 0.5, 0.9), {Task<double>("tool", TaskKind::pose, fixed_target(target))});
    Eigen::VectorXd qn = q;
    qn[2] = std::nan("");
    ik.reset(0.0, qn, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
    const auto r = ik.step();
    CHECK(r.status == QpStatus::invalid_input);
    CHECK_FALSE(r.advanced);
  }
}

TEST_CASE("setup errors throw and name the culprit") {
  const Chain6 chain = make_chain6();
  const Transform<double> target = Transform<double>::Identity();
  using IK = PredictiveIK<Chain6, NewmarkBeta<>, Solver>;
  const NewmarkBeta<> nb(0.005, 0.5, 0.9);
  auto message_of = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message_of([&] { IK(chain, nb, {Task<double>("nope", TaskKind::pose, fixed_target(target))}); }).find("nope") !=
        std::string::npos);
  CHECK(message_of([&] { IK(chain, nb, {}); }).find("no task") != std::string::npos);
  IK::Settings s;
  s.velocity_weight = Eigen::VectorXd::Ones(3);
  CHECK(message_of([&] {
          IK(chain, nb, {Task<double>("tool", TaskKind::pose, fixed_target(target))}, s);
        }).find("velocity_weight") != std::string::npos);
  CHECK(message_of([&] { IK(chain, nb, {Task<double>("tool", TaskKind::pose, nullptr)}); }).find("reference") !=
        std::string::npos);
  CHECK_THROWS_AS(TaskAxes::linear("xw"), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// A mock model (analytic 2-link planar arm) through the IkModel concept: the IK
// on it must match the IK on the equivalent SerialChain.
namespace mock {

struct Planar2Mock {
  using Scalar = double;
  static constexpr int NV = 2;
  using Vector = Eigen::Vector2d;
  struct Data {
    explicit Data(const Planar2Mock&) {}
    Eigen::Vector2d q, dq, ddq;
  };
  Eigen::Index nv() const { return 2; }
  int frame_index(const std::string& name) const {
    if (name != "tip") throw std::invalid_argument("unknown frame '" + name + "'");
    return 0;
  }
  Vector position_lower() const { return Vector::Constant(-INFINITY); }
  Vector position_upper() const { return Vector::Constant(INFINITY); }
  Vector velocity_limit() const { return Vector::Constant(0.7); }
  Vector acceleration_limit() const { return Vector::Constant(INFINITY); }
};

template <class A, class B, class C>
void forward_kinematics(const Planar2Mock&, Planar2Mock::Data& d, const A& q, const B& dq, const C& ddq) {
  d.q = q;
  d.dq = dq;
  d.ddq = ddq;
}

/// Tip of two unit links; J columns [0 0 1 | z x (p - p_j)] and their time derivatives, analytically.
template <int Order>
void frame_jacobians(const Planar2Mock&, const Planar2Mock::Data& d, int,
                     std::array<Eigen::Matrix<double, 6, 2>, Order + 1>& out) {
  const double t1 = d.q[0], t2 = d.q[0] + d.q[1];
  const double w1 = d.dq[0], w2 = d.dq[0] + d.dq[1];
  const double a1 = d.ddq[0], a2 = d.ddq[0] + d.ddq[1];
  // r_j = p_tip - p_j; for joint 1 both links, for joint 2 the second link only.
  // z x r = (-r_y, r_x). Link k contributes L (cos t_k, sin t_k).
  auto link = [](double t, double w, double a, int order) {
    Eigen::Vector2d c(std::cos(t), std::sin(t)), s(-std::sin(t), std::cos(t));
    if (order == 0) return c;
    if (order == 1) return Eigen::Vector2d(w * s);
    return Eigen::Vector2d(a * s - w * w * c);
  };
  for (int k = 0; k <= Order; ++k) {
    const Eigen::Vector2d r2 = link(t2, w2, a2, k), r1 = link(t1, w1, a1, k) + r2;
    out[std::size_t(k)].setZero();
    if (k == 0) out[0].row(2).setOnes();
    out[std::size_t(k)](3, 0) = -r1.y();
    out[std::size_t(k)](4, 0) = r1.x();
    out[std::size_t(k)](3, 1) = -r2.y();
    out[std::size_t(k)](4, 1) = r2.x();
  }
}

inline Transform<double> frame_placement(const Planar2Mock&, const Planar2Mock::Data& d, int) {
  Transform<double> T;
  const double t1 = d.q[0], t2 = d.q[0] + d.q[1];
  T.R = Eigen::AngleAxisd(t2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.p = Eigen::Vector3d(std::cos(t1) + std::cos(t2), std::sin(t1) + std::sin(t2), 0);
  return T;
}

}  // namespace mock

TEST_CASE("IkModel concept: a mock analytic model gives the same IK steps as the SerialChain") {
  static_assert(IkModel<mock::Planar2Mock>);
  static_assert(IkModel<Planar2>);
  Planar2::Placements pl;
  pl[0] = Transform<double>::Identity();
  pl[1] = Transform<double>::Identity();
  pl[1].p = Eigen::Vector3d(1, 0, 0);
  Planar2 chain(pl);
  Transform<double> tip = Transform<double>::Identity();
  tip.p = Eigen::Vector3d(1, 0, 0);
  chain.add_frame("tip", 1, tip);
  chain.set_velocity_limit(Eigen::Vector2d::Constant(0.7));
  const mock::Planar2Mock mock_model;
  const auto reference = [](const double& t, TaskReference<double>& out) {
    out.pose.p = Eigen::Vector3d(1.2 + 0.3 * std::cos(t), 0.8 + 0.3 * std::sin(t), 0);
    out.velocity.setZero();
    out.velocity.segment<2>(3) = Eigen::Vector2d(-0.3 * std::sin(t), 0.3 * std::cos(t));
  };
  Task<double> task("tip", TaskKind::position, reference, 10.0, 1000.0);
  task.axes = TaskAxes::linear("xy");
  using Param = CubicBSpline<5, 4>;
  PredictiveIK<Planar2, Param, Solver>::Settings s1;
  PredictiveIK<mock::Planar2Mock, Param, Solver>::Settings s2;
  s1.velocity_weight = s2.velocity_weight = Eigen::VectorXd::Constant(2, 1e-3);
  s1.acceleration_weight = s2.acceleration_weight = Eigen::VectorXd::Constant(2, 1e-4);
  PredictiveIK<Planar2, Param, Solver> a(chain, Param(0.01, 0.02), {task}, s1);
  PredictiveIK<mock::Planar2Mock, Param, Solver> b(mock_model, Param(0.01, 0.02), {task}, s2);
  const Eigen::Vector2d q0(0.3, 1.2);
  a.reset(0.0, q0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  b.reset(0.0, q0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  for (int k = 0; k < 200; ++k) {
    CAPTURE(k);
    REQUIRE(a.step().status == QpStatus::optimal);
    REQUIRE(b.step().status == QpStatus::optimal);
    REQUIRE((a.state().q - b.state().q).norm() < 1e-9);
    REQUIRE(a.state().dq.cwiseAbs().maxCoeff() <= 0.7 + 1e-7);
  }
  CHECK(a.task_error(0).segment<2>(3).norm() < 0.01);  // tracks the circle
}
