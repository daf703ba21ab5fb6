// predik.retarget: the retargeting driver of `predik retarget` (paper Sec.
// IV-C) on a target-motion CSV, a numpy array of the same columns, or a BVH
// motion with its human-to-robot map; joint trajectories and metrics out.
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/retarget/bvh_map.hpp"
#include "predik/retarget/driver.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/target_csv.hpp"

namespace predik::python {
namespace {

void require_file(const std::string& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileMissing(std::string("cannot open ") + what + " '" + path + "'");
}

/// As `predik retarget`: throws naming `name` unless lo <= value <= hi (so NaN fails too).
void require_range(const char* name, double value, double lo, double hi, const char* unit = "") {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << name << " " << value << ": must be in [" << lo << ", " << hi << "]" << unit;
    throw BadValue(s.str());
  }
}

/// A target motion from an array whose columns are those of the CSV (t, then
/// F.px, F.py, F.pz, F.qw, F.qx, F.qy, F.qz per frame): written as CSV text and
/// read by the CSV reader, so the checks and messages are the same.
TargetMotion motion_from_array(py::handle targets, py::handle frames) {
  if (frames.is_none()) throw BadValue("targets given as an array need frames=[names], one per 7 columns");
  const auto names = frames.cast<std::vector<std::string>>();
  const ArrayIn a(targets, "targets");
  const auto T = a.matrix(-1, static_cast<Eigen::Index>(1 + 7 * names.size()),
                          "expected (samples, " + std::to_string(1 + 7 * names.size()) +
                              "): t, then 7 columns for each of " + std::to_string(names.size()) + " frames");
  std::ostringstream csv;
  csv.precision(17);
  csv << "t";
  const char* suffix[] = {"px", "py", "pz", "qw", "qx", "qy", "qz"};
  for (const auto& f : names)
    for (const char* s : suffix) csv << ',' << f << '.' << s;
  csv << '\n';
  for (Eigen::Index k = 0; k < T.rows(); ++k) {
    for (Eigen::Index c = 0; c < T.cols(); ++c) csv << (c ? "," : "") << T(k, c);
    csv << '\n';
  }
  std::istringstream in(csv.str());
  return parse_target_csv(in, "targets", &std::cerr);
}

py::dict metrics_dict(const RetargetMetrics& m) {
  py::dict d;
  py::list frames;
  for (const auto& f : m.frames) {
    py::dict fd;
    fd["name"] = f.name;
    fd["position_rms"] = f.position_rms;
    fd["position_max"] = f.position_max;
    fd["rotation_rms"] = f.rotation_rms;
    fd["rotation_max"] = f.rotation_max;
    frames.append(fd);
  }
  d["frames"] = frames;
  d["acceleration_rms"] = m.acceleration_rms;
  d["acceleration_peak"] = m.acceleration_peak;
  d["acceleration_peak_joint"] = m.acceleration_peak_joint;
  d["acceleration_peak_time"] = m.acceleration_peak_time;
  d["jerk_rms"] = m.jerk_rms;
  d["jerk_peak"] = m.jerk_peak;
  d["velocity_peak"] = m.velocity_peak;
  d["position_violations"] = m.position_violations;
  d["velocity_violations"] = m.velocity_violations;
  d["acceleration_violations"] = m.acceleration_violations;
  d["limit_violations"] = m.limit_violations();
  d["limit_tolerance"] = m.limit_tolerance;
  d["failed_steps"] = m.failed_steps;
  d["step_mean_us"] = m.step_mean_us;
  d["step_median_us"] = m.step_median_us;
  d["step_max_us"] = m.step_max_us;
  return d;
}

py::dict retarget_py(py::handle urdf, py::handle targets, py::handle frames, py::handle bvh, py::handle map,
                     const std::string& method, const std::string& tasks, double dt, double gain, double slack_weight,
                     double orientation_length, double velocity_weight, double acceleration_weight,
                     double posture_weight, double beta, double gamma, double knot_spacing, double acceleration_limit,
                     double pre_roll, bool eliminate_slack, double max_steps, bool warnings) {
  RetargetOptions o;
  o.method = parse_retarget_method(method);
  o.tasks = parse_retarget_tasks(tasks);
  require_range("dt", dt, 1e-6, 1.0, " s");
  require_range("gain", gain, 0, 1e6, " 1/s");
  require_range("slack_weight", slack_weight, 1e-12, 1e12);
  require_range("orientation_length", orientation_length, 0, 1e3, " m");
  require_range("velocity_weight", velocity_weight, 0, 1e12);
  require_range("acceleration_weight", acceleration_weight, 0, 1e12);
  require_range("posture_weight", posture_weight, 0, 1e12);
  if (!(acceleration_limit > 0)) throw BadValue("acceleration_limit: must be positive (inf: no limit)");
  require_range("pre_roll", pre_roll, 0, 1e6, " s");
  require_range("max_steps", max_steps, 1, 1e12);
  if (!std::isfinite(beta) || !std::isfinite(gamma)) throw BadValue("beta, gamma: must be finite");
  if (o.method == RetargetMethod::bspline && !(knot_spacing >= 4 * dt && knot_spacing <= 1e3)) {
    std::ostringstream s;
    s << "knot_spacing " << knot_spacing << ": must be in [4 dt, 1000] s = [" << 4 * dt
      << ", 1000] s (the B-spline's 8 predicted steps of dt = " << dt << " s must fit in its 2 knot spans)";
    throw BadValue(s.str());
  }
  o.dt = dt;
  o.gain = gain;
  o.slack_weight = slack_weight;
  o.orientation_length = orientation_length;
  o.velocity_weight = velocity_weight;
  o.acceleration_weight = acceleration_weight;
  o.posture_weight = posture_weight;
  o.beta = beta;
  o.gamma = gamma;
  o.knot_spacing = knot_spacing;
  o.acceleration_limit = acceleration_limit;
  o.pre_roll = pre_roll;
  o.eliminate_slack = eliminate_slack;
  o.failure_warnings = warnings;

  std::unique_ptr<Robot> loaded;
  const Robot* robot = nullptr;
  if (py::isinstance<Robot>(urdf)) {
    robot = &urdf.cast<const Robot&>();
  } else {
    loaded = load_robot_file(urdf.cast<std::string>());
    robot = loaded.get();
  }
  const KinematicTree<double>& model = robot->model;
  if (model.nv() == 0)
    throw BadValue(robot->source + ": the robot has no moving joint (all " + std::to_string(model.joints().size()) +
                   " joints are fixed), nothing to retarget");
  TargetMotion motion;
  std::string source;
  if (!bvh.is_none()) {
    if (!targets.is_none()) throw BadValue("give targets or bvh (with map), not both");
    if (map.is_none()) throw BadValue("bvh: needs map (a human-to-robot map JSON)");
    const auto bvh_path = bvh.cast<std::string>(), map_path = map.cast<std::string>();
    require_file(bvh_path, "BVH file");
    require_file(map_path, "map file");
    BvhTargets from_bvh = read_bvh_targets(bvh_path, map_path, model);
    o.frame_tasks = from_bvh.tasks;
    motion = std::move(from_bvh.motion);
    source = bvh_path;
  } else if (targets.is_none()) {
    throw BadValue("give targets (a CSV path or an array) or bvh with map");
  } else if (py::isinstance<py::str>(targets)) {
    source = targets.cast<std::string>();
    require_file(source, "target CSV");
    motion = read_target_csv(source);
  } else {
    motion = motion_from_array(targets, frames);
    source = "targets";
  }
  for (const auto& name : motion.frames) {
    bool found = false;
    for (const auto& link : model.links()) found = found || link.name == name;
    if (!found) throw BadValue(source + ": target frame '" + name + "' is not a link of the robot in " + robot->source);
  }
  const double span = motion.t.back() - motion.t.front();
  const double run_steps = std::ceil(o.pre_roll / o.dt) + std::floor(span / o.dt);
  if (!(run_steps <= max_steps)) {
    std::ostringstream s;
    s << source << ": " << span << " s of motion";
    if (o.pre_roll > 0) s << " and a " << o.pre_roll << " s pre-roll";
    s << " at dt " << o.dt << " s make " << run_steps << " IK steps per run, more than max_steps " << max_steps;
    throw BadValue(s.str());
  }
  if (!(span / o.dt >= 1)) {
    std::ostringstream s;
    s << "dt " << o.dt << " s is longer than the target motion in " << source << " (" << span << " s)";
    throw BadValue(s.str());
  }
  RetargetResult r;
  RetargetMetrics metrics;
  {
    py::gil_scoped_release release;
    const ResampledMotion resampled = resample(motion, o.dt);
    r = retarget(model, resampled, o);
    metrics = compute_metrics(r, o.dt);
  }
  py::dict out;
  out["method"] = std::string(to_string(r.method));
  out["joint_names"] = r.joint_names;
  out["frames"] = r.frames;
  out["t"] = Eigen::Map<const Eigen::VectorXd>(r.t.data(), static_cast<Eigen::Index>(r.t.size())).eval();
  out["q"] = r.q;
  out["dq"] = r.dq;
  out["ddq"] = r.ddq;
  out["position_error"] = r.position_error;
  out["rotation_error"] = r.rotation_error;
  out["failed_steps"] = r.failed_steps;
  py::list failures;
  for (const auto& f : r.failures) {
    py::dict fd;
    fd["t"] = f.t;
    fd["status"] = std::string(to_string(f.status));
    failures.append(fd);
  }
  out["failures"] = failures;
  py::dict limits;
  limits["position_lower"] = r.lower;
  limits["position_upper"] = r.upper;
  limits["velocity"] = r.velocity_limit;
  limits["acceleration"] = r.acceleration_limit;
  out["limits"] = limits;
  out["initial_posture"] = r.initial_posture;
  out["metrics"] = metrics_dict(metrics);
  return out;
}

}  // namespace

