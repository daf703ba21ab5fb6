// 05: the problem of example 03 solved by NLopt's SLSQP instead of the default
// active-set solver: any type that models the QpSolver concept plugs in as the
// third template argument. The two trajectories agree to the solvers' tolerances.
#include <cmath>
#include <cstdio>

#include "panda_chain.hpp"
#include "predik/ik/ik.hpp"
#include "predik/qp/nlopt_slsqp.hpp"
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
  const auto set = tasks(PoseTask{.frame = "flange", .reference = circle});
  const NewmarkBeta<> newmark(0.005, 0.5, 11.0 / 12.0);
  const IkSettings<double, 7> settings{.velocity_weight = 1e-3, .acceleration_weight = 1e-4};
  PredictiveIK active_set(panda, newmark, set, settings);  // the default: ActiveSetSolver, fixed sizes
  PredictiveIK<examples::Panda, NewmarkBeta<>, NloptSlsqpSolver<double>, std::decay_t<decltype(set)>> slsqp(
      panda, newmark, set, settings);
  active_set.reset(0.0, q0);
  slsqp.reset(0.0, q0);
  double gap = 0;
  for (int k = 0; k < 400; ++k) {
    if (!active_set.step() || !slsqp.step()) return std::fprintf(stderr, "step %d failed\n", k), 1;
    gap = std::max(gap, (active_set.state().q - slsqp.state().q).cwiseAbs().maxCoeff());
  }
  std::printf("largest joint difference between the two solvers over 2 s: %.2e rad\n", gap);
  return gap < 1e-6 ? 0 : 1;
}
