// The shipped humanoid model and the retargeting driver (valve demo on
// hrp4_upper and on JVRC-1).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "predik/multibody/urdf.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/driver.hpp"
#include "predik/retarget/valve_demo.hpp"

using namespace predik;

namespace {

const std::string hrp4_path = std::string(PREDIK_SOURCE_DIR) + "/data/robots/hrp4_upper.urdf";
const std::string jvrc1_path = std::string(PREDIK_SOURCE_DIR) + "/data/robots/jvrc1.urdf";

/// Valve placed for JVRC-1: shoulders at about (0, +-0.24, 0.52) from base_link,
/// upper arm 0.305 m, forearm 0.239 m (read from jvrc1.urdf).
ValveDemoOptions jvrc1_valve() {
  ValveDemoOptions o;
  o.left_frame = "l_wrist";
  o.right_frame = "r_wrist";
  o.center = Eigen::Vector3d(0.32, 0.0, 0.40);
  o.radius = 0.22;
  return o;
}

RetargetMetrics run(const KinematicTree<double>& robot, const TargetMotion& motion, RetargetMethod method,
                    RetargetOptions o = {}) {
  o.method = method;
  const ResampledMotion targets = resample(motion, o.dt);
  const RetargetResult r = retarget(robot, targets, o);
  REQUIRE(r.q.rows() == static_cast<Eigen::Index>(targets.t.size()));
  return compute_metrics(r, o.dt);
}

}  // namespace

TEST_CASE("hrp4_upper.urdf loads with the expected joints, limits and hand frames") {
  const KinematicTree<double> robot = load_urdf_file(hrp4_path);
  const std::vector<std::string> expected = {"CHEST_P",      "CHEST_Y",      "R_SHOULDER_P", "R_SHOULDER_R",
                                             "R_SHOULDER_Y", "R_ELBOW_P",    "R_WRIST_Y",    "R_WRIST_P",
                                             "R_WRIST_R",    "L_SHOULDER_P", "L_SHOULDER_R", "L_SHOULDER_Y",
                                             "L_ELBOW_P",    "L_WRIST_Y",    "L_WRIST_P",    "L_WRIST_R"};
  REQUIRE(robot.joint_names() == expected);
  REQUIRE(robot.nv() == 16);
  const Eigen::VectorXd lo = robot.position_lower(), hi = robot.position_upper(), v = robot.velocity_limit();
  for (Eigen::Index i = 0; i < 16; ++i) {
    CAPTURE(expected[static_cast<std::size_t>(i)]);
    CHECK(std::isfinite(lo[i]));
    CHECK(std::isfinite(hi[i]));
    CHECK(lo[i] < hi[i]);
    CHECK(v[i] > 0.5);
    CHECK(v[i] < 10.0);
  }
  // a few figures from HRP-4C's URDF (the source cited in the file)
  CHECK(lo[2] == doctest::Approx(-2.56563));    // R_SHOULDER_P
  CHECK(hi[3] == doctest::Approx(0.174533));    // R_SHOULDER_R
  CHECK(lo[10] == doctest::Approx(-0.174533));  // L_SHOULDER_R, mirrored
  CHECK(v[5] == doctest::Approx(2.09104));      // R_ELBOW_P
  // the hands: symmetric about the x-z plane, arms hanging at q = 0
  KinematicTreeData<double> data(robot);
  forward_kinematics(robot, data, Eigen::VectorXd::Zero(16).eval());
  const Eigen::Vector3d l = frame_placement(robot, data, robot.frame_index("l_hand")).p;
  const Eigen::Vector3d r = frame_placement(robot, data, robot.frame_index("r_hand")).p;
  CHECK(l.y() > 0.1);
  CHECK(r.y() == doctest::Approx(-l.y()));
  CHECK(l.x() == doctest::Approx(r.x()));
  CHECK(l.z() == doctest::Approx(r.z()));
  // shoulder height 0.197 + 0.285, minus the upper arm 0.283, minus forearm + hand
  // (0.222445 + 0.07) tilted by the 10 deg carrying angle
  CHECK(l.z() == doctest::Approx(0.482 - 0.283 - 0.292445 * std::cos(0.174533)).epsilon(1e-9));
}

