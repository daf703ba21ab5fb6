// Frame Jacobians of SerialChain against closed forms: the planar 4R arm of the
// paper, a chain with fixed joints against the chain with the placements merged,
// and a prismatic-only chain (the Jet and finite-difference checks of random
// mixed chains are in test_jacobians_chain.cpp).
#include "jacobian_checks.hpp"

using namespace predik;
using namespace predik::test;

TEST_CASE("planar 4R arm: FK, J and Jdot against the closed form; r0 = p(q0) of Sec. IV-A") {
  using Arm = SerialChain<double, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ>;
  Arm::Placements pl;
  pl[0] = Transform<double>::Identity();
  for (int i = 1; i < 4; ++i) pl[static_cast<std::size_t>(i)] = Transform<double>::Translation({1, 0, 0});
  Arm arm(pl);
  const auto tip = arm.add_frame("tip", 3, Transform<double>::Translation({1, 0, 0}));
  Arm::Data data(arm);
  Rng rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector4d q, dq, ddq;
    if (trial == 0) {
      q = Eigen::Vector4d(20, -10, -70, 120) * (M_PI / 180);
    } else {
      for (int i = 0; i < 4; ++i) q[i] = uniform(rng, -3, 3);
    }
    for (int i = 0; i < 4; ++i) dq[i] = uniform(rng, -1, 1), ddq[i] = uniform(rng, -1, 1);
    forward_kinematics(arm, data, q, dq, ddq);
    std::array<Arm::Jacobian, 3> J;
    frame_jacobians<2>(arm, data, tip, J);
    // closed form: theta_i = q_1 + .. + q_i, p = sum (cos theta_i, sin theta_i)
    Eigen::Vector4d th, dth;
    double t = 0, dt = 0;
    for (int i = 0; i < 4; ++i) th[i] = (t += q[i]), dth[i] = (dt += dq[i]);
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    Eigen::Matrix<double, 2, 4> Jp = Eigen::Matrix<double, 2, 4>::Zero(), Jpdot = Jp;
    for (int i = 0; i < 4; ++i) {
      p += Eigen::Vector2d(std::cos(th[i]), std::sin(th[i]));
      for (int j = 0; j <= i; ++j) {
        Jp.col(j) += Eigen::Vector2d(-std::sin(th[i]), std::cos(th[i]));
        Jpdot.col(j) += dth[i] * Eigen::Vector2d(-std::cos(th[i]), -std::sin(th[i]));
      }
    }
    CAPTURE(trial);
    CHECK((frame_placement(arm, data, tip).p.head<2>() - p).norm() <= 1e-13);
    CHECK((J[0].block<2, 4>(3, 0) - Jp).norm() <= 1e-13);
    CHECK((J[1].block<2, 4>(3, 0) - Jpdot).norm() <= 1e-13);
    CHECK((J[0].row(2) - Eigen::RowVector4d::Ones()).norm() == 0.0);
    CHECK(J[1].row(2).norm() == 0.0);
    if (trial == 0) {
      CHECK(frame_placement(arm, data, tip).p.x() == doctest::Approx(2.9245).epsilon(1e-4));
      CHECK(frame_placement(arm, data, tip).p.y() == doctest::Approx(0.5157).epsilon(1e-3));
    }
  }
}

TEST_CASE("fixed joints: a chain with a fixed joint equals the chain with the placements merged") {
  Rng rng(8);
  using WithFixed = SerialChain<double, RevoluteZ, Fixed, Revolute, Fixed, PrismaticX>;
  using Merged = SerialChain<double, RevoluteZ, Revolute, PrismaticX>;
  for (int trial = 0; trial < 20; ++trial) {
    WithFixed::Placements p;
    for (auto& x : p) x = random_transform(rng);
    WithFixed::JointTuple jw;
    const Eigen::Vector3d axis = random_unit(rng);
    std::get<2>(jw).axis = axis;
    Merged::JointTuple jm;
    std::get<1>(jm).axis = axis;
    const WithFixed a(p, jw);
    const Merged b(Merged::Placements{p[0], p[1] * p[2], p[3] * p[4]}, jm);
    static_assert(WithFixed::NV == 3 && Merged::NV == 3);
    const auto qd = random_derivatives(rng, 3, 5, 1.0);
    const auto Ja = jacobians_at<4>(a, qd, a.frame_index("link5"));
    const auto Jb = jacobians_at<4>(b, qd, b.frame_index("link3"));
    CAPTURE(trial);
    for (int k = 0; k <= 4; ++k) CHECK(rel_err(Ja[k], Jb[k]) <= 1e-12);
    CHECK(a.joint_names() == std::vector<std::string>{"joint1", "joint3", "joint5"});
  }
}

TEST_CASE("prismatic-only chain: J = [0; z] constant, derivatives vanish") {
  using Cart = SerialChain<double, PrismaticX, PrismaticY, PrismaticZ>;
  Rng rng(3);
  const Eigen::Matrix3d R0 = random_rotation(rng);
  Cart cart(Cart::Placements{Transform<double>{R0, random_vector(rng)},
                             Transform<double>::Translation(random_vector(rng)),
                             Transform<double>::Translation(random_vector(rng))});
  const auto qd = random_derivatives(rng, 3, 5, 1.0);
  const auto J = jacobians_at<3>(cart, qd, cart.frame_index("link3"));
  CHECK(J[0].topRows<3>().norm() == 0.0);
  CHECK((J[0].bottomRows<3>() - R0).norm() <= 1e-15);
  for (int k = 1; k <= 3; ++k) CHECK(J[k].norm() == 0.0);
}
