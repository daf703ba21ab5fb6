#pragma once
/// \file
/// From a human skeleton's motion (BVH) to target poses of robot frames: the
/// human-to-robot map (a small JSON file per robot, docs/retargeting.md "The
/// map file") and the conversion to a TargetMotion in the robot's base frame.
///
/// For each arm, with the human's anchor joint (the chest) C, shoulder S,
/// a driving joint H (wrist, elbow), and the robot's shoulder link and target
/// frame F at the robot's rest pose (q = 0, clamped into the limits):
///
///   d(t)   = R_C(t)^T (p_H(t) - p_S(t))                  hand in the chest frame
///   p_F(t) = p_F,shoulder^rest + s R_a A R_C^rest d(t)    anchored on its own shoulder
///   R_F(t) = A D(t) A^T R_F^rest,  D(t) = R_C^rest Q(t) Q_rest^T R_C^rest^T,
///   Q(t)   = R_C(t)^T R_H(t)                               hand rotation in the chest frame
///
/// A (robot_R_bvh) is the axis convention (which BVH axis is the robot's
/// forward x, left y and up z); "rest" is the skeleton's HIERARCHY pose (all
/// channels zero) or a chosen frame. At the rest pose every target equals the
/// robot's rest pose of its frame: the rest pose maps to the rest pose.
/// R_a is the smallest rotation that takes the human's rest direction
/// (shoulder to H, robot axes) onto the robot's (shoulder link to F), identity
/// when both hang alike. The torso's own motion is removed (the hands move
/// with the chest), so the targets are in the base frame of a robot whose
/// torso stays at rest.
/// Scale s per arm: the robot's shoulder-to-hand distance at rest over the
/// human's (for a straight rest arm: the bones' length), or a number from the
/// file; an elbow gets the ratio of the upper arms at rest, unless the file
/// gives the arm a number.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/io/bvh.hpp"
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/retarget/driver.hpp"
#include "predik/retarget/target_csv.hpp"

#include "predik/config.hpp"
// The non-template functions below are defined here for header-only use, and in
// libpredik (src/lib/bvh.cpp) with PREDIK_SEPARATE_COMPILATION (predik/config.hpp).
#if !defined(PREDIK_SEPARATE_COMPILATION) || defined(PREDIK_DEFINE_BVH_MAP)
#define PREDIK_BVH_MAP_DEFINITIONS 1
#else
#define PREDIK_BVH_MAP_DEFINITIONS 0
#endif

