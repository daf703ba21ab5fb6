#pragma once
/// \file
/// The `Data` of a KinematicTree: the preallocated workspace and the results
/// of forward_kinematics (kinematic_tree_algorithms.hpp), and the restriction
/// to the frames a controller asks for (set_active_frames).

#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "predik/multibody/detail/kinematics_step.hpp"
#include "predik/multibody/detail/simd_kinematics.hpp"
#include "predik/multibody/frame_state.hpp"
#include "predik/multibody/kinematic_tree_model.hpp"

namespace predik {

/// Workspace and results of the tree algorithms; sized by the constructor,
/// nothing allocates afterwards.
template <class Scalar>
struct KinematicTreeData {
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  KinematicTreeData() = default;
  explicit KinematicTreeData(const KinematicTree<Scalar>& model)
      : link(model.links().size()), axis(model.joints().size()) {
    if (!model.finalized()) throw std::invalid_argument("KinematicTree::Data: the model is not finalized");
    for (auto& v : qd) v = VectorX::Zero(model.nv());
    if constexpr (std::is_same_v<Scalar, double>) {
      const std::size_t nj = model.joints().size();
      simd.z.resize(nj);
      simd.p.resize(nj);
      simd.angle.assign(detail::padded_lanes(nj), 0.0);
      simd.sin.assign(detail::padded_lanes(nj), 0.0);
      simd.cos.assign(detail::padded_lanes(nj), 0.0);
    }
  }
  std::vector<FrameState<Scalar>> link;             ///< per link (= frame), world motion
  std::vector<AxisDerivatives<Scalar>> axis;        ///< per joint, world axis derivatives
  std::array<VectorX, kMaxDerivativeOrder + 1> qd;  ///< last q, dq, ... given to forward_kinematics
  int order = -1;                                   ///< derivative order of the last forward_kinematics

  /// Restricts forward_kinematics to the links that move `frames` (their root
  /// paths): a controller that needs one or two frames of a large tree (a
  /// hand, not the fingers; an arm of a humanoid) skips the rest. The other
  /// frames are then not computed, and asking for them throws. Allocates;
  /// call it once, outside the control loop.
  void set_active_frames(const KinematicTree<Scalar>& model, std::span<const std::size_t> frames) {
    if (link.size() != model.links().size()) throw std::invalid_argument("set_active_frames: Data of another model");
    for (const std::size_t f : frames)
      if (f >= model.links().size())
        throw std::invalid_argument("set_active_frames: frame index " + std::to_string(f) + " out of range (" +
                                    std::to_string(model.links().size()) + " frames)");
    // the requested frames, and the moving links their anchors hang from
    std::vector<char> moving(model.links().size(), 0);
    for (const std::size_t f : frames)
      for (int l = static_cast<int>(model.anchor(f)); l > 0; l = model.parent_link(static_cast<std::size_t>(l)))
        if (model.anchor(static_cast<std::size_t>(l)) == static_cast<std::size_t>(l))
          moving[static_cast<std::size_t>(l)] = 1;
    active_joints.clear();
    for (const std::size_t j : model.moving_joints())
      if (moving[model.joints()[j].child_link]) active_joints.push_back(j);
    active_attached.clear();
    moving[0] = 1;
    for (const std::size_t f : frames)
      if (!moving[f]) {  // a rigidly attached frame
        moving[f] = 1;
        active_attached.push_back(f);
      }
    active_link = std::move(moving);
    restricted = true;
  }
  /// Back to computing every frame.
  void clear_active_frames() {
    restricted = false;
    active_joints.clear();
    active_attached.clear();
    active_link.clear();
  }
  /// Whether forward_kinematics computes `frame`.
  bool is_active(std::size_t frame) const { return !restricted || (frame < active_link.size() && active_link[frame]); }

  /// State of the vector path (detail/simd_kinematics.hpp, double only):
  /// per joint, its axis derivatives and its origin's position derivatives;
  /// the angles of the joints computed, in their order, with sin and cos.
  struct Slots {
    std::vector<std::array<detail::Slot4, kMaxDerivativeOrder + 1>> z, p;
    std::vector<double> angle, sin, cos;
  };
  struct NoSlots {};
  std::conditional_t<std::is_same_v<Scalar, double>, Slots, NoSlots> simd{};

  bool restricted = false;                   ///< set_active_frames in effect
  std::vector<std::size_t> active_joints;    ///< moving joints computed when restricted (parents first)
  std::vector<std::size_t> active_attached;  ///< rigidly attached links computed when restricted
  std::vector<char> active_link;             ///< per link, computed when restricted
};

}  // namespace predik

#include "predik/config.hpp"
#if PREDIK_EXTERN_TEMPLATES  // compiled once in libpredik (src/lib/kinematic_tree.cpp)
namespace predik {
extern template struct KinematicTreeData<double>;
}  // namespace predik
#endif
