#pragma once
/// \file
/// Feasibility of a target motion for a robot, checked before solving: per
/// target frame, how often the target is beyond the reach of the frame's own
/// chain (e.g. the arm from the shoulder), and how fast the target moves
/// against what the joint velocity limits allow.
///
/// - The frame's chain: the moving joints on its root path that move no other
///   target frame on another branch (for two hands: each arm from its
///   shoulder; an elbow target on the same arm does not count, being on the
///   same branch); all of them if every joint is shared. Its root is the chain
///   joint nearest the robot's root, its length the sum of the distances
///   between consecutive joint origins from the root to the frame, at the rest
///   pose (q = 0 clamped into the limits): the reach of the stretched chain.
/// - Reach: |p_target - p_root| / length, with p_root at rest (the targets are
///   in the base frame of a robot at rest, as the human-to-robot map makes them).
/// - Speed: the largest target speed between consecutive samples against the
///   fastest the frame can move at the rest pose with the chain's joints (those
///   that are QP variables) within their velocity limits, max |J_v dq| over
///   |dq_i| <= v_i (a vertex of the box, enumerated), and likewise the angular
///   speed with J_w. A ratio above 1 means the chain cannot follow that peak
///   near its rest pose (other postures differ; the torso's help is not
///   counted); slowing the motion by that factor (`--time-scale`) removes it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/multibody/kinematic_tree.hpp"
#include "predik/retarget/target_csv.hpp"

namespace predik {

struct TargetFeasibility {
  std::string frame;
  std::string chain_root;      ///< the joint whose origin the reach is measured from
  double chain_length = 0;     ///< m, at rest
  double reach_max = 0;        ///< max |p_target - p_root| / chain_length
  double fraction_near = 0;    ///< of samples at >= 0.95 of the reach
  double fraction_beyond = 0;  ///< of samples beyond the reach
  double speed_peak = 0;       ///< m/s, between consecutive samples
  double speed_peak_time = 0;  ///< s, start of that interval
  double speed_allowed = 0;    ///< m/s, from the velocity limits at rest
  double angular_peak = 0;     ///< rad/s
  double angular_allowed = 0;  ///< rad/s
  double speed_ratio() const { return speed_allowed > 0 ? speed_peak / speed_allowed : HUGE_VAL; }
  double angular_ratio() const { return angular_allowed > 0 ? angular_peak / angular_allowed : HUGE_VAL; }
};

namespace detail {

/// max |sum_i s_i v_i| over s in [-1, 1]^n (a convex function: at a vertex); the
/// vertices are enumerated up to 16 vectors, beyond that the bound sum |v_i|.
inline double largest_box_image(const std::vector<Eigen::Vector3d>& v) {
  if (v.size() > 16) {
    double sum = 0;
    for (const auto& x : v) sum += x.norm();
    return sum;
  }
  double best = 0;
  const std::size_t vertices = std::size_t(1) << v.size();
  for (std::size_t mask = 0; mask < vertices; mask += 2) {  // s and -s give the same norm
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < v.size(); ++i) sum += ((mask >> i) & 1) ? v[i] : -v[i];
    best = std::max(best, sum.norm());
  }
  return best;
}

}  // namespace detail

