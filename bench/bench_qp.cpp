// QP benchmarks: ActiveSetSolver against its previous (Q R) form and NLopt SLSQP on
// drifting sequences of IK-shaped QPs (joints + slacks, joint box, J qd - s = b, diagonal H;
// warm and cold, n = 7 box-only to 120), on QP sequences dumped from real IK runs
// (tests/data/qp_sequences) and on the Maros-Meszaros problems of tests/data/qp.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "predik/io/qp_json.hpp"
#include "predik/qp/active_set.hpp"
#include "qp_previous_solver.hpp"
#if defined(PREDIK_HAS_NLOPT) && PREDIK_HAS_NLOPT
#include "predik/qp/nlopt_slsqp.hpp"
#endif

namespace {

constexpr int kSequence = 64;  // problems in one receding-horizon sequence

/// A sequence of IK-shaped QPs: nj joint velocities, ns slacks,
///   minimize 1/2 reg |qd|^2 + 1/2 lambda |s|^2  s.t.  J qd - s = b,  -qd_max <= qd <= qd_max,
/// where J and b drift slowly along the sequence (seeded). ns == 0 is the slack-eliminated
/// form of a 6-row task: minimize 1/2 qd^T (reg I + J^T J) qd - b^T J qd over the box only
/// (dense H, no rows).
template <int N, int M>
std::vector<predik::QpProblem<double, N, M>> ik_sequence(int nj, int ns, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int nt = ns > 0 ? ns : 6;  // task rows
  Eigen::MatrixXd J0(nt, nj), dJ(nt, nj);
  Eigen::VectorXd b0(nt), db(nt);
  for (int i = 0; i < nt; ++i) {
    for (int c = 0; c < nj; ++c) {
      J0(i, c) = gauss(rng);
      dJ(i, c) = gauss(rng);
    }
    b0(i) = 1.5 * gauss(rng);
    db(i) = gauss(rng);
  }
  std::vector<predik::QpProblem<double, N, M>> seq;
  for (int t = 0; t < kSequence; ++t) {
    const double s = 0.02 * t;
    predik::QpProblem<double, N, M> p(nj + ns, ns);
    const Eigen::MatrixXd J = J0 + 0.2 * std::sin(s) * dJ;
    const Eigen::VectorXd b = b0 + 0.3 * std::cos(s) * db;
    if (ns > 0) {
      p.H.setZero();
      p.H.diagonal().head(nj).setConstant(1e-2);
      p.H.diagonal().tail(ns).setConstant(1.0);
      p.hessian_diagonal = true;  // the IK's slack form: H is diagonal (read by ActiveSetSolver only)
      p.g.setZero();
      p.A.leftCols(nj) = J;
      p.A.rightCols(ns) = -Eigen::MatrixXd::Identity(ns, ns);
      p.lA = b;
      p.uA = p.lA;
    } else {
      p.H = J.transpose() * J;
      p.H.diagonal().array() += 1e-2;
      p.g = -J.transpose() * b;
    }
    p.lb.head(nj).setConstant(-0.3);
    p.ub.head(nj).setConstant(0.3);
    seq.push_back(p);
  }
  return seq;
}

template <class Solver, int N, int M>
void run_sequence(benchmark::State& state, int nj, int ns, bool warm) {
  const auto seq = ik_sequence<N, M>(nj, ns, 2026u + unsigned(nj));
  Solver solver;
  solver.reserve(nj + ns, ns);
  solver.settings().warm_start = warm;
  predik::QpResult<double, N, M> result(nj + ns, ns);
  std::size_t t = 0;
  long iterations = 0, failures = 0, solves = 0, active = 0;
  for (auto _ : state) {
    const auto st = solver.solve(seq[t], result);
    benchmark::DoNotOptimize(result.x.data());
    iterations += result.iterations;
    failures += st != predik::QpStatus::optimal;
    ++solves;
    t = (t + 1) % seq.size();
  }
  for (Eigen::Index i = 0; i < nj; ++i) active += result.active_bounds(i) != predik::ActiveSide::inactive;
  state.counters["iters"] = benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
  state.counters["fail"] = benchmark::Counter(double(failures), benchmark::Counter::kAvgIterations);
  state.counters["bounds"] = double(active);  // active joint bounds at the last solve
  (void)solves;
}

/// (joints, slacks) from the argument index: n = 7 (slack eliminated, box only), 13, 30, 60, 120
void shape(int arg, int& nj, int& ns) {
  static const int shapes[5][2] = {{7, 0}, {7, 6}, {24, 6}, {48, 12}, {96, 24}};
  nj = shapes[arg][0];
  ns = shapes[arg][1];
}

template <template <class, int, int> class S>
void ik_dynamic(benchmark::State& s, bool warm) {
  int nj, ns;
  shape(int(s.range(0)), nj, ns);
  s.SetLabel("n=" + std::to_string(nj + ns));
  run_sequence<S<double, Eigen::Dynamic, Eigen::Dynamic>, Eigen::Dynamic, Eigen::Dynamic>(s, nj, ns, warm);
}

// --- IK-shaped, active set: this solver and the previous one (bench/qp_previous_solver.hpp) ---
void BM_Ik13_ActiveSet_Fixed_Warm(benchmark::State& s) {
  run_sequence<predik::ActiveSetSolver<double, 13, 6>, 13, 6>(s, 7, 6, true);
}
void BM_Ik13_ActiveSet_Fixed_Cold(benchmark::State& s) {
  run_sequence<predik::ActiveSetSolver<double, 13, 6>, 13, 6>(s, 7, 6, false);
}
void BM_Ik13_Previous_Fixed_Warm(benchmark::State& s) {
  run_sequence<predik::PreviousActiveSetSolver<double, 13, 6>, 13, 6>(s, 7, 6, true);
}
void BM_Ik13_Previous_Fixed_Cold(benchmark::State& s) {
  run_sequence<predik::PreviousActiveSetSolver<double, 13, 6>, 13, 6>(s, 7, 6, false);
}
BENCHMARK(BM_Ik13_ActiveSet_Fixed_Warm);
BENCHMARK(BM_Ik13_ActiveSet_Fixed_Cold);
BENCHMARK(BM_Ik13_Previous_Fixed_Warm);
BENCHMARK(BM_Ik13_Previous_Fixed_Cold);

void BM_Ik_ActiveSet_Warm(benchmark::State& s) { ik_dynamic<predik::ActiveSetSolver>(s, true); }
void BM_Ik_ActiveSet_Cold(benchmark::State& s) { ik_dynamic<predik::ActiveSetSolver>(s, false); }
void BM_Ik_Previous_Warm(benchmark::State& s) { ik_dynamic<predik::PreviousActiveSetSolver>(s, true); }
void BM_Ik_Previous_Cold(benchmark::State& s) { ik_dynamic<predik::PreviousActiveSetSolver>(s, false); }
BENCHMARK(BM_Ik_ActiveSet_Warm)->DenseRange(0, 4);
BENCHMARK(BM_Ik_ActiveSet_Cold)->DenseRange(0, 4);
BENCHMARK(BM_Ik_Previous_Warm)->DenseRange(0, 4);
BENCHMARK(BM_Ik_Previous_Cold)->DenseRange(0, 4);

#if defined(PREDIK_HAS_NLOPT) && PREDIK_HAS_NLOPT
void BM_Ik_Slsqp_Warm(benchmark::State& s) { ik_dynamic<predik::NloptSlsqpSolver>(s, true); }
void BM_Ik_Slsqp_Cold(benchmark::State& s) { ik_dynamic<predik::NloptSlsqpSolver>(s, false); }
BENCHMARK(BM_Ik_Slsqp_Warm)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ik_Slsqp_Cold)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
#endif

