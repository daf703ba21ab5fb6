// Maros-Meszaros reference problems (known optima) with both solvers, and the
// QP JSON reader/writer (round trip, malformed files).
#include <doctest/doctest.h>

#include <sstream>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "predik/io/qp_json.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/qp/nlopt_slsqp.hpp"
#include "qp_test_support.hpp"

using predik::QpStatus;

namespace {

std::vector<std::string> maros_meszaros_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(PREDIK_SOURCE_DIR) + "/tests/data/qp"))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool objective_matches(double got, double known, double rel) {
  if (known == 0.0) return std::abs(got) <= 1e-6;
  return std::abs(got - known) <= rel * std::abs(known);
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("predik_qp_test_" + name)).string();
}

}  // namespace

TEST_CASE("Maros-Meszaros: active set reaches the known optimum with KKT, both bound encodings") {
  const auto files = maros_meszaros_files();
  REQUIRE(files.size() >= 14);
  for (const auto& file : files) {
    for (const bool rows_to_bounds : {true, false}) {
      const auto f = predik::read_qp_json(file, rows_to_bounds);
      REQUIRE(f.objective.has_value());
      predik::ActiveSetSolver<double> s;
      predik::QpResult<double> r;
      const QpStatus st = s.solve(f.problem, r);
      CAPTURE(file);
      CAPTURE(rows_to_bounds);
      CAPTURE(predik::to_string(st));
      REQUIRE(st == QpStatus::optimal);
      const double obj = r.objective + f.r;
      CAPTURE(obj);
      CAPTURE(*f.objective);
      CHECK(objective_matches(obj, *f.objective, f.objective_tolerance_rel));
      const auto k = predik::test::kkt_residuals(f.problem, r);
      CAPTURE(k.primal);
      CAPTURE(k.stationarity);
      CAPTURE(k.dual_sign);
      CAPTURE(k.complementarity);
      CHECK(k.max() <= 1e-9);
      // warm start from its own solution: same optimum, no more work
      predik::ActiveSetSolver<double> w;
      w.settings().warm_start = true;
      predik::QpResult<double> rw = r;
      REQUIRE(w.solve(f.problem, rw) == QpStatus::optimal);
      CHECK(objective_matches(rw.objective + f.r, *f.objective, f.objective_tolerance_rel));
      CHECK(rw.iterations <= r.iterations);
    }
  }
}

TEST_CASE("Maros-Meszaros: SLSQP is optimal only where it matches the known optimum") {
  int optimal = 0, total = 0;
  for (const auto& file : maros_meszaros_files()) {
    const auto f = predik::read_qp_json(file);
    predik::NloptSlsqpSolver<double> s;
    predik::QpResult<double> r;
    const QpStatus st = s.solve(f.problem, r);
    CAPTURE(file);
    CAPTURE(predik::to_string(st));
    ++total;
    MESSAGE(f.name << ": SLSQP " << predik::to_string(st) << " objective " << r.objective + f.r << " (known "
                   << *f.objective << ", NLopt code " << int(s.nlopt_result()) << ", " << r.iterations
                   << " evaluations)");
    if (st == QpStatus::optimal) {
      ++optimal;
      CHECK(objective_matches(r.objective + f.r, *f.objective, 1e-5));
    }
    CHECK(st != QpStatus::invalid_input);
  }
  CHECK(optimal >= total / 2);
}

TEST_CASE("QP JSON: a problem round-trips through the writer and the reader") {
  std::mt19937_64 rng(31);
  for (int t = 0; t < 60; ++t) {
    // kinds without single-entry rows (those would be read back as bounds)
    const predik::test::QpKind kinds[] = {predik::test::QpKind::feasible, predik::test::QpKind::psd,
                                          predik::test::QpKind::many_active, predik::test::QpKind::equality};
    const auto kind = kinds[t % 4];
    const auto p = predik::test::random_qp(rng, kind, 2 + t % 7, t % 6);
    const std::string path = temp_path("roundtrip.json");
    predik::write_qp_json(path, p, 1.5, "roundtrip");
    for (const bool rows_to_bounds : {true, false}) {
      const auto f = predik::read_qp_json(path, rows_to_bounds);
      CAPTURE(t);
      CAPTURE(rows_to_bounds);
      CHECK(f.name == "roundtrip");
      CHECK(f.r == 1.5);
      CHECK(f.problem.H == p.H);
      CHECK(f.problem.g == p.g);
      if (rows_to_bounds) {
        // random rows are dense, so only the written bound rows become bounds again
        REQUIRE(f.problem.num_rows() == p.num_rows());
        CHECK(f.problem.A == p.A);
        CHECK(f.problem.lA == p.lA);
        CHECK(f.problem.uA == p.uA);
        CHECK(f.problem.lb == p.lb);
        CHECK(f.problem.ub == p.ub);
      }
      predik::ActiveSetSolver<double> s;
      predik::QpResult<double> r0, r1;
      const auto s0 = s.solve(p, r0);
      const auto s1 = s.solve(f.problem, r1);
      CHECK(s0 == s1);
      if (s0 == QpStatus::optimal) CHECK(std::abs(r0.objective - r1.objective) <= 1e-9 * (1 + std::abs(r0.objective)));
    }
    std::filesystem::remove(path);
  }
  // fixed-size problems are written too
  predik::QpProblem<double, 2, 1> q;
  q.H.setIdentity();
  q.g << 1, -1;
  q.A << 1, 2;
  q.lA << 0;
  q.uA << 0;
  q.lb(0) = -1;
  std::ostringstream text;
  predik::write_qp_json(text, q);
  const auto j = nlohmann::json::parse(text.str());
  CHECK(j.at("A").size() == 2);  // one row + one bound row (x1 is free: not written)
  CHECK(j.at("u")[1].is_null());
  CHECK(j.at("l")[1].get<double>() == -1.0);
}

