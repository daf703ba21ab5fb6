#pragma once
/// \file
/// Runtime kinematic tree: the `Model` of the Model/Data split (and its
/// builder) for robots known only at run time, e.g. loaded from URDF. Constant
/// after finalize(): topology, joint types, placements, limits, mimic
/// couplings. Its Data: kinematic_tree_data.hpp; the algorithms:
/// kinematic_tree_algorithms.hpp; all three: kinematic_tree.hpp.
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

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "predik/multibody/detail/kinematics_step.hpp"
#include "predik/multibody/joints.hpp"
#include "predik/spatial/transform.hpp"

namespace predik {

template <class Scalar>
struct JointLimits {
  Scalar lower = Scalar(-std::numeric_limits<double>::infinity());  ///< position (rad or m)
  Scalar upper = Scalar(std::numeric_limits<double>::infinity());
  Scalar velocity = Scalar(std::numeric_limits<double>::infinity());  ///< |dq| <= velocity
  Scalar acceleration = Scalar(std::numeric_limits<double>::infinity());
  Scalar effort = Scalar(std::numeric_limits<double>::infinity());
};

template <class Scalar>
struct MimicCoupling {
  std::size_t master = 0;  ///< index of the master joint in KinematicTree::joints()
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
  Transform<Scalar> placement;  ///< parent_link_T_joint at q = 0
  JointLimits<Scalar> limits;
  std::optional<MimicCoupling<Scalar>> mimic;  ///< set for a mimic joint
  int coordinate = -1;                         ///< index in q, -1 for fixed / mimic (set by finalize)
};

template <class Scalar>
struct TreeLink {
  std::string name;
  int parent_joint = -1;  ///< -1 for the root link
};

template <class Scalar>
struct KinematicTreeData;

/// Runtime kinematic tree (Model). Build with add_link / add_joint, then
/// finalize(); afterwards the model is constant.
template <class Scalar_>
class KinematicTree {
 public:
  using Scalar = Scalar_;
  static constexpr int NV = Eigen::Dynamic;
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Jacobian = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>;
  using FrameIndex = std::size_t;
  using Vector = VectorX;
  using Data = KinematicTreeData<Scalar>;

  /// Adds a link; the first one is the root. Returns its index.
  std::size_t add_link(std::string name) {
    finalized_ = false;
    if (link_index_.find(name) != link_index_.end()) throw std::invalid_argument("duplicate link name '" + name + "'");
    link_index_.emplace(name, links_.size());
    links_.push_back(TreeLink<Scalar>{std::move(name), -1});
    return links_.size() - 1;
  }

  /// Adds a joint between two existing links; normalizes a non-unit axis.
  /// Returns its index in joints().
  std::size_t add_joint(TreeJoint<Scalar> joint) {
    using std::isfinite;
    using std::sqrt;
    const std::string& n = joint.name;
    auto fail = [&](const std::string& why) { throw std::invalid_argument("joint '" + n + "': " + why); };
    if (joint_index_.find(n) != joint_index_.end()) fail("duplicate joint name");
    if (joint.parent_link >= links_.size())
      fail("parent link index " + std::to_string(joint.parent_link) + " does not exist");
    if (joint.child_link >= links_.size())
      fail("child link index " + std::to_string(joint.child_link) + " does not exist");
    if (joint.child_link == joint.parent_link)
      fail("parent and child are the same link '" + links_[joint.child_link].name + "'");
    if (joint.child_link == 0) fail("child is the root link '" + links_[0].name + "'");
    if (links_[joint.child_link].parent_joint >= 0)
      fail("child link '" + links_[joint.child_link].name + "' already has parent joint '" +
           joints_[static_cast<std::size_t>(links_[joint.child_link].parent_joint)].name + "'");
    for (int i = 0; i < 3; ++i) {
      if (!finite(joint.axis[i])) fail("non-finite axis");
      if (!finite(joint.placement.p[i])) fail("non-finite placement");
      for (int k = 0; k < 3; ++k)
        if (!finite(joint.placement.R(i, k))) fail("non-finite placement");
    }
    if (joint.type != JointType::fixed) {
      if constexpr (std::is_arithmetic_v<Scalar>) {
        // scale first, so that an axis such as (1e200, 1e200, 1e200) does not overflow its norm
        const Scalar largest = joint.axis.cwiseAbs().maxCoeff();
        if (largest > Scalar(1)) joint.axis /= largest;
      }
      const Scalar norm = sqrt(joint.axis.squaredNorm());
      if (!(as_double(norm) > 1e-12)) fail("zero axis");
      joint.axis /= norm;
    }
    joint.coordinate = -1;
    const std::size_t index = joints_.size();
    links_[joint.child_link].parent_joint = static_cast<int>(index);
    joint_index_.emplace(joint.name, index);
    joints_.push_back(std::move(joint));
    finalized_ = false;
    return index;
  }

