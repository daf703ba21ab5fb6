// Runs `predik bvh-targets` and `predik retarget --bvh` on one robot and checks
// that they succeed and that their outputs exist and hold finite numbers.
// Usage: check_bvh_cli PREDIK URDF MAP BVH OUTDIR
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "check_bvh_cli: FAILED: %s\n", what.c_str());
    ++failures;
  }
}

int run(const std::string& command) {
  std::fprintf(stderr, "+ %s\n", command.c_str());
  return std::system(command.c_str());
}

// A CSV with a header and at least `min_rows` rows of finite numbers; returns the row count.
std::size_t check_csv(const std::string& path, std::size_t min_rows) {
  std::ifstream in(path);
  check(static_cast<bool>(in), path + " exists");
  std::string line;
  std::getline(in, line);
  std::size_t rows = 0, columns = 0;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string field;
    std::size_t c = 0;
    while (std::getline(s, field, ',')) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      check(end != field.c_str() && *end == '\0' && std::isfinite(v), path + ": finite number, got '" + field + "'");
      ++c;
    }
    if (rows == 0) columns = c;
    check(c == columns && c >= 2, path + ": same number of fields in every row");
    ++rows;
  }
  check(rows >= min_rows, path + ": at least " + std::to_string(min_rows) + " rows");
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: check_bvh_cli PREDIK URDF MAP BVH OUTDIR\n");
    return 2;
  }
  const std::string predik = argv[1], urdf = argv[2], map = argv[3], bvh = argv[4], out = argv[5];
  std::filesystem::create_directories(out);
  const std::string q = "'";
  check(run(q + predik + q + " bvh-targets --bvh " + q + bvh + q + " --map " + q + map + q + " --urdf " + q + urdf + q +
            " --out " + q + out + "/targets.csv" + q) == 0,
        "bvh-targets exits 0");
  check_csv(out + "/targets.csv", 240);
  check(run(q + predik + q + " retarget --urdf " + q + urdf + q + " --bvh " + q + bvh + q + " --map " + q + map + q +
            " --method newmark --pre-roll 0.5 --no-compare --no-plots --out " + q + out + "/run" + q) == 0,
        "retarget --bvh exits 0");
  const std::size_t rows = check_csv(out + "/run/joints.csv", 500);
  check_csv(out + "/run/errors.csv", 500);
  check(std::filesystem::exists(out + "/run/metrics.md"), "metrics.md exists");
  {
    std::ifstream in(out + "/run/metrics.md");
    std::stringstream text;
    text << in.rdbuf();
    const std::string md = text.str();
    check(md.find("## Feasibility of the targets (before solving)") != std::string::npos,
          "metrics.md has the feasibility section");
    check(md.find("| frame | chain root | chain length (m) | max reach |") != std::string::npos,
          "metrics.md has the feasibility table");
  }
  // Slowed down twice: twice the steps.
  check(run(q + predik + q + " retarget --urdf " + q + urdf + q + " --bvh " + q + bvh + q + " --map " + q + map + q +
            " --method standard --time-scale 2 --pre-roll 0.5 --no-compare --no-plots --out " + q + out + "/slow" +
            q) == 0,
        "retarget --bvh --time-scale 2 exits 0");
  const std::size_t slow_rows = check_csv(out + "/slow/joints.csv", 1000);
  check(slow_rows + 1 >= 2 * rows - 1 && slow_rows <= 2 * rows, "--time-scale 2 doubles the number of steps");
  // The CSV route with the written targets gives a run too.
  check(run(q + predik + q + " retarget --urdf " + q + urdf + q + " --targets " + q + out + "/targets.csv" + q +
            " --method standard --pre-roll 0.5 --no-plots --out " + q + out + "/csv" + q) == 0,
        "retarget --targets (the written CSV) exits 0");
  check_csv(out + "/csv/joints.csv", 500);
  if (failures == 0) std::fprintf(stderr, "check_bvh_cli: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
