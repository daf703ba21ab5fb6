// The synthetic upper-body motion-capture clip: the properties of real capture
// that it promises (segment lengths, rate, noise, speed, reach, wrist twist),
// measured on the generated clip and on the shipped one.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "predik/io/bvh.hpp"
#include "predik/retarget/human_clip.hpp"

using namespace predik;

namespace {

struct ArmStats {
  double reach_max = 0;    // |wrist - shoulder| / bone length
  double fraction_95 = 0;  // frames at >= 0.95 of the length
  double speed_peak = 0;   // m/s, wrist relative to the shoulder, chest frame
  double twist_peak = 0;   // deg, largest wrist rotation (chest frame) over two frames
};

Eigen::Vector3d chest_vector(const BvhMotion& m, const std::vector<BvhPose>& pose, const std::string& from,
                             const std::string& to) {
  const Eigen::Matrix3d& Rc = pose[m.joint_index("Chest")].R;
  return Rc.transpose() * (pose[m.joint_index(to)].p - pose[m.joint_index(from)].p);
}

ArmStats arm_stats(const BvhMotion& m, const std::string& side) {
  ArmStats s;
  const std::size_t elbow = m.joint_index(side + "Elbow"), wrist = m.joint_index(side + "Wrist");
  const double length = m.joints[elbow].offset.norm() + m.joints[wrist].offset.norm();
  std::vector<Eigen::Vector3d> d;
  std::vector<Eigen::Matrix3d> Q;
  for (std::size_t k = 0; k < m.frame_count(); ++k) {
    const auto pose = bvh_forward_kinematics(m, k);
    d.push_back(chest_vector(m, pose, side + "Shoulder", side + "Wrist"));
    Q.push_back(pose[m.joint_index("Chest")].R.transpose() * pose[wrist].R);
  }
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double r = d[k].norm() / length;
    s.reach_max = std::max(s.reach_max, r);
    if (r >= 0.95) s.fraction_95 += 1.0 / static_cast<double>(d.size());
    if (k >= 1) s.speed_peak = std::max(s.speed_peak, (d[k] - d[k - 1]).norm() / m.frame_time);
    if (k >= 2) {
      const double c = std::clamp(((Q[k] * Q[k - 2].transpose()).trace() - 1) / 2, -1.0, 1.0);
      s.twist_peak = std::max(s.twist_peak, std::acos(c) * 180 / M_PI);
    }
  }
  return s;
}

// Checks the promised properties of a clip read in metres.
void check_clip(const BvhMotion& m) {
  CHECK(m.frame_time == doctest::Approx(1.0 / 120).epsilon(1e-6));
  CHECK(m.frame_count() >= 240);
  // Segment lengths of a 1.75 m human (Winter 2009): upper arm 0.186 H, forearm 0.146 H.
  CHECK(m.joints[m.joint_index("RightElbow")].offset.norm() == doctest::Approx(0.186 * 1.75).epsilon(1e-6));
  CHECK(m.joints[m.joint_index("LeftWrist")].offset.norm() == doctest::Approx(0.146 * 1.75).epsilon(1e-6));
  const double width =
      (bvh_rest_pose(m)[m.joint_index("LeftShoulder")].p - bvh_rest_pose(m)[m.joint_index("RightShoulder")].p).norm();
  CAPTURE(width);
  CHECK(width == doctest::Approx(0.259 * 1.75).epsilon(1e-4));  // centimetres with three decimals
  const ArmStats right = arm_stats(m, "Right"), left = arm_stats(m, "Left");
  CAPTURE(right.reach_max);
  CAPTURE(right.fraction_95);
  CAPTURE(left.speed_peak);
  CAPTURE(right.twist_peak);
  // Through the stretched-arm singularity, slightly beyond the bones' length (stretch).
  CHECK(right.reach_max >= 1.0);
  CHECK(right.reach_max <= 1.012);
  // 15-35 % of all hand samples at >= 0.95 of the reach.
  const double fraction = 0.5 * (right.fraction_95 + left.fraction_95);
  CAPTURE(fraction);
  CHECK(fraction >= 0.15);
  CHECK(fraction <= 0.35);
  // A fast hand: about 4 m/s.
  CHECK(left.speed_peak >= 3.5);
  CHECK(left.speed_peak <= 4.6);
  // A wrist twist of 40-65 deg within two frames.
  CHECK(right.twist_peak >= 40);
  CHECK(right.twist_peak <= 65);
  CHECK(left.twist_peak < 10);
}

}  // namespace

TEST_CASE("human clip: the generated clip has the properties of fast, clean capture") {
  const BvhMotion cm = human_upper_body_clip();
  std::ostringstream text;
  write_bvh(text, cm, 1.0, 3);  // as shipped: centimetres, three decimals
  const BvhMotion m = parse_bvh(text.str(), "clip.bvh", BvhOptions{0.01});
  check_clip(m);

  // Noise: 0.1-0.3 mm RMS on the hand relative to the shoulder, against the noiseless clip.
  HumanClipOptions clean;
  clean.noise_deg = 0;
  clean.noise_pos = 0;
  BvhMotion c = human_upper_body_clip(clean);
  c.frames *= 1.0;
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < m.frame_count(); ++k) {
    const auto noisy = bvh_forward_kinematics(m, k);
    const auto exact = bvh_forward_kinematics(c, k);
    for (const char* side : {"Right", "Left"}) {
      const Eigen::Vector3d a = chest_vector(m, noisy, std::string(side) + "Shoulder", std::string(side) + "Wrist");
      const Eigen::Vector3d b =
          0.01 * chest_vector(c, exact, std::string(side) + "Shoulder", std::string(side) + "Wrist");
      sum += (a - b).squaredNorm();
      ++count;
    }
  }
  const double rms_mm = 1e3 * std::sqrt(sum / static_cast<double>(count));
  CAPTURE(rms_mm);
  CHECK(rms_mm >= 0.1);
  CHECK(rms_mm <= 0.3);

  // Seeded: the same seed gives the same clip, another seed another noise.
  HumanClipOptions other;
  other.seed = 2;
  CHECK((human_upper_body_clip().frames - cm.frames).cwiseAbs().maxCoeff() == 0.0);
  CHECK((human_upper_body_clip(other).frames - cm.frames).cwiseAbs().maxCoeff() > 0.0);
}

TEST_CASE("human clip: the shipped clip has the same properties") {
  const BvhMotion m = read_bvh(std::string(PREDIK_SOURCE_DIR) + "/data/motions/upper_body_reach.bvh", BvhOptions{0.01});
  check_clip(m);
}
