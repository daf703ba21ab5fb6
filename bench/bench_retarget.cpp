// Retargeting benchmarks (docs/benchmarks.md): the step time of the
// standard IK, Newmark-beta and B-splines on the shipped humanoid
// (data/robots/hrp4_upper.urdf, 16 joints) with two 6-D hand tasks, the
// throughput of a whole 60 s clip at 200 Hz, and a 30 s motion-capture clip
// at 120 Hz on JVRC-1 end to end from the BVH file, with and without the
// restriction of the QP to the joints on the task frames' root paths.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "predik/io/bvh.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/retarget/bvh_map.hpp"
#include "predik/retarget/human_clip.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/driver.hpp"
#include "predik/retarget/valve_demo.hpp"

using namespace predik;

namespace {

const std::string hrp4_path = std::string(PREDIK_SOURCE_DIR) + "/data/robots/hrp4_upper.urdf";

/// The default valve demo, stretched to `seconds` (4 s per cycle as by default).
ResampledMotion valve_targets(double seconds, double dt) {
  ValveDemoOptions o;
  o.duration = seconds;
  o.cycles = seconds / 4.0;
  return resample(valve_demo(o), dt);
}

template <class Param>
void step_benchmark(benchmark::State& state, Param param, bool standard) {
  const KinematicTree<double> robot = load_urdf_file(hrp4_path);
  RetargetOptions o;
  const ResampledMotion targets = valve_targets(60.0, o.dt);
  // limits and the initial posture as the driver uses them (a short run gives them)
  RetargetOptions probe = o;
  probe.method = RetargetMethod::standard;
  const ResampledMotion start = resample(valve_demo(ValveDemoOptions{}), o.dt);
  const RetargetResult limits = retarget(robot, start, probe);
  const Eigen::VectorXd q0 = limits.q.row(0).transpose();
  const std::vector<std::size_t> frames = {0, 1};
  auto ik = detail::make_retarget_ik(robot, targets, frames, std::move(param), o, standard, false, limits, q0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.nv());
  ik.reset(targets.t.front(), q0, zero, zero);
  std::size_t k = 0, failures = 0;
  for (auto _ : state) {
    const auto res = ik.step();
    failures += res.advanced ? 0 : 1;
    benchmark::DoNotOptimize(ik.state().q.data());
    if (++k + 1 >= targets.t.size() || !res.advanced) {
      ik.reset(targets.t.front(), q0, zero, zero);
      k = 0;
    }
  }
  state.counters["failed_steps"] = static_cast<double>(failures);
  state.counters["qp_variables"] = static_cast<double>(ik.num_variables());
}

void BM_step_standard(benchmark::State& s) { step_benchmark(s, Euler<>(0.005), true); }
void BM_step_newmark(benchmark::State& s) { step_benchmark(s, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), false); }
void BM_step_bspline(benchmark::State& s) { step_benchmark(s, CubicBSpline<5, 8>(0.005, 0.02), false); }

/// A 60 s clip at 200 Hz (12000 steps) through the whole driver: resampling,
/// pre-roll (3 s of standard IK), IK, error bookkeeping.
void BM_clip_60s_200Hz(benchmark::State& state) {
  const KinematicTree<double> robot = load_urdf_file(hrp4_path);
  RetargetOptions o;
  o.method = static_cast<RetargetMethod>(state.range(0));
  ValveDemoOptions v;
  v.duration = 60.0;
  v.cycles = 15.0;
  v.rate = 200.0;
  const TargetMotion motion = valve_demo(v);
  int failed = 0;
  for (auto _ : state) {
    const ResampledMotion targets = resample(motion, o.dt);
    const RetargetResult r = retarget(robot, targets, o);
    failed = r.failed_steps;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["failed_steps"] = failed;
  state.SetLabel(to_string(o.method));
}

/// A 30 s clip at 120 Hz (3601 frames): ten 3 s clips of `predik bvh-demo` one after the other (seeds 1..10:
/// the same motion, its noise differs), written once to a temporary BVH file.
const std::string& mocap_30s_file() {
  static const std::string path = [] {
    BvhMotion all;
    for (unsigned seed = 1; seed <= 10; ++seed) {
      HumanClipOptions o;
      o.seed = seed;
      const BvhMotion clip = human_upper_body_clip(o);
      if (seed == 1) {
        all = clip;
        continue;
      }
      const Eigen::Index rows = all.frames.rows(), more = clip.frames.rows() - 1;
      all.frames.conservativeResize(rows + more, Eigen::NoChange);
      all.frames.bottomRows(more) = clip.frames.bottomRows(more);
    }
    const std::string file = (std::filesystem::temp_directory_path() / "predik_bench_mocap_30s.bvh").string();
    write_bvh(file, all, 1.0, 3);
    return file;
  }();
  return path;
}

/// The 30 s clip on JVRC-1 with its map (both hands as pose tasks, both elbows as position tasks): reading
/// the BVH file, the mapping, the resampling, the 3 s pre-roll and the IK. Arguments: method, 0 for the
/// joints on the task frames' root paths (the default, 17 joints) or 1 for all 34 joints.
void BM_mocap_30s_120Hz_jvrc1(benchmark::State& state) {
  const std::string bvh = mocap_30s_file();
  const KinematicTree<double> robot = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/jvrc1.urdf");
  const std::string map = std::string(PREDIK_SOURCE_DIR) + "/data/robots/jvrc1.map.json";
  RetargetOptions o;
  o.method = static_cast<RetargetMethod>(state.range(0));
  o.joint_selection = state.range(1) == 0 ? RetargetJoints::task_paths : RetargetJoints::all;
  RetargetResult r;
  for (auto _ : state) {
    const BvhTargets t = read_bvh_targets(bvh, map, robot);
    o.frame_tasks = t.tasks;
    r = retarget(robot, resample(t.motion, o.dt), o);
    benchmark::DoNotOptimize(r.q.data());
  }
  std::vector<double> steps = r.step_seconds;
  std::sort(steps.begin(), steps.end());
  state.counters["steps"] = static_cast<double>(steps.size());
  state.counters["step_median_us"] = steps.empty() ? 0.0 : 1e6 * steps[steps.size() / 2];
  state.counters["failed_steps"] = r.failed_steps;
  state.counters["qp_joints"] = static_cast<double>(r.qp_joints.size());
  state.SetLabel(std::string(to_string(o.method)) + (state.range(1) == 0 ? ", root paths" : ", all joints"));
}

}  // namespace

BENCHMARK(BM_mocap_30s_120Hz_jvrc1)
    ->Args({static_cast<int>(RetargetMethod::newmark), 0})
    ->Args({static_cast<int>(RetargetMethod::newmark), 1})
    ->Args({static_cast<int>(RetargetMethod::bspline), 0})
    ->Args({static_cast<int>(RetargetMethod::bspline), 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_step_standard)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_step_newmark)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_step_bspline)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_clip_60s_200Hz)
    ->Arg(static_cast<int>(RetargetMethod::standard))
    ->Arg(static_cast<int>(RetargetMethod::newmark))
    ->Arg(static_cast<int>(RetargetMethod::bspline))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