// --- QP sequences dumped from real IK runs (tests/data/qp_sequences, bench/dump_ik_qps.cpp) ---
std::vector<predik::QpProblem<double>> read_sequence(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::vector<predik::QpProblem<double>> seq;
  for (std::size_t k = 0; k < j.size(); ++k)
    seq.push_back(predik::parse_qp_json(j[k], path + " [" + std::to_string(k) + "]").problem);
  return seq;
}

/// Solves the sequence in order, one problem per benchmark iteration (warm: along the sequence).
template <class Solver>
void run_dumped(benchmark::State& state, const std::vector<predik::QpProblem<double>>& seq, bool warm) {
  Solver solver;
  Eigen::Index n = 0, m = 0;
  for (const auto& p : seq) {
    n = std::max(n, p.num_variables());
    m = std::max(m, p.num_rows());
  }
  solver.reserve(n, m);
  solver.settings().warm_start = warm;
  predik::QpResult<double> result;
  std::size_t t = 0;
  long iterations = 0, failures = 0;
  for (auto _ : state) {
    const auto st = solver.solve(seq[t], result);
    benchmark::DoNotOptimize(result.x.data());
    iterations += result.iterations;
    failures += st != predik::QpStatus::optimal;
    t = (t + 1) % seq.size();
  }
  state.counters["iters"] = benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
  state.counters["fail"] = benchmark::Counter(double(failures), benchmark::Counter::kAvgIterations);
  state.SetLabel("n=" + std::to_string(n) + " m=" + std::to_string(m));
}