TEST_CASE("retarget: a target frame the robot lacks is named in the error") {
  const KinematicTree<double> robot = load_urdf_file(hrp4_path);
  ValveDemoOptions o;
  o.duration = 0.1;
  o.right_frame = "right_palm";
  const ResampledMotion targets = resample(valve_demo(o), 0.005);
  CHECK_THROWS_WITH_AS(retarget(robot, targets, RetargetOptions{}), doctest::Contains("'right_palm'"),
                       std::invalid_argument);
  CHECK_THROWS_AS(parse_retarget_method("euler"), std::invalid_argument);
  CHECK(parse_retarget_method("bspline") == RetargetMethod::bspline);
}

TEST_CASE("retarget: a valve out of reach shows as tracking error, within limits, and the run goes on") {
  const KinematicTree<double> robot = load_urdf_file(hrp4_path);
  ValveDemoOptions o;
  o.noise_pos = 0.0;
  o.noise_rot_deg = 0.0;
  o.duration = 2.0;
  o.cycles = 0.5;
  o.center = Eigen::Vector3d(1.2, 0.0, 0.36);  // 1.2 m ahead: the arms reach 0.575 m
  for (RetargetMethod method : {RetargetMethod::standard, RetargetMethod::newmark, RetargetMethod::bspline}) {
    CAPTURE(to_string(method));
    const RetargetMetrics m = run(robot, valve_demo(o), method);
    CHECK(m.failed_steps == 0);
    CHECK(m.limit_violations() == 0);
    for (const auto& f : m.frames) CHECK(f.position_rms > 0.3);
  }
}

TEST_CASE("retarget: the noiseless valve demo is reachable on hrp4_upper with every method") {
  const KinematicTree<double> robot = load_urdf_file(hrp4_path);
  ValveDemoOptions o;
  o.noise_pos = 0.0;
  o.noise_rot_deg = 0.0;
  o.duration = 4.0;
  o.cycles = 1.0;
  const TargetMotion motion = valve_demo(o);
  // The standard IK shows the targets are reachable (sub-millimetre); the
  // predictive methods trade a bounded lag for smoothness (docs/retargeting.md).
  struct Bound {
    RetargetMethod method;
    double rms, max;
  };
  for (const Bound b : {Bound{RetargetMethod::standard, 0.001, 0.003}, Bound{RetargetMethod::bspline, 0.003, 0.010},
                        Bound{RetargetMethod::newmark, 0.008, 0.025}}) {
    CAPTURE(to_string(b.method));
    const RetargetMetrics m = run(robot, motion, b.method);
    CHECK(m.failed_steps == 0);
    CHECK(m.limit_violations() == 0);
    for (const auto& f : m.frames) {
      CAPTURE(f.name);
      CHECK(f.position_rms < b.rms);
      CHECK(f.position_max < b.max);
      CHECK(f.rotation_rms < 0.03);
      CHECK(f.rotation_max < 0.1);
    }
  }
}

TEST_CASE("retarget: on the noisy valve demo Newmark and B-splines are 5x smoother than the standard IK") {
  const KinematicTree<double> robot = load_urdf_file(hrp4_path);
  const TargetMotion motion = valve_demo(ValveDemoOptions{});  // the default demo
  const RetargetMetrics standard = run(robot, motion, RetargetMethod::standard);
  const RetargetMetrics newmark = run(robot, motion, RetargetMethod::newmark);
  const RetargetMetrics bspline = run(robot, motion, RetargetMethod::bspline);
  CAPTURE(standard.acceleration_rms);
  CAPTURE(newmark.acceleration_rms);
  CAPTURE(bspline.acceleration_rms);
  for (const RetargetMetrics* m : {&standard, &newmark, &bspline}) {
    CHECK(m->limit_violations() == 0);
    CHECK(m->failed_steps == 0);
    for (const auto& f : m->frames) CHECK(f.position_rms < 0.015);  // still following the wheel
  }
  CHECK(newmark.acceleration_rms * 5.0 <= standard.acceleration_rms);
  CHECK(bspline.acceleration_rms * 5.0 <= standard.acceleration_rms);
}

