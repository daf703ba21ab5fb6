// A failed IK step during retargeting: the state follows the previous B-spline
// prediction or the joints brake within their
// acceleration limits (no jolt), the failure is listed with its time and
// status, and its QP is written in the `predik qp` JSON format and replays.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "predik/io/qp_json.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/retarget/driver.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/valve_demo.hpp"

using namespace predik;

TEST_CASE("retarget: failed steps brake within the acceleration limits and leave a replayable QP") {
  const KinematicTree<double> robot = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/hrp4_upper.urdf");
  ValveDemoOptions demo;
  demo.duration = 2.0;
  demo.ramp = 0.3;
  const ResampledMotion targets = resample(valve_demo(demo), 0.005);
  const std::string dir = (std::filesystem::temp_directory_path() / "predik_test_retarget_failures").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);

  // B-spline with acceleration limits as constraints; Newmark without, braking at failure_deceleration.
  struct Case {
    RetargetMethod method;
    double acceleration_limit;
  };
  for (const Case c : {Case{RetargetMethod::bspline, 200.0}, Case{RetargetMethod::newmark, HUGE_VAL}}) {
    CAPTURE(to_string(c.method));
    RetargetOptions o;
    o.method = c.method;
    o.pre_roll = 0.3;
    o.acceleration_limit = c.acceleration_limit;     // rad/s^2 for every joint (the model has none)
    o.failure_deceleration = 10.0;                   // where a joint has no limit
    o.forced_failures = {60, 61, 62, 63, 200, 330};  // mid-motion, four in a row, and one near the end
    o.failure_dir = dir;
    o.failure_files = 3;
    o.failure_warnings = false;
    const RetargetResult r = retarget(robot, targets, o);
    REQUIRE(r.t.size() > 331);
    CAPTURE(r.failed_steps);
    REQUIRE(r.failed_steps == 6);
    REQUIRE(r.failures.size() == 6);
    CHECK(r.failures[0].status == QpStatus::max_iterations);
    CHECK(r.failures[4].t == doctest::Approx(r.t[200]));

    // Joint accelerations (finite differences of the velocities): within the limits everywhere
    // (B-spline), and at the failed steps within the limit or, without one, the braking deceleration: no jolt.
    double peak = 0, peak_failed = 0, speed = 0;
    for (Eigen::Index k = 1; k < r.dq.rows(); ++k) {
      const double a = ((r.dq.row(k) - r.dq.row(k - 1)) / o.dt).cwiseAbs().maxCoeff();
      peak = std::max(peak, a);
      for (std::size_t f : o.forced_failures)
        if (static_cast<Eigen::Index>(f) + 1 == k)
          peak_failed = std::max(peak_failed, a), speed = std::max(speed, r.dq.row(k - 1).cwiseAbs().maxCoeff());
    }
    CAPTURE(peak);
    CAPTURE(peak_failed);
    const double brake = std::isfinite(c.acceleration_limit) ? c.acceleration_limit : o.failure_deceleration;
    CHECK(peak_failed <= brake * (1 + 1e-9));
    CHECK(speed > 0.1);  // the joints were moving when the steps failed (a stop would have cost speed / dt)
    if (std::isfinite(c.acceleration_limit)) CHECK(peak <= c.acceleration_limit * (1 + 1e-6));
    CHECK(r.q.allFinite());
    const RetargetMetrics m = compute_metrics(r, o.dt);
    CHECK(m.failed_steps == 6);
    CHECK(m.acceleration_violations == 0);
    CHECK(m.velocity_violations == 0);
    CHECK(m.limit_tolerance == retarget_limit_tolerance);

    // The first failures' QPs were written (no more than failure_files) and replay to optimal.
    int written = 0;
    for (const auto& f : r.failures)
      if (!f.qp_file.empty()) {
        ++written;
        CHECK(std::filesystem::exists(f.qp_file));
      }
    CHECK(written == 3);
    const QpJsonFile qp = read_qp_json(r.failures[0].qp_file);
    ActiveSetSolver<double> solver;
    QpResult<double> result;
    CHECK(solver.solve(qp.problem, result) == QpStatus::optimal);
    const std::string notes = retarget_failure_notes(r, m);
    CHECK(notes.find("max_iterations") != std::string::npos);
    CHECK(notes.find(r.failures[0].qp_file) != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("retarget: a failed B-spline step follows the previous step's prediction, within the limits") {
  const KinematicTree<double> robot = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/hrp4_upper.urdf");
  ValveDemoOptions demo;
  demo.duration = 1.5;
  demo.ramp = 0.3;
  const ResampledMotion targets = resample(valve_demo(demo), 0.005);
  RetargetOptions o;
  o.method = RetargetMethod::bspline;
  o.pre_roll = 0.3;
  o.acceleration_limit = 200.0;
  o.failure_warnings = false;
  const RetargetResult reference = retarget(robot, targets, o);
  REQUIRE(reference.failed_steps == 0);
  // ten failures in a row: the 8 predicted instants of the last good step carry the first 7, then it brakes
  for (std::size_t k = 150; k < 160; ++k) o.forced_failures.push_back(k);
  o.forced_failures.push_back(200);
  const RetargetResult r = retarget(robot, targets, o);
  REQUIRE(r.failures.size() == 11);
  for (std::size_t i = 0; i < 7; ++i) {
    CAPTURE(i);
    CHECK(r.failures[i].followed_prediction);
  }
  for (std::size_t i = 7; i < 10; ++i) {
    CAPTURE(i);
    CHECK(!r.failures[i].followed_prediction);
  }
  CHECK(r.failures[10].followed_prediction);
  // The first followed instants stay close to the run without failures, where braking would have taken
  // 200 rad/s^2 x 5 ms = 1 rad/s per step off the fastest joints; the later predicted instants, near the end
  // of the horizon, slow down by themselves (within the limits) and drift away, and then the joints brake.
  const double speed = reference.dq.row(150).cwiseAbs().maxCoeff();
  CAPTURE(speed);
  REQUIRE(speed > 2.0);
  CHECK((r.dq.row(151) - reference.dq.row(151)).cwiseAbs().maxCoeff() < 0.1);
  CHECK((r.dq.row(152) - reference.dq.row(152)).cwiseAbs().maxCoeff() < 0.3);
  // joint accelerations (finite differences of the velocities) within the limit everywhere: no jolt
  const Eigen::MatrixXd acc = (r.dq.bottomRows(r.dq.rows() - 1) - r.dq.topRows(r.dq.rows() - 1)) / o.dt;
  CHECK(acc.cwiseAbs().maxCoeff() <= 200.0 * (1 + 1e-6));
  const RetargetMetrics m = compute_metrics(r, o.dt);
  CHECK(m.limit_violations() == 0);
  const std::string notes = retarget_failure_notes(r, m);
  CHECK(notes.find("| prediction |") != std::string::npos);
  CHECK(notes.find("| brake |") != std::string::npos);
}