TEST_CASE("QP JSON: malformed files give errors naming the file and the key") {
  struct Bad {
    const char* text;
    const char* expect;
  };
  const Bad bad[] = {
      {"[1, 2]", "top level"},
      {"{\"P\": [[1]], \"A\": [], \"l\": [], \"u\": []}", "'q'"},
      {"{\"q\": [1], \"A\": [], \"l\": [], \"u\": []}", "'P'"},
      {"{\"P\": [[1, 2]], \"q\": [1]}", "'P' row 0"},
      {"{\"P\": [[1]], \"q\": [\"a\"]}", "q[0]"},
      {"{\"P\": [[1]], \"q\": [1], \"A\": [[1]], \"l\": [0]}", "'u'"},
      {"{\"P\": [[1]], \"q\": [1], \"A\": [[1]], \"l\": [0, 1], \"u\": [1]}", "'l'"},
      {"{\"P\": [[1]], \"q\": [1], \"A\": [[1, 2]], \"l\": [0], \"u\": [1]}", "'A' row 0"},
      {"{\"P\": [[1]], \"q\": [1], \"A\": [[1]], \"l\": [2], \"u\": [1]}", "row 0"},
      {"{\"P\": [[null]], \"q\": [1]}", "P[0][0]"},
      {"{\"P\": [[1]], \"q\": [1], \"A\": [[true]], \"l\": [0], \"u\": [1]}", "A[0][0]"},
      {"{\"P\": [[1]], \"q\": [1], \"n\": 2}", "'n'"},
      {"{\"P\": [[1]], \"q\": [1], \"r\": \"x\"}", "'r'"},
      {"{\"P\": [[1]], \"q\": [1e30]}", "q[0]"},
      {"{\"P\": [[1]], \"q\": [1], ", "invalid JSON"},
  };
  int i = 0;
  for (const auto& b : bad) {
    const std::string path = temp_path("bad" + std::to_string(i++) + ".json");
    {
      std::ofstream out(path);
      out << b.text;
    }
    CAPTURE(b.text);
    std::string msg;
    try {
      (void)predik::read_qp_json(path);
    } catch (const std::runtime_error& e) {
      msg = e.what();
    }
    CAPTURE(msg);
    CHECK(msg.find(path) != std::string::npos);
    CHECK(msg.find(b.expect) != std::string::npos);
    std::filesystem::remove(path);
  }
  std::string msg;
  try {
    (void)predik::read_qp_json("/nonexistent/dir/qp.json");
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  CHECK(msg.find("/nonexistent/dir/qp.json") != std::string::npos);
  // unknown keys are ignored, null bounds are infinite, 1e20 is infinite
  const auto f =
      predik::parse_qp_json(nlohmann::json::parse(R"({"P": [[2, 0], [0, 2]], "q": [-2, -4], "extra": {"x": 1},
        "A": [[1, 1], [1, 0]], "l": [null, -1e20], "u": [1, 0.5]})"),
                            "inline");
  CHECK(f.problem.num_rows() == 1);  // [1, 0] became the bound x0 <= 0.5
  CHECK(f.problem.ub(0) == 0.5);
  CHECK(std::isinf(f.problem.lb(0)));
  CHECK(std::isinf(f.problem.lA(0)));
}

TEST_CASE("a badly scaled QP (P = diag(1e19, 1e-19)) is equilibrated and solved to its known optimum") {
  const auto f = predik::read_qp_json(std::string(PREDIK_SOURCE_DIR) + "/tests/qp/data/badly_scaled.json");
  for (const bool warm : {false, true}) {
    predik::ActiveSetSolver<double> s;
    s.settings().warm_start = warm;
    predik::QpResult<double> r;
    if (warm) {
      r.resize(2, 1);
      r.active_rows(0) = predik::ActiveSide::lower;  // the optimal working set: the guess path
    }
    REQUIRE(s.solve(f.problem, r) == QpStatus::optimal);
    CHECK(s.info().equilibrated);
    CHECK(objective_matches(r.objective, -1.0, 1e-9));
    // the optimum: y = 1 + 1e-19 x_1 (row multiplier, lower side), x_0 = (y - 1) / 1e19 ~ -1e-38, x_1 = -1 - x_0.
    // x_0 is checked in the metric of H (the equilibrated variables D^-1 x, D = diag(H)^-1/2), relative to
    // the size of the solution there: -1e-38 is 1e-19 of it, below rounding, so its digits depend on the
    // instructions (with FMA contraction x_0 comes out 5.8e-36) and no backward-stable method fixes them
    const double xs_norm = std::hypot(r.x(0) * std::sqrt(1e19), r.x(1) * std::sqrt(1e-19));
    CHECK(std::abs(r.x(1) + 1.0) <= 1e-12);
    CHECK(std::abs(r.x(0) + 1e-38) * std::sqrt(1e19) <= 1e-12 * xs_norm);
    CHECK(predik::test::kkt_residuals(f.problem, r).max() <= 1e-9);
  }
}
