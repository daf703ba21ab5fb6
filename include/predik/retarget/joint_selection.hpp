#pragma once
/// \file
/// Which joints are the retargeting QP's variables: the joints on the task
/// frames' root paths, or a list of names; and the reduced model in which every
/// other joint is fixed at a given posture (same links and joints in the same
/// order, so frame indices are unchanged; the reduced coordinates are the kept
/// ones in their original order).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/multibody/kinematic_tree.hpp"

namespace predik {

/// Coordinates (indices into q) that move at least one of `frames` (link
/// indices): the driving coordinates of the moving joints on their root paths
/// (a mimic joint's master included). Sorted, no duplicates.
inline std::vector<Eigen::Index> task_path_coordinates(const KinematicTree<double>& model,
                                                       const std::vector<std::size_t>& frames) {
  std::vector<char> used(static_cast<std::size_t>(model.nv()), 0);
  for (std::size_t f : frames)
    for (std::size_t j : model.support(f)) {
      const int c = model.driving_coordinate(j);
      if (c >= 0) used[static_cast<std::size_t>(c)] = 1;
    }
  std::vector<Eigen::Index> out;
  for (std::size_t c = 0; c < used.size(); ++c)
    if (used[c]) out.push_back(static_cast<Eigen::Index>(c));
  return out;
}

/// Coordinates of the named joints, sorted. Throws std::invalid_argument naming
/// a name that is not a joint with its own coordinate (unknown, fixed, mimic)
/// or that is given twice.
inline std::vector<Eigen::Index> named_coordinates(const KinematicTree<double>& model,
                                                   const std::vector<std::string>& names) {
  std::vector<char> used(static_cast<std::size_t>(model.nv()), 0);
  for (const std::string& name : names) {
    const TreeJoint<double>* joint = nullptr;
    for (const auto& j : model.joints())
      if (j.name == name) joint = &j;
    if (joint == nullptr) {
      std::string list;
      for (const auto& n : model.joint_names()) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument("the robot has no joint '" + name + "' (its moving joints: " + list + ")");
    }
    if (joint->type == JointType::fixed) throw std::invalid_argument("joint '" + name + "' is fixed");
    if (joint->mimic)
      throw std::invalid_argument("joint '" + name + "' mimics '" + model.joints()[joint->mimic->master].name +
                                  "' (name its master)");
    const auto c = static_cast<std::size_t>(joint->coordinate);
    if (used[c]) throw std::invalid_argument("joint '" + name + "' is listed twice");
    used[c] = 1;
  }
  std::vector<Eigen::Index> out;
  for (std::size_t c = 0; c < used.size(); ++c)
    if (used[c]) out.push_back(static_cast<Eigen::Index>(c));
  return out;
}

/// The middle of each joint's position range (0 for a coordinate with an
/// unlimited side), clamped to the range: the retargeting driver's initial posture.
inline Eigen::VectorXd mid_range_posture(const KinematicTree<double>& model) {
  const Eigen::VectorXd& lower = model.position_lower();
  const Eigen::VectorXd& upper = model.position_upper();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (std::isfinite(lower[i]) && std::isfinite(upper[i])) q[i] = 0.5 * (lower[i] + upper[i]);
    q[i] = std::clamp(q[i], lower[i], upper[i]);
  }
  return q;
}

/// The entries `keep` of q, in that order: a posture of the model of
/// fix_joints(model, q, keep).
inline Eigen::VectorXd kept_coordinates(const Eigen::VectorXd& q, const std::vector<Eigen::Index>& keep) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(keep.size()));
  for (std::size_t i = 0; i < keep.size(); ++i) out[static_cast<Eigen::Index>(i)] = q[keep[i]];
  return out;
}

/// The model with every joint whose coordinate is not in `keep` (sorted
/// coordinates of `model`) turned into a fixed joint at its value in `q`
/// (a mimic joint of a fixed master too, at multiplier q_master + offset).
/// Its coordinates are `keep`, in that order.
inline KinematicTree<double> fix_joints(const KinematicTree<double>& model, const Eigen::VectorXd& q,
                                        const std::vector<Eigen::Index>& keep) {
  if (q.size() != model.nv()) throw std::invalid_argument("fix_joints: q has the wrong size");
  std::vector<char> kept(static_cast<std::size_t>(model.nv()), 0);
  for (Eigen::Index c : keep) kept[static_cast<std::size_t>(c)] = 1;
  KinematicTree<double> out;
  for (const auto& l : model.links()) out.add_link(l.name);
  for (std::size_t i = 0; i < model.joints().size(); ++i) {
    TreeJoint<double> j = model.joints()[i];
    const int c = model.driving_coordinate(i);
    if (j.type != JointType::fixed && !kept[static_cast<std::size_t>(c)]) {
      double value = q[c];
      if (j.mimic) value = j.mimic->multiplier * value + j.mimic->offset;
      Transform<double> motion;
      if (j.type == JointType::revolute)
        motion.R = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
      else
        motion.p = value * j.axis;
      j.placement = j.placement * motion;
      j.type = JointType::fixed;
      j.mimic.reset();
    }
    out.add_joint(std::move(j));
  }
  out.finalize();
  return out;
}

}  // namespace predik
