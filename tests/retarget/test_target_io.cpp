// Target-motion CSV reader/writer, resampling, and the valve-demo generator.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "predik/retarget/plots.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/target_csv.hpp"
#include "predik/retarget/valve_demo.hpp"

using namespace predik;

std::string retarget_second_tu_roundtrip(const predik::TargetMotion& m);  // odr_second_tu.cpp

namespace {

// Parses `text`; returns the exception message, or "" if none was thrown.
std::string parse_error(const std::string& text, std::ostream* warnings = nullptr) {
  std::istringstream in(text);
  try {
    (void)parse_target_csv(in, "src.csv", warnings);
  } catch (const TargetCsvError& e) {
    return e.what();
  }
  return "";
}

const std::string header1 = "t,h.px,h.py,h.pz,h.qw,h.qx,h.qy,h.qz\n";

Eigen::Quaterniond random_quaternion(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

double rotation_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return detail::quaternion_log(a * b.conjugate()).norm();
}

}  // namespace

TEST_CASE("target CSV: a written motion reads back identically") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    TargetMotion m;
    const int frames = 1 + trial % 3;
    for (int f = 0; f < frames; ++f) m.frames.push_back("frame_" + std::to_string(f));
    double t = u(rng);
    for (int k = 0; k < 30; ++k) {
      t += 0.001 + 0.05 * (u(rng) + 1.0);
      m.t.push_back(t);
      std::vector<FramePose> row(frames);
      for (auto& pose : row) {
        pose.p = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 1e3;
        pose.q = random_quaternion(rng);
      }
      m.poses.push_back(row);
    }
    std::stringstream io;
    write_target_csv(io, m);
    std::ostringstream warnings;
    const TargetMotion back = parse_target_csv(io, "roundtrip", &warnings);
    CHECK(warnings.str().empty());
    REQUIRE(back.frames == m.frames);
    REQUIRE(back.t.size() == m.t.size());
    for (std::size_t k = 0; k < m.t.size(); ++k) {
      CHECK(back.t[k] == m.t[k]);
      for (int f = 0; f < frames; ++f) {
        CHECK(back.poses[k][f].p == m.poses[k][f].p);
        CHECK((back.poses[k][f].q.coeffs() - m.poses[k][f].q.coeffs()).norm() < 1e-15);
      }
    }
  }
}

TEST_CASE("target CSV: spaces, comments, blank lines, CRLF and a leading '+' are accepted") {
  const std::string text =
      "# a comment before the header\n"
      "t, a.px ,a.py,a.pz,a.qw,a.qx,a.qy,a.qz\r\n"
      "\n"
      "0, 1, 2, 3, 1, 0, 0, 0\r\n"
      "# a comment between rows\n"
      "+0.5,1e-3,-2,3.5,0,1,0,0\n";
  std::istringstream in(text);
  const TargetMotion m = parse_target_csv(in, "ok.csv", nullptr);
  REQUIRE(m.frames.size() == 1);
  CHECK(m.frames[0] == "a");
  REQUIRE(m.t.size() == 2);
  CHECK(m.t[1] == 0.5);
  CHECK(m.poses[1][0].p.x() == 1e-3);
  CHECK(m.poses[1][0].q.x() == 1.0);
  CHECK(m.frame_index("a") == 0);
  CHECK_THROWS_WITH_AS(m.frame_index("b"), doctest::Contains("'b'"), TargetCsvError);
}

