// One PredictiveIK step (forward kinematics with J, Jdot, Jddot, QP assembly,
// ActiveSetSolver warm-started solve, state update) for each method on the
// planar arm of Sec. IV, the whole 800-step planar run with Newmark, and
// Newmark / B-spline steps on a Panda tracking a moving 6-D pose, as a
// compile-time 7-DoF SerialChain and as a KinematicTree loaded from URDF, and
// on JVRC-1's two wrists (6-D poses) with the QP restricted to the joints of
// the waist and both arms.
#include <benchmark/benchmark.h>

#include <cmath>

#include "predik/experiments/planar4.hpp"
#include "predik/ik/ik.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/spatial/sincos.hpp"
#include "predik/trajectory/trajectory.hpp"
#if defined(PREDIK_HAS_URDFDOM) && __has_include("predik/multibody/urdf.hpp")
#include "predik/multibody/urdf.hpp"
#include "predik/retarget/joint_selection.hpp"
#define PREDIK_BENCH_URDF 1
#endif

using namespace predik;
namespace p4 = predik::planar4;

namespace {

// ---- planar arm ----------------------------------------------------------
template <class Param>
void planar_step(benchmark::State& state, p4::Method method, Param param, bool eliminate = false) {
  const p4::Chain chain = p4::make_chain();
  p4::Options o;
  o.eliminate_slack = eliminate;
  auto ik =
      p4::make_ik(method, chain, param, o,
                  method == p4::Method::explicit_step ? JacobianPrediction::frozen : JacobianPrediction::second_order);
  int k = 0;
  for (auto _ : state) {
    if (k == o.steps) {  // restart the 4 s experiment (cheap; keeps the mix of active sets realistic)
      state.PauseTiming();
      ik.reset(0.0, p4::initial_q(), p4::Vec4::Zero(), p4::Vec4::Zero());
      k = 0;
      state.ResumeTiming();
    }
    auto r = ik.step();
    benchmark::DoNotOptimize(r);
    ++k;
  }
}

void BM_planar_standard(benchmark::State& s) { planar_step(s, p4::Method::standard, Euler<>(0.005)); }
void BM_planar_explicit(benchmark::State& s) { planar_step(s, p4::Method::explicit_step, ExplicitNextStep<>(0.005)); }
void BM_planar_newmark(benchmark::State& s) {
  planar_step(s, p4::Method::newmark, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0));
}
void BM_planar_bspline(benchmark::State& s) { planar_step(s, p4::Method::bspline, CubicBSpline<5, 8>(0.005, 0.02)); }
void BM_planar_bspline_eliminated(benchmark::State& s) {
  planar_step(s, p4::Method::bspline, CubicBSpline<5, 8>(0.005, 0.02), true);
}
/// The planar task as a callable type of its own (for the static path).
struct PlanarCircle {
  p4::Reference ref;
  void operator()(const double& t, TaskReference<double>& out) const {
    out.pose.R.setIdentity();
    out.pose.p << ref.position(t), 0.0;
    out.velocity.setZero();
    out.velocity.segment<2>(3) = ref.velocity(t);
  }
};

/// The planar B-spline step on the static path (same problem as BM_planar_bspline). With Kinds = limit::all
/// the QP has rows for every limit kind at every instant; the arm limits only velocities, which
/// limit_kinds<limit::velocity> tells at compile time (BM_planar_static_bspline_limited; `_eliminated`:
/// eliminate_slack(limit_kinds<limit::velocity>(tasks(...))), 8 variables and 32 rows).
template <unsigned Kinds = limit::all, bool Eliminated = false>
void planar_static_bspline(benchmark::State& state) {
  const p4::Chain chain = p4::make_chain();
  p4::Options o;
  const PlanarCircle c{p4::Reference(p4::tip_position(chain, p4::initial_q()))};
  auto set =
      tasks(PositionTask<PlanarCircle, axes::xy>{.frame = "tip", .reference = c, .gain = o.K, .weight = o.lambda});
  auto task_container = [&] {
    if constexpr (Kinds == limit::all)
      return set;
    else if constexpr (Eliminated)
      return eliminate_slack(limit_kinds<Kinds>(set));
    else
      return limit_kinds<Kinds>(set);
  };
  PredictiveIK ik(chain, CubicBSpline<5, 8>(0.005, 0.02), task_container(),
                  {.velocity_weight = o.w_vel, .acceleration_weight = o.w_acc});
  ik.solver().settings().tolerance = o.solver_tolerance;
  ik.reset(0.0, p4::initial_q());
  int k = 0;
  for (auto _ : state) {
    if (k == o.steps) {
      state.PauseTiming();
      ik.reset(0.0, p4::initial_q());
      k = 0;
      state.ResumeTiming();
    }
    auto r = ik.step();
    benchmark::DoNotOptimize(r);
    ++k;
  }
}