TEST_CASE("retarget: JVRC-1 (hands r_wrist / l_wrist) turns its own valve, smoothly and within limits") {
  const KinematicTree<double> robot = load_urdf_file(jvrc1_path);
  ValveDemoOptions o = jvrc1_valve();
  o.duration = 6.0;
  o.cycles = 1.5;
  const TargetMotion motion = valve_demo(o);
  ValveDemoOptions clean = o;
  clean.noise_pos = 0.0;
  clean.noise_rot_deg = 0.0;
  const RetargetMetrics reach = run(robot, valve_demo(clean), RetargetMethod::standard);
  for (const auto& f : reach.frames) {
    CAPTURE(f.name);
    CHECK(f.position_rms < 0.001);
    CHECK(f.rotation_rms < 0.01);
  }
  const RetargetMetrics standard = run(robot, motion, RetargetMethod::standard);
  const RetargetMetrics newmark = run(robot, motion, RetargetMethod::newmark);
  const RetargetMetrics bspline = run(robot, motion, RetargetMethod::bspline);
  CAPTURE(standard.acceleration_rms);
  CAPTURE(newmark.acceleration_rms);
  CAPTURE(bspline.acceleration_rms);
  for (const RetargetMetrics* m : {&reach, &standard, &newmark, &bspline}) {
    CHECK(m->limit_violations() == 0);
    CHECK(m->failed_steps == 0);
  }
  CHECK(newmark.acceleration_rms * 5.0 <= standard.acceleration_rms);
  CHECK(bspline.acceleration_rms * 5.0 <= standard.acceleration_rms);
}

TEST_CASE("PredictiveIK on a tree computes only its task frames' root paths, and steps exactly as with every frame") {
  const KinematicTree<double> robot = load_urdf_file(jvrc1_path);
  const std::size_t hand = robot.frame_index("r_wrist"), foot = robot.frame_index("L_ANKLE_P_S");
  Eigen::VectorXd q0(robot.nv());  // mid-range, inside every limit
  const Eigen::VectorXd lo = robot.position_lower(), hi = robot.position_upper();
  for (Eigen::Index i = 0; i < robot.nv(); ++i)
    q0[i] = std::isfinite(lo[i]) && std::isfinite(hi[i]) ? 0.5 * (lo[i] + hi[i]) : 0.1;
  KinematicTreeData<double> d0(robot);
  forward_kinematics(robot, d0, q0);
  const Transform<double> start = frame_placement(robot, d0, hand);
  const auto reference = [start](const double& t, TaskReference<double>& out) {
    out.pose = start;
    out.pose.p += Eigen::Vector3d(0.05 * std::sin(t), 0.04 * (1 - std::cos(t)), 0.03 * std::sin(2 * t));
    out.velocity.setZero();
    out.velocity.tail<3>() = Eigen::Vector3d(0.05 * std::cos(t), 0.04 * std::sin(t), 0.06 * std::cos(2 * t));
  };
  Task<double> task("r_wrist", TaskKind::position, reference, 10.0, 1000.0);
  task.axes = TaskAxes::linear("xyz");
  using Param = CubicBSpline<5, 4>;
  using IK = PredictiveIK<KinematicTree<double>, Param, ActiveSetSolver<double>>;
  IK::Settings s;
  s.velocity_weight = Eigen::VectorXd::Constant(robot.nv(), 1e-3);
  s.acceleration_weight = Eigen::VectorXd::Constant(robot.nv(), 1e-4);
  IK restricted(robot, Param(0.01, 0.02), {task}, s);
  IK full(robot, Param(0.01, 0.02), {task}, s);
  full.data().clear_active_frames();
  CHECK(restricted.data().is_active(hand));
  CHECK_FALSE(restricted.data().is_active(foot));
  CHECK(full.data().is_active(foot));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.nv());
  restricted.reset(0.0, q0, zero, zero);
  full.reset(0.0, q0, zero, zero);
  for (int k = 0; k < 100; ++k) {
    CAPTURE(k);
    REQUIRE(restricted.step().status == QpStatus::optimal);
    REQUIRE(full.step().status == QpStatus::optimal);
    REQUIRE((restricted.state().q - full.state().q).cwiseAbs().maxCoeff() == 0.0);
  }
  CHECK(restricted.task_error(0).tail<3>().norm() < 0.01);
  CHECK_THROWS_WITH_AS(frame_placement(robot, restricted.data(), foot),
                       "frame 'L_ANKLE_P_S' is not among the active frames of this Data (set_active_frames)",
                       std::invalid_argument);
}
