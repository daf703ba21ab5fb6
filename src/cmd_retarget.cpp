// The 'valve-demo' and 'retarget' subcommands (humanoid motion retargeting, paper Sec. IV-C).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/retarget/plots.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/sweep.hpp"
#include "predik/retarget/bvh_map.hpp"
#include "predik/retarget/driver.hpp"
#include "predik/retarget/feasibility.hpp"
#include "predik/retarget/joint_selection.hpp"
#include "predik/retarget/target_csv.hpp"
#include "predik/retarget/valve_demo.hpp"

namespace predik::cli {
namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

double parse_number(const std::string& option, const std::string& text) {
  double value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || ptr != last || !std::isfinite(value))
    throw Error(option + ": '" + detail::csv_excerpt(text) + "' is not a finite number");
  return value;
}

/// Throws naming `option` unless lo <= value <= hi (so NaN fails too).
void require_range(const char* option, double value, double lo, double hi, const char* what = "") {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << option << " " << value << ": must be in [" << lo << ", " << hi << "]" << what;
    throw Error(s.str());
  }
}

/// An output directory: created if missing; an existing file of that name is an error naming `option`.
void make_output_dir(const char* option, const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw Error(std::string(option) + " '" + dir + "': exists and is not a directory");
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Error(std::string(option) + " '" + dir + "': cannot create the directory (" + ec.message() + ")");
}

struct ValveDemoArgs {
  std::string out;
  std::string frames = "l_hand,r_hand";
  std::string center;
  double max_samples = 1e6;
  ValveDemoOptions options;
};

void run_valve_demo(const ValveDemoArgs& args) {
  ValveDemoOptions o = args.options;
  const std::vector<std::string> frames = split_list(args.frames);
  if (frames.size() != 2 || frames[0].empty() || frames[1].empty())
    throw Error("--frames: expected LEFT,RIGHT (two frame names), got '" + args.frames + "'");
  o.left_frame = frames[0];
  o.right_frame = frames[1];
  if (!args.center.empty()) {
    const std::vector<std::string> xyz = split_list(args.center);
    if (xyz.size() != 3) throw Error("--center: expected X,Y,Z (metres), got '" + args.center + "'");
    for (int i = 0; i < 3; ++i) o.center[i] = parse_number("--center", xyz[static_cast<std::size_t>(i)]);
  }
  require_range("--amplitude", o.amplitude_deg, -1e6, 1e6, " deg");
  require_range("--cycles", o.cycles, 0, 1e6);
  require_range("--rate", o.rate, 1e-6, 1e9, " Hz");
  require_range("--duration", o.duration, 1e-9, 1e9, " s");
  if (!(o.duration * o.rate + 1 <= args.max_samples)) {
    std::ostringstream s;
    s << "--duration " << o.duration << " s at --rate " << o.rate << " Hz: " << o.duration * o.rate + 1
      << " samples, more than --max-samples " << args.max_samples;
    throw Error(s.str());
  }
  TargetMotion motion;
  try {
    motion = valve_demo(o);
  } catch (const std::invalid_argument& e) {
    throw Error(e.what());
  }
  write_target_csv(args.out, motion);
  std::fprintf(stderr, "predik valve-demo: %zu samples of %s and %s at %g Hz over %g s written to %s\n",
               motion.sample_count(), o.left_frame.c_str(), o.right_frame.c_str(), o.rate, o.duration,
               args.out.c_str());
}

struct RetargetArgs {
  std::string urdf;
  std::string targets;
  std::string bvh, map;  ///< instead of targets: a BVH motion and its human-to-robot map
  std::string method = "newmark";
  std::string tasks = "pose";
  std::string out = "retarget_out";
  std::string joints = "paths";  ///< paths | all | NAME,NAME,...
  int snapshots = 5;
  double max_steps = 1e5;
  double time_scale = 1.0;  ///< t - t0 multiplied by it (> 1: slower)
  bool sweep = false;
  std::string sweep_vel = "1e-3,3e-3,1e-2,3e-2,1e-1,3e-1";
  std::string sweep_acc = "1e-4,3e-4,1e-3,3e-3,1e-2,3e-2,1e-1";
  bool compare = true;
  bool plots = true;
  RetargetOptions options;
};

