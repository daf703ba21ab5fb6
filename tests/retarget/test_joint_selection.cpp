// Only the joints that move the task frames are QP variables: the reduced
// model (other joints fixed at a posture) has the same kinematics, and the
// retargeting result equals the full QP's, where the other joints do not move.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "predik/multibody/urdf.hpp"
#include "predik/retarget/driver.hpp"
#include "predik/retarget/joint_selection.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/valve_demo.hpp"

using namespace predik;

namespace {

const std::string jvrc1_path = std::string(PREDIK_SOURCE_DIR) + "/data/robots/jvrc1.urdf";

std::vector<std::string> names_of(const KinematicTree<double>& robot, const std::vector<Eigen::Index>& coords) {
  const std::vector<std::string> all = robot.joint_names();
  std::vector<std::string> out;
  for (Eigen::Index c : coords) out.push_back(all[static_cast<std::size_t>(c)]);
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

ResampledMotion jvrc1_valve(double seconds) {
  ValveDemoOptions o;
  o.left_frame = "l_wrist";
  o.right_frame = "r_wrist";
  o.center = Eigen::Vector3d(0.32, 0.0, 0.40);
  o.radius = 0.22;
  o.duration = seconds;
  o.cycles = seconds / 4.0;
  o.ramp = 0.2;
  return resample(valve_demo(o), 0.005);
}

}  // namespace

TEST_CASE("fix_joints: the reduced model places every frame as the full model does") {
  const KinematicTree<double> robot = load_urdf_file(jvrc1_path);
  std::mt19937_64 rng(7);
  const Eigen::VectorXd lo = robot.position_lower(), hi = robot.position_upper();
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(robot.nv());
    for (Eigen::Index i = 0; i < q.size(); ++i)
      q[i] = std::uniform_real_distribution<double>(std::max(lo[i], -2.0), std::min(hi[i], 2.0))(rng);
    std::vector<Eigen::Index> keep;
    for (Eigen::Index i = 0; i < q.size(); ++i)
      if (std::bernoulli_distribution(0.5)(rng)) keep.push_back(i);
    const KinematicTree<double> reduced = fix_joints(robot, q, keep);
    REQUIRE(reduced.nv() == static_cast<Eigen::Index>(keep.size()));
    CHECK(reduced.joint_names() == names_of(robot, keep));
    Eigen::VectorXd qr(reduced.nv());
    for (std::size_t i = 0; i < keep.size(); ++i) qr[static_cast<Eigen::Index>(i)] = q[keep[i]];
    KinematicTreeData<double> full_data(robot), reduced_data(reduced);
    forward_kinematics(robot, full_data, q);
    forward_kinematics(reduced, reduced_data, qr);
    for (std::size_t f = 0; f < robot.num_frames(); ++f) {
      CAPTURE(robot.links()[f].name);
      const Transform<double>& a = frame_placement(robot, full_data, f);
      const Transform<double>& b = frame_placement(reduced, reduced_data, f);
      CHECK((a.p - b.p).norm() < 1e-12);
      CHECK((a.R - b.R).norm() < 1e-12);
    }
  }
}

