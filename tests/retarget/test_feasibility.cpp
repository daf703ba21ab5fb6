// The feasibility report of a target motion: reach of each frame's own chain
// and peak speeds against the velocity limits, on small trees with known
// figures, and on JVRC-1 with the shipped motion-capture clip.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "predik/multibody/urdf.hpp"
#include "predik/retarget/bvh_map.hpp"
#include "predik/retarget/feasibility.hpp"

using namespace predik;

namespace {

/// Adds a revolute joint about z from `parent` to a new link `child` placed at `offset`.
void add_revolute(KinematicTree<double>& tree, const std::string& name, std::size_t parent, const std::string& child,
                  const Eigen::Vector3d& offset, double velocity) {
  const std::size_t c = tree.add_link(child);
  TreeJoint<double> j;
  j.name = name;
  j.type = JointType::revolute;
  j.axis = Eigen::Vector3d::UnitZ();
  j.parent_link = parent;
  j.child_link = c;
  j.placement = Transform<double>::Translation(offset);
  j.limits.velocity = velocity;
  tree.add_joint(j);
}

void add_fixed(KinematicTree<double>& tree, const std::string& name, std::size_t parent, const std::string& child,
               const Eigen::Vector3d& offset) {
  const std::size_t c = tree.add_link(child);
  TreeJoint<double> j;
  j.name = name;
  j.type = JointType::fixed;
  j.parent_link = parent;
  j.child_link = c;
  j.placement = Transform<double>::Translation(offset);
  tree.add_joint(j);
}

/// A torso joint (velocity 0.5), then per side a shoulder (1 rad/s) 0.2 m to the side, an elbow (2 rad/s) 0.3 m
/// ahead of it, and a hand 0.2 m further on a fixed joint: each arm reaches 0.5 m from its shoulder.
KinematicTree<double> two_arms() {
  KinematicTree<double> t;
  t.add_link("base");
  add_revolute(t, "torso", 0, "chest", Eigen::Vector3d(0, 0, 0.5), 0.5);
  for (const char* side : {"l", "r"}) {
    const double y = side[0] == 'l' ? 0.2 : -0.2;
    add_revolute(t, std::string(side) + "_shoulder", t.frame_index("chest"), std::string(side) + "_upper",
                 Eigen::Vector3d(0, y, 0), 1.0);
    add_revolute(t, std::string(side) + "_elbow", t.frame_index(std::string(side) + "_upper"),
                 std::string(side) + "_fore", Eigen::Vector3d(0.3, 0, 0), 2.0);
    add_fixed(t, std::string(side) + "_wrist", t.frame_index(std::string(side) + "_fore"), std::string(side) + "_hand",
              Eigen::Vector3d(0.2, 0, 0));
  }
  t.finalize();
  return t;
}

}  // namespace

