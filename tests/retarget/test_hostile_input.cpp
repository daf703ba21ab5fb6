// Target CSVs, resampling, the valve demo, the driver and the metrics on
// hostile input: absurd magnitudes, oversized fields, degenerate robots.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "predik/multibody/urdf.hpp"
#include "predik/retarget/driver.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/target_csv.hpp"
#include "predik/retarget/valve_demo.hpp"

using namespace predik;

namespace {

std::string csv_error(const std::string& text) {
  std::istringstream in(text);
  try {
    (void)parse_target_csv(in, "h.csv", nullptr);
  } catch (const TargetCsvError& e) {
    return e.what();
  }
  return "";
}

const std::string header = "t,h.px,h.py,h.pz,h.qw,h.qx,h.qy,h.qz\n";
const std::string row0 = "0,0,0,0,1,0,0,0\n";

}  // namespace

TEST_CASE("hostile CSV: absurd values are refused with line and column") {
  SUBCASE("a quaternion of infinite norm") {
    const std::string what = csv_error(header + row0 + "0.01,0,0,0,1e300,1e300,0,0\n");
    CAPTURE(what);
    CHECK(what.find("h.csv:3: frame 'h': quaternion norm inf is too large") == 0);
  }
  SUBCASE("a position of 1e300 m") {
    const std::string what = csv_error(header + row0 + "0.01,0,1e300,0,1,0,0,0\n");
    CAPTURE(what);
    CHECK(what.find("h.csv:3: column 3 ('h.py'): position 1e+300 m is out of range") == 0);
  }
  SUBCASE("a time of 1e300 s") {
    const std::string what = csv_error(header + row0 + "1e300,0,0,0,1,0,0,0\n");
    CAPTURE(what);
    CHECK(what.find("h.csv:3: column 1 ('t'): time 1e+300 is out of range") == 0);
  }
  SUBCASE("two samples 1e-12 s apart (the reference velocity would be 1e12 m/s)") {
    const std::string what = csv_error(header + row0 + "1e-12,1,0,0,1,0,0,0\n");
    CAPTURE(what);
    CHECK(what.find("h.csv:3: time") == 0);
    CHECK(what.find("at least 1e-09 s apart") != std::string::npos);
  }
  SUBCASE("a 100 KB field is cut in the message") {
    const std::string what = csv_error(header + row0 + "0.01,0," + std::string(100000, 'z') + ",0,1,0,0,0\n");
    CAPTURE(what.substr(0, 200));
    CHECK(what.find("h.csv:3: column 3 ('h.py'): cannot parse 'zzz") == 0);
    CHECK(what.find("(100000 characters)") != std::string::npos);
    CHECK(what.size() < 200);
  }
  SUBCASE("a directory") {
    try {
      (void)read_target_csv(std::string(PREDIK_SOURCE_DIR) + "/tests");
      FAIL("no exception");
    } catch (const TargetCsvError& e) {
      CHECK(std::string(e.what()).find("it is a directory") != std::string::npos);
    }
  }
}

TEST_CASE("hostile resample: a time step absurd for the span throws instead of overflowing") {
  std::istringstream in(header + row0 + "1e6,0,0,0,1,0,0,0\n");
  const TargetMotion m = parse_target_csv(in, "h.csv", nullptr);
  CHECK_THROWS_AS(resample(m, 1e-300), std::invalid_argument);
  CHECK(resample(m, 1e5).t.size() == 11);
}

TEST_CASE("hostile valve demo: non-finite options are refused") {
  ValveDemoOptions o;
  o.amplitude_deg = std::nan("");
  CHECK_THROWS_AS(valve_demo(o), std::invalid_argument);
  o = ValveDemoOptions{};
  o.cycles = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(valve_demo(o), std::invalid_argument);
  o = ValveDemoOptions{};
  o.radius = 1e300;
  CHECK_THROWS_AS(valve_demo(o), std::invalid_argument);
}

TEST_CASE("hostile retarget: a robot without a moving joint is an error, and its metrics do not crash") {
  const auto robot = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/tests/retarget/data/fixed_only.urdf");
  REQUIRE(robot.nv() == 0);
  std::istringstream in(
      "t,palm.px,palm.py,palm.pz,palm.qw,palm.qx,palm.qy,palm.qz\n0,0.3,0.2,0.3,1,0,0,0\n"
      "0.02,0.3,0.2,0.3,1,0,0,0\n");
  const ResampledMotion targets = resample(parse_target_csv(in, "palm.csv", nullptr), 0.005);
  RetargetOptions o;
  CHECK_THROWS_AS(retarget(robot, targets, o), std::invalid_argument);

  RetargetResult r;  // what a run without coordinates would hold
  r.frames = {"palm"};
  r.t = {0.0, 0.005, 0.01};
  r.q.resize(3, 0);
  r.dq.resize(3, 0);
  r.ddq.resize(3, 0);
  r.position_error = Eigen::MatrixXd::Constant(3, 1, 0.25);
  r.rotation_error = Eigen::MatrixXd::Zero(3, 1);
  const RetargetMetrics m = compute_metrics(r, 0.005);
  CHECK(m.velocity_peak == 0);
  CHECK(m.acceleration_peak == 0);
  REQUIRE(m.frames.size() == 1);
  CHECK(m.frames[0].position_max == 0.25);
}
