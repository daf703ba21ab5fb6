// Checks `predik kinematics` against the library: for a URDF, runs the built
// CLI (path given by meson) at seeded random states for every end frame, parses
// its JSON output and compares joint names, frame, placement and J..J^(K) with
// load_urdf_file + forward_kinematics + frame_jacobians. Exit 0 on agreement.
//
// usage: check_cli_kinematics PREDIK_EXE URDF
//        check_cli_kinematics --expect-error SUBSTRING PREDIK_EXE ARGS...
// The second form runs `PREDIK_EXE ARGS...` and passes if it exits with status
// 1, prints nothing on stdout and exactly one line on stderr that starts with
// "predik: error:" and contains SUBSTRING (bad input is reported, not crashed on).
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::cerr << "MISMATCH: " << what << "\n";
  }
}

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pclose(pipe);
  if (status != 0) {
    ++failures;
    std::cerr << "command failed (" << status << "): " << command << "\n";
  }
  return out;
}

std::string csv(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s.precision(17);
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int expect_error(const std::string& substring, int argc, char** argv) {
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + quote(argv[i]);
  std::string err_file = (std::filesystem::temp_directory_path() / "predik_cli_stderr_XXXXXX").string();
  const int fd = mkstemp(err_file.data());
  if (fd < 0) return 1;
  close(fd);
  FILE* pipe = popen((command + " 2>" + quote(err_file)).c_str(), "r");
  if (!pipe) return 1;
  std::string out;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pclose(pipe);
  std::string err;
  if (FILE* f = std::fopen(err_file.c_str(), "r")) {
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) err.append(buffer, n);
    std::fclose(f);
  }
  std::remove(err_file.c_str());
  std::cout << command << "\n  stderr: " << err;
  bool ok = true;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 1) {
    std::cerr << "expected exit status 1, got raw status " << status << "\n";
    ok = false;
  }
  if (!out.empty()) {
    std::cerr << "expected no stdout, got: " << out << "\n";
    ok = false;
  }
  if (err.rfind("predik: error: ", 0) != 0 || err.find('\n') != err.size() - 1) {
    std::cerr << "expected one line starting with 'predik: error: '\n";
    ok = false;
  }
  if (err.find(substring) == std::string::npos) {
    std::cerr << "the message does not contain '" << substring << "'\n";
    ok = false;
  }
  return ok ? 0 : 1;
}

template <int K>
void check_state(const std::string& exe, const std::string& urdf, const predik::KinematicTree<double>& t,
                 std::size_t frame, const std::array<Eigen::VectorXd, K + 1>& qd) {
  static const char* names[] = {"--q=", "--dq=", "--ddq=", "--dddq=", "--ddddq="};
  std::string command = quote(exe) + " kinematics --urdf " + quote(urdf) + " --frame " + quote(t.links()[frame].name) +
                        " --order " + std::to_string(K);
  for (int k = 0; k <= K; ++k) command += std::string(" ") + names[k] + csv(qd[k]);
  const std::string text = run(command);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    expect(false, "output is not one JSON object: " + std::string(e.what()) + " for " + command);
    return;
  }
  predik::KinematicTree<double>::Data data(t);
  predik::forward_kinematics<K>(t, data, qd);
  std::array<predik::KinematicTree<double>::Jacobian, K + 1> J;
  predik::frame_jacobians<K>(t, data, frame, J);
  const auto& T = predik::frame_placement(t, data, frame);

  const std::string where = " (" + command + ")";
  expect(j.at("joints").get<std::vector<std::string>>() == t.joint_names(), "joints" + where);
  expect(j.at("frame").get<std::string>() == t.links()[frame].name, "frame" + where);
  const double tol = 1e-13;
  for (int r = 0; r < 3; ++r) {
    expect(std::abs(j.at("position").at(r).get<double>() - T.p[r]) <= tol, "position" + where);
    for (int c = 0; c < 3; ++c)
      expect(std::abs(j.at("rotation").at(r).at(c).get<double>() - T.R(r, c)) <= tol, "rotation" + where);
  }
  const auto& jac = j.at("jacobians");
  expect(jac.size() == static_cast<std::size_t>(K + 1), "number of jacobians" + where);
  for (int k = 0; k <= K && k < static_cast<int>(jac.size()); ++k) {
    expect(jac.at(k).size() == 6, "rows of J^(" + std::to_string(k) + ")" + where);
    for (int r = 0; r < 6; ++r) {
      expect(jac.at(k).at(r).size() == static_cast<std::size_t>(t.nv()), "columns" + where);
      for (Eigen::Index c = 0; c < t.nv(); ++c) {
        const double a = jac.at(k).at(r).at(c).get<double>(), b = J[k](r, c);
        expect(std::abs(a - b) <= tol * std::max(1.0, std::abs(b)),
               "J^(" + std::to_string(k) + ")(" + std::to_string(r) + "," + std::to_string(c) + ") " +
                   std::to_string(a) + " vs " + std::to_string(b) + where);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 4 && std::string(argv[1]) == "--expect-error") return expect_error(argv[2], argc - 3, argv + 3);
  if (argc < 3) {
    std::cerr << "usage: check_cli_kinematics PREDIK_EXE URDF\n";
    return 2;
  }
  const std::string exe = argv[1], urdf = argv[2];
  try {
    const auto t = predik::load_urdf_file(urdf);
    std::vector<char> has_child(t.links().size(), 0);
    for (const auto& jt : t.joints()) has_child[jt.parent_link] = 1;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    auto random = [&] {
      Eigen::VectorXd v(t.nv());
      for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = u(rng);
      return v;
    };
    int checked = 0;
    for (std::size_t f = 0; f < t.links().size(); ++f) {
      if (has_child[f]) continue;
      check_state<3>(exe, urdf, t, f, {random(), random(), random(), random()});
      ++checked;
    }
    // the default order (2) with derivatives left out (zero)
    std::size_t last = t.links().size() - 1;
    const std::string text =
        run(quote(exe) + " kinematics --urdf " + quote(urdf) + " --frame " + quote(t.links()[last].name));
    const auto j = nlohmann::json::parse(text);
    expect(j.at("jacobians").size() == 3, "default order is 2");
    // with dq = 0 and ddq = 0, J' and J'' vanish
    for (int k = 1; k <= 2; ++k)
      for (const auto& row : j.at("jacobians").at(k))
        for (const auto& x : row) expect(x.get<double>() == 0.0, "J^(k) at rest is zero");
    std::cout << urdf << ": " << checked << " end frames checked, " << failures << " mismatches\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