void bind_retarget(py::module_& m) {
  const RetargetOptions d;
  m.def("retarget", &retarget_py, py::arg("urdf"), py::arg("targets") = py::none(), py::kw_only(),
        py::arg("frames") = py::none(), py::arg("bvh") = py::none(), py::arg("map") = py::none(),
        py::arg("method") = "newmark", py::arg("tasks") = "pose", py::arg("dt") = d.dt, py::arg("gain") = d.gain,
        py::arg("slack_weight") = d.slack_weight, py::arg("orientation_length") = d.orientation_length,
        py::arg("velocity_weight") = d.velocity_weight, py::arg("acceleration_weight") = d.acceleration_weight,
        py::arg("posture_weight") = d.posture_weight, py::arg("beta") = d.beta, py::arg("gamma") = d.gamma,
        py::arg("knot_spacing") = d.knot_spacing, py::arg("acceleration_limit") = d.acceleration_limit,
        py::arg("pre_roll") = d.pre_roll, py::arg("eliminate_slack") = d.eliminate_slack, py::arg("max_steps") = 1e5,
        py::arg("warnings") = true,
        "Retargets a target motion (CSV path, or an array with frames=[...], or bvh= with map=) onto a URDF robot "
        "(path or Robot) with the predictive IK, as `predik retarget`: {'t', 'q', 'dq', 'ddq', 'joint_names', "
        "'frames', 'position_error', 'rotation_error', 'failed_steps', 'failures', 'limits', 'metrics', ...}.");
}

}  // namespace predik::python