std::string metrics_row(const std::string& label, const RetargetMetrics& m) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "| " << label;
  for (const auto& f : m.frames)
    s << " | " << 1e3 * f.position_rms << " / " << 1e3 * f.position_max << " | "
      << f.rotation_rms * 180 / std::numbers::pi << " / " << f.rotation_max * 180 / std::numbers::pi;
  s.precision(1);
  s << " | " << m.acceleration_rms << " / " << m.acceleration_peak << " | " << m.jerk_rms << " / " << m.jerk_peak
    << " | " << m.limit_violations() << " | " << m.failed_steps << " | " << m.step_median_us << " / " << m.step_mean_us
    << " |\n";
  return s.str();
}

std::string metrics_header(const RetargetMetrics& m) {
  std::string h = "| method";
  std::string rule = "| ---";
  for (const auto& f : m.frames) {
    h += " | " + f.name + " pos. error RMS / max (mm) | " + f.name + " rot. error RMS / max (deg)";
    rule += " | --- | ---";
  }
  h += " | joint acc. RMS / peak (rad/s^2) | joint jerk RMS / peak (rad/s^3) | limit violations | failed steps | "
       "step median / mean (us) |\n";
  rule += " | --- | --- | --- | --- | --- |\n";
  return h + rule;
}

/// Snapshots of the run's postures at evenly spaced instants (stick figures).
void write_snapshots(const KinematicTree<double>& robot, const RetargetResult& r, const ResampledMotion& targets,
                     const std::string& dir, int count, bool render) {
  StickFigureModel fig;
  for (std::size_t l = 0; l < robot.links().size(); ++l) fig.parent.push_back(robot.parent_link(l));
  KinematicTreeData<double> data(robot);
  std::vector<StickSnapshot> shots;
  const std::size_t rows = r.t.size();
  for (int i = 0; i < count; ++i) {
    const std::size_t k =
        count == 1 ? 0 : (rows - 1) * static_cast<std::size_t>(i) / static_cast<std::size_t>(count - 1);
    StickSnapshot s;
    s.t = r.t[k];
    forward_kinematics(robot, data, r.q.row(static_cast<Eigen::Index>(k)).transpose().eval());
    for (std::size_t l = 0; l < robot.links().size(); ++l) s.origins.push_back(frame_placement(robot, data, l).p);
    for (const auto& sample : targets.samples[k]) s.targets.push_back(sample.p);
    shots.push_back(std::move(s));
  }
  const std::string script = write_stick_figure_plot(
      dir, "snapshots", fig, shots, std::string("postures (") + to_string(r.method) + "), targets as crosses");
  if (render && !run_gnuplot(script))
    std::fprintf(stderr, "predik retarget: warning: gnuplot failed or is missing; script left in %s\n", script.c_str());
}

std::string fmt_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

/// The joints of a run with the largest RMS acceleration, labelled with their name and it, for the velocity plot.
std::vector<VelocityPanel::Joint> roughest_highlight(const RetargetResult& r, double dt) {
  std::vector<VelocityPanel::Joint> out;
  for (const auto& [index, rms] : roughest_joints(r.dq, dt, 6)) {
    char label[160];
    std::snprintf(label, sizeof label, "%s (%.3g rad/s^2)", r.joint_names[index].c_str(), rms);
    out.push_back({index, label});
  }
  return out;
}

/// What went wrong in a run, as a phrase ("newmark: 12 of 2400 IK steps failed (first: infeasible)"), or "".
std::string run_failures(const RetargetResult& r) {
  std::ostringstream s;
  const std::size_t steps = r.t.empty() ? 0 : r.t.size() - 1;
  if (r.failed_steps > 0) {
    s << to_string(r.method) << ": " << r.failed_steps << " of " << steps << " IK steps failed";
    if (r.first_failure) s << " (first: " << to_string(*r.first_failure) << ")";
  }
  const bool finite = r.q.allFinite() && r.dq.allFinite() && r.ddq.allFinite() && r.position_error.allFinite() &&
                      r.rotation_error.allFinite();
  if (!finite)
    s << (r.failed_steps > 0 ? ", and " : "") << to_string(r.method) << ": non-finite joint values or errors";
  return s.str();
}