TEST_CASE("task_path_coordinates and named_coordinates on JVRC-1") {
  const KinematicTree<double> robot = load_urdf_file(jvrc1_path);
  const std::vector<std::string> path =
      names_of(robot, task_path_coordinates(robot, {robot.frame_index("r_wrist"), robot.frame_index("l_wrist")}));
  // waist (3) and both arms (7 each); no leg, neck or finger joint
  CHECK(path.size() == 17);
  for (const char* j : {"WAIST_Y", "WAIST_P", "WAIST_R", "R_SHOULDER_P", "R_WRIST_Y", "L_ELBOW_P", "L_WRIST_R"})
    CHECK(has(path, j));
  for (const char* j : {"R_KNEE", "NECK_Y", "R_UTHUMB", "L_HIP_P"}) CHECK(!has(path, j));

  CHECK(names_of(robot, named_coordinates(robot, {"R_ELBOW_P", "WAIST_Y"})) ==
        std::vector<std::string>{"WAIST_Y", "R_ELBOW_P"});
  CHECK_THROWS_WITH_AS(named_coordinates(robot, {"R_ELBOW"}),
                       doctest::Contains("the robot has no joint 'R_ELBOW' (its moving joints: R_HIP_P,"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(named_coordinates(robot, {"waist"}), "joint 'waist' is fixed", std::invalid_argument);
  CHECK_THROWS_WITH_AS(named_coordinates(robot, {"WAIST_Y", "WAIST_Y"}), "joint 'WAIST_Y' is listed twice",
                       std::invalid_argument);
}

TEST_CASE("retarget: the task-path QP equals the full QP, and the outputs list every joint") {
  const KinematicTree<double> robot = load_urdf_file(jvrc1_path);
  const ResampledMotion targets = jvrc1_valve(1.0);
  for (RetargetMethod method : {RetargetMethod::standard, RetargetMethod::newmark, RetargetMethod::bspline}) {
    const std::string method_name(to_string(method));  // a std::string: CAPTURE prints a char* as a pointer
    CAPTURE(method_name);
    RetargetOptions o;
    o.method = method;
    o.pre_roll = 0.3;
    o.posture_weight = 1e-3;
    o.velocity_weight = 1e-2;  // well conditioned (at 1e-3 the standard IK at its velocity limits differs by 2e-6)
    o.joint_selection = RetargetJoints::all;
    const RetargetResult full = retarget(robot, targets, o);
    o.joint_selection = RetargetJoints::task_paths;
    const RetargetResult reduced = retarget(robot, targets, o);
    REQUIRE(full.failed_steps == 0);
    REQUIRE(reduced.failed_steps == 0);
    CHECK(full.qp_joints.size() == 34);
    CHECK(reduced.qp_joints.size() == 17);
    CHECK(reduced.joint_names == robot.joint_names());
    REQUIRE(reduced.q.cols() == robot.nv());
    REQUIRE(reduced.q.rows() == full.q.rows());
    const double tol_q = 1e-6;
    CHECK((reduced.q - full.q).cwiseAbs().maxCoeff() < tol_q);
    // accelerations to 1e-6 of their peak: the QP's feasibility tolerance (1e-9 (1 + |bound|)) on a joint at
    // its velocity limit, divided by dt, differs between the two problem sizes. With Newmark, a joint that
    // stops on its position limit takes up the difference of q (within tol_q) in one step, through
    // q+ = ... + beta dt^2 ddq+ and dq+ = ... + gamma dt ddq+: ddq and dq then differ by up to
    // tol_q / (beta dt^2) and gamma tol_q / (beta dt) (L_SHOULDER_R on this clip, built with clang 14: q
    // 1.4e-7 apart one step before its limit, then dq 5e-5 and ddq 1.1e-2 apart)
    const bool nm = method == RetargetMethod::newmark;
    const double tol_dq = nm ? o.gamma * tol_q / (o.beta * o.dt) : 1e-6;
    const double tol_ddq = nm ? tol_q / (o.beta * o.dt * o.dt) : 1e-6 * (1 + full.ddq.cwiseAbs().maxCoeff());
    CHECK((reduced.dq - full.dq).cwiseAbs().maxCoeff() < tol_dq);
    CHECK((reduced.ddq - full.ddq).cwiseAbs().maxCoeff() < tol_ddq);
    CHECK((reduced.position_error - full.position_error).cwiseAbs().maxCoeff() < 1e-6);
    CHECK(full.dq.cwiseAbs().maxCoeff() > 0.1);  // the arms moved
    // the joints off the paths held their posture (and the full QP left them there too)
    const std::size_t knee = 3;
    REQUIRE(robot.joint_names()[knee] == "R_KNEE");
    CHECK(reduced.q.col(knee).maxCoeff() == reduced.q(0, knee));
    CHECK(reduced.q.col(knee).minCoeff() == reduced.q(0, knee));
    CHECK(reduced.lower.size() == robot.nv());
  }
}

TEST_CASE("retarget: a joint list restricts the QP; the listed task paths give the same result") {
  const KinematicTree<double> robot = load_urdf_file(jvrc1_path);
  const ResampledMotion targets = jvrc1_valve(0.5);
  RetargetOptions o;
  o.method = RetargetMethod::newmark;
  o.pre_roll = 0.2;
  const RetargetResult paths = retarget(robot, targets, o);
  o.joint_selection = RetargetJoints::listed;
  o.joints = paths.qp_joints;
  std::reverse(o.joints.begin(), o.joints.end());  // any order
  const RetargetResult listed = retarget(robot, targets, o);
  CHECK(listed.qp_joints == paths.qp_joints);
  CHECK((listed.q - paths.q).cwiseAbs().maxCoeff() < 1e-9);

  // without the waist: the waist holds its initial posture, the arms still move
  o.joints.erase(
      std::remove_if(o.joints.begin(), o.joints.end(), [](const std::string& j) { return j.rfind("WAIST", 0) == 0; }),
      o.joints.end());
  REQUIRE(o.joints.size() == 14);
  const RetargetResult arms = retarget(robot, targets, o);
  CHECK(arms.qp_joints.size() == 14);
  const std::vector<std::string> names = robot.joint_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].rfind("WAIST", 0) == 0) {
      CAPTURE(names[i]);
      CHECK(arms.dq.col(static_cast<Eigen::Index>(i)).cwiseAbs().maxCoeff() == 0.0);
      CHECK(paths.dq.col(static_cast<Eigen::Index>(i)).cwiseAbs().maxCoeff() > 0.0);
    }
  CHECK(arms.dq.cwiseAbs().maxCoeff() > 0.1);

  o.joints = {"R_SHOULDER_P", "R_ELBO"};
  CHECK_THROWS_WITH_AS(retarget(robot, targets, o),
                       doctest::Contains("retarget: joint list: the robot has no joint 'R_ELBO'"),
                       std::invalid_argument);
}
