// Runs `PREDIK qp FILE --solver SOLVER` and checks its one-line JSON output
// against the known optimum stored in FILE (and against the objective
// recomputed here from the printed x). Exit status 0 on success.
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: qp_cli_check PREDIK FILE SOLVER\n");
    return 2;
  }
  const std::string cmd = std::string(argv[1]) + " qp '" + argv[2] + "' --solver " + argv[3];
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) {
    std::fprintf(stderr, "cannot run %s\n", cmd.c_str());
    return 1;
  }
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), int(buf.size()), pipe)) out += buf.data();
  const int rc = pclose(pipe);
  if (rc != 0) {
    std::fprintf(stderr, "%s exited with %d\n", cmd.c_str(), rc);
    return 1;
  }
  nlohmann::json res, qp;
  try {
    res = nlohmann::json::parse(out);
    std::ifstream in(argv[2]);
    qp = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bad JSON (%s): %s\n", e.what(), out.c_str());
    return 1;
  }
  for (const char* key : {"status", "objective", "x", "iterations", "solve_time_us"})
    if (!res.contains(key)) {
      std::fprintf(stderr, "missing key %s in %s\n", key, out.c_str());
      return 1;
    }
  if (res["status"] != "optimal") {
    std::fprintf(stderr, "status %s\n", res["status"].dump().c_str());
    return 1;
  }
  const auto& P = qp["P"];
  const auto& q = qp["q"];
  const auto& x = res["x"];
  if (x.size() != q.size()) {
    std::fprintf(stderr, "x has %zu entries, expected %zu\n", x.size(), q.size());
    return 1;
  }
  double f = qp.value("r", 0.0);
  for (std::size_t i = 0; i < q.size(); ++i) {
    f += q[i].get<double>() * x[i].get<double>();
    for (std::size_t k = 0; k < q.size(); ++k)
      f += 0.5 * x[i].get<double>() * P[i][k].get<double>() * x[k].get<double>();
  }
  const double reported = res["objective"].get<double>();
  const double known = qp["objective"].get<double>();
  const double tol = qp.value("objective_tolerance_rel", 1e-6);
  const bool ok_known = known == 0.0 ? std::abs(reported) <= 1e-6 : std::abs(reported - known) <= tol * std::abs(known);
  const bool ok_self = std::abs(reported - f) <= 1e-8 * (1.0 + std::abs(f));
  std::printf("%s: reported %.12g, recomputed %.12g, known %.12g\n", argv[2], reported, f, known);
  return ok_known && ok_self ? 0 : 1;
}