BENCHMARK(BM_planar_standard);
BENCHMARK(BM_planar_explicit);
BENCHMARK(BM_planar_newmark);
BENCHMARK(BM_planar_bspline);
BENCHMARK(BM_planar_bspline_eliminated);
void BM_planar_static_bspline(benchmark::State& s) { planar_static_bspline(s); }
void BM_planar_static_bspline_limited(benchmark::State& s) { planar_static_bspline<limit::velocity>(s); }
void BM_planar_static_bspline_eliminated_limited(benchmark::State& s) {
  planar_static_bspline<limit::velocity, true>(s);
}
BENCHMARK(BM_planar_static_bspline);
BENCHMARK(BM_planar_static_bspline_limited);
BENCHMARK(BM_planar_static_bspline_eliminated_limited);

/// The whole 800-step run (IK built once outside the loop, reset inside).
void BM_planar_run_newmark(benchmark::State& state) {
  const p4::Chain chain = p4::make_chain();
  p4::Options o;
  auto ik = p4::make_ik(p4::Method::newmark, chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), o,
                        JacobianPrediction::second_order);
  for (auto _ : state) {
    ik.reset(0.0, p4::initial_q(), p4::Vec4::Zero(), p4::Vec4::Zero());
    for (int k = 0; k < o.steps; ++k) {
      auto r = ik.step();
      benchmark::DoNotOptimize(r);
    }
  }
}
BENCHMARK(BM_planar_run_newmark)->Unit(benchmark::kMicrosecond);

// ---- Panda, 6-D pose -------------------------------------------------------
// Joint origins of panda.urdf (franka_description via example-robot-data): rpy is a roll of +-pi/2.
using PandaChain = SerialChain<double, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ>;

PandaChain make_panda_chain() {
  const double h = M_PI / 2;
  const double roll[7] = {0, -h, h, h, -h, h, h};
  const double xyz[7][3] = {{0, 0, 0.333},       {0, 0, 0}, {0, -0.316, 0}, {0.0825, 0, 0},
                            {-0.0825, 0.384, 0}, {0, 0, 0}, {0.088, 0, 0}};
  PandaChain::Placements pl;
  for (int i = 0; i < 7; ++i) {
    pl[std::size_t(i)].R = Eigen::AngleAxisd(roll[i], Eigen::Vector3d::UnitX()).toRotationMatrix();
    pl[std::size_t(i)].p = Eigen::Vector3d(xyz[i][0], xyz[i][1], xyz[i][2]);
  }
  PandaChain c(pl);
  Transform<double> flange = Transform<double>::Identity();
  flange.p = Eigen::Vector3d(0, 0, 0.107);
  c.add_frame("panda_link8", 6, flange);
  c.set_velocity_limit((PandaChain::Vector() << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished());
  return c;
}

Eigen::Matrix<double, 7, 1> panda_q0() {
  return (Eigen::Matrix<double, 7, 1>() << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785).finished();
}

/// q0 for a model with nv >= 7 (the URDF model also has the two finger coordinates, left at 0).
const PandaChain& panda_chain();

template <class Model>
Eigen::VectorXd panda_start(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv());
  q.head<7>() = panda_q0();
  return q;
}

/// A circle of radius 0.1 m in the y-z plane around the start pose, with a slow roll about the world z axis.
/// Written as a control loop would write it: three sine-cosine pairs (predik's own sincos, the one the
/// kinematics use) and the z rotation built from its sine and cosine.
struct PandaCircle {
  Transform<double> start;
  void operator()(const double& t, TaskReference<double>& out) const {
    const double w = 1.0, r = 0.1, wz = 0.3;
    double s, c, sz, cz, sa, ca;
    detail::sincos(w * t, s, c);
    detail::sincos(wz * t, sz, cz);
    detail::sincos(0.2 * sz, sa, ca);
    out.pose.p = start.p + Eigen::Vector3d(0, r * s, r * (c - 1));
    Eigen::Matrix3d rz;
    rz << ca, -sa, 0, sa, ca, 0, 0, 0, 1;
    out.pose.R.noalias() = rz * start.R;
    out.velocity << 0, 0, 0.2 * wz * cz, 0, r * w * c, -r * w * s;
  }
};

