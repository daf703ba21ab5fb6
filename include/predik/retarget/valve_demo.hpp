#pragma once
/// \file
/// A seeded synthetic valve-opening motion (stand-in for the motion-capture
/// data of the paper's Sec. IV-C): two hands grip a wheel of radius r, whose
/// plane faces the robot (its axis is the base x axis), at its 9 and 3
/// o'clock points (left hand at +y, right at -y), and turn it back and forth:
///
///   theta(t) = A w(t) sin(2 pi n t / D),  0 <= t <= D,
///
/// with w a smooth ramp (quintic smoothstep, in over the first and out over
/// the last ramp seconds) so the motion starts and ends at rest. A hand at
/// rim angle a (left a = 0, right a = 180 deg, measured about +x from +y
/// towards +z) is at c + r (0, cos(a + theta), sin(a + theta)) with
/// orientation Rx(theta) R_grip: it turns with the wheel.
///
/// Measurement noise, as a motion-capture system's: each position component
/// gets N(0, sigma_p); each orientation is premultiplied by exp([delta]) with
/// each component of delta ~ N(0, sigma_r) (a random rotation vector, world
/// frame). One std::mt19937_64 seeded with `seed` draws, per sample and per
/// frame (left first), the 3 position then the 3 rotation components.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/retarget/resample.hpp"
#include "predik/retarget/target_csv.hpp"

namespace predik {

struct ValveDemoOptions {
  std::string left_frame = "l_hand";
  std::string right_frame = "r_hand";
  /// Wheel center in the base frame (m). The default suits
  /// data/robots/hrp4_upper.urdf (shoulders at about (-0.03, +-0.16, 0.48)):
  /// hands 0.40-0.48 m from the shoulders (reach 0.575 m), every joint clear
  /// of its limits in a noiseless run of the standard IK (docs/retargeting.md).
  Eigen::Vector3d center = Eigen::Vector3d(0.36, 0.0, 0.36);
  double radius = 0.2;          ///< m
  double amplitude_deg = 45.0;  ///< A
  double cycles = 3.0;          ///< n
  double duration = 12.0;       ///< D (s)
  double ramp = 1.0;            ///< s, ramp-in and ramp-out of the amplitude
  double rate = 100.0;          ///< samples per second
  double noise_pos = 0.003;     ///< sigma_p (m)
  double noise_rot_deg = 1.5;   ///< sigma_r (deg)
  std::uint64_t seed = 1;
  /// Hand orientation at theta = 0 (base_R_hand). Default Ry(-90 deg): the
  /// hand frame's z axis points back at the robot, its x axis up, which is
  /// the forward-reaching pose of an arm whose links have z along the arm
  /// (HRP-4C/JVRC-1 convention).
  Eigen::Matrix3d grip_rotation =
      Eigen::AngleAxisd(-std::numbers::pi / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
};

/// Wheel angle theta(t) (rad) of the demo.
inline double valve_angle(const ValveDemoOptions& o, double t) {
  const auto smoothstep = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
  };
  const double ramp = o.ramp > 0 ? std::min(smoothstep(t / o.ramp), smoothstep((o.duration - t) / o.ramp)) : 1.0;
  return o.amplitude_deg * std::numbers::pi / 180.0 * ramp *
         std::sin(2.0 * std::numbers::pi * o.cycles * t / o.duration);
}

/// Noise-free pose of the left (side = +1) or right (side = -1) hand at t.
inline FramePose valve_hand_pose(const ValveDemoOptions& o, int side, double t) {
  const double theta = valve_angle(o, t);
  const double a = (side > 0 ? 0.0 : std::numbers::pi) + theta;
  FramePose pose;
  pose.p = o.center + o.radius * Eigen::Vector3d(0.0, std::cos(a), std::sin(a));
  pose.q = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).toRotationMatrix() * o.grip_rotation);
  pose.q.normalize();
  return pose;
}

/// Generates the demo (throws std::invalid_argument naming a bad option).
inline TargetMotion valve_demo(const ValveDemoOptions& o) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("valve-demo: " + what);
  };
  require(o.rate > 0 && std::isfinite(o.rate), "rate must be positive");
  require(o.duration > 0 && std::isfinite(o.duration), "duration must be positive");
  require(o.duration * o.rate >= 1.0, "duration * rate must give at least 2 samples");
  require(o.radius > 0 && std::isfinite(o.radius), "radius must be positive");
  require(o.noise_pos >= 0 && std::isfinite(o.noise_pos), "noise-pos must be >= 0");
  require(o.noise_rot_deg >= 0 && std::isfinite(o.noise_rot_deg), "noise-rot must be >= 0");
  require(o.center.allFinite(), "center must be finite");
  require(std::isfinite(o.amplitude_deg), "amplitude must be finite");
  require(std::isfinite(o.cycles) && o.cycles >= 0, "cycles must be >= 0 and finite");
  require(std::isfinite(o.ramp) && o.ramp >= 0, "ramp must be >= 0 and finite");
  require(o.grip_rotation.allFinite(), "grip rotation must be finite");
  require(!o.left_frame.empty() && !o.right_frame.empty() && o.left_frame != o.right_frame,
          "the two frame names must be distinct and not empty");

  TargetMotion m;
  m.frames = {o.left_frame, o.right_frame};
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double sigma_r = o.noise_rot_deg * std::numbers::pi / 180.0;
  const auto samples = static_cast<std::size_t>(std::floor(o.duration * o.rate + 1e-9)) + 1;
  m.t.reserve(samples);
  m.poses.reserve(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) / o.rate;
    std::vector<FramePose> row;
    for (int side : {+1, -1}) {
      FramePose pose = valve_hand_pose(o, side, t);
      const Eigen::Vector3d dp(unit(rng), unit(rng), unit(rng));
      const Eigen::Vector3d dr(unit(rng), unit(rng), unit(rng));
      pose.p += o.noise_pos * dp;
      pose.q = (detail::quaternion_exp(sigma_r * dr) * pose.q).normalized();
      row.push_back(pose);
    }
    for (const FramePose& pose : row)
      require(pose.p.cwiseAbs().maxCoeff() <= TargetCsvOptions{}.max_position,
              "center, radius and noise put a hand beyond the positions a target CSV may hold");
    m.t.push_back(t);
    m.poses.push_back(std::move(row));
  }
  return m;
}

}  // namespace predik