TEST_CASE("target CSV: every malformed input is rejected with file, line and column") {
  SUBCASE("no header at all") {
    CHECK(parse_error("") == "src.csv: no header line (expected 't,FRAME.px,...')");
    CHECK(parse_error("# only a comment\n\n").find("no header") != std::string::npos);
  }
  SUBCASE("first header column is not t") {
    CHECK(parse_error("time,h.px,h.py,h.pz,h.qw,h.qx,h.qy,h.qz\n0,0,0,0,1,0,0,0\n1,0,0,0,1,0,0,0\n") ==
          "src.csv:1: header column 1 is 'time', expected 't'");
  }
  SUBCASE("wrong number of header columns") {
    const std::string e = parse_error("t,h.px,h.py,h.pz,h.qw,h.qx,h.qy\n");
    CHECK(e.find("src.csv:1: header has 7 columns") == 0);
    CHECK(parse_error("t\n").find("src.csv:1: header has 1 columns") == 0);
  }
  SUBCASE("header groups out of order or misnamed") {
    CHECK(parse_error("t,h.px,h.py,h.pz,h.qx,h.qw,h.qy,h.qz\n") ==
          "src.csv:1: header column 5 is 'h.qx', expected 'h.qw'");
    CHECK(parse_error("t,h.px,h.py,h.pz,h.qw,h.qx,h.qy,g.qz\n") ==
          "src.csv:1: header column 8 is 'g.qz', expected 'h.qz'");
    CHECK(parse_error("t,hpx,h.py,h.pz,h.qw,h.qx,h.qy,h.qz\n") ==
          "src.csv:1: header column 2 is 'hpx', expected 'FRAME.px'");
    // a comment line before the header shifts the line number
    CHECK(parse_error("# c\nt,h.x,h.py,h.pz,h.qw,h.qx,h.qy,h.qz\n") ==
          "src.csv:2: header column 2 is 'h.x', expected 'FRAME.px'");
  }
  SUBCASE("the same frame twice") {
    CHECK(parse_error("t,h.px,h.py,h.pz,h.qw,h.qx,h.qy,h.qz,h.px,h.py,h.pz,h.qw,h.qx,h.qy,h.qz\n") ==
          "src.csv:1: frame 'h' appears twice in the header");
  }
  SUBCASE("a field that is not a number") {
    CHECK(parse_error(header1 + "0,0,0,0,1,0,0,0\n1,0,abc,0,1,0,0,0\n") ==
          "src.csv:3: column 3 ('h.py'): cannot parse 'abc' as a number");
    CHECK(parse_error(header1 + "0,0,0,0,1,0,0,0\n1,0,1.5x,0,1,0,0,0\n") ==
          "src.csv:3: column 3 ('h.py'): cannot parse '1.5x' as a number");
    CHECK(parse_error(header1 + "0,0,0,,1,0,0,0\n") == "src.csv:2: column 4 ('h.pz'): empty field");
    CHECK(parse_error(header1 + "x0,0,0,0,1,0,0,0\n") == "src.csv:2: column 1 ('t'): cannot parse 'x0' as a number");
  }
  SUBCASE("NaN and infinity") {
    CHECK(parse_error(header1 + "0,0,0,0,1,0,0,0\n1,0,0,nan,1,0,0,0\n") ==
          "src.csv:3: column 4 ('h.pz'): value 'nan' is not finite");
    CHECK(parse_error(header1 + "0,0,0,0,1,0,0,0\n1,0,0,0,1,0,-inf,0\n") ==
          "src.csv:3: column 7 ('h.qy'): value '-inf' is not finite");
    CHECK(parse_error(header1 + "0,1e999,0,0,1,0,0,0\n").find("src.csv:2: column 2 ('h.px'): value '1e999'") == 0);
  }
  SUBCASE("wrong number of fields in a row") {
    CHECK(parse_error(header1 + "0,0,0,0,1,0,0\n") == "src.csv:2: expected 8 fields (as the header), found 7");
    CHECK(parse_error(header1 + "0,0,0,0,1,0,0,0,9\n") == "src.csv:2: expected 8 fields (as the header), found 9");
  }
  SUBCASE("times that do not increase") {
    CHECK(parse_error(header1 + "0,0,0,0,1,0,0,0\n\n0.5,0,0,0,1,0,0,0\n0.5,0,0,0,1,0,0,0\n") ==
          "src.csv:5: time 0.5 is not greater than the previous time 0.5 (line 4); "
          "times must increase strictly");
    CHECK(parse_error(header1 + "1,0,0,0,1,0,0,0\n0.25,0,0,0,1,0,0,0\n").find("src.csv:3: time 0.25") == 0);
  }
  SUBCASE("a quaternion of near-zero norm") {
    CHECK(parse_error(header1 + "0,0,0,0,0,0,0,0\n") ==
          "src.csv:2: frame 'h': quaternion norm 0 is near zero (columns 5-8)");
    CHECK(parse_error("t,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,b.px,b.py,b.pz,b.qw,b.qx,b.qy,b.qz\n"
                      "0,0,0,0,1,0,0,0,0,0,0,1e-9,0,0,0\n")
              .find("src.csv:2: frame 'b': quaternion norm 1e-09 is near zero (columns 12-15)") == 0);
  }
  SUBCASE("fewer than two samples") {
    CHECK(parse_error(header1) == "src.csv: 0 sample(s); at least 2 are needed");
    CHECK(parse_error(header1 + "0,0,0,0,1,0,0,0\n") == "src.csv: 1 sample(s); at least 2 are needed");
  }
  SUBCASE("a file that does not exist") {
    CHECK_THROWS_WITH_AS(read_target_csv("/nonexistent/dir/x.csv"), "cannot open target CSV '/nonexistent/dir/x.csv'",
                         TargetCsvError);
  }
}

