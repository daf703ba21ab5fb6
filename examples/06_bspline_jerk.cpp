// 06: a cubic B-spline horizon (8 instants of 5 ms over 5 bases of 20 ms) on a
// fast 10 cm circle, with and without a joint jerk limit of 300 rad/s^3. The
// limit holds at every predicted instant, so the realized jerk stays within it.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "panda_chain.hpp"
#include "predik/ik/ik.hpp"
#include "predik/trajectory/cubic_bspline.hpp"

namespace {

/// Peak realized joint jerk |ddq_{k+1} - ddq_k| / dt over 2 s, or -1 if a step failed.
double peak_jerk(const examples::Panda& panda, double jerk_limit) {
  using namespace predik;
  const Eigen::Matrix<double, 7, 1> q0(0, -0.3, 0, -2.0, 0, 1.7, 0.8);
  const Transform<double> start = examples::placement(panda, q0, "flange");
  auto fast_circle = [start](const double& t, TaskReference<double>& out) {
    out.pose = start;
    out.pose.p += 0.1 * Eigen::Vector3d(0, std::sin(3 * t), std::cos(3 * t) - 1);
    out.velocity << 0, 0, 0, 0, 0.3 * std::cos(3 * t), -0.3 * std::sin(3 * t);
  };
  const CubicBSpline<5, 8> spline(0.005, 0.02);
  PredictiveIK ik(panda, spline, tasks(PoseTask{.frame = "flange", .reference = fast_circle}),
                  {.velocity_weight = 1e-3, .acceleration_weight = 1e-4, .jerk_limit = jerk_limit});
  ik.reset(0.0, q0);
  double peak = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Matrix<double, 7, 1> before = ik.state().ddq;
    if (!ik.step()) return -1;
    peak = std::max(peak, ((ik.state().ddq - before) / spline.dt).cwiseAbs().maxCoeff());
  }
  return peak;
}

}  // namespace

int main() {
  const auto panda = examples::make_panda();
  const double limit = 300.0;
  const double free = peak_jerk(panda, INFINITY), limited = peak_jerk(panda, limit);
  std::printf("peak joint jerk: %.0f rad/s^3 without a limit, %.1f with a limit of %.0f\n", free, limited, limit);
  return free > limit && limited >= 0 && limited <= limit * (1 + 1e-6) ? 0 : 1;
}
