// QP sequences dumped from real PredictiveIK runs (tests/data/qp_sequences/, written by
// bench/dump_ik_qps.cpp): the planar experiment's four methods, a Panda 6-D pose and JVRC-1's
// two wrists with Newmark and B-splines, stretches where limits engage and release. Every
// problem is solved cold and warm along its sequence, with KKT residuals <= 1e-9, and the two
// objectives agree to 1e-8 (relative).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "predik/io/qp_json.hpp"
#include "predik/qp/active_set.hpp"
#include "qp_test_support.hpp"

using predik::QpStatus;

namespace {

std::vector<std::string> sequence_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(PREDIK_SOURCE_DIR) + "/tests/data/qp_sequences"))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<predik::QpProblem<double>> read_sequence(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::vector<predik::QpProblem<double>> seq;
  for (std::size_t k = 0; k < j.size(); ++k)
    seq.push_back(predik::parse_qp_json(j[k], path + " [" + std::to_string(k) + "]").problem);
  return seq;
}

}  // namespace

TEST_CASE("dumped IK QP sequences: cold and warm solves are optimal, KKT <= 1e-9") {
  const auto files = sequence_files();
  REQUIRE(files.size() == 10);
  int problems = 0, active = 0;
  for (const auto& file : files) {
    const auto seq = read_sequence(file);
    REQUIRE(seq.size() >= 5);
    predik::ActiveSetSolver<double> cold, warm;
    warm.settings().warm_start = true;
    predik::QpResult<double> rc, rw;
    for (std::size_t k = 0; k < seq.size(); ++k) {
      CAPTURE(file);
      CAPTURE(k);
      const auto& p = seq[k];
      REQUIRE(cold.solve(p, rc) == QpStatus::optimal);
      REQUIRE(warm.solve(p, rw) == QpStatus::optimal);
      CHECK(predik::test::kkt_residuals(p, rc).max() <= 1e-9);
      CHECK(predik::test::kkt_residuals(p, rw).max() <= 1e-9);
      CHECK(std::abs(rc.objective - rw.objective) <= 1e-8 * (1.0 + std::abs(rc.objective)));
      for (Eigen::Index i = 0; i < rc.active_bounds.size(); ++i)
        active += rc.active_bounds(i) == predik::ActiveSide::lower || rc.active_bounds(i) == predik::ActiveSide::upper;
      ++problems;
    }
  }
  CHECK(problems >= 200);
  CHECK(active > 0);  // limits engage somewhere along the stretches
}
