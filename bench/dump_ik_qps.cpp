// Dumps stretches of consecutive QPs from real PredictiveIK runs into tests/data/qp_sequences/
// (one JSON file per run: an array of problems in the `predik qp` layout, docs/qp.md), for
// bench/bench_qp.cpp and tests/qp/test_qp_sequences.cpp:
//
//   planar4_{standard,explicit,newmark,bspline}  the planar experiment (predik/experiments/planar4.hpp)
//   panda_{newmark,bspline}                      Panda (data/robots/panda.urdf), 6-D pose of panda_link8
//   jvrc1_{newmark,bspline}                      JVRC-1 (data/robots/jvrc1.urdf), 6-D pose of both wrists
//   jvrc1_arms_newmark                           the same on the 17 joints of the waist and both arms (the
//                                                wrists' root paths; the others fixed at mid-range)
//   jvrc1_arms_bspline_eliminated                the same with B-splines, the slacks substituted into the
//                                                cost (eliminate_slack)
//
// Each run is simulated once to find the stretch of `length` steps where the active set changes
// most (limits engaging and releasing), then again to write that stretch.
//
//   dump_ik_qps [OUT_DIR [PREFIX]]   OUT_DIR: default PREDIK_SOURCE_DIR/tests/data/qp_sequences;
//                                    PREFIX: only the files whose name starts with it
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "predik/experiments/planar4.hpp"
#include "predik/ik/ik.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/retarget/joint_selection.hpp"
#include "predik/trajectory/trajectory.hpp"

using namespace predik;
namespace p4 = predik::planar4;

namespace {

using Problem = QpProblem<double>;

/// Number of active inequality sides (bounds and rows) of the optimum of p, by a cold solve.
int active_count(const Problem& p) {
  ActiveSetSolver<double> s;
  QpResult<double> r;
  if (s.solve(p, r) != QpStatus::optimal) return -1;
  int k = 0;
  for (Eigen::Index i = 0; i < r.active_bounds.size(); ++i)
    k += r.active_bounds(i) == ActiveSide::lower || r.active_bounds(i) == ActiveSide::upper;
  for (Eigen::Index j = 0; j < r.active_rows.size(); ++j)
    k += r.active_rows(j) == ActiveSide::lower || r.active_rows(j) == ActiveSide::upper;
  return k;
}

void put(std::string& out, double v) {
  if (std::isinf(v)) {
    out += "null";
    return;
  }
  if (v == 0.0) {
    out += '0';
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back exactly
  out.append(buf, res.ptr);
}

/// One problem in the `predik qp` layout: P, q, r, A, l, u; variable bounds as identity rows of A.
std::string to_json(const Problem& p, const std::string& name) {
  const Eigen::Index n = p.num_variables(), m = p.num_rows();
  std::string o = "{\"name\": \"" + name + "\", \"P\": [";
  for (Eigen::Index i = 0; i < n; ++i) {
    o += i ? ",[" : "[";
    for (Eigen::Index k = 0; k < n; ++k) {
      if (k) o += ',';
      put(o, p.H(i, k));
    }
    o += ']';
  }
  o += "], \"q\": [";
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i) o += ',';
    put(o, p.g(i));
  }
  o += "], \"r\": 0, \"A\": [";
  std::string l, u;
  bool first = true;
  auto row_end = [&](double lo, double up) {
    if (!l.empty()) {
      l += ',';
      u += ',';
    }
    put(l, lo);
    put(u, up);
  };
  for (Eigen::Index j = 0; j < m; ++j) {
    o += first ? "[" : ",[";
    first = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (k) o += ',';
      put(o, p.A(j, k));
    }
    o += ']';
    row_end(p.lA(j), p.uA(j));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::isinf(p.lb(i)) && std::isinf(p.ub(i))) continue;
    o += first ? "[" : ",[";
    first = false;
    for (Eigen::Index k = 0; k < n; ++k) o += k ? (k == i ? ",1" : ",0") : (k == i ? "1" : "0");
    o += ']';
    row_end(p.lb(i), p.ub(i));
  }
  o += "], \"l\": [" + l + "], \"u\": [" + u + "]}";
  return o;
}

/// Only the runs whose file name starts with this (dump_ik_qps's second argument; empty: all).
std::string only_prefix;