namespace predik {

/// Malformed map file, or a map that does not fit the skeleton / robot.
struct BvhMapError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One robot frame driven by one skeleton joint.
struct BvhMapTarget {
  std::string human;  ///< BVH joint
  std::string robot;  ///< robot link
  RetargetTasks task = RetargetTasks::pose;
  double weight = 1.0;  ///< multiplies the slack weights of its task rows
};

struct BvhMapArm {
  std::string name;
  std::string human_shoulder, robot_shoulder;
  BvhMapTarget hand;
  std::optional<BvhMapTarget> elbow;
  std::optional<double> scale;  ///< none: from both models
};

struct HumanRobotMap {
  std::string source;
  double length_unit = 1.0;  ///< metres per BVH length unit (0.01: centimetres)
  Eigen::Matrix3d robot_R_bvh = Eigen::Matrix3d::Identity();
  std::string human_anchor, robot_anchor;
  int rest_frame = -1;  ///< -1: the HIERARCHY pose (all channels zero)
  std::vector<BvhMapArm> arms;
};

namespace detail {

inline std::string map_key_type(const nlohmann::json& v) {
  return v.is_null()      ? "null"
         : v.is_string()  ? "a string"
         : v.is_number()  ? "a number"
         : v.is_object()  ? "an object"
         : v.is_array()   ? "an array"
         : v.is_boolean() ? "a boolean"
                          : "a value";
}

struct MapReader {
  std::string source;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw BvhMapError(source + ": key '" + key + "': " + what);
  }
  const nlohmann::json& member(const nlohmann::json& j, const std::string& path, const char* key) const {
    const std::string full = path.empty() ? key : path + "." + key;
    if (!j.is_object()) fail(path.empty() ? "(top level)" : path, "expected an object, found " + map_key_type(j));
    const auto it = j.find(key);
    if (it == j.end()) fail(full, "missing");
    return *it;
  }
  std::string string(const nlohmann::json& j, const std::string& path, const char* key) const {
    const nlohmann::json& v = member(j, path, key);
    const std::string full = path.empty() ? key : path + "." + key;
    if (!v.is_string() || v.get<std::string>().empty())
      fail(full, "expected a non-empty string, found " + map_key_type(v));
    return v.get<std::string>();
  }
  double positive(const nlohmann::json& v, const std::string& full) const {
    if (!v.is_number()) fail(full, "expected a number, found " + map_key_type(v));
    const double x = v.get<double>();
    if (!(x > 0) || !std::isfinite(x)) fail(full, "must be positive and finite, found " + v.dump());
    return x;
  }
  /// "+X", "-Y", ...: the unit vector of a BVH axis.
  Eigen::Vector3d axis(const nlohmann::json& j, const std::string& path, const char* key) const {
    const std::string s = string(j, path, key);
    const std::string full = path + "." + key;
    if (s.size() != 2 || (s[0] != '+' && s[0] != '-') || (s[1] != 'X' && s[1] != 'Y' && s[1] != 'Z'))
      fail(full, "'" + s + "' is not one of +X, -X, +Y, -Y, +Z, -Z");
    return (s[0] == '+' ? 1.0 : -1.0) * Eigen::Vector3d::Unit(s[1] - 'X');
  }
  BvhMapTarget target(const nlohmann::json& j, const std::string& path) const {
    BvhMapTarget t;
    t.human = string(j, path, "human");
    t.robot = string(j, path, "robot");
    if (j.contains("task")) {
      const std::string task = string(j, path, "task");
      if (task == "pose")
        t.task = RetargetTasks::pose;
      else if (task == "position")
        t.task = RetargetTasks::position;
      else
        fail(path + ".task", "'" + task + "' is not 'pose' or 'position'");
    }
    if (j.contains("weight")) t.weight = positive(j["weight"], path + ".weight");
    return t;
  }
};

/// The smallest rotation taking the direction of u onto that of v (u, v nonzero).
inline Eigen::Matrix3d rotation_between(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const Eigen::Vector3d a = u.normalized(), b = v.normalized(), c = a.cross(b);
  const double s = c.norm(), cos_angle = a.dot(b);
  if (s < 1e-12) {
    if (cos_angle > 0) return Eigen::Matrix3d::Identity();
    // Opposite: half a turn about any axis perpendicular to a.
    Eigen::Vector3d axis = a.cross(Eigen::Vector3d::UnitX());
    if (axis.norm() < 1e-6) axis = a.cross(Eigen::Vector3d::UnitY());
    return Eigen::AngleAxisd(std::numbers::pi, axis.normalized()).toRotationMatrix();
  }
  return Eigen::AngleAxisd(std::atan2(s, cos_angle), c / s).toRotationMatrix();
}

}  // namespace detail