template <class Model>
PandaCircle panda_circle(const Model& model) {
  typename Model::Data d(model);
  forward_kinematics(model, d, typename Model::Vector(panda_start(model)));
  return PandaCircle{frame_placement(model, d, model.frame_index("panda_link8"))};
}

template <class Model>
Task<double> panda_task(const Model& model) {
  return Task<double>("panda_link8", TaskKind::pose, panda_circle(model), 10.0, 1000.0);
}

/// The same step on the static path: a TaskSet with the callable's own type, fixed-size QP and solver.
template <bool Eliminated = false, class Param>
void panda_static_step(benchmark::State& state, Param param) {
  const auto& model = panda_chain();
  auto set = tasks(PoseTask{.frame = "panda_link8", .reference = panda_circle(model)});
  auto make = [&] {
    if constexpr (Eliminated)
      return PredictiveIK(model, param, eliminate_slack(set), {.velocity_weight = 1e-3, .acceleration_weight = 1e-4});
    else
      return PredictiveIK(model, param, set, {.velocity_weight = 1e-3, .acceleration_weight = 1e-4});
  };
  auto ik = make();
  const Eigen::Matrix<double, 7, 1> q0 = panda_q0();
  ik.reset(0.0, q0);
  int k = 0, failures = 0;
  for (auto _ : state) {
    if (k == 2000) {
      state.PauseTiming();
      ik.reset(0.0, q0);
      k = 0;
      state.ResumeTiming();
    }
    auto r = ik.step();
    failures += r.status == QpStatus::optimal ? 0 : 1;
    benchmark::DoNotOptimize(r);
    ++k;
  }
  state.counters["failures"] = failures;
}

template <class Model, class Param>
void panda_step(benchmark::State& state, const Model& model, Param param, bool eliminate) {
  using IK = PredictiveIK<Model, Param, ActiveSetSolver<double>>;
  typename IK::Settings s;
  s.eliminate_slack = eliminate;
  const Eigen::Index n = model.nv();
  s.velocity_weight = Eigen::VectorXd::Constant(n, 1e-3);
  s.acceleration_weight = Eigen::VectorXd::Constant(n, 1e-4);
  IK ik(model, param, {panda_task(model)}, s);
  const Eigen::VectorXd q0 = panda_start(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  ik.reset(0.0, q0, zero, zero);
  int k = 0, failures = 0;
  for (auto _ : state) {
    if (k == 2000) {
      state.PauseTiming();
      ik.reset(0.0, q0, zero, zero);
      k = 0;
      state.ResumeTiming();
    }
    auto r = ik.step();
    failures += r.status == QpStatus::optimal ? 0 : 1;
    benchmark::DoNotOptimize(r);
    ++k;
  }
  state.counters["failures"] = failures;
}

const PandaChain& panda_chain() {
  static const PandaChain c = make_panda_chain();
  return c;
}

void BM_panda_chain_newmark(benchmark::State& s) {
  panda_step(s, panda_chain(), NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), false);
}
void BM_panda_chain_newmark_eliminated(benchmark::State& s) {
  panda_step(s, panda_chain(), NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), true);
}
void BM_panda_chain_bspline(benchmark::State& s) {
  panda_step(s, panda_chain(), CubicBSpline<5, 8>(0.005, 0.02), false);
}
void BM_panda_chain_bspline_eliminated(benchmark::State& s) {
  panda_step(s, panda_chain(), CubicBSpline<5, 8>(0.005, 0.02), true);
}
void BM_panda_static_newmark(benchmark::State& s) { panda_static_step(s, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0)); }
void BM_panda_static_bspline(benchmark::State& s) { panda_static_step(s, CubicBSpline<5, 8>(0.005, 0.02)); }
void BM_panda_static_newmark_eliminated(benchmark::State& s) {
  panda_static_step<true>(s, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0));
}
void BM_panda_static_bspline_eliminated(benchmark::State& s) {
  panda_static_step<true>(s, CubicBSpline<5, 8>(0.005, 0.02));
}
BENCHMARK(BM_panda_chain_newmark);
BENCHMARK(BM_panda_chain_newmark_eliminated);
BENCHMARK(BM_panda_static_newmark);
BENCHMARK(BM_panda_static_newmark_eliminated);
BENCHMARK(BM_panda_chain_bspline);
BENCHMARK(BM_panda_chain_bspline_eliminated);
BENCHMARK(BM_panda_static_bspline);
BENCHMARK(BM_panda_static_bspline_eliminated);

