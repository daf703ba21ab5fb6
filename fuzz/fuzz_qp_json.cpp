// libFuzzer target: the QP JSON reader and the QP validation. A rejected file
// must be a std::runtime_error; a problem that passes validate_qp is solved by
// the active-set solver (small sizes only) and an `optimal` answer must be
// finite.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "predik/io/qp_json.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/qp/validate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  predik::QpJsonFile f;
  try {
    f = predik::parse_qp_json_text(text, "fuzz.json");
  } catch (const std::runtime_error&) {
    return 0;
  }
  const std::string defect = predik::qp_problem_defect(f.problem);
  if (!defect.empty()) return 0;
  const Eigen::Index n = f.problem.num_variables(), m = f.problem.num_rows();
  if (n > 16 || m > 32) return 0;
  predik::ActiveSetSolver<double> solver(n, m);
  solver.settings().max_iterations = 200;
  predik::QpResult<double> result;
  const predik::QpStatus st = solver.solve(f.problem, result);
  if (st == predik::QpStatus::optimal && !result.x.allFinite()) std::abort();
  return 0;
}