/// Parses a map file's text; `source` names it in messages ("file: key 'a.b': ...").
PREDIK_INLINE HumanRobotMap parse_human_robot_map(const std::string& text, const std::string& source)
#if PREDIK_BVH_MAP_DEFINITIONS
{
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw BvhMapError(source + ": not valid JSON (" + e.what() + ")");
  }
  const detail::MapReader r{source};
  HumanRobotMap m;
  m.source = source;
  if (!j.is_object()) r.fail("(top level)", "expected an object, found " + detail::map_key_type(j));
  if (j.contains("length_unit")) m.length_unit = r.positive(j["length_unit"], "length_unit");
  // Axes: the BVH axis that is the robot's x (forward), y (left) and z (up).
  const nlohmann::json& axes = r.member(j, "", "axes");
  const Eigen::Vector3d fwd = r.axis(axes, "axes", "forward"), left = r.axis(axes, "axes", "left"),
                        up = r.axis(axes, "axes", "up");
  Eigen::Matrix3d bvh_R_robot;
  bvh_R_robot << fwd, left, up;
  if ((bvh_R_robot.transpose() * bvh_R_robot - Eigen::Matrix3d::Identity()).norm() > 1e-12)
    r.fail("axes", "forward, left and up must be three different BVH axes");
  if (bvh_R_robot.determinant() < 0)
    r.fail("axes", "forward, left and up must form a right-handed frame (left = up x forward); flip one sign");
  m.robot_R_bvh = bvh_R_robot.transpose();
  const nlohmann::json& anchor = r.member(j, "", "anchor");
  m.human_anchor = r.string(anchor, "anchor", "human");
  m.robot_anchor = r.string(anchor, "anchor", "robot");
  if (j.contains("rest")) {
    const nlohmann::json& rest = j["rest"];
    if (rest.is_string() && rest.get<std::string>() == "hierarchy") {
      m.rest_frame = -1;
    } else if (rest.is_object()) {
      const nlohmann::json& f = r.member(rest, "rest", "frame");
      if (!f.is_number_integer() || f.get<long long>() < 0) r.fail("rest.frame", "expected a frame index >= 0");
      m.rest_frame = static_cast<int>(f.get<long long>());
    } else {
      r.fail("rest", "expected \"hierarchy\" or {\"frame\": N}");
    }
  }
  const nlohmann::json& arms = r.member(j, "", "arms");
  if (!arms.is_array() || arms.empty()) r.fail("arms", "expected a non-empty array of arms");
  for (std::size_t a = 0; a < arms.size(); ++a) {
    const std::string path = "arms[" + std::to_string(a) + "]";
    const nlohmann::json& arm = arms[a];
    BvhMapArm out;
    out.name = arm.is_object() && arm.contains("name") ? r.string(arm, path, "name") : path;
    const nlohmann::json& shoulder = r.member(arm, path, "shoulder");
    out.human_shoulder = r.string(shoulder, path + ".shoulder", "human");
    out.robot_shoulder = r.string(shoulder, path + ".shoulder", "robot");
    out.hand = r.target(r.member(arm, path, "hand"), path + ".hand");
    if (arm.contains("elbow")) {
      out.elbow = r.target(arm["elbow"], path + ".elbow");
      if (!arm["elbow"].contains("task")) out.elbow->task = RetargetTasks::position;
    }
    if (arm.contains("scale")) {
      const nlohmann::json& s = arm["scale"];
      if (!(s.is_string() && s.get<std::string>() == "auto")) out.scale = r.positive(s, path + ".scale");
    }
    m.arms.push_back(std::move(out));
  }
  return m;
}
#else
    ;
#endif

PREDIK_INLINE HumanRobotMap read_human_robot_map(const std::string& path)
#if PREDIK_BVH_MAP_DEFINITIONS
{
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BvhMapError("cannot open map file '" + path + "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_human_robot_map(text, path);
}
#else
    ;
#endif

/// What the conversion found, per target frame (for the feasibility table).
struct BvhTargetReport {
  std::string frame, human, arm;
  double scale = 1.0;
  double human_length = 0, robot_length = 0;  ///< shoulder to this joint / frame at rest (m)
  double reach_max = 0;                       ///< max |target - shoulder| / robot_length
  double fraction_95 = 0, fraction_100 = 0;   ///< of frames at >= 0.95 / > 1.0 of robot_length
  double speed_peak = 0;                      ///< m/s, finite differences of the targets
};

/// The targets and the per-frame tasks of a mapped skeleton motion.
struct BvhTargets {
  TargetMotion motion;
  std::vector<RetargetOptions::FrameTask> tasks;
  std::vector<BvhTargetReport> report;
};

/// Robot rest pose used by the map: q = 0, clamped into the position limits.
PREDIK_INLINE Eigen::VectorXd robot_rest_posture(const KinematicTree<double>& robot)
#if PREDIK_BVH_MAP_DEFINITIONS
{
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.nv());
  const Eigen::VectorXd lo = robot.position_lower(), hi = robot.position_upper();
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = std::clamp(q[i], lo[i], hi[i]);
  return q;
}
#else
    ;
#endif

/// Converts a skeleton motion (read with its lengths in metres, i.e. with
/// BvhOptions{map.length_unit}) into targets of the robot's frames.
PREDIK_INLINE BvhTargets bvh_to_targets(const BvhMotion& bvh, const HumanRobotMap& map,
                                        const KinematicTree<double>& robot)
