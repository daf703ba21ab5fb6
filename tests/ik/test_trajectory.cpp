// Trajectory parameterizations as linear maps (Eq. 6): each map reproduces its
// integration formula, the B-spline D matrices match finite differences of the
// spline in time, boundary conditions hold exactly, partition of unity.
#include <doctest/doctest.h>

#include <random>

#include "predik/trajectory/trajectory.hpp"

using namespace predik;
using Vec = Eigen::VectorXd;

namespace {

struct RandomState {
  Vec q0, dq0, ddq0, alpha;
};

RandomState random_state(std::mt19937& rng, int n, int blocks) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  auto rnd = [&](int m) {
    Vec v(m);
    for (int i = 0; i < m; ++i) v[i] = u(rng);
    return v;
  };
  return {rnd(n), rnd(n), rnd(n), rnd(n * blocks)};
}

}  // namespace

TEST_CASE("Euler map is q1 = q0 + dt qdot, qddot1 = (qdot - qdot0)/dt") {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const double dt = 0.001 + 0.01 * trial;
    const Euler<> map(dt);
    const auto s = random_state(rng, 3, 1);
    const auto d = dense_linear_map(map, s.q0, s.dq0, s.ddq0);
    const Vec q1 = d.D_q * s.alpha + d.d_q, v1 = d.D_dq * s.alpha + d.d_dq, a1 = d.D_ddq * s.alpha + d.d_ddq;
    CHECK((q1 - (s.q0 + dt * s.alpha)).norm() < 1e-12);
    CHECK((v1 - s.alpha).norm() < 1e-12);
    CHECK((a1 - (s.alpha - s.dq0) / dt).norm() < 1e-9);
    CHECK(map.times[0].jacobian == 0.0);
    CHECK(map.times[0].reference == 0.0);
  }
}

TEST_CASE("ExplicitNextStep map is qdot1 = qdot0 + dt a, q1 = q0 + dt qdot0, qddot1 = a") {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const double dt = 0.002 + 0.003 * trial;
    const ExplicitNextStep<> map(dt);
    const auto s = random_state(rng, 4, 1);
    const auto d = dense_linear_map(map, s.q0, s.dq0, s.ddq0);
    CHECK((d.D_q * s.alpha + d.d_q - (s.q0 + dt * s.dq0)).norm() < 1e-12);
    CHECK((d.D_dq * s.alpha + d.d_dq - (s.dq0 + dt * s.alpha)).norm() < 1e-12);
    CHECK((d.D_ddq * s.alpha + d.d_ddq - s.alpha).norm() < 1e-12);
    CHECK(map.times[0].reference == doctest::Approx(dt));
    CHECK(map.times[0].error == 0.0);
  }
}

TEST_CASE("NewmarkBeta map is the Newmark update (corrected Eq. 22)") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    CAPTURE(trial);
    const double dt = 0.005 * (1 + trial % 4), beta = u(rng), gamma = u(rng);
    CAPTURE(beta);
    CAPTURE(gamma);
    const NewmarkBeta<> map(dt, beta, gamma);
    const auto s = random_state(rng, 5, 1);
    const auto d = dense_linear_map(map, s.q0, s.dq0, s.ddq0);
    const Vec& a = s.alpha;
    // q1 = q0 + dt qd0 + dt^2 ((1/2 - beta) qdd0 + beta qdd1), qd1 = qd0 + dt ((1 - gamma) qdd0 + gamma qdd1)
    const Vec q1 = s.q0 + dt * s.dq0 + dt * dt * ((0.5 - beta) * s.ddq0 + beta * a);
    const Vec v1 = s.dq0 + dt * ((1 - gamma) * s.ddq0 + gamma * a);
    CHECK((d.D_q * a + d.d_q - q1).norm() < 1e-12);
    CHECK((d.D_dq * a + d.d_dq - v1).norm() < 1e-12);
    CHECK((d.D_ddq * a + d.d_ddq - a).norm() < 1e-12);
  }
  CHECK_THROWS_AS(NewmarkBeta<>(0.005, 0.5, 0.0), std::invalid_argument);
}