void run_retarget(const RetargetArgs& a) {
  RetargetOptions o = a.options;
  try {
    o.method = parse_retarget_method(a.method);
    o.tasks = parse_retarget_tasks(a.tasks);
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("--method/--tasks: ") + e.what());
  }
  if (!(o.dt > 0)) throw Error("--dt: must be positive");
  require_range("--dt", o.dt, 1e-6, 1.0, " s");
  require_range("--gain", o.gain, 0, 1e6, " 1/s");
  require_range("--slack-weight", o.slack_weight, 1e-12, 1e12);
  require_range("--orientation-length", o.orientation_length, 0, 1e3, " m");
  require_range("--vel-weight", o.velocity_weight, 0, 1e12);
  require_range("--acc-weight", o.acceleration_weight, 0, 1e12);
  require_range("--posture-weight", o.posture_weight, 0, 1e12);
  if (!(o.acceleration_limit > 0)) throw Error("--acc-limit: must be positive (inf: no limit)");
  require_range("--pre-roll", o.pre_roll, 0, 1e6, " s");
  require_range("--max-steps", a.max_steps, 1, 1e12);
  require_range("--time-scale", a.time_scale, 1e-3, 1e3);
  if (o.method == RetargetMethod::bspline && !(o.knot_spacing >= 4 * o.dt && o.knot_spacing <= 1e3)) {
    std::ostringstream s;
    s << "--knot-spacing " << o.knot_spacing << ": must be in [4 dt, 1000] s = [" << 4 * o.dt
      << ", 1000] s (the B-spline's 8 predicted steps of dt = " << o.dt << " s must fit in its 2 knot spans)";
    throw Error(s.str());
  }
  std::vector<double> sweep_vel, sweep_acc;
  if (a.sweep) {
    for (const auto& [option, text, out] : {std::tuple{"--sweep-vel-weights", &a.sweep_vel, &sweep_vel},
                                            std::tuple{"--sweep-acc-weights", &a.sweep_acc, &sweep_acc}}) {
      for (const std::string& item : split_list(*text)) {
        out->push_back(parse_number(option, item));
        require_range(option, out->back(), 0, 1e12);
      }
      if (out->size() > 100) throw Error(std::string(option) + ": at most 100 values");
    }
  }
  if (a.snapshots < 1)
    throw Error("--snapshots " + std::to_string(a.snapshots) + ": must be at least 1 (--no-plots skips the figures)");
  o.progress = true;
  const KinematicTree<double> robot = load_urdf_file(a.urdf);
  if (robot.nv() == 0)
    throw Error(a.urdf + ": the robot has no moving joint (all " + std::to_string(robot.joints().size()) +
                " joints are fixed), nothing to retarget");
  if (a.joints == "paths") {
    o.joint_selection = RetargetJoints::task_paths;
  } else if (a.joints == "all") {
    o.joint_selection = RetargetJoints::all;
  } else {
    o.joint_selection = RetargetJoints::listed;
    o.joints = split_list(a.joints);
    for (const auto& name : o.joints)
      if (name.empty()) throw Error("--joints '" + a.joints + "': an empty joint name (expected paths, all or A,B,C)");
    try {
      named_coordinates(robot, o.joints);
    } catch (const std::invalid_argument& e) {
      throw Error(std::string("--joints: ") + e.what());
    }
  }
  std::optional<BvhTargets> from_bvh;
  if (!a.bvh.empty()) {
    from_bvh = read_bvh_targets(a.bvh, a.map, robot);
    o.frame_tasks = from_bvh->tasks;
  }
  TargetMotion motion = from_bvh ? from_bvh->motion : read_target_csv(a.targets);
  for (const auto& name : motion.frames) {
    bool found = false;
    for (const auto& link : robot.links()) found = found || link.name == name;
    if (!found) throw Error(a.targets + ": target frame '" + name + "' is not a link of the robot in " + a.urdf);
  }
  if (a.time_scale != 1.0) scale_motion_time(motion, a.time_scale);
  const double span = motion.t.back() - motion.t.front();
  const double run_steps = std::ceil(o.pre_roll / o.dt) + std::floor(span / o.dt);
  if (!(run_steps <= a.max_steps)) {
    std::ostringstream s;
    s << a.targets << ": " << span << " s of motion";
    if (o.pre_roll > 0) s << " and a " << o.pre_roll << " s pre-roll";
    s << " at --dt " << o.dt << " s make " << run_steps << " IK steps per run, more than --max-steps " << a.max_steps;
    throw Error(s.str());
  }
  if (!(span / o.dt >= 1)) {
    std::ostringstream s;
    s << "--dt " << o.dt << " s is longer than the target motion in " << a.targets << " (" << span << " s)";
    throw Error(s.str());
  }
  if (a.plots && !(a.snapshots <= std::floor(span / o.dt) + 1)) {
    std::ostringstream s;
    s << "--snapshots " << a.snapshots << ": more than the " << std::floor(span / o.dt) + 1 << " instants of the run";
    throw Error(s.str());
  }
  make_output_dir("--out", a.out);
  if (from_bvh) std::printf("%s", bvh_target_table(*from_bvh).c_str());
  const std::vector<TargetFeasibility> feasibility = target_feasibility(
      robot, motion,
      o.joint_selection == RetargetJoints::listed ? named_coordinates(robot, o.joints) : std::vector<Eigen::Index>{});
  const std::string feasibility_text = feasibility_table(feasibility);
  std::printf("feasibility of the targets%s:\n%s", a.time_scale != 1.0 ? " (after --time-scale)" : "",
              feasibility_text.c_str());
  std::fflush(stdout);
  const ResampledMotion targets = resample(motion, o.dt);

  if (a.sweep) {
    const std::vector<SweepRun> runs = retarget_sweep(robot, targets, o, sweep_vel, sweep_acc);
    write_sweep_csv(a.out + "/sweep.csv", runs);
    std::printf(
        "| method | weight | tracking error RMS (mm) | rot. error RMS (deg) | joint acc. RMS (rad/s^2) | "
        "joint jerk RMS (rad/s^3) | failed steps |\n| --- | --- | --- | --- | --- | --- | --- |\n");
    for (const auto& r : runs)
      std::printf("| %s | %s %g | %.2f | %.2f | %.1f | %.0f | %d |\n", to_string(r.method), r.parameter, r.weight,
                  1e3 * r.position_rms, r.rotation_rms * 180 / std::numbers::pi, r.metrics.acceleration_rms,
                  r.metrics.jerk_rms, r.metrics.failed_steps);
    if (a.plots) {
      const std::string script =
          write_sweep_plot(a.out, "sweep", a.out + "/sweep.csv",
                           "tracking error against smoothness: " + a.urdf + ", " + a.targets +
                               (a.time_scale != 1.0 ? ", --time-scale " + fmt_number(a.time_scale) : std::string()));
      if (!run_gnuplot(script))
        std::fprintf(stderr, "predik retarget: warning: gnuplot failed or is missing; script left in %s\n",
                     script.c_str());
    }
    std::fprintf(stderr, "predik retarget: %zu sweep runs written to %s/sweep.csv\n", runs.size(), a.out.c_str());
    return;
  }
  const RetargetResult main_run = retarget(robot, targets, o);
  const RetargetMetrics main_metrics = compute_metrics(main_run, o.dt);
  write_joints_csv(a.out + "/joints.csv", main_run);
  write_errors_csv(a.out + "/errors.csv", main_run);
  std::vector<VelocityPanel> panels;
  std::optional<RetargetMetrics> standard_metrics;
  std::string failures = run_failures(main_run);
  if (a.compare && o.method != RetargetMethod::standard) {
    RetargetOptions so = o;
    so.method = RetargetMethod::standard;
    const RetargetResult standard = retarget(robot, targets, so);
    standard_metrics = compute_metrics(standard, o.dt);
    const std::string f = run_failures(standard);
    if (!f.empty()) failures += (failures.empty() ? "" : "; ") + f;
    write_joints_csv(a.out + "/joints_standard.csv", standard);
    panels.push_back({a.out + "/joints_standard.csv",
                      "standard IK (in colour: the 6 joints of largest RMS acceleration)",
                      roughest_highlight(standard, o.dt)});
  }
  panels.push_back(
      {a.out + "/joints.csv",
       std::string("predictive IK, ") + to_string(o.method) + " (in colour: the 6 joints of largest RMS acceleration)",
       roughest_highlight(main_run, o.dt)});

  std::ofstream md(a.out + "/metrics.md");
  if (!md) throw Error("cannot write '" + a.out + "/metrics.md'");
  md << "# Retargeting metrics\n\n"
     << "- robot: `" << a.urdf << "` (" << robot.nv() << " joints); targets: `" << a.targets << "` ("
     << motion.sample_count() << " samples over " << motion.t.back() - motion.t.front()
     << " s, resampled at dt = " << o.dt << " s: " << targets.step_count() << " steps)\n"
     << "- tasks: " << a.tasks << " of";
  for (const auto& f : motion.frames) md << " `" << f << "`";
  md << "; K = " << o.gain << ", lambda = " << o.slack_weight << ", Q_qdot = " << o.velocity_weight
     << " I, Q_qddot = " << o.acceleration_weight << " I (not for the standard IK)"
     << ", Q_q = " << o.posture_weight << " I\n"
     << "- QP variables: " << main_run.qp_joints.size() << " of " << robot.nv() << " joints ("
     << (o.joint_selection == RetargetJoints::task_paths ? "the task frames' root paths"
         : o.joint_selection == RetargetJoints::all      ? "all"
                                                         : "--joints")
     << "):";
  for (const auto& j : main_run.qp_joints) md << " `" << j << "`";
  md << "\n"
     << "- initial posture: " << main_run.initial_posture << "\n"
     << "- errors are against the (resampled) targets; acceleration and jerk are finite differences of the joint "
        "velocities; a limit violation is a (joint, instant) outside its position, velocity or acceleration limit\n\n"
     << metrics_header(main_metrics);
  if (standard_metrics) md << metrics_row("standard", *standard_metrics);
  md << metrics_row(to_string(o.method), main_metrics);
  md << retarget_failure_notes(main_run, main_metrics);
  md << "\n## Feasibility of the targets (before solving)\n\n"
     << "Reach: distance of the target from the root joint of the frame's own chain over the chain's length "
        "along its joints, at the rest pose. Allowed speed: the fastest the frame can move at the rest pose with "
        "its chain's QP joints within their velocity limits (linear and angular)."
     << (a.time_scale != 1.0 ? " Times multiplied by --time-scale " + std::to_string(a.time_scale) + "."
                             : std::string())
     << "\n\n"
     << feasibility_text;
  md << "\nPeak joint acceleration of " << to_string(o.method) << ": joint `"
     << main_run.joint_names[main_metrics.acceleration_peak_joint] << "` at t = " << main_metrics.acceleration_peak_time
     << " s.\n";
  md.close();

  if (a.plots) {
    double vmax = 0;
    for (Eigen::Index i = 0; i < main_run.velocity_limit.size(); ++i)
      if (std::isfinite(main_run.velocity_limit[i])) vmax = std::max(vmax, main_run.velocity_limit[i]);
    const std::string vel = write_velocity_plot(a.out, "velocities", panels, main_run.joint_names.size(), 0.0);
    if (!run_gnuplot(vel))
      std::fprintf(stderr, "predik retarget: warning: gnuplot failed or is missing; script left in %s\n", vel.c_str());
    write_snapshots(robot, main_run, targets, a.out, a.snapshots, true);
  }
  std::printf("%s",
              (metrics_header(main_metrics) + (standard_metrics ? metrics_row("standard", *standard_metrics) : "") +
               metrics_row(to_string(o.method), main_metrics))
                  .c_str());
  std::printf("peak acceleration: %s at t = %g s\n", main_run.joint_names[main_metrics.acceleration_peak_joint].c_str(),
              main_metrics.acceleration_peak_time);
  if (main_metrics.limit_violations() != 0)
    std::fprintf(stderr, "predik retarget: warning: %d limit violations\n", main_metrics.limit_violations());
  if (!failures.empty()) throw Error("retarget: " + failures + " (outputs written to " + a.out + ")");
}

}  // namespace