  /// Checks mimic couplings and reachability, assigns coordinates in insertion
  /// order and computes the topological order (parents before children).
  void finalize() {
    if (links_.empty()) throw std::invalid_argument("kinematic tree has no link");
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      auto& j = joints_[i];
      if (!j.mimic) continue;
      const std::size_t m = j.mimic->master;
      if (m >= joints_.size())
        throw std::invalid_argument("joint '" + j.name + "': mimic master index " + std::to_string(m) +
                                    " does not exist");
      if (m == i) throw std::invalid_argument("joint '" + j.name + "': mimics itself");
      if (j.type == JointType::fixed)
        throw std::invalid_argument("joint '" + j.name + "': a fixed joint cannot be a mimic joint");
      if (joints_[m].type == JointType::fixed)
        throw std::invalid_argument("joint '" + j.name + "': mimic master '" + joints_[m].name + "' is fixed");
      if (joints_[m].mimic)
        throw std::invalid_argument("joint '" + j.name + "': mimic master '" + joints_[m].name +
                                    "' is itself a mimic joint (chains or cycles are not supported)");
      if (!finite(j.mimic->multiplier) || !finite(j.mimic->offset))
        throw std::invalid_argument("joint '" + j.name + "': non-finite mimic multiplier or offset");
    }
    // reachability: walk each link up to the root
    for (std::size_t l = 1; l < links_.size(); ++l)
      if (links_[l].parent_joint < 0)
        throw std::invalid_argument("link '" + links_[l].name + "' is not reachable from the root link '" +
                                    links_[0].name + "'");
    // topological order: BFS from the root over the child lists
    std::vector<std::vector<std::size_t>> children(links_.size());
    for (std::size_t i = 0; i < joints_.size(); ++i) children[joints_[i].parent_link].push_back(i);
    topo_.clear();
    std::vector<std::size_t> frontier{0};
    std::vector<char> seen(links_.size(), 0);
    seen[0] = 1;
    while (!frontier.empty()) {
      std::vector<std::size_t> next;
      for (std::size_t l : frontier)
        for (std::size_t ji : children[l]) {
          const std::size_t c = joints_[ji].child_link;
          if (seen[c]) continue;
          seen[c] = 1;
          topo_.push_back(ji);
          next.push_back(c);
        }
      frontier.swap(next);
    }
    for (std::size_t l = 0; l < links_.size(); ++l)
      if (!seen[l])
        throw std::invalid_argument("link '" + links_[l].name + "' is not reachable from the root link '" +
                                    links_[0].name + "' (loop?)");
    int c = 0;
    for (auto& j : joints_) j.coordinate = (j.type != JointType::fixed && !j.mimic) ? c++ : -1;
    nv_ = c;
    // a coordinate for each joint (mimic: the master's) and a multiplier
    coord_of_joint_.assign(joints_.size(), -1);
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      const auto& j = joints_[i];
      if (j.type == JointType::fixed) continue;
      coord_of_joint_[i] = j.mimic ? joints_[j.mimic->master].coordinate : j.coordinate;
    }
    // ancestors chain: for each link, the parent link's index (or -1)
    parent_link_of_.assign(links_.size(), -1);
    for (std::size_t l = 1; l < links_.size(); ++l)
      parent_link_of_[l] = static_cast<int>(joints_[static_cast<std::size_t>(links_[l].parent_joint)].parent_link);
    aligned_axis_.assign(joints_.size(), -1);
    for (std::size_t i = 0; i < joints_.size(); ++i) aligned_axis_[i] = aligned_axis(joints_[i].axis);
    // anchors: every link is either moved by its own joint (its anchor is
    // itself) or rigidly attached to the nearest such ancestor (or the root)
    // by a composed offset; moving joints are placed relative to the anchor
    // of their parent link, so chains of fixed joints cost one offset step,
    // and only for the frames that are asked for
    anchor_.assign(links_.size(), 0);
    anchor_offset_.assign(links_.size(), Transform<Scalar>::Identity());
    anchor_rotation_.assign(links_.size(), detail::RotationPattern{});
    joint_anchor_placement_.assign(joints_.size(), Transform<Scalar>::Identity());
    joint_anchor_rotation_.assign(joints_.size(), detail::RotationPattern{});
    moving_joints_.clear();
    attached_links_.clear();
    for (const std::size_t j : topo_) {
      const auto& jt = joints_[j];
      const std::size_t P = jt.parent_link, C = jt.child_link;
      if (jt.type == JointType::fixed) {
        anchor_[C] = anchor_[P];
        anchor_offset_[C] = anchor_offset_[P] * jt.placement;
        anchor_rotation_[C] = detail::classify_rotation(anchor_offset_[C].R);
        attached_links_.push_back(C);
      } else {
        anchor_[C] = C;
        joint_anchor_placement_[j] = anchor_offset_[P] * jt.placement;
        joint_anchor_rotation_[j] = detail::classify_rotation(joint_anchor_placement_[j].R);
        moving_joints_.push_back(j);
      }
    }
    // support of each link: the moving joints on its root path, nearest
    // first, those that are not mimic joints first (frame_jacobians assigns
    // their columns, then adds the mimic ones); built in topological order from
    // the parent's list, in time linear in the total size, which is capped
    std::vector<std::size_t> own(links_.size(), 0), mimics(links_.size(), 0), depth(links_.size(), 0);
    std::size_t total = 0;
    for (const std::size_t j : topo_) {
      const auto& jt = joints_[j];
      const std::size_t P = jt.parent_link, C = jt.child_link;
      const bool moving = jt.type != JointType::fixed;
      own[C] = own[P] + (moving && !jt.mimic ? 1 : 0);
      mimics[C] = mimics[P] + (moving && jt.mimic ? 1 : 0);
      depth[C] = depth[P] + 1;
      total += own[C] + mimics[C];
      if (total > max_support_entries)
        throw std::invalid_argument(
            "the tree is too deep: the moving joints on the root paths of its links add up to more than " +
            std::to_string(max_support_entries) + " (a chain of k moving joints needs k (k + 1) / 2; link '" +
            links_[C].name + "' alone has " + std::to_string(own[C] + mimics[C]) + ")");
    }
    support_offset_.assign(links_.size() + 1, 0);
    for (std::size_t l = 0; l < links_.size(); ++l) support_offset_[l + 1] = support_offset_[l] + own[l] + mimics[l];
    support_.assign(total, 0);
    for (const std::size_t j : topo_) {
      const auto& jt = joints_[j];
      const std::size_t P = jt.parent_link, C = jt.child_link;
      std::size_t* out = support_.data() + support_offset_[C];
      const std::size_t* from = support_.data() + support_offset_[P];
      const bool moving = jt.type != JointType::fixed;
      if (moving && !jt.mimic) *out++ = j;
      out = std::copy(from, from + own[P], out);
      if (moving && jt.mimic) *out++ = j;
      std::copy(from + own[P], from + own[P] + mimics[P], out);
    }
    depth_max_ = 0;
    for (std::size_t l = 0; l < links_.size(); ++l) depth_max_ = depth[l] > depth_max_ ? depth[l] : depth_max_;
    finalized_ = true;
  }

  bool finalized() const { return finalized_; }
  const std::vector<TreeLink<Scalar>>& links() const { return links_; }
  const std::vector<TreeJoint<Scalar>>& joints() const { return joints_; }
  /// Joint indices, parents before children (set by finalize()).
  const std::vector<std::size_t>& topological_order() const { return topo_; }
  /// Coordinate that drives joint i (the master's for a mimic joint), -1 for fixed.
  int driving_coordinate(std::size_t joint) const { return coord_of_joint_[joint]; }
  /// Parent link of link l, -1 for the root.
  int parent_link(std::size_t link) const { return parent_link_of_[link]; }
  /// joints()[j].placement.R is exactly the identity (used to skip a product).
  /// k in 0..2 when the joint axis is +-e_k (then the structured rotation is
  /// used; the sign is axis[k]), -1 for a general axis.
  int aligned_axis_index(std::size_t joint) const { return aligned_axis_[joint]; }
  /// Largest number of joints between the root and a link.
  std::size_t max_depth() const { return depth_max_; }
  /// The link whose motion carries `link`: itself if its parent joint moves,
  /// else the nearest such ancestor (or the root).
  std::size_t anchor(std::size_t link) const { return anchor_[link]; }
  /// anchor_T_link (identity for a moving link) and how its rotation is applied.
  const Transform<Scalar>& anchor_offset(std::size_t link) const { return anchor_offset_[link]; }
  const detail::RotationPattern& anchor_rotation(std::size_t link) const { return anchor_rotation_[link]; }
  /// A moving joint's placement relative to the anchor of its parent link.
  const Transform<Scalar>& anchor_placement(std::size_t joint) const { return joint_anchor_placement_[joint]; }
  const detail::RotationPattern& anchor_placement_rotation(std::size_t joint) const {
    return joint_anchor_rotation_[joint];
  }
  /// Moving joints, parents first; links attached by fixed joints, parents first.
  const std::vector<std::size_t>& moving_joints() const { return moving_joints_; }
  const std::vector<std::size_t>& attached_links() const { return attached_links_; }
  /// The moving joints whose coordinates move `link` (non-mimic ones first).
  std::span<const std::size_t> support(std::size_t link) const {
    return {support_.data() + support_offset_[link], support_offset_[link + 1] - support_offset_[link]};
  }

  Eigen::Index nv() const { return nv_; }
  std::size_t num_frames() const { return links_.size(); }
  /// Largest total size of the links' supports (the moving joints on their
  /// root paths) that finalize() accepts: 2^23 entries, 64 MiB.
  static constexpr std::size_t max_support_entries = std::size_t(1) << 23;

  std::vector<std::string> joint_names() const {
    std::vector<std::string> names;
    for (const auto& j : joints_)
      if (j.coordinate >= 0) names.push_back(j.name);
    return names;
  }

  /// Index of a link frame; throws std::invalid_argument("unknown frame 'X'").
  std::size_t frame_index(std::string_view link_name) const {
    const auto it = link_index_.find(link_name);
    if (it != link_index_.end()) return it->second;
    throw std::invalid_argument("unknown frame '" + std::string(link_name) + "'");
  }

  VectorX position_lower() const {
    return per_coordinate([](const JointLimits<Scalar>& l) { return l.lower; });
  }
  VectorX position_upper() const {
    return per_coordinate([](const JointLimits<Scalar>& l) { return l.upper; });
  }
  VectorX velocity_limit() const {
    return per_coordinate([](const JointLimits<Scalar>& l) { return l.velocity; });
  }
  VectorX acceleration_limit() const {
    return per_coordinate([](const JointLimits<Scalar>& l) { return l.acceleration; });
  }

  template <class Other>
  KinematicTree<Other> cast() const {
    KinematicTree<Other> out;
    for (const auto& l : links_) out.add_link(l.name);
    for (const auto& j : joints_) {
      TreeJoint<Other> o;
      o.name = j.name;
      o.type = j.type;
      o.axis = j.axis.template cast<Other>();
      o.parent_link = j.parent_link;
      o.child_link = j.child_link;
      o.placement = j.placement.template cast<Other>();
      o.limits = JointLimits<Other>{Other(j.limits.lower), Other(j.limits.upper), Other(j.limits.velocity),
                                    Other(j.limits.acceleration), Other(j.limits.effort)};
      if (j.mimic) o.mimic = MimicCoupling<Other>{j.mimic->master, Other(j.mimic->multiplier), Other(j.mimic->offset)};
      out.add_joint(std::move(o));
    }
    if (finalized_) out.finalize();
    return out;
  }

 private:
  template <class S>
  static double as_double(const S& x) {
    if constexpr (std::is_arithmetic_v<S>)
      return static_cast<double>(x);
    else
      return as_double(x.a);  // ceres::Jet
  }
  template <class S>
  static bool finite(const S& x) {
    return std::isfinite(as_double(x));
  }

  /// k when the unit axis a is +-e_k within 1e-14 (double and float only: a
  /// Jet axis keeps its derivative parts on the general path); the axis is
  /// then snapped to exactly +-e_k.
  static signed char aligned_axis(Vector3& a) {
    if constexpr (std::is_arithmetic_v<Scalar>) {
      for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        if (std::abs(std::abs(double(a[k])) - 1.0) <= 1e-14 && std::abs(double(a[i])) <= 1e-14 &&
            std::abs(double(a[j])) <= 1e-14) {
          const Scalar sign = a[k] < Scalar(0) ? Scalar(-1) : Scalar(1);
          a.setZero();
          a[k] = sign;
          return static_cast<signed char>(k);
        }
      }
    }
    return -1;
  }

  template <class F>
  VectorX per_coordinate(F f) const {
    VectorX v(nv_);
    for (const auto& j : joints_)
      if (j.coordinate >= 0) v[j.coordinate] = f(j.limits);
    return v;
  }

  std::vector<TreeLink<Scalar>> links_;
  std::vector<TreeJoint<Scalar>> joints_;
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  using NameIndex = std::unordered_map<std::string, std::size_t, NameHash, std::equal_to<>>;
  NameIndex link_index_;   ///< link name -> index
  NameIndex joint_index_;  ///< joint name -> index
  std::vector<std::size_t> topo_;
  std::vector<int> coord_of_joint_;
  std::vector<int> parent_link_of_;
  std::vector<signed char> aligned_axis_;
  std::vector<std::size_t> support_;
  std::vector<std::size_t> support_offset_;
  std::vector<std::size_t> anchor_;
  std::vector<Transform<Scalar>> anchor_offset_;
  std::vector<detail::RotationPattern> anchor_rotation_;
  std::vector<Transform<Scalar>> joint_anchor_placement_;
  std::vector<detail::RotationPattern> joint_anchor_rotation_;
  std::vector<std::size_t> moving_joints_;
  std::vector<std::size_t> attached_links_;
  std::size_t depth_max_ = 0;
  Eigen::Index nv_ = 0;
  bool finalized_ = false;
};

}  // namespace predik

#include "predik/config.hpp"
#if PREDIK_EXTERN_TEMPLATES  // compiled once in libpredik (src/lib/kinematic_tree.cpp)
namespace predik {
extern template class KinematicTree<double>;
}  // namespace predik
#endif
