// Jerk in the horizon: the jerk maps of the parameterizations (against the
// definition for the one-step maps, against finite differences of the
// acceleration for the B-spline), jerk limits that hold on every step, and a
// jerk weight that lowers the realized jerk.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "ik_test_chain.hpp"
#include "predik/ik/ik.hpp"
#include "predik/trajectory/trajectory.hpp"

using namespace predik;
using namespace predik_test;

namespace {

using Vec = Eigen::VectorXd;

struct RandomState {
  Vec q0, dq0, ddq0, alpha;
};
RandomState random_state(std::mt19937& rng, Eigen::Index n, Eigen::Index blocks) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto rnd = [&](Eigen::Index k) {
    Vec v(k);
    for (Eigen::Index i = 0; i < k; ++i) v[i] = u(rng);
    return v;
  };
  return {rnd(n), rnd(n), rnd(n), rnd(n * blocks)};
}

template <class Map>
void check_one_step_jerk(const Map& map) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const auto s = random_state(rng, 3, 1);
    const auto d = dense_linear_map(map, s.q0, s.dq0, s.ddq0);
    const Vec ddq1 = d.D_ddq * s.alpha + d.d_ddq;
    const Vec jerk = d.D_dddq * s.alpha + d.d_dddq;
    CHECK((jerk - (ddq1 - s.ddq0) / map.dt).norm() < 1e-9 * (1 + jerk.norm()));
  }
}

/// The jerk map against finite differences of the B-spline's acceleration (left differences, matching the
/// left limit the map takes at a knot) and against the spline's third derivative.
template <int NB, int N>
void check_bspline_jerk(double dt, double h) {
  const CubicBSpline<NB, N> map(dt, h);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const auto s = random_state(rng, 2, NB - 3);
    const Eigen::Map<const Eigen::MatrixXd> alpha(s.alpha.data(), 2, NB - 3);
    const auto c = map.coefficients(alpha, s.q0, s.dq0, s.ddq0);
    const auto d = dense_linear_map(map, s.q0, s.dq0, s.ddq0);
    const Vec jerk = d.D_dddq * s.alpha + d.d_dddq;
    for (int j = 0; j < N; ++j) {
      const double t = (j + 1) * dt, eps = 1e-6 * h;
      const Vec fd = (map.template evaluate_at<2>(t, c) - map.template evaluate_at<2>(t - eps, c)) / eps;
      const Vec third = map.template evaluate_at<3>(t, c);
      CAPTURE(j);
      CHECK((jerk.segment(2 * j, 2) - third).norm() < 1e-9 * (1 + third.norm()));
      CHECK((jerk.segment(2 * j, 2) - fd).norm() < 1e-4 * (1 + fd.norm()));
    }
  }
}

Transform<double> start_pose(const Chain6& chain) { return placement_at(chain, Vec::Constant(6, 0.2), "tool"); }

/// A fast 6-D target: a 10 cm circle at 3 rad/s, so that the realized jerk is large without a limit.
ReferenceFunction<double> fast_circle(const Transform<double>& start) {
  return [start](const double& t, TaskReference<double>& out) {
    const double w = 3.0, r = 0.1;
    out.pose = start;
    out.pose.p += Eigen::Vector3d(0, r * std::sin(w * t), r * (std::cos(w * t) - 1));
    out.velocity << 0, 0, 0, 0, r * w * std::cos(w * t), -r * w * std::sin(w * t);
  };
}

/// Peak and RMS of the realized joint jerk (ddq_{k+1} - ddq_k) / dt over `steps` steps.
template <class Param>
std::pair<double, double> realized_jerk(const Param& param, IkSettings<double, 6> s, int steps) {
  const Chain6 chain = make_chain6();
  PredictiveIK<Chain6, Param, ActiveSetSolver<double>> ik(
      chain, param, {Task<double>("tool", TaskKind::pose, fast_circle(start_pose(chain)))}, s);
  ik.reset(0.0, Vec::Constant(6, 0.2));
  double peak = 0, sum = 0;
  long count = 0;
  for (int k = 0; k < steps; ++k) {
    const Vec before = ik.state().ddq;
    REQUIRE(ik.step().advanced);
    const Vec jerk = (ik.state().ddq - before) / param.dt;
    if (k < 2) continue;  // the start from rest
    peak = std::max(peak, jerk.cwiseAbs().maxCoeff());
    sum += jerk.squaredNorm();
    count += jerk.size();
  }
  return {peak, std::sqrt(sum / double(count))};
}

