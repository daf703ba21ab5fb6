// The weight sweep: one run per method and weight, the tracking error over
// the highest-weight frames, and the trend every user relies on (a larger
// acceleration weight: smoother and lagging), written as CSV and a plot script.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "predik/multibody/urdf.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/sweep.hpp"
#include "predik/retarget/valve_demo.hpp"

using namespace predik;

TEST_CASE("sweep_tracked_frames: the frames of the largest task weight") {
  RetargetOptions o;
  o.frame_tasks = {{"r_elbow", RetargetTasks::position, 0.05}, {"l_elbow", RetargetTasks::position, 0.05}};
  CHECK(sweep_tracked_frames({"r_hand", "r_elbow", "l_hand", "l_elbow"}, o) == std::vector<std::size_t>{0, 2});
  o.frame_tasks.clear();
  CHECK(sweep_tracked_frames({"a", "b"}, o) == std::vector<std::size_t>{0, 1});
}

TEST_CASE("retarget_sweep on the valve demo: more acceleration weight, lower accelerations and more lag") {
  const KinematicTree<double> robot = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/hrp4_upper.urdf");
  ValveDemoOptions demo;
  demo.duration = 2.0;
  demo.cycles = 0.5;
  const ResampledMotion targets = resample(valve_demo(demo), 0.005);
  RetargetOptions o;
  o.pre_roll = 0.3;
  const std::vector<SweepRun> runs = retarget_sweep(robot, targets, o, {1e-3, 1e-1}, {1e-3, 1e-1});
  REQUIRE(runs.size() == 6);
  CHECK(runs[0].method == RetargetMethod::standard);
  CHECK(std::string(runs[0].parameter) == "vel_weight");
  CHECK(runs[1].weight == 1e-1);
  CHECK(runs[2].method == RetargetMethod::newmark);
  CHECK(std::string(runs[2].parameter) == "acc_weight");
  CHECK(runs[5].method == RetargetMethod::bspline);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CAPTURE(i);
    CHECK(runs[i].metrics.failed_steps == 0);
    CHECK(runs[i].position_rms > 0);
    // both hands are tracked: the RMS over both lies between the two hands' RMS
    const double a = runs[i].metrics.frames[0].position_rms, b = runs[i].metrics.frames[1].position_rms;
    CHECK(runs[i].position_rms >= std::min(a, b) * (1 - 1e-12));
    CHECK(runs[i].position_rms <= std::max(a, b) * (1 + 1e-12));
  }
  for (std::size_t i : {2, 4}) {  // Newmark, B-spline: 1e-3 then 1e-1
    CAPTURE(i);
    CHECK(runs[i + 1].metrics.acceleration_rms < runs[i].metrics.acceleration_rms);
    CHECK(runs[i + 1].metrics.jerk_rms < runs[i].metrics.jerk_rms);
    CHECK(runs[i + 1].position_rms > runs[i].position_rms);
  }

  const std::string dir = (std::filesystem::temp_directory_path() / "predik_test_sweep").string();
  std::filesystem::create_directories(dir);
  write_sweep_csv(dir + "/sweep.csv", runs);
  std::ifstream in(dir + "/sweep.csv");
  std::string line;
  std::getline(in, line);
  CHECK(line.rfind("method,parameter,weight,pos_err_rms_mm,rot_err_rms_deg,acc_rms,jerk_rms,", 0) == 0);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string method, parameter, field;
    std::getline(s, method, ',');
    std::getline(s, parameter, ',');
    std::vector<double> v;
    while (std::getline(s, field, ',')) v.push_back(std::stod(field));
    REQUIRE(v.size() == 8);
    REQUIRE(rows < runs.size());
    const SweepRun& r = runs[rows];
    CHECK(method == to_string(r.method));
    CHECK(parameter == r.parameter);
    CHECK(v[0] == doctest::Approx(r.weight));
    CHECK(v[1] == doctest::Approx(1e3 * r.position_rms));
    CHECK(v[3] == doctest::Approx(r.metrics.acceleration_rms));
    CHECK(v[4] == doctest::Approx(r.metrics.jerk_rms));
    ++rows;
  }
  CHECK(rows == runs.size());
  const std::string script = write_sweep_plot(dir, "sweep", dir + "/sweep.csv", "test");
  std::ifstream gp(script);
  std::stringstream text;
  text << gp.rdbuf();
  CHECK(text.str().find("strcol(1) eq 'bspline' ? $7 : NaN") != std::string::npos);   // error against jerk
  CHECK(text.str().find("strcol(1) eq 'standard' ? $6 : NaN") != std::string::npos);  // error against acceleration
  std::filesystem::remove_all(dir);
}