TEST_CASE("target CSV: non-unit quaternions are normalized, with a warning beyond the tolerance") {
  std::ostringstream warnings;
  std::istringstream in(header1 + "0,0,0,0,2,0,0,0\n1,0,0,0,1.0001,0,0,0\n2,0,0,0,0,0.6,0.8,0\n");
  const TargetMotion m = parse_target_csv(in, "w.csv", &warnings);
  CHECK(warnings.str() == "predik: warning: w.csv:2: frame 'h': quaternion norm 2 is not 1; normalized\n");
  for (const auto& row : m.poses) CHECK(std::abs(row[0].q.norm() - 1.0) < 1e-15);
  CHECK(m.poses[0][0].q.w() == 1.0);
  CHECK(m.poses[2][0].q.y() == doctest::Approx(0.8));
}

TEST_CASE("resample: linear positions and constant-rate rotations are reproduced exactly") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const Eigen::Vector3d omega = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Quaterniond q0 = random_quaternion(rng);
    const auto truth_q = [&](double t) { return detail::quaternion_exp(t * omega) * q0; };
    TargetMotion m;
    m.frames = {"f"};
    double t = u(rng);
    for (int k = 0; k < 40; ++k) {  // irregular sampling, segments shorter than 0.1 s
      m.t.push_back(t);
      m.poses.push_back({FramePose{a + b * t, truth_q(t)}});
      t += 0.005 + 0.045 * (u(rng) + 1.0);
    }
    const double dt = 0.004 + 0.01 * (u(rng) + 1.0);
    const ResampledMotion r = resample(m, dt);
    REQUIRE(r.step_count() >= 2);
    CHECK(r.t.front() == m.t.front());
    CHECK(r.t.back() <= m.t.back());
    CHECK(r.t.back() + dt > m.t.back() - 1e-12);
    for (std::size_t k = 0; k < r.step_count(); ++k) {
      CAPTURE(k);
      CHECK(r.t[k] == doctest::Approx(m.t.front() + static_cast<double>(k) * dt).epsilon(1e-14));
      const TargetSample& s = r.samples[k][0];
      CHECK((s.p - (a + b * r.t[k])).norm() < 1e-12);
      CHECK((s.v - b).norm() < 1e-10);
      CHECK(rotation_distance(s.q, truth_q(r.t[k])) < 1e-12);
      CHECK((s.omega - omega).norm() < 1e-9);
    }
  }
}