TEST_CASE("target_feasibility: reach from the frame's own chain, speeds against the velocity limits") {
  const KinematicTree<double> robot = two_arms();
  // left hand: 100 samples at 10 ms on a circle about the left shoulder in the horizontal plane, radius 0.4 m
  // for the first half and 0.6 m (beyond the 0.5 m reach) for the second; 2 rad/s about the circle; the hand
  // turns about z at 3 rad/s. Right hand: still, at 0.45 m (reach 0.9), and the right elbow frame with it.
  TargetMotion m;
  m.frames = {"l_hand", "r_hand", "r_fore"};
  const Eigen::Vector3d ls(0, 0.2, 0.5), rs(0, -0.2, 0.5);
  for (int k = 0; k < 100; ++k) {
    const double t = 0.01 * k, r = k < 50 ? 0.4 : 0.6;
    m.t.push_back(t);
    std::vector<FramePose> poses(3);
    poses[0].p = ls + r * Eigen::Vector3d(std::cos(2 * t), std::sin(2 * t), 0);
    poses[0].q = Eigen::Quaterniond(Eigen::AngleAxisd(3 * t, Eigen::Vector3d::UnitZ()));
    poses[1].p = rs + Eigen::Vector3d(0.45, 0, 0);
    poses[2].p = rs + Eigen::Vector3d(0.3, 0, 0);
    m.poses.push_back(poses);
  }
  const std::vector<TargetFeasibility> f = target_feasibility(robot, m);
  REQUIRE(f.size() == 3);
  const TargetFeasibility& l = f[0];
  CHECK(l.frame == "l_hand");
  CHECK(l.chain_root == "l_shoulder");  // the torso also moves the right hand: not the left arm's own
  CHECK(l.chain_length == doctest::Approx(0.5));
  CHECK(l.reach_max == doctest::Approx(1.2));
  CHECK(l.fraction_beyond == doctest::Approx(0.5));
  CHECK(l.fraction_near == doctest::Approx(0.5));
  // the 0.4 -> 0.6 jump is the fastest interval: |0.6 e(t) - 0.4 e(t - dt)| / dt
  const double t49 = 0.49, t50 = 0.50;
  const Eigen::Vector3d jump = 0.6 * Eigen::Vector3d(std::cos(2 * t50), std::sin(2 * t50), 0) -
                               0.4 * Eigen::Vector3d(std::cos(2 * t49), std::sin(2 * t49), 0);
  CHECK(l.speed_peak == doctest::Approx(jump.norm() / 0.01));
  CHECK(l.speed_peak_time == doctest::Approx(0.49));
  // at rest, the arm's own joints: shoulder 1 rad/s x 0.5 m and elbow 2 rad/s x 0.2 m, both along y
  CHECK(l.speed_allowed == doctest::Approx(1.0 * 0.5 + 2.0 * 0.2));
  CHECK(l.angular_peak == doctest::Approx(3.0).epsilon(1e-6));
  CHECK(l.angular_allowed == doctest::Approx(3.0));

  CHECK(f[1].chain_root == "r_shoulder");  // the right elbow frame is on the same branch
  CHECK(f[1].reach_max == doctest::Approx(0.9));
  CHECK(f[1].fraction_near == 0.0);
  CHECK(f[1].speed_peak == 0.0);
  CHECK(f[2].chain_root == "r_shoulder");
  CHECK(f[2].chain_length == doctest::Approx(0.3));
  CHECK(f[2].reach_max == doctest::Approx(1.0));
  CHECK(f[2].fraction_near == 1.0);
  CHECK(f[2].fraction_beyond == 0.0);

  // without the torso and the shoulder as QP variables only the elbow counts
  const std::vector<TargetFeasibility> elbow = target_feasibility(robot, m, {2});
  CHECK(elbow[0].speed_allowed == doctest::Approx(2.0 * 0.2));

  // a single target frame: its chain is its whole root path
  TargetMotion one = m;
  one.frames = {"l_hand"};
  for (auto& p : one.poses) p.resize(1);
  const std::vector<TargetFeasibility> single = target_feasibility(robot, one);
  CHECK(single[0].chain_root == "torso");
  CHECK(single[0].chain_length == doctest::Approx(0.2 + 0.5));
  // with the torso (0.5 rad/s, axis z through (0, 0, 0.5)): z x (0.5, 0.2, 0) = (-0.2, 0.5, 0) adds to the arm's y
  CHECK(single[0].speed_allowed == doctest::Approx(std::hypot(0.5 * 0.2, 0.5 * 0.5 + 1.0 * 0.5 + 2.0 * 0.2)));
  CHECK(single[0].angular_allowed == doctest::Approx(3.5));

  // slowing down by 4 divides the speeds by 4, keeps the reach
  TargetMotion slow = m;
  scale_motion_time(slow, 4.0);
  CHECK(slow.t.back() == doctest::Approx(3.96));
  const std::vector<TargetFeasibility> s = target_feasibility(robot, slow);
  CHECK(s[0].speed_peak == doctest::Approx(l.speed_peak / 4));
  CHECK(s[0].angular_peak == doctest::Approx(l.angular_peak / 4));
  CHECK(s[0].fraction_beyond == l.fraction_beyond);
  CHECK_THROWS_AS(scale_motion_time(slow, 0.0), std::invalid_argument);

  const std::string table = feasibility_table(f);
  CHECK(table.find("| l_hand | l_shoulder | 0.500 | 1.200 | 50.0 % | 50.0 % |") != std::string::npos);
  CHECK(table.find("--time-scale") != std::string::npos);  // the jump is faster than the limits allow
  CHECK(feasibility_table(target_feasibility(robot, one)).find("Every peak") == std::string::npos);
}

TEST_CASE("target_feasibility on JVRC-1 with the shipped clip: hands from the shoulders, as the map measures") {
  const KinematicTree<double> robot = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/jvrc1.urdf");
  const BvhTargets t = read_bvh_targets(std::string(PREDIK_SOURCE_DIR) + "/data/motions/upper_body_reach.bvh",
                                        std::string(PREDIK_SOURCE_DIR) + "/data/robots/jvrc1.map.json", robot);
  const std::vector<TargetFeasibility> f = target_feasibility(robot, t.motion);
  REQUIRE(f.size() == t.report.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    CAPTURE(f[i].frame);
    CHECK(f[i].frame == t.report[i].frame);
    CHECK(f[i].chain_root.find("SHOULDER_P") != std::string::npos);
    // the same peak speed as the map's report (both from consecutive samples)
    CHECK(f[i].speed_peak == doctest::Approx(t.report[i].speed_peak).epsilon(1e-9));
    CHECK(f[i].chain_length >= t.report[i].robot_length * (1 - 1e-9));  // along the joints, not straight
    CHECK(f[i].speed_allowed > 0);
  }
}
