// The umbrella header compiles on its own and gives the whole core: a planar
// 3-link arm's tip through predik.hpp alone matches its closed form.
#include "predik/predik.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

TEST_CASE("predik.hpp: planar 3R tip position and Jacobian against the closed form") {
  using Chain = predik::SerialChain<double, predik::RevoluteZ, predik::RevoluteZ, predik::RevoluteZ>;
  Chain::Placements placements;
  const double l[3] = {0.7, 0.5, 0.3};
  placements[1].p.x() = l[0];
  placements[2].p.x() = l[1];
  Chain chain(placements);
  predik::Transform<double> tip_offset;
  tip_offset.p.x() = l[2];
  const auto tip = chain.add_frame("tip", 2, tip_offset);
  Chain::Data data(chain);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    CAPTURE(q.transpose());
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    predik::forward_kinematics(chain, data, q, zero, zero);
    std::array<Chain::Jacobian, 1> J;
    predik::frame_jacobians<0>(chain, data, tip, J);
    const double a1 = q[0], a2 = q[0] + q[1], a3 = q[0] + q[1] + q[2];
    const Eigen::Vector3d p(l[0] * std::cos(a1) + l[1] * std::cos(a2) + l[2] * std::cos(a3),
                            l[0] * std::sin(a1) + l[1] * std::sin(a2) + l[2] * std::sin(a3), 0.0);
    CHECK((predik::frame_placement(chain, data, tip).p - p).norm() < 1e-12);
    // d p_x / d q_1 = -y, d p_y / d q_1 = x; angular row z is all ones.
    CHECK(std::abs(J[0](3, 0) + p.y()) < 1e-12);
    CHECK(std::abs(J[0](4, 0) - p.x()) < 1e-12);
    CHECK((J[0].row(2) - Eigen::RowVector3d::Ones()).norm() < 1e-12);
  }
}

TEST_CASE("predik.hpp gives the QP and I/O layers: a box QP and a one-joint BVH") {
  // minimize 1/2 |x - (2, -3)|^2 s.t. -1 <= x <= 1: x = (1, -1)
  predik::QpProblem<double> p;
  p.H = Eigen::Matrix2d::Identity();
  p.g = Eigen::Vector2d(-2.0, 3.0);
  p.lb = Eigen::Vector2d::Constant(-1.0);
  p.ub = Eigen::Vector2d::Constant(1.0);
  p.A.resize(0, 2);
  p.lA.resize(0);
  p.uA.resize(0);
  predik::ActiveSetSolver<double> solver;
  predik::QpResult<double> r;
  CHECK(solver.solve(p, r) == predik::QpStatus::optimal);
  CHECK((r.x - Eigen::Vector2d(1.0, -1.0)).norm() < 1e-12);

  const predik::BvhMotion m = predik::parse_bvh(
      "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.5\n90 0 0\n",
      "umbrella.bvh");
  CHECK(m.frame_count() == 1);
  CHECK(m.frame_time == 0.5);
  const auto poses = predik::bvh_forward_kinematics(m, 0);
  REQUIRE(poses.size() == 2);
  // Rz(90 deg) takes the end site's (0, 1, 0) offset to (-1, 0, 0)
  CHECK((poses[1].p - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm() < 1e-12);
}