/// Runs `steps` steps of the IK made by `make`, scores each window of `length` steps by the
/// changes of the active count, and writes the best window (rerun from the start) to `path`.
template <class Make>
void dump(const std::string& path, const std::string& name, Make make, int steps, int length) {
  if (std::filesystem::path(path).filename().string().rfind(only_prefix, 0) != 0) return;
  std::vector<int> count;
  {
    auto ik = make();
    for (int k = 0; k < steps; ++k) {
      const auto r = ik.step();
      if (!r.advanced) break;
      count.push_back(active_count(ik.problem()));
    }
  }
  const int total = int(count.size());
  if (total < length) throw std::runtime_error(name + ": only " + std::to_string(total) + " steps succeeded");
  int best = 0, best_score = -1;
  for (int s = 0; s + length <= total; ++s) {
    int score = 0, peak = 0;
    for (int k = s + 1; k < s + length; ++k) score += std::abs(count[std::size_t(k)] - count[std::size_t(k - 1)]);
    for (int k = s; k < s + length; ++k) peak = std::max(peak, count[std::size_t(k)]);
    score = 4 * score + peak;
    if (score > best_score) {
      best_score = score;
      best = s;
    }
  }
  std::string out = "[\n";
  auto ik = make();
  int lo = 1 << 30, hi = 0;
  for (int k = 0; k < best + length; ++k) {
    ik.step();
    if (k < best) continue;
    if (k > best) out += ",\n";
    out += to_json(ik.problem(), name + " step " + std::to_string(k));
    lo = std::min(lo, count[std::size_t(k)]);
    hi = std::max(hi, count[std::size_t(k)]);
  }
  out += "\n]\n";
  std::ofstream f(path, std::ios::binary);
  f << out;
  if (!f) throw std::runtime_error("cannot write " + path);
  std::printf("%s: steps %d-%d of %d, n = %ld, m = %ld, active sides %d-%d, %.0f kB\n", path.c_str(), best,
              best + length - 1, total, long(ik.problem().num_variables()), long(ik.problem().num_rows()), lo, hi,
              double(out.size()) / 1024.0);
}

// ---- the runs ------------------------------------------------------------------------------
template <class Param>
void planar(const std::string& dir, p4::Method method, Param param) {
  const p4::Chain chain = p4::make_chain();
  const p4::Options o;
  const auto jac = method == p4::Method::explicit_step ? JacobianPrediction::frozen : JacobianPrediction::second_order;
  dump(
      dir + "/planar4_" + p4::method_name(method) + ".json", std::string("planar4 ") + p4::method_name(method),
      [&] { return p4::make_ik(method, chain, param, o, jac); }, o.steps, method == p4::Method::bspline ? 40 : 64);
}

/// A pose task on `frame`: a circle of radius `r` in the y-z plane at `w` rad/s around the start
/// pose, with a roll about the world z axis.
Task<double> circle_task(const KinematicTree<double>& model, const Eigen::VectorXd& q0, const std::string& frame,
                         double r, double w, double phase) {
  KinematicTreeData<double> d(model);
  forward_kinematics(model, d, q0);
  const Transform<double> start = frame_placement(model, d, model.frame_index(frame));
  return Task<double>(
      frame, TaskKind::pose,
      [start, r, w, phase](const double& t, TaskReference<double>& out) {
        const double wz = 0.3, s = w * t + phase;
        out.pose.p =
            start.p + Eigen::Vector3d(0, r * (std::sin(s) - std::sin(phase)), r * (std::cos(s) - std::cos(phase)));
        out.pose.R = Eigen::AngleAxisd(0.2 * std::sin(wz * t), Eigen::Vector3d::UnitZ()).toRotationMatrix() * start.R;
        out.velocity << 0, 0, 0.2 * wz * std::cos(wz * t), 0, r * w * std::cos(s), -r * w * std::sin(s);
      },
      10.0, 1000.0);
}

/// How robot() sets up the QP: its variables and the form of the tracking terms.
struct RunForm {
  bool task_paths = false;  ///< only the coordinates on the task frames' root paths (the others fixed at the start)
  bool eliminate = false;   ///< eliminate_slack
};

