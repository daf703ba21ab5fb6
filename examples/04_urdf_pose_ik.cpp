// 04: a Panda loaded from URDF follows a 6-D pose (its hand moves 10 cm to and
// fro along y, keeping its orientation) with a Newmark-beta PredictiveIK and
// the active-set QP solver. Linked against libpredik (predik/config.hpp); the
// compile-time table of docs/benchmarks.md times this file header-only and
// linked (scripts/compile_times.sh).
//
//   04_urdf_pose_ik [data/robots/panda.urdf]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "predik/ik/predictive_ik.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/newmark_beta.hpp"

int main(int argc, char** argv) {
  const std::string urdf = argc > 1 ? argv[1] : "data/robots/panda.urdf";
  const predik::KinematicTree<double> robot = predik::load_urdf_file(urdf);
  const auto hand = robot.frame_index("panda_hand");
  predik::KinematicTreeData<double> data(robot);
  const Eigen::VectorXd q0 = 0.5 * (robot.position_lower() + robot.position_upper());  // mid-range posture
  predik::forward_kinematics(robot, data, q0);
  const predik::Transform<double> start = predik::frame_placement(robot, data, hand);
  auto circle = [start](const double& t, predik::TaskReference<double>& out) {
    out.pose = start;
    out.pose.p.y() += 0.1 * std::sin(t);
    out.velocity.setZero();
    out.velocity[4] = 0.1 * std::cos(t);
  };
  std::vector<predik::Task<double>> tasks;
  tasks.emplace_back("panda_hand", predik::TaskKind::pose, circle, 10.0, 1000.0);
  using IK =
      predik::PredictiveIK<predik::KinematicTree<double>, predik::NewmarkBeta<>, predik::ActiveSetSolver<double>>;
  IK::Settings settings;
  settings.velocity_weight = Eigen::VectorXd::Constant(robot.nv(), 1e-3);
  settings.acceleration_weight = Eigen::VectorXd::Constant(robot.nv(), 1e-4);
  IK ik(robot, predik::NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), std::move(tasks), settings);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.nv());
  ik.reset(0.0, q0, zero, zero);
  double worst = 0;
  for (int k = 0; k < 400; ++k) {
    const auto step = ik.step();
    if (!step.advanced) {
      std::fprintf(stderr, "step %d failed: %s\n", k, std::string(predik::to_string(step.status)).c_str());
      return 1;
    }
    if (k >= 200) worst = std::max(worst, ik.task_error(0).norm());
  }
  std::printf("pose error over the second second: at most %.3g (m and rad)\n", worst);
  return worst < 1e-3 ? 0 : 1;
}
