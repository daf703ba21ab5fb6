// `predik qp FILE.json [--solver active-set|slsqp]`: solves one QP of the JSON
// format of io/qp_json.hpp and prints one JSON object on stdout:
//   {"status", "objective" (including r), "x", "iterations", "solve_time_us", ...}
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "predik/io/qp_json.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/qp/validate.hpp"
#if defined(PREDIK_HAS_NLOPT) && PREDIK_HAS_NLOPT
#include "predik/qp/nlopt_slsqp.hpp"
#endif

namespace predik::cli {
namespace {

struct QpOptions {
  std::string file;
  std::string solver = "active-set";
  int max_iterations = 0;  ///< 0: 1000 + 10 (n + m)
};

template <class Solver>
nlohmann::json run_solver(Solver& solver, const QpJsonFile& f, int max_iterations) {
  solver.settings().max_iterations = max_iterations;
  QpResult<double> result;
  const auto t0 = std::chrono::steady_clock::now();
  const QpStatus st = solver.solve(f.problem, result);
  const auto t1 = std::chrono::steady_clock::now();
  nlohmann::json out;
  out["status"] = std::string(to_string(st));
  const double obj = result.objective + f.r;
  if (std::isfinite(obj))
    out["objective"] = obj;
  else
    out["objective"] = nullptr;
  nlohmann::json x = nlohmann::json::array();
  for (Eigen::Index i = 0; i < result.x.size(); ++i) {
    if (std::isfinite(result.x(i)))
      x.push_back(result.x(i));
    else
      x.push_back(nullptr);
  }
  out["x"] = x;
  out["iterations"] = result.iterations;
  out["solve_time_us"] = std::chrono::duration<double, std::micro>(t1 - t0).count();
  if constexpr (requires { solver.info().reason; }) {
    if (st == QpStatus::numerical_issue && solver.info().reason[0] != '\0') out["reason"] = solver.info().reason;
  }
  return out;
}

void run_qp(const QpOptions& o) {
  QpJsonFile f;
  try {
    f = read_qp_json(o.file);
  } catch (const std::exception& e) {
    throw Error(std::string("qp: ") + e.what());
  }
  // the solvers are for convex QPs: refuse the rest with the reason, before solving
  const std::string defect = qp_problem_defect(f.problem);
  if (!defect.empty()) throw Error("qp: " + o.file + ": invalid problem: " + defect);
  if (o.max_iterations < 0) throw Error("qp: --max-iterations " + std::to_string(o.max_iterations) + ": must be >= 0");
  const long long automatic = 1000 + 10 * (static_cast<long long>(f.problem.num_variables()) + f.problem.num_rows());
  const int max_iterations =
      o.max_iterations > 0 ? o.max_iterations : static_cast<int>(std::min<long long>(automatic, 1000000000));
  nlohmann::json out;
  if (o.solver == "active-set") {
    ActiveSetSolver<double> solver(f.problem.num_variables(), f.problem.num_rows());
    out = run_solver(solver, f, max_iterations);
  } else if (o.solver == "slsqp") {
#if defined(PREDIK_HAS_NLOPT) && PREDIK_HAS_NLOPT
    NloptSlsqpSolver<double> solver;
    out = run_solver(solver, f, max_iterations);
#else
    throw Error("qp: --solver slsqp: this predik was built without NLopt");
#endif
  } else {
    throw Error("qp: unknown solver '" + o.solver + "' (expected active-set or slsqp)");
  }
  out["solver"] = o.solver;
  if (!f.name.empty()) out["name"] = f.name;
  std::printf("%s\n", out.dump().c_str());
  std::fflush(stdout);
  if (out["status"] != "optimal")
    throw Error("qp: " + o.file + ": the " + o.solver + " solver stopped with status " +
                out["status"].get<std::string>() + " after " + out["iterations"].dump() + " iterations (of at most " +
                std::to_string(max_iterations) + ")" +
                (out.contains("reason") ? ": " + out["reason"].get<std::string>() : std::string()));
}

}  // namespace

void add_qp_command(Command app) {
  auto opts = std::make_shared<QpOptions>();
  Command sub = app.subcommand("qp", "Solve a QP given as JSON (P, q, r, A, l, u) and print the result as JSON");
  sub.option("file", opts->file, "QP file (JSON, format of docs/qp.md)").required();
  sub.option("--solver", opts->solver, "active-set (default) or slsqp").choices({"active-set", "slsqp"});
  sub.option("--max-iterations", opts->max_iterations,
             "working-set changes (active set) or SQP iterations; default 1000 + 10 (n + m)");
  sub.callback([opts] { run_qp(*opts); });
}

}  // namespace predik::cli