void add_retarget_commands(Command app) {
  auto args = std::make_shared<ValveDemoArgs>();
  Command demo = app.subcommand(
      "valve-demo", "Write a seeded synthetic valve-opening motion (two hands turning a wheel) as a target-motion CSV");
  demo.option("--out", args->out, "output CSV file").required();
  demo.option("--frames", args->frames, "LEFT,RIGHT hand frame names").show_default();
  demo.option("--center", args->center,
              "X,Y,Z wheel center in the robot base frame, m (default 0.36,0,0.36: the shipped hrp4_upper)");
  demo.option("--radius", args->options.radius, "wheel radius, m").show_default();
  demo.option("--amplitude", args->options.amplitude_deg, "turning amplitude, deg").show_default();
  demo.option("--cycles", args->options.cycles, "back-and-forth cycles over the duration").show_default();
  demo.option("--duration", args->options.duration, "duration, s").show_default();
  demo.option("--rate", args->options.rate, "sample rate, Hz").show_default();
  demo.option("--noise-pos", args->options.noise_pos, "position noise std per axis, m").show_default();
  demo.option("--noise-rot", args->options.noise_rot_deg, "rotation noise std per axis, deg").show_default();
  demo.option("--seed", args->options.seed, "random seed (std::mt19937_64)").show_default();
  demo.option("--max-samples", args->max_samples, "most samples to write, a guard against typos").show_default();
  demo.callback([args] { run_valve_demo(*args); });

  auto ra = std::make_shared<RetargetArgs>();
  Command rt = app.subcommand(
      "retarget",
      "Convert a target-motion CSV (hand poses) into joint trajectories of a URDF robot with the predictive IK");
  rt.option("--urdf", ra->urdf, "robot description").required();
  Option targets_option =
      rt.option("--targets", ra->targets, "target-motion CSV (t, then F.px..F.qz per frame F, a link name)");
  Option bvh_option = rt.option("--bvh", ra->bvh, "BVH motion instead of --targets (needs --map)");
  rt.option("--map", ra->map, "human-to-robot map for --bvh (JSON, e.g. data/robots/hrp4_upper.map.json)")
      .needs(bvh_option);
  bvh_option.excludes(targets_option);
  rt.option("--method", ra->method, "standard | newmark | bspline").show_default();
  rt.option("--tasks", ra->tasks, "position | pose").show_default();
  rt.option("--out", ra->out, "output directory").show_default();
  rt.option("--joints", ra->joints,
            "QP variables: paths (the joints on the task frames' root paths), all, or NAME,NAME,... (the others "
            "hold their initial posture)")
      .show_default();
  rt.option("--dt", ra->options.dt, "IK time step, s").show_default();
  rt.option("--gain", ra->options.gain, "K of the error dynamics, 1/s").show_default();
  rt.option("--slack-weight", ra->options.slack_weight, "lambda of the position rows").show_default();
  rt.option("--orientation-length", ra->options.orientation_length, "L (m): orientation rows get lambda L^2")
      .show_default();
  rt.option("--vel-weight", ra->options.velocity_weight, "Q_qdot = w I").show_default();
  rt.option("--acc-weight", ra->options.acceleration_weight, "Q_qddot = w I").show_default();
  rt.option("--posture-weight", ra->options.posture_weight, "Q_q = w I towards the initial posture").show_default();
  rt.option("--acc-limit", ra->options.acceleration_limit, "acceleration limit for joints without one, rad/s^2")
      .show_default();
  rt.option("--knot-spacing", ra->options.knot_spacing, "B-spline h, s").show_default();
  rt.option("--pre-roll", ra->options.pre_roll, "s of standard IK onto the first target before t0").show_default();
  rt.option("--time-scale", ra->time_scale, "multiply the motion's times by S (> 1 slows it down)").show_default();
  rt.option("--snapshots", ra->snapshots, "number of posture snapshots (at most one per IK step)").show_default();
  rt.option("--max-steps", ra->max_steps, "most IK steps of one run (pre-roll and motion), a guard against typos")
      .show_default();
  rt.flag("--sweep", ra->sweep,
          "instead of one run: the standard IK over --sweep-vel-weights, Newmark and the B-spline over "
          "--sweep-acc-weights (sweep.csv, sweep.png)");
  rt.option("--sweep-vel-weights", ra->sweep_vel, "velocity weights of the standard IK for --sweep").show_default();
  rt.option("--sweep-acc-weights", ra->sweep_acc, "acceleration weights of the predictive methods for --sweep")
      .show_default();
  rt.flag("!--no-compare", ra->compare, "do not also run the standard IK for the comparison");
  rt.flag("!--no-plots", ra->plots, "do not write or render the figures");
  rt.callback([ra] {
    if (ra->targets.empty() && ra->bvh.empty())
      throw Error("retarget: give --targets CSV, or --bvh FILE --map MAP.json");
    if (!ra->bvh.empty() && ra->map.empty()) throw Error("--bvh " + ra->bvh + ": needs --map MAP.json");
    if (!ra->bvh.empty()) ra->targets = ra->bvh;  // names the input in messages and metrics.md
    ra->options.failure_dir = ra->out;            // failed QPs are written next to the results
    run_retarget(*ra);
  });
}

}  // namespace predik::cli