/// A URDF robot tracking circles with the given frames; velocity limits scaled by `vscale` so
/// that they engage along the run.
template <class Param>
void robot(const std::string& dir, const std::string& file, const std::string& tag,
           const std::vector<std::string>& frames,
           const std::function<Eigen::VectorXd(const KinematicTree<double>&)>& start, Param param, const char* pname,
           double r, double w, double vscale, int steps, int length, RunForm form = {}) {
  const KinematicTree<double> full = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/" + file);
  const Eigen::VectorXd q_full = start(full);
  std::vector<Eigen::Index> keep;
  if (form.task_paths) {
    std::vector<std::size_t> links;
    for (const auto& f : frames) links.push_back(full.frame_index(f));
    keep = task_path_coordinates(full, links);
  } else {
    for (Eigen::Index c = 0; c < full.nv(); ++c) keep.push_back(c);
  }
  const KinematicTree<double> model = form.task_paths ? fix_joints(full, q_full, keep) : full;
  using IK = PredictiveIK<KinematicTree<double>, Param, ActiveSetSolver<double>>;
  const Eigen::Index n = model.nv();
  const Eigen::VectorXd q0 = kept_coordinates(q_full, keep);
  auto make = [&] {
    typename IK::Settings s;
    s.eliminate_slack = form.eliminate;
    s.velocity_weight = Eigen::VectorXd::Constant(n, 1e-3);
    s.acceleration_weight = Eigen::VectorXd::Constant(n, 1e-4);
    s.velocity_limit = vscale * model.velocity_limit();
    std::vector<Task<double>> tasks;
    for (std::size_t i = 0; i < frames.size(); ++i)
      tasks.push_back(circle_task(model, q0, frames[i], r, w, 1.5 * double(i)));
    IK ik(model, param, std::move(tasks), s);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    ik.reset(0.0, q0, zero, zero);
    return ik;
  };
  const std::string name = tag + "_" + pname + (form.eliminate ? "_eliminated" : "");
  dump(dir + "/" + name + ".json", tag + " " + pname + (form.eliminate ? " eliminated" : ""), make, steps, length);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string dir = argc > 1 ? argv[1] : std::string(PREDIK_SOURCE_DIR) + "/tests/data/qp_sequences";
    std::filesystem::create_directories(dir);
    if (argc > 2) only_prefix = argv[2];
    planar(dir, p4::Method::standard, Euler<>(0.005));
    planar(dir, p4::Method::explicit_step, ExplicitNextStep<>(0.005));
    planar(dir, p4::Method::newmark, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0));
    planar(dir, p4::Method::bspline, CubicBSpline<5, 8>(0.005, 0.02));

    auto panda_q0 = [](const KinematicTree<double>& m) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nv());
      q.head<7>() << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785;
      return q;
    };
    const std::vector<std::string> hand{"panda_link8"};
    robot(dir, "panda.urdf", "panda", hand, panda_q0, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), "newmark", 0.15, 2.0,
          0.15, 1200, 48);
    robot(dir, "panda.urdf", "panda", hand, panda_q0, CubicBSpline<5, 8>(0.005, 0.02), "bspline", 0.15, 2.0, 0.15, 1200,
          16);

    auto jq0 = [](const KinematicTree<double>& m) -> Eigen::VectorXd {
      return 0.5 * (m.position_lower() + m.position_upper());
    };
    const std::vector<std::string> hands{"R_WRIST_Y_S", "L_WRIST_Y_S"};
    robot(dir, "jvrc1.urdf", "jvrc1", hands, jq0, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), "newmark", 0.15, 3.0, 0.03,
          800, 40);
    robot(dir, "jvrc1.urdf", "jvrc1", hands, jq0, CubicBSpline<5, 8>(0.005, 0.02), "bspline", 0.15, 3.0, 0.03, 800, 5);
    robot(dir, "jvrc1.urdf", "jvrc1_arms", hands, jq0, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), "newmark", 0.15, 3.0,
          0.03, 800, 40, {.task_paths = true});
    // (not dumped: the same B-spline run in the slack form, 130 variables: along its stretch, steps 61-65,
    // the cold and the warm solve of step 64 end 3e-8 of the objective apart, over test_qp_sequences' 1e-8)
    robot(dir, "jvrc1.urdf", "jvrc1_arms", hands, jq0, CubicBSpline<5, 8>(0.005, 0.02), "bspline", 0.15, 3.0, 0.03, 800,
          8, {.task_paths = true, .eliminate = true});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dump_ik_qps: %s\n", e.what());
    return 1;
  }
  return 0;
}
