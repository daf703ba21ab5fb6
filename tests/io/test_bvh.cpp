// BVH reader, writer and the skeleton's forward kinematics.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "predik/io/bvh.hpp"

using namespace predik;

namespace {

const std::string data_dir = std::string(PREDIK_SOURCE_DIR) + "/tests/io/data/";

// Reads a file of tests/io/data; returns the exception message, or "" if none was thrown.
std::string read_error(const std::string& name) {
  try {
    (void)read_bvh(data_dir + name);
  } catch (const BvhError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Elementary rotations written out (independent of the reader's Eigen::AngleAxis).
Eigen::Matrix3d rot(int axis, double deg) {
  const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  if (axis == 0)
    R << 1, 0, 0, 0, c, -s, 0, s, c;
  else if (axis == 1)
    R << c, 0, s, 0, 1, 0, -s, 0, c;
  else
    R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

}  // namespace

TEST_CASE("bvh: hierarchy, channels and forward kinematics of a small skeleton, by hand") {
  const BvhMotion m = read_bvh(data_dir + "good_small.bvh");
  REQUIRE(m.joint_count() == 3);
  CHECK(m.joints[0].name == "Hips");
  CHECK(m.joints[1].name == "Arm");
  CHECK(m.joints[2].name == "Arm_end");
  CHECK(m.joints[2].end_site);
  CHECK(m.joints[1].parent == 0);
  CHECK(m.joints[2].parent == 1);
  CHECK(m.channel_count == 9);
  CHECK(m.joints[1].first_channel == 6);
  CHECK(m.frame_count() == 2);
  CHECK(m.frame_time == doctest::Approx(0.0083333333));

  // Frame 0: root at (1,2,3) turned 90 deg about Z; arm turned 90 deg about its X.
  // Arm origin: (1,2,3) + Rz(90) (0,10,0) = (-9,2,3); end: + Rz(90) Rx(90) (5,0,0) = + (0,5,0).
  const auto pose = bvh_forward_kinematics(m, 0);
  CHECK((pose[0].p - Eigen::Vector3d(1, 2, 3)).norm() < 1e-12);
  CHECK((pose[1].p - Eigen::Vector3d(-9, 2, 3)).norm() < 1e-12);
  CHECK((pose[2].p - Eigen::Vector3d(-9, 7, 3)).norm() < 1e-12);
  Eigen::Matrix3d arm;  // Rz(90) Rx(90): columns are the images of x, y, z
  arm << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  CHECK((pose[1].R - arm).norm() < 1e-12);
  CHECK((pose[2].R - arm).norm() < 1e-12);

  // Frame 1 (all zero) is the rest pose: offsets only.
  const auto rest = bvh_forward_kinematics(m, 1);
  CHECK((rest[2].p - Eigen::Vector3d(5, 10, 0)).norm() < 1e-12);
  const auto rest2 = bvh_rest_pose(m);
  CHECK((rest2[2].p - rest[2].p).norm() < 1e-15);
  CHECK_THROWS_AS((void)bvh_forward_kinematics(m, 2), std::out_of_range);

  // Units: scale 0.01 (centimetres to metres) scales offsets and positions, not angles.
  const BvhMotion cm = read_bvh(data_dir + "good_small.bvh", BvhOptions{0.01});
  const auto pose_m = bvh_forward_kinematics(cm, 0);
  for (std::size_t j = 0; j < 3; ++j) {
    CHECK((pose_m[j].p - 0.01 * pose[j].p).norm() < 1e-14);
    CHECK((pose_m[j].R - pose[j].R).norm() < 1e-14);
  }
}

TEST_CASE("bvh: every order of rotation channels composes as listed, position channels anywhere") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-170.0, 170.0), length(-50.0, 50.0);
  const std::array<const char*, 3> rot_names = {"Xrotation", "Yrotation", "Zrotation"};
  const std::array<const char*, 3> pos_names = {"Xposition", "Yposition", "Zposition"};
  std::array<int, 3> order = {0, 1, 2};
  int permutations = 0;
  do {
    for (int layout = 0; layout < 3; ++layout) {  // 3 channels; 6 with positions first; 6 interleaved
      CAPTURE(order[0]);
      CAPTURE(order[1]);
      CAPTURE(order[2]);
      CAPTURE(layout);
      const double a[3] = {angle(rng), angle(rng), angle(rng)};  // per listed rotation channel
      const double t[3] = {length(rng), length(rng), length(rng)};
      const double off[3] = {length(rng), length(rng), length(rng)};
      std::ostringstream text, row;
      text.precision(17);
      row.precision(17);
      text << "HIERARCHY\nROOT Base\n{\n OFFSET 0 0 0\n CHANNELS 0\n JOINT J\n {\n  OFFSET " << off[0] << ' ' << off[1]
           << ' ' << off[2] << "\n  CHANNELS " << (layout == 0 ? 3 : 6);
      if (layout == 1)
        for (int i = 0; i < 3; ++i) text << ' ' << pos_names[static_cast<std::size_t>(i)], row << t[i] << ' ';
      for (int i = 0; i < 3; ++i) {
        text << ' ' << rot_names[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
        row << a[i] << ' ';
        if (layout == 2) {  // a position channel after each rotation, in reverse axis order
          text << ' ' << pos_names[static_cast<std::size_t>(2 - i)];
          row << t[2 - i] << ' ';
        }
      }
      text << "\n  End Site\n  {\n   OFFSET 1 2 3\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n"
           << row.str() << "\n";
      const BvhMotion m = parse_bvh(text.str(), "perm.bvh");
      const auto pose = bvh_forward_kinematics(m, 0);
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      for (int i = 0; i < 3; ++i) R = R * rot(order[static_cast<std::size_t>(i)], a[i]);
      Eigen::Vector3d p(off[0], off[1], off[2]);
      if (layout != 0) p += Eigen::Vector3d(t[0], t[1], t[2]);
      CHECK((pose[1].R - R).norm() < 1e-12);
      CHECK((pose[1].p - p).norm() < 1e-10);
      CHECK((pose[2].p - (p + R * Eigen::Vector3d(1, 2, 3))).norm() < 1e-10);
    }
    ++permutations;
  } while (std::next_permutation(order.begin(), order.end()));
  CHECK(permutations == 6);
}

TEST_CASE("bvh: write then read gives the same motion") {
  BvhMotion m = read_bvh(data_dir + "good_small.bvh", BvhOptions{0.01});
  m.frames(0, 4) = 12.345678;
  std::ostringstream out;
  write_bvh(out, m, 0.01, 8);
  const BvhMotion back = parse_bvh(out.str(), "roundtrip.bvh", BvhOptions{0.01});
  REQUIRE(back.joint_count() == m.joint_count());
  for (std::size_t j = 0; j < m.joint_count(); ++j) {
    CHECK(back.joints[j].name == m.joints[j].name);
    CHECK(back.joints[j].parent == m.joints[j].parent);
    CHECK(back.joints[j].channels == m.joints[j].channels);
    CHECK((back.joints[j].offset - m.joints[j].offset).norm() < 1e-12);
  }
  CHECK(back.frame_time == doctest::Approx(m.frame_time).epsilon(1e-9));
  CHECK((back.frames - m.frames).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("bvh: malformed files give one error naming file, line and token") {
  struct Case {
    const char* file;
    const char* line;
    const char* part;
  };
  const Case cases[] = {
      {"unbalanced_open.bvh", ":11:", "'MOTION' inside joint 'Hips'"},
      {"unbalanced_close.bvh", ":7:", "unbalanced '}'"},
      {"channel_mismatch.bvh", ":16:", "frame 2 has 8 values, the HIERARCHY declares 9 channels"},
      {"non_numeric.bvh", ":11:", "cannot parse 'abc' as a finite number (frame 2, channel 'Hips.Xrotation')"},
      {"zero_frame_time.bvh", ":9:", "'Frame Time:' must be positive and at most 1e6 (seconds per frame), found '0'"},
      {"negative_frame_time.bvh", ":9:", "found '-0.01'"},
      {"duplicate_joint.bvh", ":11:", "joint name 'Arm' is used twice (first on line 6)"},
      {"truncated_rows.bvh", ":11:", "truncated file: 'Frames: 4' declared but only 2 motion rows found"},
      {"truncated_hierarchy.bvh", ":8:", "unexpected end of file"},
      {"bad_channel.bvh", ":5:", "unknown channel 'Wrotation' of joint 'Hips'"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.file);
    const std::string msg = read_error(c.file);
    CAPTURE(msg);
    CHECK(contains(msg, data_dir + c.file + c.line));
    CHECK(contains(msg, c.part));
    CHECK(msg.find('\n') == std::string::npos);
  }
  CHECK(contains(read_error("truncated_hierarchy.bvh"), "joint 'Arm' opened on line 6 is not closed"));
  CHECK(contains(read_error("no_such_file.bvh"), "cannot open BVH file"));
  CHECK(read_error("good_small.bvh").empty());
  // More rows than declared, a non-finite value, a bad frame count.
  const std::string head = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n}\nMOTION\n";
  const auto error_of = [](const std::string& text) {
    try {
      (void)parse_bvh(text, "inline.bvh");
    } catch (const BvhError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(contains(error_of(head + "Frames: 1\nFrame Time: 0.1\n0\n1\n"), "inline.bvh:11: more motion rows"));
  CHECK(contains(error_of(head + "Frames: 1\nFrame Time: 0.1\nnan\n"), "inline.bvh:10: cannot parse 'nan'"));
  CHECK(contains(error_of(head + "Frames: 1.5\nFrame Time: 0.1\n0\n"), "inline.bvh:8: 'Frames:' needs"));
  CHECK(contains(error_of(head + "Frames: 1\nFrame Time: x\n0\n"), "inline.bvh:9: 'Frame Time:' needs a number"));
  CHECK(contains(error_of("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 7\n}\n"), "inline.bvh:5: channel count"));
  // Magnitudes beyond 1e6 (the forward kinematics would overflow or lose every digit).
  CHECK(contains(error_of(head + "Frames: 1\nFrame Time: 0.1\n1e300\n"),
                 "inline.bvh:10: value '1e300' (frame 1, channel 'A.Zrotation') is beyond 1e6"));
  CHECK(contains(error_of("HIERARCHY\nROOT A\n{\nOFFSET 0 1e200 0\nCHANNELS 1 Zrotation\n}\n"),
                 "inline.bvh:4: value '1e200'"));
  CHECK(contains(error_of(head + "Frames: 1\nFrame Time: 1e9\n0\n"), "inline.bvh:9: 'Frame Time:' must be positive"));
  CHECK(error_of(head + "Frames: 1\nFrame Time: 0.1\n-1e6\n").empty());
  CHECK(error_of(head + "Frames: 0\nFrame Time: 0.1\n").empty());
}
