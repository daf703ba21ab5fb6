#pragma once
/// \file
/// IK tasks: a frame, which of its 6 motion rows are controlled (position,
/// orientation, full pose, or any subset of axes), a reference trajectory that
/// gives the desired placement and velocity at any time, the gain K of the error
/// dynamics (Eq. 8) and the slack weight lambda (Eq. 11).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "predik/spatial/transform.hpp"

namespace predik {

enum class TaskKind { position, orientation, pose };

/// Desired placement (world_T_desired) and velocity [omega; v] (world-aligned, at the frame origin).
template <class Scalar>
struct TaskReference {
  Transform<Scalar> pose;
  Eigen::Matrix<Scalar, 6, 1> velocity = Eigen::Matrix<Scalar, 6, 1>::Zero();
};

/// A reference trajectory: fills `out` with the reference at absolute time t (s). Must not allocate.
template <class Scalar>
using ReferenceFunction = std::function<void(const Scalar& t, TaskReference<Scalar>& out)>;

/// Rows of the 6-D motion vector (wx wy wz vx vy vz) a task controls.
struct TaskAxes {
  std::array<bool, 6> rows{};
  static TaskAxes of(TaskKind kind) {
    TaskAxes a;
    for (int i = 0; i < 6; ++i) a.rows[i] = kind == TaskKind::pose || (kind == TaskKind::orientation ? i < 3 : i >= 3);
    return a;
  }
  /// Linear axes only, from a string of 'x', 'y', 'z' (e.g. "xy"); throws naming a bad character.
  static TaskAxes linear(const std::string& axes) {
    TaskAxes a;
    for (char ch : axes) {
      if (ch < 'x' || ch > 'z')
        throw std::invalid_argument(std::string("TaskAxes::linear: bad axis '") + ch + "' in \"" + axes + "\"");
      a.rows[3 + (ch - 'x')] = true;
    }
    return a;
  }
  int count() const { return int(std::count(rows.begin(), rows.end(), true)); }
};

template <class Scalar>
struct Task {
  std::string frame;  ///< model.frame_index(frame)
  TaskKind kind = TaskKind::pose;
  TaskAxes axes = TaskAxes::of(TaskKind::pose);
  ReferenceFunction<Scalar> reference;  ///< desired placement and velocity at time t
  Scalar gain = Scalar(10);             ///< K of edot = -K e (1/s)
  Scalar slack_weight = Scalar(1000);   ///< lambda of Eq. 11

  Task() = default;
  Task(std::string frame_, TaskKind kind_, ReferenceFunction<Scalar> ref, Scalar gain_ = Scalar(10),
       Scalar slack_weight_ = Scalar(1000))
      : frame(std::move(frame_)),
        kind(kind_),
        axes(TaskAxes::of(kind_)),
        reference(std::move(ref)),
        gain(gain_),
        slack_weight(slack_weight_) {}
};

/// A reference sampled at increasing times: position and velocity interpolated
/// linearly, orientation by slerp; held constant (zero velocity) outside the samples.
template <class Scalar>
class SampledReference {
 public:
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;

  /// Throws std::invalid_argument naming the first non-increasing sample or a size mismatch.
  SampledReference(std::vector<Scalar> times, std::vector<Transform<Scalar>> poses, std::vector<Vector6> velocities)
      : times_(std::move(times)), poses_(std::move(poses)), velocities_(std::move(velocities)) {
    if (times_.empty() || poses_.size() != times_.size() || velocities_.size() != times_.size())
      throw std::invalid_argument("SampledReference: need as many poses and velocities as times (" +
                                  std::to_string(times_.size()) + " times, " + std::to_string(poses_.size()) +
                                  " poses, " + std::to_string(velocities_.size()) + " velocities)");
    for (std::size_t i = 1; i < times_.size(); ++i)
      if (!(times_[i] > times_[i - 1]))
        throw std::invalid_argument("SampledReference: time of sample " + std::to_string(i) + " is not increasing");
  }

  void operator()(const Scalar& t, TaskReference<Scalar>& out) const {
    if (!(t > times_.front())) return hold(0, out);
    if (!(t < times_.back())) return hold(times_.size() - 1, out);
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    const std::size_t i = std::size_t(it - times_.begin()) - 1;
    const Scalar u = (t - times_[i]) / (times_[i + 1] - times_[i]);
    out.pose.p = (Scalar(1) - u) * poses_[i].p + u * poses_[i + 1].p;
    const Eigen::Quaternion<Scalar> qa(poses_[i].R), qb(poses_[i + 1].R);
    out.pose.R = qa.slerp(u, qb).toRotationMatrix();
    out.velocity = (Scalar(1) - u) * velocities_[i] + u * velocities_[i + 1];
  }

 private:
  void hold(std::size_t i, TaskReference<Scalar>& out) const {
    out.pose = poses_[i];
    out.velocity.setZero();
  }
  std::vector<Scalar> times_;
  std::vector<Transform<Scalar>> poses_;
  std::vector<Vector6> velocities_;
};

}  // namespace predik