IkSettings<double, 6> base_settings() {
  IkSettings<double, 6> s;
  s.velocity_weight = 1e-3;
  s.acceleration_weight = 1e-4;
  return s;
}

}  // namespace

TEST_CASE("jerk maps: one-step maps are the difference of successive accelerations over dt") {
  check_one_step_jerk(Euler<>(0.01));
  check_one_step_jerk(ExplicitNextStep<>(0.01));
  check_one_step_jerk(NewmarkBeta<>(0.01, 0.5, 11.0 / 12.0));
  check_one_step_jerk(NewmarkBeta<>(0.005, 0.25, 0.5));
}

TEST_CASE("jerk maps: the B-spline's third derivative, left limit at the knots") {
  check_bspline_jerk<5, 8>(0.005, 0.02);  // instants 4 and 8 fall on knots
  check_bspline_jerk<7, 10>(0.01, 0.03);
  CHECK(cubic_bspline_basis<3>(0.5) == 3.0);
  CHECK(cubic_bspline_basis<3>(1.0) == 3.0);  // left limit
  CHECK(cubic_bspline_basis<3>(1.0 + 1e-12) == 3.0);
  CHECK(cubic_bspline_basis<3>(1.5) == -1.0);
  CHECK(cubic_bspline_basis<3>(-1.5) == 1.0);
  CHECK(cubic_bspline_basis<3>(2.5) == 0.0);
}

TEST_CASE("jerk limits hold on every step; a jerk weight lowers the B-spline's realized jerk") {
  const NewmarkBeta<> nb(0.005, 0.5, 11.0 / 12.0);
  const CubicBSpline<5, 8> bs(0.005, 0.02);
  const auto free_nb = realized_jerk(nb, base_settings(), 400);
  const auto free_bs = realized_jerk(bs, base_settings(), 400);
  const double limit = 0.5 * std::min(free_nb.first, free_bs.first);
  CAPTURE(free_nb.first);
  CAPTURE(free_bs.first);
  auto limited = base_settings();
  limited.jerk_limit = limit;
  const auto lim_nb = realized_jerk(nb, limited, 400);
  const auto lim_bs = realized_jerk(bs, limited, 400);
  CHECK(lim_nb.first <= limit * (1 + 1e-6) + 1e-9);
  CHECK(lim_bs.first <= limit * (1 + 1e-6) + 1e-9);

  // weights of the size of the acceleration weight times dt^2 (jerk ~ acceleration / dt); much larger
  // weights make the one-step maps keep their acceleration and overshoot (docs/planar4.md, "Jerk")
  auto weighted = base_settings();
  weighted.jerk_weight = 2.5e-9;
  const auto w_nb = realized_jerk(nb, weighted, 400);
  weighted.jerk_weight = 2.5e-8;
  const auto w_bs = realized_jerk(bs, weighted, 400);
  CAPTURE(w_nb.second);
  CAPTURE(w_bs.second);
  CHECK(w_bs.second < 0.8 * free_bs.second);
  // Newmark: the one-step jerk term pulls qddot_1 towards qddot_0, a lag in the acceleration that the
  // error feedback turns into ringing: it does not lower the realized jerk here (docs/planar4.md, "Jerk").
  CHECK(w_nb.second != doctest::Approx(free_nb.second));  // the term is in the QP
}

TEST_CASE("jerk: the static path equals the run-time path with a jerk weight and limit") {
  const Chain6 chain = make_chain6();
  const Transform<double> start = start_pose(chain);
  auto s = base_settings();
  s.jerk_weight = 1e-7;
  s.jerk_limit = 200.0;
  const CubicBSpline<5, 8> bs(0.005, 0.02);
  PredictiveIK<Chain6, CubicBSpline<5, 8>, ActiveSetSolver<double>> dyn(
      chain, bs, {Task<double>("tool", TaskKind::pose, fast_circle(start))}, s);
  PredictiveIK stat(chain, bs,
                    tasks(PoseTask<ReferenceFunction<double>>{.frame = "tool", .reference = fast_circle(start)}), s);
  dyn.reset(0.0, Vec::Constant(6, 0.2));
  stat.reset(0.0, Vec::Constant(6, 0.2));
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    REQUIRE(dyn.step().advanced);
    REQUIRE(stat.step().advanced);
    worst = std::max(worst, (dyn.state().ddq - stat.state().ddq).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-9);
}