#if PREDIK_BVH_MAP_DEFINITIONS
{
  const auto human = [&](const std::string& name, const std::string& key) {
    if (!bvh.has_joint(name))
      throw BvhMapError(map.source + ": key '" + key + "': the skeleton has no joint '" + name + "'");
    return bvh.joint_index(name);
  };
  const auto link = [&](const std::string& name, const std::string& key) {
    for (std::size_t l = 0; l < robot.links().size(); ++l)
      if (robot.links()[l].name == name) return l;
    throw BvhMapError(map.source + ": key '" + key + "': the robot has no link '" + name + "'");
  };
  if (bvh.frame_count() < 2) throw BvhMapError("the BVH motion has fewer than 2 frames");
  if (map.rest_frame >= static_cast<int>(bvh.frame_count()))
    throw BvhMapError(map.source + ": key 'rest.frame': frame " + std::to_string(map.rest_frame) + " of a motion of " +
                      std::to_string(bvh.frame_count()) + " frames");
  const std::size_t anchor = human(map.human_anchor, "anchor.human");
  const std::size_t robot_anchor = link(map.robot_anchor, "anchor.robot");
  const auto descends = [&](std::size_t l, std::size_t ancestor) {
    for (int x = static_cast<int>(l); x >= 0; x = robot.parent_link(static_cast<std::size_t>(x)))
      if (static_cast<std::size_t>(x) == ancestor) return true;
    return false;
  };
  const auto bvh_descends = [&](std::size_t j, std::size_t ancestor) {
    for (int x = static_cast<int>(j); x >= 0; x = bvh.joints[static_cast<std::size_t>(x)].parent)
      if (static_cast<std::size_t>(x) == ancestor) return true;
    return false;
  };

  KinematicTreeData<double> data(robot);
  forward_kinematics(robot, data, robot_rest_posture(robot));
  const std::vector<BvhPose> rest =
      map.rest_frame < 0 ? bvh_rest_pose(bvh) : bvh_forward_kinematics(bvh, static_cast<std::size_t>(map.rest_frame));
  const Eigen::Matrix3d& A = map.robot_R_bvh;
  const Eigen::Matrix3d Rc0 = rest[anchor].R;

  struct Driven {
    std::size_t human, shoulder, link;
    Eigen::Vector3d robot_shoulder;
    Eigen::Matrix3d robot_rest_R, human_rest_Q;
    Eigen::Matrix3d align;  ///< smallest rotation taking the human's rest direction onto the robot's
    double scale;
  };
  std::vector<Driven> driven;
  BvhTargets out;
  for (std::size_t a = 0; a < map.arms.size(); ++a) {
    const BvhMapArm& arm = map.arms[a];
    const std::string path = "arms[" + std::to_string(a) + "]";
    const std::size_t hs = human(arm.human_shoulder, path + ".shoulder.human");
    const std::size_t rs = link(arm.robot_shoulder, path + ".shoulder.robot");
    if (!bvh_descends(hs, anchor))
      throw BvhMapError(map.source + ": key '" + path + ".shoulder.human': joint '" + arm.human_shoulder +
                        "' is not below the anchor '" + map.human_anchor + "'");
    if (!descends(rs, robot_anchor))
      throw BvhMapError(map.source + ": key '" + path + ".shoulder.robot': link '" + arm.robot_shoulder +
                        "' is not below the anchor link '" + map.robot_anchor + "'");
    const Eigen::Vector3d p_rs = frame_placement(robot, data, rs).p;
    double scale = 0;
    std::vector<std::pair<const BvhMapTarget*, std::string>> targets = {{&arm.hand, path + ".hand"}};
    if (arm.elbow) targets.emplace_back(&*arm.elbow, path + ".elbow");
    for (const auto& [t, key] : targets) {
      const std::size_t h = human(t->human, key + ".human");
      const std::size_t f = link(t->robot, key + ".robot");
      if (!bvh_descends(h, hs) || h == hs)
        throw BvhMapError(map.source + ": key '" + key + ".human': joint '" + t->human +
                          "' is not below the shoulder '" + arm.human_shoulder + "'");
      if (!descends(f, rs))
        throw BvhMapError(map.source + ": key '" + key + ".robot': link '" + t->robot +
                          "' is not below the shoulder link '" + arm.robot_shoulder + "'");
      for (const auto& other : out.report)
        if (other.frame == t->robot)
          throw BvhMapError(map.source + ": key '" + key + ".robot': frame '" + t->robot + "' is driven twice");
      BvhTargetReport rep;
      rep.frame = t->robot;
      rep.human = t->human;
      rep.arm = arm.name;
      const Eigen::Vector3d human_rest = A * (rest[h].p - rest[hs].p);  // robot axes
      const Eigen::Vector3d robot_rest = frame_placement(robot, data, f).p - p_rs;
      rep.human_length = human_rest.norm();
      rep.robot_length = robot_rest.norm();
      if (!(rep.human_length > 0) || !(rep.robot_length > 1e-6))
        throw BvhMapError(map.source + ": key '" + key + "': zero length from the shoulder to '" + t->human + "' / '" +
                          t->robot + "'");
      // The hand sets the arm's scale (or the file does); an elbow gets its own ratio, so that its
      // target stays at the robot's upper-arm length in the direction of the human's upper arm.
      if (t == &arm.hand) scale = arm.scale ? *arm.scale : rep.robot_length / rep.human_length;
      if (t != &arm.hand && !arm.scale) scale = rep.robot_length / rep.human_length;
      rep.scale = scale;
      out.report.push_back(rep);
      const Eigen::Matrix3d align = detail::rotation_between(human_rest, robot_rest);
      driven.push_back(
          {h, hs, f, p_rs, frame_placement(robot, data, f).R, rest[anchor].R.transpose() * rest[h].R, align, scale});
      out.motion.frames.push_back(t->robot);
      out.tasks.push_back({t->robot, t->task, t->weight});
    }
  }

  const std::size_t frames = bvh.frame_count();
  std::vector<BvhPose> pose;
  out.motion.t.reserve(frames);
  out.motion.poses.reserve(frames);
  for (std::size_t k = 0; k < frames; ++k) {
    const Eigen::RowVectorXd row = bvh.frames.row(static_cast<Eigen::Index>(k));
    bvh_forward_kinematics(bvh, row.data(), pose);
    const Eigen::Matrix3d Rc = pose[anchor].R;
    std::vector<FramePose> poses(driven.size());
    for (std::size_t i = 0; i < driven.size(); ++i) {
      const Driven& d = driven[i];
      const Eigen::Vector3d chest_d = Rc.transpose() * (pose[d.human].p - pose[d.shoulder].p);
      poses[i].p = d.robot_shoulder + d.scale * (d.align * (A * (Rc0 * chest_d)));
      const Eigen::Matrix3d Q = Rc.transpose() * pose[d.human].R;
      const Eigen::Matrix3d D = Rc0 * Q * d.human_rest_Q.transpose() * Rc0.transpose();
      poses[i].q = Eigen::Quaterniond(A * D * A.transpose() * d.robot_rest_R).normalized();
      BvhTargetReport& rep = out.report[i];
      const double reach = (poses[i].p - d.robot_shoulder).norm() / rep.robot_length;
      rep.reach_max = std::max(rep.reach_max, reach);
      if (reach >= 0.95) rep.fraction_95 += 1;
      if (reach > 1.0) rep.fraction_100 += 1;
      if (k > 0)
        rep.speed_peak = std::max(rep.speed_peak, (poses[i].p - out.motion.poses.back()[i].p).norm() / bvh.frame_time);
    }
    out.motion.t.push_back(static_cast<double>(k) * bvh.frame_time);
    out.motion.poses.push_back(std::move(poses));
  }
  for (auto& rep : out.report) {
    rep.fraction_95 /= static_cast<double>(frames);
    rep.fraction_100 /= static_cast<double>(frames);
  }
  return out;
}
#else
    ;
