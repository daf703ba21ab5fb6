// The human-to-robot map: rest maps to rest, directions and rotations follow
// the axis convention, the torso's motion is removed, scale from both models,
// and malformed map files name file and key.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "predik/io/bvh.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/retarget/bvh_map.hpp"
#include "predik/retarget/human_clip.hpp"

using namespace predik;

namespace {

const std::string root = PREDIK_SOURCE_DIR;

// Sets one channel of frame k of joint `name`.
void set(BvhMotion& m, Eigen::Index k, const std::string& name, BvhChannel c, double value) {
  const BvhJoint& j = m.joints[m.joint_index(name)];
  for (std::size_t i = 0; i < j.channels.size(); ++i)
    if (j.channels[i] == c) {
      m.frames(k, static_cast<Eigen::Index>(j.first_channel + i)) = value;
      return;
    }
  FAIL("joint " << name << " has no channel " << to_string(c));
}

// The upper-body skeleton in metres with `frames` frames of zeros at 120 Hz.
BvhMotion skeleton(Eigen::Index frames) {
  BvhMotion m = human_upper_body_skeleton(1.75);
  for (auto& j : m.joints) j.offset *= 0.01;
  m.frame_time = 1.0 / 120;
  m.frames = Eigen::MatrixXd::Zero(frames, static_cast<Eigen::Index>(m.channel_count));
  return m;
}

Eigen::Matrix3d rot(int axis, double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

struct Robot {
  const char* urdf;
  const char* map;
  const char* right;
  const char* left;
  const char* right_shoulder;
  const char* left_shoulder;
};
const Robot robots[] = {
    {"hrp4_upper.urdf", "hrp4_upper.map.json", "r_hand", "l_hand", "R_SHOULDER_P_LINK", "L_SHOULDER_P_LINK"},
    {"jvrc1.urdf", "jvrc1.map.json", "r_wrist", "l_wrist", "R_SHOULDER_P_S", "L_SHOULDER_P_S"},
};

std::string map_error(const std::string& file, const KinematicTree<double>& robot) {
  try {
    const HumanRobotMap map = read_human_robot_map(root + "/tests/io/data/maps/" + file);
    (void)bvh_to_targets(skeleton(2), map, robot);
  } catch (const BvhMapError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("bvh map: the shipped maps on the shipped robots") {
  for (const Robot& rb : robots) {
    CAPTURE(rb.urdf);
    const KinematicTree<double> robot = load_urdf_file(root + "/data/robots/" + rb.urdf);
    const HumanRobotMap map = read_human_robot_map(root + "/data/robots/" + rb.map);
    CHECK(map.length_unit == 0.01);
    REQUIRE(map.arms.size() == 2);
    KinematicTreeData<double> data(robot);
    forward_kinematics(robot, data, robot_rest_posture(robot));
    const auto place = [&](const char* link) { return frame_placement(robot, data, robot.frame_index(link)); };

    // Frame 0: rest. Frame 1: right arm flexed forward 90 deg, left arm abducted 90 deg,
    // right wrist twisted 40 deg about the forearm. Frame 2: frame 1 under a moving torso.
    BvhMotion m = skeleton(3);
    for (Eigen::Index k : {1, 2}) {
      set(m, k, "RightShoulder", BvhChannel::x_rotation, -90);
      set(m, k, "LeftShoulder", BvhChannel::z_rotation, 90);
      set(m, k, "RightWrist", BvhChannel::y_rotation, 40);
    }
    set(m, 2, "Hips", BvhChannel::x_position, 0.3);
    set(m, 2, "Hips", BvhChannel::y_position, 0.9);
    set(m, 2, "Hips", BvhChannel::y_rotation, 30);
    set(m, 2, "Spine", BvhChannel::x_rotation, 20);
    set(m, 2, "Chest", BvhChannel::z_rotation, -10);
    const BvhTargets t = bvh_to_targets(m, map, robot);
    REQUIRE(t.motion.frames.size() == 4);  // hands and elbows
    CHECK(t.motion.frames[0] == rb.right);
    CHECK(t.motion.frames[2] == rb.left);
    CHECK(t.tasks[0].tasks == RetargetTasks::pose);
    CHECK(t.tasks[1].tasks == RetargetTasks::position);
    CHECK(t.tasks[1].weight == doctest::Approx(0.05));
    CHECK(t.motion.t[1] == doctest::Approx(1.0 / 120));

    // Rest maps to rest: every target is the robot's rest pose of its frame.
    for (std::size_t f = 0; f < 4; ++f) {
      const Transform<double>& X = place(t.motion.frames[f].c_str());
      CHECK((t.motion.poses[0][f].p - X.p).norm() < 1e-12);
      CHECK((t.motion.poses[0][f].q.toRotationMatrix() - X.R).norm() < 1e-12);
    }
    // Scale: the robot's shoulder-to-hand distance at rest over the human's bones.
    const double human = (0.186 + 0.146) * 1.75;
    const double r_len = (place(rb.right).p - place(rb.right_shoulder).p).norm();
    const double l_len = (place(rb.left).p - place(rb.left_shoulder).p).norm();
    CHECK(t.report[0].human_length == doctest::Approx(human));
    CHECK(t.report[0].scale == doctest::Approx(r_len / human));
    CHECK(t.report[2].scale == doctest::Approx(l_len / human));
    // The elbow: the ratio of the upper arms.
    const double r_upper = (place(t.motion.frames[1].c_str()).p - place(rb.right_shoulder).p).norm();
    CHECK(t.report[1].scale == doctest::Approx(r_upper / (0.186 * 1.75)));

    // Directions (BVH +Z forward -> robot +x, BVH +X left -> robot +y), each hand on its own shoulder.
    // The robot's rest hand need not hang straight below its shoulder (HRP-4's is 5 cm out): the
    // arm's directions turn with the rotation about (down x rest direction) that aligns the rests.
    const auto align = [&](const char* shoulder, const char* hand) {
      const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ(), dir = (place(hand).p - place(shoulder).p).normalized();
      const Eigen::Vector3d axis = down.cross(dir);
      if (axis.norm() < 1e-12) return Eigen::Matrix3d::Identity().eval();
      return Eigen::AngleAxisd(std::asin(axis.norm()), axis.normalized()).toRotationMatrix();
    };
    const Eigen::Vector3d right =
        place(rb.right_shoulder).p + r_len * (align(rb.right_shoulder, rb.right) * Eigen::Vector3d::UnitX());
    const Eigen::Vector3d left =
        place(rb.left_shoulder).p + l_len * (align(rb.left_shoulder, rb.left) * Eigen::Vector3d::UnitY());
    CHECK((t.motion.poses[1][0].p - right).norm() < 1e-9);
    CHECK((t.motion.poses[1][2].p - left).norm() < 1e-9);
    // Rotations: flexion about BVH -X is about robot -y; the twist about the forearm (BVH Y, up
    // in the arm's rest) is about the robot's z before the flexion.
    const Eigen::Matrix3d r_expected = rot(1, -90) * rot(2, 40) * place(rb.right).R;
    const Eigen::Matrix3d l_expected = rot(0, 90) * place(rb.left).R;
    CHECK((t.motion.poses[1][0].q.toRotationMatrix() - r_expected).norm() < 1e-9);
    CHECK((t.motion.poses[1][2].q.toRotationMatrix() - l_expected).norm() < 1e-9);
    // The torso's own motion is removed.
    for (std::size_t f = 0; f < 4; ++f) {
      CHECK((t.motion.poses[2][f].p - t.motion.poses[1][f].p).norm() < 1e-9);
      CHECK(t.motion.poses[2][f].q.angularDistance(t.motion.poses[1][f].q) < 1e-9);
    }
    // Reach: the stretched arm is at the robot's full rest length.
    CHECK(t.report[0].reach_max == doctest::Approx(1.0));
    CHECK(t.report[0].fraction_95 == doctest::Approx(1.0));

    // A rest frame: frame 1 maps to the robot's rest pose.
    HumanRobotMap other = map;
    other.rest_frame = 1;
    const BvhTargets u = bvh_to_targets(m, other, robot);
    CHECK((u.motion.poses[1][0].p - place(rb.right).p).norm() < 1e-12);  // frame 1 is now the rest
    CHECK((u.motion.poses[1][0].q.toRotationMatrix() - place(rb.right).R).norm() < 1e-12);
    // An explicit scale holds for the whole arm and scales the hand's distance from the shoulder.
    other.rest_frame = -1;
    other.arms[0].scale = 0.5;
    const BvhTargets w = bvh_to_targets(m, other, robot);
    CHECK(w.report[0].scale == 0.5);
    CHECK(w.report[1].scale == 0.5);
    CHECK((w.motion.poses[1][0].p - place(rb.right_shoulder).p).norm() == doctest::Approx(0.5 * human));
  }
}

TEST_CASE("bvh map: the shipped clip through the shipped maps") {
  for (const Robot& rb : robots) {
    CAPTURE(rb.urdf);
    const KinematicTree<double> robot = load_urdf_file(root + "/data/robots/" + rb.urdf);
    const BvhTargets t =
        read_bvh_targets(root + "/data/motions/upper_body_reach.bvh", root + "/data/robots/" + rb.map, robot);
    CHECK(t.motion.sample_count() >= 240);
    for (const auto& poses : t.motion.poses)
      for (const auto& p : poses) {
        CHECK(p.p.allFinite());
        CHECK(std::abs(p.q.norm() - 1) < 1e-12);
      }
    CAPTURE(t.report[0].reach_max);
    CAPTURE(t.report[2].speed_peak);
    CHECK(t.report[0].reach_max >= 1.0);
    CHECK(t.report[0].reach_max <= 1.012);
    CHECK(t.report[2].speed_peak >= 3.0);
    CHECK(t.report[2].speed_peak <= 5.0);
    const std::string table = bvh_target_table(t);
    CHECK(table.find(rb.right) != std::string::npos);
  }
}

TEST_CASE("bvh map: malformed map files name the file and the key") {
  const KinematicTree<double> robot = load_urdf_file(root + "/data/robots/hrp4_upper.urdf");
  struct Case {
    const char* file;
    const char* part;
  };
  const Case cases[] = {
      {"missing_anchor.json", "key 'anchor': missing"},
      {"bad_axis.json", "key 'axes.up': '+Q' is not one of +X, -X, +Y, -Y, +Z, -Z"},
      {"left_handed.json", "key 'axes': forward, left and up must form a right-handed frame"},
      {"unknown_joint.json", "key 'arms[1].hand.human': the skeleton has no joint 'LeftPinky'"},
      {"unknown_link.json", "key 'arms[0].hand.robot': the robot has no link 'r_gripper'"},
      {"negative_weight.json", "key 'arms[0].elbow.weight': must be positive and finite, found -1"},
      {"bad_task.json", "key 'arms[0].hand.task': 'orientation' is not 'pose' or 'position'"},
      {"not_json.json", "not valid JSON"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.file);
    const std::string msg = map_error(c.file, robot);
    CAPTURE(msg);
    CHECK(msg.find(root + "/tests/io/data/maps/" + c.file + ": ") == 0);
    CHECK(msg.find(c.part) != std::string::npos);
  }
  CHECK(map_error("no_such_map.json", robot).find("cannot open map file") != std::string::npos);
  // A map whose hand is not below its shoulder.
  HumanRobotMap map = read_human_robot_map(root + "/data/robots/hrp4_upper.map.json");
  map.arms[0].hand.human = "LeftWrist";
  try {
    (void)bvh_to_targets(skeleton(2), map, robot);
    FAIL("no error");
  } catch (const BvhMapError& e) {
    CHECK(std::string(e.what()).find("key 'arms[0].hand.human': joint 'LeftWrist' is not below the shoulder") !=
          std::string::npos);
  }
}
