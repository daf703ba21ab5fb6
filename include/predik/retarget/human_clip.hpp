#pragma once
/// \file
/// A seeded synthetic motion-capture clip of a human upper body, as BVH, with
/// the properties of clean, solved optical capture of fast arm motion:
///
/// - skeleton: Hips (root, 6 channels), Spine, Chest, Neck, Head end site, and
///   per side Collar, Shoulder (the upper arm's root), Elbow and Wrist (6
///   channels each: solved skeletons often let bones stretch slightly) and a
///   hand end site; Y up, facing +Z, left = +X; the rest pose (all channels
///   zero) stands with the arms hanging; lengths in centimetres;
/// - segment lengths as fractions of body height H (Winter, *Biomechanics and
///   Motor Control of Human Movement*, 4th ed., 2009, Fig. 4.1, after Drillis
///   and Contini): hip (greater trochanter) 0.530 H, shoulder 0.818 H, chin
///   0.870 H, biacromial width 0.259 H, upper arm 0.186 H, forearm 0.146 H,
///   hand 0.108 H;
/// - motion (at `rate`, 120 Hz by default): the right arm reaches forward to
///   a fully stretched arm (bones stretched by up to `stretch`, so the wrist
///   reaches 1 + stretch of the arm's length), holds it while the wrist twists
///   by `twist_deg` within `twist_frames` frames and back, and returns; the
///   left arm swings from the side to forward-up and back with a peak hand
///   speed of about `peak_speed`; a slow torso sway under both;
/// - noise: N(0, noise_deg) on every rotation channel and N(0, noise_pos) on
///   the root position, which gives 0.1-0.3 mm of wrist position noise.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/io/bvh.hpp"

