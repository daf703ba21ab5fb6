#pragma once
/// \file
/// Resampling of a target motion to the IK's time step: piecewise-linear
/// positions, slerp orientations (the shorter arc), and the reference
/// velocities those interpolants imply, in the base ("world") frame:
///
///   on [t_i, t_{i+1}], s = (t - t_i) / (t_{i+1} - t_i):
///     p(t) = p_i + s (p_{i+1} - p_i),          v = (p_{i+1} - p_i) / (t_{i+1} - t_i)
///     R(t) = exp(s [phi]) R_i,  phi = log(R_{i+1} R_i^T)^vee,
///                                              omega = phi / (t_{i+1} - t_i)
///
/// (omega is the world-frame angular velocity: dR/dt = [omega] R.) At a sample
/// time the velocity of the segment that starts there is used (of the last
/// segment at the end).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/retarget/target_csv.hpp"
#include "predik/spatial/so3.hpp"

namespace predik {

/// Interpolated reference of one frame at one instant (base frame).
struct TargetSample {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            ///< position (m)
  Eigen::Vector3d v = Eigen::Vector3d::Zero();            ///< linear velocity (m/s)
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< base_R_frame
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();        ///< angular velocity, world (rad/s)
};

/// A target motion on a uniform grid t_k = t_0 + k dt, k = 0..K-1, with
/// t_{K-1} <= t_end: `samples[k][f]`.
struct ResampledMotion {
  std::vector<std::string> frames;
  double dt = 0.0;
  std::vector<double> t;
  std::vector<std::vector<TargetSample>> samples;

  std::size_t step_count() const { return t.size(); }
};

namespace detail {

// The quaternion maps of the SO(3) toolbox (spatial/so3.hpp), also under detail:: for older callers.
using predik::quaternion_exp;
using predik::quaternion_log;

/// Interpolates frame f on segment i (t_i <= t <= t_{i+1}).
inline TargetSample interpolate_segment(const TargetMotion& m, std::size_t i, std::size_t f, double t) {
  const double t0 = m.t[i], t1 = m.t[i + 1];
  const double span = t1 - t0;
  const double s = (t - t0) / span;
  const FramePose& a = m.poses[i][f];
  const FramePose& b = m.poses[i + 1][f];
  TargetSample out;
  out.v = (b.p - a.p) / span;
  out.p = a.p + s * (b.p - a.p);
  const Eigen::Vector3d phi = quaternion_log(b.q * a.q.conjugate());
  out.omega = phi / span;
  out.q = (quaternion_exp(s * phi) * a.q).normalized();
  return out;
}

}  // namespace detail

/// Reference of frame `f` at time t (clamped to the motion's time span).
inline TargetSample interpolate_target(const TargetMotion& m, std::size_t f, double t) {
  if (m.t.size() < 2) throw std::invalid_argument("interpolate_target: fewer than 2 samples");
  if (f >= m.frames.size()) throw std::invalid_argument("interpolate_target: frame index out of range");
  t = std::clamp(t, m.t.front(), m.t.back());
  // Segment i with t_i <= t < t_{i+1}; the last segment for t = t_end.
  const auto it = std::upper_bound(m.t.begin(), m.t.end(), t);
  std::size_t i = static_cast<std::size_t>(it - m.t.begin());
  i = (i == 0) ? 0 : i - 1;
  if (i + 1 >= m.t.size()) i = m.t.size() - 2;
  return detail::interpolate_segment(m, i, f, t);
}

/// Most steps `resample` makes (a guard against a time step that is absurd
/// for the motion's span; callers cap the work far below it).
inline constexpr double kMaxResampledSteps = 1e9;

/// Resamples every frame on t_k = t_0 + k dt up to the last sample's time.
/// Throws std::invalid_argument for dt <= 0 or not finite, or for more than
/// kMaxResampledSteps steps.
inline ResampledMotion resample(const TargetMotion& m, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("resample: time step " + std::to_string(dt) + " is not positive");
  if (m.t.size() < 2) throw std::invalid_argument("resample: fewer than 2 samples");
  ResampledMotion out;
  out.frames = m.frames;
  out.dt = dt;
  const double t0 = m.t.front();
  const double span = m.t.back() - t0;
  const double count = std::floor(span / dt * (1.0 + 1e-12) + 1e-9);
  if (!(count <= kMaxResampledSteps))
    throw std::invalid_argument("resample: " + std::to_string(span) + " s at a time step of " + std::to_string(dt) +
                                " s is more than " + std::to_string(static_cast<long long>(kMaxResampledSteps)) +
                                " steps");
  const auto steps = static_cast<std::size_t>(count) + 1;
  out.t.reserve(steps);
  out.samples.reserve(steps);
  std::size_t i = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = std::min(t0 + static_cast<double>(k) * dt, m.t.back());
    while (i + 2 < m.t.size() && m.t[i + 1] <= t) ++i;
    std::vector<TargetSample> row(m.frames.size());
    for (std::size_t f = 0; f < m.frames.size(); ++f) row[f] = detail::interpolate_segment(m, i, f, t);
    out.t.push_back(t);
    out.samples.push_back(std::move(row));
  }
  return out;
}

}  // namespace predik