#ifdef PREDIK_BENCH_URDF
const KinematicTree<double>& panda_tree() {
  static const KinematicTree<double> t = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/panda.urdf");
  return t;
}
void BM_panda_urdf_newmark(benchmark::State& s) {
  panda_step(s, panda_tree(), NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), false);
}
void BM_panda_urdf_newmark_eliminated(benchmark::State& s) {
  panda_step(s, panda_tree(), NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), true);
}
void BM_panda_urdf_bspline(benchmark::State& s) { panda_step(s, panda_tree(), CubicBSpline<5, 8>(0.005, 0.02), false); }
void BM_panda_urdf_bspline_eliminated(benchmark::State& s) {
  panda_step(s, panda_tree(), CubicBSpline<5, 8>(0.005, 0.02), true);
}
BENCHMARK(BM_panda_urdf_newmark);
BENCHMARK(BM_panda_urdf_newmark_eliminated);
BENCHMARK(BM_panda_urdf_bspline);
BENCHMARK(BM_panda_urdf_bspline_eliminated);

// ---- JVRC-1, both wrists as 6-D poses, QP on the waist and arms --------------------------------
/// JVRC-1 (data/robots/jvrc1.urdf) reduced to the coordinates on the root paths of both wrists (the
/// waist and both arms, 17; task_path_coordinates), every other joint fixed at the middle of its
/// limits (fix_joints), as the retargeting driver does; q0: the kept joints at mid-range.
struct Jvrc1Arms {
  KinematicTree<double> model;
  Eigen::VectorXd q0;
};

const Jvrc1Arms& jvrc1_arms() {
  static const Jvrc1Arms arms = [] {
    const KinematicTree<double> full = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/jvrc1.urdf");
    const Eigen::VectorXd mid = mid_range_posture(full);
    const auto keep = task_path_coordinates(full, {full.frame_index("R_WRIST_Y_S"), full.frame_index("L_WRIST_Y_S")});
    return Jvrc1Arms{fix_joints(full, mid, keep), kept_coordinates(mid, keep)};
  }();
  return arms;
}

/// The two JVRC-1 runs. reach (4.19 s): each wrist moves from its start pose 0.3 m forward, 0.5 m outward
/// and 0.1 m up and back, 0.5 (1 - cos 1.5 t) of the way, rolling 0.3 rad about the world z axis on the way;
/// the target leaves the arm's workspace (tracking error up to 0.37 m), so the arm joints stop at their
/// position and velocity limits (the robot's own) and leave them on the way back. circle (4 s): the run of
/// dump_ik_qps's JVRC-1 sequences, each wrist on a circle of radius 0.15 m in the y-z plane at 3 rad/s (the
/// two 1.5 rad apart) around its start pose with a roll of 0.2 sin(0.3 t), and the velocity limits scaled by
/// 0.03, so that about 22 limit rows are active at every step.
enum class Jvrc1Run { reach, circle };

Task<double> jvrc1_wrist_task(const KinematicTree<double>& model, const Eigen::VectorXd& q0, const std::string& frame,
                              Jvrc1Run run, double side) {
  KinematicTreeData<double> d(model);
  forward_kinematics(model, d, q0);
  const Transform<double> start = frame_placement(model, d, model.frame_index(frame));
  auto z_roll = [](double angle) {
    double s, c;
    detail::sincos(angle, s, c);
    Eigen::Matrix3d rz;
    rz << c, -s, 0, s, c, 0, 0, 0, 1;
    return rz;
  };
  if (run == Jvrc1Run::reach) {
    const Eigen::Vector3d to(0.3, 0.5 * side, 0.1);
    return Task<double>(
        frame, TaskKind::pose,
        [start, to, z_roll](const double& t, TaskReference<double>& out) {
          const double w = 1.5;
          double s, c;
          detail::sincos(w * t, s, c);
          const double a = 0.5 * (1.0 - c), da = 0.5 * w * s;
          out.pose.p = start.p + a * to;
          out.pose.R.noalias() = z_roll(0.3 * a) * start.R;
          out.velocity << 0, 0, 0.3 * da, da * to;
        },
        10.0, 1000.0);
  }
  const double phase = side > 0 ? 1.5 : 0.0;
  return Task<double>(
      frame, TaskKind::pose,
      [start, phase, z_roll](const double& t, TaskReference<double>& out) {
        const double r = 0.15, w = 3.0, wz = 0.3;
        double ss, cs, sz, cz, sp, cp;
        detail::sincos(w * t + phase, ss, cs);
        detail::sincos(wz * t, sz, cz);
        detail::sincos(phase, sp, cp);
        out.pose.p = start.p + Eigen::Vector3d(0, r * (ss - sp), r * (cs - cp));
        out.pose.R.noalias() = z_roll(0.2 * sz) * start.R;
        out.velocity << 0, 0, 0.2 * wz * cz, 0, r * w * cs, -r * w * ss;
      },
      10.0, 1000.0);
}