#endif

/// Reads a map file and a BVH file (lengths in the map's unit) and maps the motion onto `robot`.
PREDIK_INLINE BvhTargets read_bvh_targets(const std::string& bvh_path, const std::string& map_path,
                                          const KinematicTree<double>& robot)
#if PREDIK_BVH_MAP_DEFINITIONS
{
  const HumanRobotMap map = read_human_robot_map(map_path);
  return bvh_to_targets(read_bvh(bvh_path, BvhOptions{map.length_unit}), map, robot);
}
#else
    ;
#endif

/// A readable table of the report (one line per target frame).
PREDIK_INLINE std::string bvh_target_table(const BvhTargets& t)
#if PREDIK_BVH_MAP_DEFINITIONS
{
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s << "| frame | human joint | scale | human / robot length (m) | max reach | frames >= 0.95 reach | frames > reach | "
       "peak speed (m/s) |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& r : t.report) {
    s.precision(3);
    s << "| " << r.frame << " | " << r.human << " | " << r.scale << " | " << r.human_length << " / " << r.robot_length
      << " | " << r.reach_max << " | ";
    s.precision(1);
    s << 100 * r.fraction_95 << " % | " << 100 * r.fraction_100 << " % | ";
    s.precision(2);
    s << r.speed_peak << " |\n";
  }
  return s.str();
}
#else
    ;
#endif

}  // namespace predik