void register_sequences() {
  const std::string dir = std::string(PREDIK_SOURCE_DIR) + "/tests/data/qp_sequences";
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("bench_qp: no directory " + dir);
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    const auto seq = read_sequence(file);
    const std::string name = std::filesystem::path(file).stem().string();
    for (const bool warm : {false, true}) {
      const std::string mode = warm ? "_Warm/" : "_Cold/";
      benchmark::RegisterBenchmark(("BM_Seq_ActiveSet" + mode + name).c_str(), [seq, warm](benchmark::State& s) {
        run_dumped<predik::ActiveSetSolver<double>>(s, seq, warm);
      })->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("BM_Seq_Previous" + mode + name).c_str(), [seq, warm](benchmark::State& s) {
        run_dumped<predik::PreviousActiveSetSolver<double>>(s, seq, warm);
      })->Unit(benchmark::kMicrosecond);
    }
  }
}

// --- Maros-Meszaros ---------------------------------------------------------------
template <class Solver>
void run_file(benchmark::State& state, const predik::QpJsonFile& f) {
  Solver solver;
  solver.reserve(f.problem.num_variables(), f.problem.num_rows());
  predik::QpResult<double> result;
  long failures = 0;
  for (auto _ : state) {
    const auto st = solver.solve(f.problem, result);
    benchmark::DoNotOptimize(result.x.data());
    failures += st != predik::QpStatus::optimal;
  }
  state.counters["iters"] = double(result.iterations);
  state.counters["fail"] = benchmark::Counter(double(failures), benchmark::Counter::kAvgIterations);
}

void register_maros_meszaros() {
  const std::string dir = std::string(PREDIK_SOURCE_DIR) + "/tests/data/qp";
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("bench_qp: no directory " + dir);
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    const auto f = predik::read_qp_json(file);
    benchmark::RegisterBenchmark(("BM_MM_ActiveSet/" + f.name).c_str(), [f](benchmark::State& s) {
      run_file<predik::ActiveSetSolver<double>>(s, f);
    })->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_MM_Previous/" + f.name).c_str(), [f](benchmark::State& s) {
      run_file<predik::PreviousActiveSetSolver<double>>(s, f);
    })->Unit(benchmark::kMicrosecond);
#if defined(PREDIK_HAS_NLOPT) && PREDIK_HAS_NLOPT
    benchmark::RegisterBenchmark(("BM_MM_Slsqp/" + f.name).c_str(), [f](benchmark::State& s) {
      run_file<predik::NloptSlsqpSolver<double>>(s, f);
    })->Unit(benchmark::kMicrosecond);
#endif
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_maros_meszaros();
  register_sequences();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