TEST_CASE("resample: interpolation is exact at the samples and velocities match finite differences") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TargetMotion m;
  m.frames = {"a", "b"};
  double t = 0.0;
  Eigen::Quaterniond qa = random_quaternion(rng), qb = random_quaternion(rng);
  for (int k = 0; k < 50; ++k) {
    m.t.push_back(t);
    // small random steps in orientation, and a sign flip now and then (same rotation)
    qa = (detail::quaternion_exp(0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng))) * qa).normalized();
    qb = (detail::quaternion_exp(0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng))) * qb).normalized();
    Eigen::Quaterniond qb_stored = qb;
    if (k % 7 == 3) qb_stored.coeffs() = -qb_stored.coeffs();
    m.poses.push_back({FramePose{Eigen::Vector3d(u(rng), u(rng), u(rng)), qa},
                       FramePose{Eigen::Vector3d(u(rng), u(rng), u(rng)), qb_stored}});
    t += 0.01 + 0.02 * (u(rng) + 1.0);
  }
  for (std::size_t k = 0; k < m.t.size(); ++k) {
    for (std::size_t f = 0; f < 2; ++f) {
      const TargetSample s = interpolate_target(m, f, m.t[k]);
      CHECK((s.p - m.poses[k][f].p).norm() < 1e-14);
      CHECK(rotation_distance(s.q, m.poses[k][f].q) < 1e-12);
    }
  }
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t i = static_cast<std::size_t>(trial) % (m.t.size() - 1);
    const double s = 0.1 + 0.4 * (u(rng) + 1.0);  // inside the segment, away from its ends
    const double tq = m.t[i] + s * (m.t[i + 1] - m.t[i]);
    const std::size_t f = static_cast<std::size_t>(trial) % 2;
    CAPTURE(trial);
    CAPTURE(tq);
    const TargetSample mid = interpolate_target(m, f, tq);
    const TargetSample lo = interpolate_target(m, f, tq - h);
    const TargetSample hi = interpolate_target(m, f, tq + h);
    const Eigen::Vector3d v_fd = (hi.p - lo.p) / (2 * h);
    const Eigen::Vector3d w_fd = detail::quaternion_log(hi.q * lo.q.conjugate()) / (2 * h);
    CHECK((mid.v - v_fd).norm() < 1e-6 * (1.0 + mid.v.norm()));
    CHECK((mid.omega - w_fd).norm() < 1e-6 * (1.0 + mid.omega.norm()));
    // the shorter arc: per-segment rotation below pi even across a sign flip
    CHECK(mid.omega.norm() * (m.t[i + 1] - m.t[i]) < 0.3 * std::sqrt(3.0) + 1e-9);
  }
  CHECK_THROWS_AS(resample(m, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(resample(m, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(resample(m, std::nan("")), std::invalid_argument);
}

TEST_CASE("valve demo: seeded, reproducible, on the rim, and at rest at both ends") {
  ValveDemoOptions o;
  o.duration = 6.0;
  const TargetMotion a = valve_demo(o);
  const TargetMotion b = valve_demo(o);
  REQUIRE(a.t.size() == 601);
  CHECK(a.frames == std::vector<std::string>{"l_hand", "r_hand"});
  bool all_equal = true;
  for (std::size_t k = 0; k < a.t.size(); ++k)
    for (std::size_t f = 0; f < 2; ++f)
      all_equal =
          all_equal && a.poses[k][f].p == b.poses[k][f].p && a.poses[k][f].q.coeffs() == b.poses[k][f].q.coeffs();
  CHECK(all_equal);
  ValveDemoOptions o2 = o;
  o2.seed = 2;
  const TargetMotion c = valve_demo(o2);
  CHECK(c.poses[10][0].p != a.poses[10][0].p);

  ValveDemoOptions clean = o;
  clean.noise_pos = 0.0;
  clean.noise_rot_deg = 0.0;
  const TargetMotion m = valve_demo(clean);
  double max_theta = 0.0;
  for (std::size_t k = 0; k < m.t.size(); ++k) {
    CAPTURE(k);
    const Eigen::Vector3d l = m.poses[k][0].p, r = m.poses[k][1].p;
    CHECK(((l + r) / 2 - clean.center).norm() < 1e-12);  // diametrically opposite
    CHECK((l - clean.center).norm() == doctest::Approx(clean.radius));
    CHECK(l.x() == doctest::Approx(clean.center.x()));  // in the wheel plane
    const double theta = valve_angle(clean, m.t[k]);
    max_theta = std::max(max_theta, std::abs(theta));
    // left hand at rim angle theta from +y (the robot's left), right hand
    // opposite; both oriented Rx(theta) R_grip
    CHECK(l.y() - clean.center.y() == doctest::Approx(clean.radius * std::cos(theta)));
    CHECK(l.z() - clean.center.z() == doctest::Approx(clean.radius * std::sin(theta)));
    CHECK(l.y() > clean.center.y() + 0.4 * clean.radius);  // |theta| <= 60 deg
    CHECK(r.y() < clean.center.y() - 0.4 * clean.radius);
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                                      clean.grip_rotation);
    CHECK(rotation_distance(m.poses[k][0].q, expected) < 1e-12);
    CHECK(rotation_distance(m.poses[k][1].q, expected) < 1e-12);
  }
  CHECK(max_theta > 0.9 * clean.amplitude_deg * std::numbers::pi / 180);
  CHECK(max_theta <= clean.amplitude_deg * std::numbers::pi / 180 + 1e-12);
  // at rest at both ends: angle and its rate vanish
  const double eps = 1e-4;
  CHECK(std::abs(valve_angle(clean, 0.0)) < 1e-15);
  CHECK(std::abs(valve_angle(clean, clean.duration)) < 1e-12);
  CHECK(std::abs(valve_angle(clean, eps) / eps) < 1e-6);
  CHECK(std::abs(valve_angle(clean, clean.duration - eps) / eps) < 1e-6);

  ValveDemoOptions bad = o;
  bad.rate = 0.0;
  CHECK_THROWS_WITH_AS(valve_demo(bad), doctest::Contains("rate"), std::invalid_argument);
  bad = o;
  bad.right_frame = bad.left_frame;
  CHECK_THROWS_AS(valve_demo(bad), std::invalid_argument);
}

TEST_CASE("valve demo: the noise has the requested standard deviation") {
  for (const auto& noise : {std::tuple{0.003, 1.5, 1ULL}, std::tuple{0.01, 4.0, 99ULL}}) {
    // plain variables, not structured bindings: doctest's CAPTURE takes them into a lambda
    const double sigma_p = std::get<0>(noise), sigma_deg = std::get<1>(noise);
    const unsigned long long seed = std::get<2>(noise);
    CAPTURE(sigma_p);
    CAPTURE(sigma_deg);
    ValveDemoOptions noisy;
    noisy.duration = 30.0;
    noisy.noise_pos = sigma_p;
    noisy.noise_rot_deg = sigma_deg;
    noisy.seed = seed;
    ValveDemoOptions clean = noisy;
    clean.noise_pos = 0.0;
    clean.noise_rot_deg = 0.0;
    const TargetMotion n = valve_demo(noisy), c = valve_demo(clean);
    double sp = 0, sp2 = 0, sr = 0, sr2 = 0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < n.t.size(); ++k)
      for (std::size_t f = 0; f < 2; ++f) {
        const Eigen::Vector3d dp = n.poses[k][f].p - c.poses[k][f].p;
        const Eigen::Vector3d dr = detail::quaternion_log(n.poses[k][f].q * c.poses[k][f].q.conjugate());
        sp += dp.sum();
        sp2 += dp.squaredNorm();
        sr += dr.sum();
        sr2 += dr.squaredNorm();
        count += 3;
      }
    const double N = static_cast<double>(count);  // 18006 values each
    const double sigma_r = sigma_deg * std::numbers::pi / 180;
    const double std_p = std::sqrt(sp2 / N - (sp / N) * (sp / N));
    const double std_r = std::sqrt(sr2 / N - (sr / N) * (sr / N));
    // sample std of N normal values: relative standard error 1/sqrt(2N) ~ 0.5 %
    CHECK(std_p == doctest::Approx(sigma_p).epsilon(0.03));
    CHECK(std_r == doctest::Approx(sigma_r).epsilon(0.03));
    CHECK(std::abs(sp / N) < 4 * sigma_p / std::sqrt(N));
    CHECK(std::abs(sr / N) < 4 * sigma_r / std::sqrt(N));
  }
}

TEST_CASE("retarget headers: a second translation unit links and agrees") {
  ValveDemoOptions o;
  o.duration = 0.05;
  const TargetMotion m = valve_demo(o);
  std::ostringstream here;
  write_target_csv(here, m);
  CHECK(retarget_second_tu_roundtrip(m) == here.str() + "bspline");
}

TEST_CASE("velocity plot: the roughest joints by RMS acceleration are named in a legend") {
  // joint 0 still, joint 1 a ramp (constant velocity: no acceleration), joint 2 chatters by +-1 rad/s,
  // joint 3 chatters by +-0.5 rad/s: RMS accelerations 0, 0, 2 / dt, 1 / dt
  const double dt = 0.01;
  Eigen::MatrixXd dq(5, 4);
  for (Eigen::Index k = 0; k < 5; ++k) {
    const double s = k % 2 == 0 ? 1.0 : -1.0;
    dq.row(k) << 0.0, 0.3, s, 0.5 * s;
  }
  const auto worst = roughest_joints(dq, dt, 2);
  REQUIRE(worst.size() == 2);
  CHECK(worst[0].first == 2);
  CHECK(worst[0].second == doctest::Approx(2.0 / dt));
  CHECK(worst[1].first == 3);
  CHECK(worst[1].second == doctest::Approx(1.0 / dt));
  CHECK(roughest_joints(dq, dt, 10).size() == 4);
  CHECK(roughest_joints(dq.topRows(1), dt, 2).empty());

  const std::string dir = (std::filesystem::temp_directory_path() / "predik_test_velocity_plot").string();
  std::filesystem::create_directories(dir);
  VelocityPanel panel{dir + "/joints.csv", "run", {{2, "R_WRIST_Y (200 rad/s^2)"}, {3, "it's"}}};
  const std::string script = write_velocity_plot(dir, "velocities", {panel}, 4, 0.0);
  std::ifstream in(script);
  std::stringstream text;
  text << in.rdbuf();
  const std::string gp = text.str();
  CHECK(gp.find("noenhanced") != std::string::npos);  // underscores in joint names are not subscripts
  CHECK(gp.find("using 1:9 with lines lw 1.5 lc rgb '#d62728' title 'R_WRIST_Y (200 rad/s^2)'") != std::string::npos);
  CHECK(gp.find("using 1:12 with lines lw 1.5 lc rgb '#1f77b4' title 'it''s'") != std::string::npos);
  CHECK(gp.find("lc rgb '#c0c0c0' notitle") != std::string::npos);  // the others grey, without a legend entry
  panel.highlight = {{4, "none"}};
  CHECK_THROWS_AS(write_velocity_plot(dir, "velocities", {panel}, 4, 0.0), std::invalid_argument);
  std::filesystem::remove_all(dir);
}