/// One warm-started step per iteration along the run (restarted from q0 at rest at its end).
template <class Param>
void jvrc1_step(benchmark::State& state, Param param, bool eliminate, Jvrc1Run run) {
  const Jvrc1Arms& arms = jvrc1_arms();
  const KinematicTree<double>& model = arms.model;
  using IK = PredictiveIK<KinematicTree<double>, Param, ActiveSetSolver<double>>;
  typename IK::Settings s;
  s.eliminate_slack = eliminate;
  const Eigen::Index n = model.nv();
  s.velocity_weight = Eigen::VectorXd::Constant(n, 1e-3);
  s.acceleration_weight = Eigen::VectorXd::Constant(n, 1e-4);
  if (run == Jvrc1Run::circle) s.velocity_limit = 0.03 * model.velocity_limit();
  IK ik(model, param,
        {jvrc1_wrist_task(model, arms.q0, "R_WRIST_Y_S", run, -1.0),
         jvrc1_wrist_task(model, arms.q0, "L_WRIST_Y_S", run, 1.0)},
        s);
  const int steps = run == Jvrc1Run::reach ? 838 : 800;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  ik.reset(0.0, arms.q0, zero, zero);
  int k = 0;
  long failures = 0, iterations = 0, active = 0;
  for (auto _ : state) {
    if (k == steps) {
      state.PauseTiming();
      ik.reset(0.0, arms.q0, zero, zero);
      k = 0;
      state.ResumeTiming();
    }
    auto r = ik.step();
    failures += r.status == QpStatus::optimal ? 0 : 1;
    iterations += r.iterations;
    benchmark::DoNotOptimize(r);
    ++k;
    // active limit sides (bounds for Newmark, rows for B-splines; about 0.1 us)
    const auto& res = ik.result();
    for (Eigen::Index i = 0; i < res.active_bounds.size(); ++i)
      active += res.active_bounds(i) == ActiveSide::lower || res.active_bounds(i) == ActiveSide::upper;
    for (Eigen::Index j = 0; j < res.active_rows.size(); ++j)
      active += res.active_rows(j) == ActiveSide::lower || res.active_rows(j) == ActiveSide::upper;
  }
  state.counters["failures"] = double(failures);
  state.counters["iters"] = benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
  state.counters["active"] = benchmark::Counter(double(active), benchmark::Counter::kAvgIterations);
  state.SetLabel("nv=" + std::to_string(n) + " n=" + std::to_string(ik.num_variables()) +
                 " m=" + std::to_string(ik.num_rows()));
}

const NewmarkBeta<> jvrc1_newmark(0.005, 0.5, 11.0 / 12.0);
const CubicBSpline<5, 8> jvrc1_bspline(0.005, 0.02);
void BM_jvrc1_newmark(benchmark::State& s) { jvrc1_step(s, jvrc1_newmark, false, Jvrc1Run::reach); }
void BM_jvrc1_newmark_eliminated(benchmark::State& s) { jvrc1_step(s, jvrc1_newmark, true, Jvrc1Run::reach); }
void BM_jvrc1_bspline(benchmark::State& s) { jvrc1_step(s, jvrc1_bspline, false, Jvrc1Run::reach); }
void BM_jvrc1_bspline_eliminated(benchmark::State& s) { jvrc1_step(s, jvrc1_bspline, true, Jvrc1Run::reach); }
void BM_jvrc1_circle_newmark(benchmark::State& s) { jvrc1_step(s, jvrc1_newmark, false, Jvrc1Run::circle); }
void BM_jvrc1_circle_bspline(benchmark::State& s) { jvrc1_step(s, jvrc1_bspline, false, Jvrc1Run::circle); }
void BM_jvrc1_circle_bspline_eliminated(benchmark::State& s) { jvrc1_step(s, jvrc1_bspline, true, Jvrc1Run::circle); }
BENCHMARK(BM_jvrc1_newmark);
BENCHMARK(BM_jvrc1_newmark_eliminated);
BENCHMARK(BM_jvrc1_bspline);
BENCHMARK(BM_jvrc1_bspline_eliminated);
BENCHMARK(BM_jvrc1_circle_newmark);
BENCHMARK(BM_jvrc1_circle_bspline);
BENCHMARK(BM_jvrc1_circle_bspline_eliminated);
#endif

}  // namespace

BENCHMARK_MAIN();