namespace predik {

struct HumanClipOptions {
  double height = 1.75;     ///< body height H (m)
  double rate = 120.0;      ///< frames per second
  double duration = 3.0;    ///< s
  double peak_speed = 4.5;  ///< nominal peak speed of the left hand's swing (m/s; about 4.1 measured)
  double twist_deg = 55.0;  ///< right wrist twist about the forearm axis
  int twist_frames = 2;     ///< frames over which the twist happens
  double stretch = 0.01;    ///< relative bone stretch at full reach
  double noise_deg = 0.01;  ///< std of every rotation channel (deg)
  double noise_pos = 1e-4;  ///< std of the root position (m)
  std::uint64_t seed = 1;
};

namespace detail {

/// 0 -> 1 with zero velocity and acceleration at both ends (quintic).
inline double smooth_step(double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * x * (10 - 15 * x + 6 * x * x);
}

/// Euler angles (degrees) of R for the rotation channels of `joint`, in their
/// listed order, chosen among the two solutions and the 360-degree wraps as
/// the one nearest `previous` (continuous channels).
inline Eigen::Vector3d euler_near(const Eigen::Matrix3d& R, const BvhJoint& joint, const Eigen::Vector3d& previous) {
  int axes[3], n = 0;
  for (BvhChannel c : joint.channels)
    if (is_rotation(c)) axes[n++] = channel_axis(c);
  const Eigen::Vector3d e = R.eulerAngles(axes[0], axes[1], axes[2]) * 180.0 / std::numbers::pi;
  const Eigen::Vector3d alt(e[0] + 180.0, 180.0 - e[1], e[2] + 180.0);  // the other solution (distinct axes)
  const auto unwrap = [&](Eigen::Vector3d a) {
    for (int i = 0; i < 3; ++i) a[i] -= 360.0 * std::round((a[i] - previous[i]) / 360.0);
    return a;
  };
  const Eigen::Vector3d a = unwrap(e), b = unwrap(alt);
  return (a - previous).squaredNorm() <= (b - previous).squaredNorm() ? a : b;
}

inline Eigen::Matrix3d rot_deg(int axis, double deg) {
  return Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

}  // namespace detail

/// The skeleton (HIERARCHY) of the clip, in centimetres, without frames.
inline BvhMotion human_upper_body_skeleton(double height = 1.75) {
  const double H = 100.0 * height;  // cm
  using C = BvhChannel;
  const std::vector<C> root = {C::x_position, C::y_position, C::z_position,
                               C::z_rotation, C::x_rotation, C::y_rotation};
  const std::vector<C> zxy = {C::z_rotation, C::x_rotation, C::y_rotation};
  const std::vector<C> six = {C::x_position, C::y_position, C::z_position, C::z_rotation, C::y_rotation, C::x_rotation};
  BvhMotion m;
  const auto add = [&](const std::string& name, int parent, Eigen::Vector3d offset, std::vector<C> channels) {
    BvhJoint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.end_site = channels.empty() && name.ends_with("_end");
    j.channels = std::move(channels);
    j.first_channel = m.channel_count;
    m.channel_count += j.channels.size();
    m.joints.push_back(j);
    return static_cast<int>(m.joints.size() - 1);
  };
  const int hips = add("Hips", -1, Eigen::Vector3d::Zero(), root);
  const int spine = add("Spine", hips, Eigen::Vector3d(0, 0.096 * H, 0), zxy);
  const int chest = add("Chest", spine, Eigen::Vector3d(0, 0.096 * H, 0), zxy);
  const int neck = add("Neck", chest, Eigen::Vector3d(0, 0.148 * H, 0), zxy);
  add("Neck_end", neck, Eigen::Vector3d(0, 0.130 * H, 0), {});
  for (const double side : {-1.0, 1.0}) {  // right (-X), then left (+X)
    const std::string s = side < 0 ? "Right" : "Left";
    const int collar = add(s + "Collar", chest, Eigen::Vector3d(side * 0.030 * H, 0.080 * H, 0), zxy);
    const int shoulder = add(s + "Shoulder", collar, Eigen::Vector3d(side * 0.0995 * H, 0.016 * H, 0), zxy);
    const int elbow = add(s + "Elbow", shoulder, Eigen::Vector3d(0, -0.186 * H, 0), six);
    const int wrist = add(s + "Wrist", elbow, Eigen::Vector3d(0, -0.146 * H, 0), six);
    add(s + "Wrist_end", wrist, Eigen::Vector3d(0, -0.108 * H, 0), {});
  }
  return m;
}

/// The clip (see the file comment); lengths in centimetres (read it with
/// BvhOptions{0.01} for metres).
inline BvhMotion human_upper_body_clip(const HumanClipOptions& o = {}) {
  BvhMotion m = human_upper_body_skeleton(o.height);
  m.frame_time = 1.0 / o.rate;
  const auto frames = static_cast<Eigen::Index>(std::llround(o.duration * o.rate)) + 1;
  m.frames = Eigen::MatrixXd::Zero(frames, static_cast<Eigen::Index>(m.channel_count));
  const double H = 100.0 * o.height;
  const double T = o.duration;
  using detail::rot_deg;
  using detail::smooth_step;

  // Left swing: from hanging (0 deg) to 130 deg of flexion about the
  // shoulder's X axis, combined with 30 deg abduction, and back; the swing
  // time follows from the peak speed (quintic: peak = 1.875 x mean).
  // (radius: the hand's distance from the shoulder at the swing's mean elbow flexion of 55 deg).
  const double swing_deg = 130.0, a = 0.186 * H / 100.0, b = 0.146 * H / 100.0;
  const double radius = std::sqrt(a * a + b * b + 2 * a * b * std::cos(55.0 * std::numbers::pi / 180.0));
  const double swing_time = 1.875 * radius * swing_deg * std::numbers::pi / 180.0 / o.peak_speed;
  const double swing0 = 0.35 * T, swing1 = 0.65 * T;

  std::vector<Eigen::Vector3d> previous(m.joints.size(), Eigen::Vector3d::Zero());
  const auto set_rotation = [&](Eigen::Index k, std::size_t j, const Eigen::Matrix3d& R) {
    const BvhJoint& joint = m.joints[j];
    const Eigen::Vector3d e = detail::euler_near(R, joint, previous[j]);
    previous[j] = e;
    int n = 0;
    for (std::size_t i = 0; i < joint.channels.size(); ++i)
      if (is_rotation(joint.channels[i])) m.frames(k, static_cast<Eigen::Index>(joint.first_channel + i)) = e[n++];
  };
  const auto set_position = [&](Eigen::Index k, std::size_t j, const Eigen::Vector3d& p) {
    const BvhJoint& joint = m.joints[j];
    for (std::size_t i = 0; i < joint.channels.size(); ++i)
      if (!is_rotation(joint.channels[i]))
        m.frames(k, static_cast<Eigen::Index>(joint.first_channel + i)) = p[channel_axis(joint.channels[i])];
  };
  const std::size_t hips = m.joint_index("Hips"), spine = m.joint_index("Spine"), chest = m.joint_index("Chest");
  const std::size_t r_collar = m.joint_index("RightCollar"), r_shoulder = m.joint_index("RightShoulder");
  const std::size_t r_elbow = m.joint_index("RightElbow"), r_wrist = m.joint_index("RightWrist");
  const std::size_t l_collar = m.joint_index("LeftCollar"), l_shoulder = m.joint_index("LeftShoulder");
  const std::size_t l_elbow = m.joint_index("LeftElbow"), l_wrist = m.joint_index("LeftWrist");
  const double upper = 0.186 * H, fore = 0.146 * H;

  for (Eigen::Index k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / o.rate;
    // Torso: hips at their height, a slow sway; spine and chest bend a little.
    set_position(k, hips, Eigen::Vector3d(1.0 * std::sin(1.3 * t), 0.530 * H + 0.5 * std::sin(2.1 * t), 0));
    set_rotation(k, hips, rot_deg(1, 6.0 * std::sin(0.9 * t)));
    set_rotation(k, spine, rot_deg(0, 4.0 * std::sin(1.1 * t)) * rot_deg(2, 2.0 * std::sin(0.7 * t)));
    set_rotation(k, chest, rot_deg(0, 3.0 * std::sin(1.7 * t)));

    // Right arm: reach forward (flexion 90 deg about -X turns the hanging arm
    // to +Z), the elbow straightening from 35 deg to 0, then back.
    const double reach = smooth_step((t - 0.05 * T) / (0.25 * T)) * (1 - smooth_step((t - 0.62 * T) / (0.25 * T)));
    const double full = smooth_step((t - 0.22 * T) / (0.08 * T)) * (1 - smooth_step((t - 0.55 * T) / (0.08 * T)));
    const double flex = 90.0 * reach, elbow_flex = 65.0 * (1 - full);
    set_rotation(k, r_collar, rot_deg(0, -4.0 * reach));  // the shoulder comes forward as one reaches
    set_rotation(k, r_shoulder, rot_deg(0, -flex) * rot_deg(2, -8.0 * (1 - reach)));
    set_rotation(k, r_elbow, rot_deg(0, -elbow_flex));
    set_position(k, r_elbow, Eigen::Vector3d(0, -o.stretch * upper * full, 0));
    // Wrist twist about the forearm axis (local Y): out and back while stretched.
    const double tw0 = 0.38 * T * o.rate, tw1 = 0.48 * T * o.rate, kk = static_cast<double>(k);
    const double twist =
        o.twist_deg * (smooth_step((kk - tw0) / o.twist_frames) - smooth_step((kk - tw1) / o.twist_frames));
    set_rotation(k, r_wrist, rot_deg(1, twist) * rot_deg(0, 10.0 * reach));
    set_position(k, r_wrist, Eigen::Vector3d(0, -o.stretch * fore * full, 0));

    // Left arm: the fast swing, forward-up and out.
    const double s = smooth_step((t - swing0) / swing_time) * (1 - smooth_step((t - swing1) / swing_time));
    set_rotation(k, l_collar, rot_deg(2, 5.0 * s));
    set_rotation(k, l_shoulder, rot_deg(0, -swing_deg * s) * rot_deg(2, 30.0 * s + 8.0 * (1 - s)));
    set_rotation(k, l_elbow, rot_deg(0, -(70.0 - 30.0 * s)));
    set_position(k, l_elbow, Eigen::Vector3d::Zero());
    set_rotation(k, l_wrist, rot_deg(1, -20.0 * s));
    set_position(k, l_wrist, Eigen::Vector3d::Zero());
    // Neck: keep the head looking ahead.
    set_rotation(k, m.joint_index("Neck"), rot_deg(0, -3.0 * std::sin(1.7 * t)));
  }

  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> angle_noise(0.0, o.noise_deg), root_noise(0.0, 100.0 * o.noise_pos);
  for (const BvhJoint& joint : m.joints)
    for (std::size_t i = 0; i < joint.channels.size(); ++i) {
      const auto c = static_cast<Eigen::Index>(joint.first_channel + i);
      const bool rotation = is_rotation(joint.channels[i]);
      if (!rotation && joint.parent >= 0) continue;  // bone stretch: no noise of its own
      for (Eigen::Index k = 0; k < frames; ++k) m.frames(k, c) += rotation ? angle_noise(rng) : root_noise(rng);
    }
  return m;
}

}  // namespace predik
