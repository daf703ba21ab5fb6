#pragma once
/// \file
/// Runtime kinematic tree (the `Model` of the Model/Data split for robots known
/// only at run time, e.g. loaded from URDF). Constant after finalize():
/// topology, joint types, placements, limits, mimic couplings.
///
/// Conventions (as URDF): each joint connects a parent link to a child link;
/// `parent_T_child(q) = placement * motion(q)`, where `placement` is the
/// joint's origin in the parent link frame and `motion(q)` rotates about /
/// translates along `axis` (a unit vector in the joint frame). The joint frame
/// coincides with the child link frame. Every link is a frame.
///
/// Coordinates: revolute and prismatic joints that are not mimic joints get one
/// coordinate each, in the order they were added. A mimic joint follows
/// `q = multiplier * q_master + offset` and owns no coordinate; a fixed joint
/// owns none either.

#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "predik/spatial/transform.hpp"

namespace predik {

enum class JointType { revolute, prismatic, fixed };

template <class Scalar>
struct JointLimits {
  Scalar lower = -std::numeric_limits<double>::infinity();     ///< position (rad or m)
  Scalar upper = std::numeric_limits<double>::infinity();
  Scalar velocity = std::numeric_limits<double>::infinity();   ///< |dq| <= velocity
  Scalar acceleration = std::numeric_limits<double>::infinity();
  Scalar effort = std::numeric_limits<double>::infinity();
};

template <class Scalar>
struct MimicCoupling {
  std::size_t master = 0;   ///< index of the master joint in KinematicTree::joints()
  Scalar multiplier = Scalar(1);
  Scalar offset = Scalar(0);
};

template <class Scalar>
struct TreeJoint {
  std::string name;
  JointType type = JointType::fixed;
  Eigen::Matrix<Scalar, 3, 1> axis = Eigen::Matrix<Scalar, 3, 1>::UnitZ();
  std::size_t parent_link = 0;
  std::size_t child_link = 0;
  Transform<Scalar> placement;                 ///< parent_link_T_joint at q = 0
  JointLimits<Scalar> limits;
  std::optional<MimicCoupling<Scalar>> mimic;  ///< set for a mimic joint
  int coordinate = -1;                         ///< index in q, -1 for fixed / mimic (set by finalize)
};

template <class Scalar>
struct TreeLink {
  std::string name;
  int parent_joint = -1;   ///< -1 for the root link
};

}  // namespace predik