/// The feasibility of each target frame of `motion` (frames must be links of
/// `model`). `variables`: the coordinates that are QP variables (empty: all).
inline std::vector<TargetFeasibility> target_feasibility(const KinematicTree<double>& model, const TargetMotion& motion,
                                                         const std::vector<Eigen::Index>& variables = {}) {
  std::vector<char> variable(static_cast<std::size_t>(model.nv()), variables.empty() ? 1 : 0);
  for (Eigen::Index c : variables) variable[static_cast<std::size_t>(c)] = 1;
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(model.nv());
  const Eigen::VectorXd lo = model.position_lower(), hi = model.position_upper(), vmax = model.velocity_limit();
  for (Eigen::Index i = 0; i < rest.size(); ++i) rest[i] = std::clamp(0.0, lo[i], hi[i]);
  KinematicTreeData<double> data(model);
  forward_kinematics(model, data, rest);
  std::vector<std::size_t> links;
  for (const auto& name : motion.frames) links.push_back(model.frame_index(name));
  const auto below = [&](std::size_t link, std::size_t ancestor) {
    for (int x = static_cast<int>(link); x >= 0; x = model.parent_link(static_cast<std::size_t>(x)))
      if (static_cast<std::size_t>(x) == ancestor) return true;
    return false;
  };
  std::vector<TargetFeasibility> out;
  for (std::size_t f = 0; f < links.size(); ++f) {
    TargetFeasibility r;
    r.frame = motion.frames[f];
    const std::size_t link = links[f];
    const Eigen::Vector3d p_frame = frame_placement(model, data, link).p;
    // the chain: moving joints on the path that move no target on another branch
    std::vector<char> shared(model.joints().size(), 0);
    for (std::size_t g = 0; g < links.size(); ++g)
      if (g != f && !below(links[g], link) && !below(link, links[g]))
        for (std::size_t j : model.support(links[g])) shared[j] = 1;
    // walk up from the frame: joint origins (child links of moving joints)
    std::vector<std::size_t> path;  // moving joints, nearest the frame first
    for (int x = static_cast<int>(link); x > 0; x = model.parent_link(static_cast<std::size_t>(x))) {
      const auto j = static_cast<std::size_t>(model.links()[static_cast<std::size_t>(x)].parent_joint);
      if (model.joints()[j].type != JointType::fixed) path.push_back(j);
    }
    std::size_t own = 0;  // the chain: path[0, own)
    while (own < path.size() && !shared[path[own]]) ++own;
    if (own == 0) own = path.size();
    Eigen::Vector3d root = p_frame, previous = p_frame;
    for (std::size_t i = 0; i < own; ++i) {
      const Eigen::Vector3d p = frame_placement(model, data, model.joints()[path[i]].child_link).p;
      r.chain_length += (p - previous).norm();
      previous = root = p;
    }
    r.chain_root = own > 0 ? model.joints()[path[own - 1]].name : "";
    // the chain's QP joints: linear and angular velocity per unit joint speed, scaled by its limit
    std::vector<Eigen::Vector3d> lin, ang;
    for (std::size_t i = 0; i < own; ++i) {
      const std::size_t j = path[i];
      const int c = model.driving_coordinate(j);
      if (c < 0 || !variable[static_cast<std::size_t>(c)]) continue;
      const auto& jt = model.joints()[j];
      const double v = (std::isfinite(vmax[c]) ? vmax[c] : 1e6) * (jt.mimic ? std::abs(jt.mimic->multiplier) : 1.0);
      const Transform<double>& X = frame_placement(model, data, jt.child_link);
      const Eigen::Vector3d axis = X.R * jt.axis;
      if (jt.type == JointType::prismatic) {
        lin.push_back(v * axis);
        ang.push_back(Eigen::Vector3d::Zero());
      } else {
        lin.push_back(v * axis.cross(p_frame - X.p));
        ang.push_back(v * axis);
      }
    }
    r.speed_allowed = detail::largest_box_image(lin);
    r.angular_allowed = detail::largest_box_image(ang);
    const std::size_t n = motion.sample_count();
    for (std::size_t k = 0; k < n; ++k) {
      const FramePose& s = motion.poses[k][f];
      const double reach = r.chain_length > 0 ? (s.p - root).norm() / r.chain_length : HUGE_VAL;
      r.reach_max = std::max(r.reach_max, reach);
      if (reach >= 0.95) r.fraction_near += 1;
      if (reach > 1.0) r.fraction_beyond += 1;
      if (k == 0) continue;
      const FramePose& prev = motion.poses[k - 1][f];
      const double dt = motion.t[k] - motion.t[k - 1];
      const double speed = (s.p - prev.p).norm() / dt;
      if (speed > r.speed_peak) r.speed_peak = speed, r.speed_peak_time = motion.t[k - 1];
      r.angular_peak = std::max(r.angular_peak, s.q.angularDistance(prev.q) / dt);
    }
    if (n > 0) r.fraction_near /= static_cast<double>(n), r.fraction_beyond /= static_cast<double>(n);
    out.push_back(r);
  }
  return out;
}

/// Slows a motion down by `scale` (> 1) or speeds it up (< 1): t_k = t_0 + scale (t_k - t_0).
inline void scale_motion_time(TargetMotion& motion, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) throw std::invalid_argument("scale_motion_time: scale must be positive");
  if (motion.t.empty()) return;
  const double t0 = motion.t.front();
  for (double& t : motion.t) t = t0 + scale * (t - t0);
}

/// A Markdown table of the feasibility, one line per target frame, and a line
/// with the time scale that brings every speed within its bound.
inline std::string feasibility_table(const std::vector<TargetFeasibility>& rows) {
  std::ostringstream s;
  s << "| frame | chain root | chain length (m) | max reach | samples >= 0.95 reach | samples beyond reach | "
       "peak speed / allowed (m/s) | peak angular speed / allowed (rad/s) |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  double scale = 1.0;
  char line[512];
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line,
                  "| %s | %s | %.3f | %.3f | %.1f %% | %.1f %% | %.2f / %.2f (%.2fx) | %.1f / %.1f (%.2fx) |\n",
                  r.frame.c_str(), r.chain_root.empty() ? "-" : r.chain_root.c_str(), r.chain_length, r.reach_max,
                  100 * r.fraction_near, 100 * r.fraction_beyond, r.speed_peak, r.speed_allowed, r.speed_ratio(),
                  r.angular_peak, r.angular_allowed, r.angular_ratio());
    s << line;
    scale = std::max({scale, r.speed_ratio(), r.angular_ratio()});
  }
  if (scale > 1.0) {
    std::snprintf(line, sizeof line,
                  "\nA peak target speed (linear or angular) exceeds what the velocity limits allow at rest: "
                  "--time-scale %.2f (or more) slows the motion to within them.\n",
                  scale);
    s << line;
  } else {
    s << "\nEvery peak target speed is within what the velocity limits allow at rest.\n";
  }
  return s.str();
}

}  // namespace predik
