// 03: a predictive IK on a compile-time 7-joint Panda chain: its flange follows
// a 5 cm circle with Newmark-beta. Chain, task set and horizon are known at
// compile time, so every size of the QP is fixed and nothing is allocated.
#include <cmath>
#include <cstdio>

#include "panda_chain.hpp"
#include "predik/ik/ik.hpp"
#include "predik/trajectory/newmark_beta.hpp"

int main() {
  using namespace predik;
  const auto panda = examples::make_panda();
  const Eigen::Matrix<double, 7, 1> q0(0, -0.3, 0, -2.0, 0, 1.7, 0.8);
  const Transform<double> start = examples::placement(panda, q0, "flange");
  auto circle = [start](const double& t, TaskReference<double>& out) {
    out.pose = start;
    out.pose.p += 0.05 * Eigen::Vector3d(0, std::sin(t), std::cos(t) - 1);
    out.velocity << 0, 0, 0, 0, 0.05 * std::cos(t), -0.05 * std::sin(t);
  };
  PredictiveIK ik(panda, NewmarkBeta{0.005, 0.5, 11.0 / 12.0}, tasks(PoseTask{.frame = "flange", .reference = circle}),
                  {.velocity_weight = 1e-3, .acceleration_weight = 1e-4});
  ik.reset(0.0, q0);
  for (int k = 0; k < 1000; ++k)
    if (!ik.step()) return std::fprintf(stderr, "step %d failed\n", k), 1;
  std::printf("after %.1f s the pose error is %.2e (m and rad)\n", ik.state().t, ik.task_error(0).norm());
  return ik.task_error(0).norm() < 1e-3 ? 0 : 1;
}