TEST_CASE("cubic B-spline basis: derivatives match finite differences, partition of unity") {
  const double eps = 1e-6;
  for (double tau = -2.5; tau <= 2.5; tau += 0.0137) {
    CAPTURE(tau);
    const double fd1 = (cubic_bspline_basis<0>(tau + eps) - cubic_bspline_basis<0>(tau - eps)) / (2 * eps);
    const double fd2 = (cubic_bspline_basis<1>(tau + eps) - cubic_bspline_basis<1>(tau - eps)) / (2 * eps);
    CHECK(cubic_bspline_basis<1>(tau) == doctest::Approx(fd1).epsilon(1e-6).scale(1));
    CHECK(cubic_bspline_basis<2>(tau) == doctest::Approx(fd2).epsilon(1e-5).scale(1));
    // Partition of unity: the integer-shifted bases sum to 1, their derivatives to 0.
    double s0 = 0, s1 = 0, s2 = 0;
    for (int k = -5; k <= 5; ++k) {
      s0 += cubic_bspline_basis<0>(tau - k);
      s1 += cubic_bspline_basis<1>(tau - k);
      s2 += cubic_bspline_basis<2>(tau - k);
    }
    CHECK(s0 == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(std::abs(s1) < 1e-13);
    CHECK(std::abs(s2) < 1e-12);
  }
  CHECK(cubic_bspline_basis<0>(0.0) == doctest::Approx(2.0 / 3.0));
  CHECK(cubic_bspline_basis<0>(1.0) == doctest::Approx(1.0 / 6.0));
  CHECK(cubic_bspline_basis<1>(1.0) == doctest::Approx(-0.5));  // the corrected Eq. 17 (docs/corrections.md)
  CHECK(cubic_bspline_basis<1>(-1.0) == doctest::Approx(0.5));
}

template <int NB, int N>
void check_bspline(double dt, double h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const CubicBSpline<NB, N> map(dt, h);
  for (int trial = 0; trial < 10; ++trial) {
    CAPTURE(trial);
    const int n = 3;
    const auto s = random_state(rng, n, NB - 3);
    const Eigen::MatrixXd alpha = Eigen::Map<const Eigen::MatrixXd>(s.alpha.data(), n, NB - 3);
    const auto c = map.coefficients(alpha, s.q0, s.dq0, s.ddq0);
    // Boundary conditions hold exactly at t0.
    CHECK((map.template evaluate_at<0>(0.0, c) - s.q0).norm() < 1e-12);
    CHECK((map.template evaluate_at<1>(0.0, c) - s.dq0).norm() < 1e-10);
    CHECK((map.template evaluate_at<2>(0.0, c) - s.ddq0).norm() < 1e-8);
    const auto d = dense_linear_map(map, s.q0, s.dq0, s.ddq0);
    const Vec q = d.D_q * s.alpha + d.d_q, v = d.D_dq * s.alpha + d.d_dq, a = d.D_ddq * s.alpha + d.d_ddq;
    for (int j = 0; j < N; ++j) {
      CAPTURE(j);
      const double t = (j + 1) * dt;
      CHECK(map.times[j].jacobian == doctest::Approx(t));
      // D_q samples the spline; D_qdot and D_qddot are its time derivatives (central differences of q(t)).
      const double e = 1e-5;
      const Vec qt = map.template evaluate_at<0>(t, c);
      const double ev = 1e-7;
      const Vec fd_v = (map.template evaluate_at<0>(t + ev, c) - map.template evaluate_at<0>(t - ev, c)) / (2 * ev);
      const Vec fd_a =
          (map.template evaluate_at<0>(t + e, c) - 2 * qt + map.template evaluate_at<0>(t - e, c)) / (e * e);
      CHECK((q.segment(j * n, n) - qt).norm() < 1e-12);
      CHECK((v.segment(j * n, n) - fd_v).norm() < 1e-6 * (1 + fd_v.norm() + c.norm()));
      CHECK((a.segment(j * n, n) - fd_a).norm() < 2e-3 * (1 + fd_a.norm()));
    }
  }
}

TEST_CASE("CubicBSpline D matrices against finite differences of the spline, boundary conditions exact") {
  SUBCASE("NB = 5, N = 8, h = 0.02 (the paper)") { check_bspline<5, 8>(0.005, 0.02, 11); }
  SUBCASE("NB = 4, N = 3") { check_bspline<4, 3>(0.01, 0.03, 12); }
  SUBCASE("NB = 7, N = 5") { check_bspline<7, 5>(0.013, 0.02, 13); }
}

TEST_CASE("CubicBSpline rejects a horizon that leaves the spline") {
  CHECK_THROWS_AS((CubicBSpline<5, 8>(0.005, 0.019)), std::invalid_argument);
  CHECK_NOTHROW((CubicBSpline<5, 8>(0.005, 0.02)));
  CHECK_THROWS_AS((CubicBSpline<5, 8>(-0.005, 0.02)), std::invalid_argument);
}

#include "predik/ik/task.hpp"

TEST_CASE("SampledReference interpolates position and velocity linearly, orientation by slerp, holds outside") {
  using V6 = Eigen::Matrix<double, 6, 1>;
  Transform<double> a, b;
  a.p = Eigen::Vector3d(0, 0, 0);
  b.p = Eigen::Vector3d(1, 2, 3);
  b.R = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const V6 va = V6::Zero(), vb = V6::Ones();
  const SampledReference<double> ref({0.0, 2.0}, {a, b}, {va, vb});
  TaskReference<double> out;
  ref(0.5, out);
  CHECK((out.pose.p - Eigen::Vector3d(0.25, 0.5, 0.75)).norm() < 1e-14);
  CHECK((out.velocity - 0.25 * V6::Ones()).norm() < 1e-14);
  CHECK((out.pose.R - Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()).toRotationMatrix()).norm() < 1e-12);
  ref(5.0, out);
  CHECK((out.pose.p - b.p).norm() == 0.0);
  CHECK(out.velocity.norm() == 0.0);
  ref(-1.0, out);
  CHECK(out.pose.p.norm() == 0.0);
  CHECK_THROWS_AS(SampledReference<double>({0.0, 0.0}, {a, b}, {va, vb}), std::invalid_argument);
  CHECK_THROWS_AS(SampledReference<double>({0.0, 1.0}, {a}, {va, vb}), std::invalid_argument);
}

TEST_CASE("LinearMap::map(Derivative) names the position, velocity, acceleration and jerk maps") {
  const NewmarkBeta<> map(0.01, 0.3, 0.6);
  CHECK(&map.map(Derivative::position) == &map.position);
  CHECK(&map.map(Derivative::velocity) == &map.velocity);
  CHECK(&map.map(Derivative::acceleration) == &map.acceleration);
  CHECK(map.map(Derivative::velocity).E(0, 1) == map.velocity.E(0, 1));
  CHECK(&map.map(Derivative::jerk) == &map.jerk);
  CHECK(static_cast<int>(Derivative::acceleration) == 2);
  CHECK(std::string(derivative_name(Derivative::jerk)) == "jerk");
}
