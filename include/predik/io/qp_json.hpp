#pragma once
/// \file
/// QP problems as JSON (the format of docs/qp.md, "JSON format"):
///
///   { "P": [[..n..] x n], "q": [n], "r": number, "A": [[..n..] x m],
///     "l": [m], "u": [m], "name": "...", "objective": number,
///     "objective_tolerance_rel": number }
///
/// minimize 1/2 x^T P x + q^T x + r  s.t.  l <= A x <= u. `null` in l / u is an
/// infinite bound; so is any |value| >= 1e20 (the Maros-Meszaros convention).
/// Unknown keys are ignored. Variable bounds are rows of A with one nonzero; the
/// reader can turn them into QpProblem::lb / ub (`rows_to_bounds`) or keep them.
/// The writer (qp_json_write.hpp, dependency-free) emits bounds as identity rows of A,
/// so a QpProblem round-trips.
///
/// Malformed input throws std::runtime_error naming the source and the key/index
/// (also for a JSON syntax error or a number that overflows a double, e.g.
/// "f.json: P[0][1]: number overflow parsing '1e999'"); echoed values are cut to
/// a few dozen characters. Needs nlohmann-json.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "predik/io/qp_json_write.hpp"
#include "predik/qp/problem.hpp"

#include "predik/config.hpp"
// The non-template functions below are defined here for header-only use, and in
// libpredik (src/lib/qp_json.cpp) with PREDIK_SEPARATE_COMPILATION (predik/config.hpp).
#if !defined(PREDIK_SEPARATE_COMPILATION) || defined(PREDIK_DEFINE_QP_JSON)
#define PREDIK_QP_JSON_DEFINITIONS 1
#else
#define PREDIK_QP_JSON_DEFINITIONS 0
#endif

namespace predik {

/// A QP read from JSON, with the metadata of the file.
struct QpJsonFile {
  QpProblem<double> problem;              ///< dynamic sizes
  double r = 0.0;                         ///< constant term of the objective
  std::string name;                       ///< "name" (empty when absent)
  std::optional<double> objective;        ///< known optimum (including r), when given
  double objective_tolerance_rel = 1e-6;  ///< "objective_tolerance_rel" (default 1e-6)
  std::vector<Eigen::Index> bound_rows;   ///< rows of the file turned into bounds
};

namespace detail {

[[noreturn]] inline void qp_json_error(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

/// `text` cut to `max` characters (with the full length said) for an error message.
inline std::string qp_json_excerpt(const std::string& text, std::size_t max = 60) {
  if (text.size() <= max) return text;
  return text.substr(0, max) + "... (" + std::to_string(text.size()) + " characters)";
}

/// Where the parser is in the document ("P[2][0]", "name"), kept up to date by
/// the parser callback so that a syntax error or an overflow can name its key.
class QpJsonPath {
 public:
  bool on_event(nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
        stack_.push_back({false, {}, 0});
        break;
      case E::array_start:
        stack_.push_back({true, {}, 0});
        break;
      case E::key:
        if (!stack_.empty() && parsed.is_string()) stack_.back().key = parsed.get<std::string>();
        break;
      case E::object_end:
      case E::array_end:
        if (!stack_.empty()) stack_.pop_back();
        element_done();
        break;
      case E::value:
        element_done();
        break;
    }
    return true;
  }
  std::string str() const {
    std::string out;
    for (const auto& f : stack_) {
      if (f.array)
        out += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty())
        out += (out.empty() ? "" : ".") + qp_json_excerpt(f.key, 40);
    }
    return out;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    std::size_t index;
  };
  void element_done() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
  }
  std::vector<Frame> stack_;
};

inline double qp_json_number(const nlohmann::json& v, const std::string& source, const std::string& where,
                             bool allow_null) {
  const double inf = std::numeric_limits<double>::infinity();
  if (v.is_null()) {
    if (allow_null) return std::numeric_limits<double>::quiet_NaN();  // caller maps to +-inf
    qp_json_error(source, where + ": null is not allowed here");
  }
  if (!v.is_number()) qp_json_error(source, where + ": expected a number, got " + qp_json_excerpt(v.dump()));
  const double x = v.get<double>();
  if (std::isnan(x)) qp_json_error(source, where + ": NaN");
  if (x >= 1e20) return inf;
  if (x <= -1e20) return -inf;
  return x;
}

inline const nlohmann::json& qp_json_array(const nlohmann::json& j, const char* key, const std::string& source,
                                           std::size_t expected, bool check_size) {
  if (!j.contains(key)) qp_json_error(source, std::string("missing key '") + key + "'");
  const auto& a = j.at(key);
  if (!a.is_array()) qp_json_error(source, std::string("key '") + key + "': expected an array");
  if (check_size && a.size() != expected)
    qp_json_error(source, std::string("key '") + key + "': expected " + std::to_string(expected) + " entries, got " +
                              std::to_string(a.size()));
  return a;
}

}  // namespace detail

/// Parses a QP from a JSON value; `source` names it in error messages.
PREDIK_INLINE QpJsonFile parse_qp_json(const nlohmann::json& j, const std::string& source, bool rows_to_bounds = true)
#if PREDIK_QP_JSON_DEFINITIONS
{
  using detail::qp_json_error;
  using detail::qp_json_excerpt;
  using detail::qp_json_number;
  const double inf = std::numeric_limits<double>::infinity();
  if (!j.is_object()) qp_json_error(source, "expected a JSON object at the top level");
  QpJsonFile f;
  const auto& q = detail::qp_json_array(j, "q", source, 0, false);
  const std::size_t n = q.size();
  if (j.contains("n") && j.at("n").is_number_integer() && j.at("n").get<long long>() != (long long)n)
    qp_json_error(source,
                  "key 'n' = " + qp_json_excerpt(j.at("n").dump()) + " but 'q' has " + std::to_string(n) + " entries");
  const auto& P = detail::qp_json_array(j, "P", source, n, true);
  const auto& A = j.contains("A") ? detail::qp_json_array(j, "A", source, 0, false) : nlohmann::json::array();
  const std::size_t m = A.size();
  if (j.contains("m") && j.at("m").is_number_integer() && j.at("m").get<long long>() != (long long)m)
    qp_json_error(source,
                  "key 'm' = " + qp_json_excerpt(j.at("m").dump()) + " but 'A' has " + std::to_string(m) + " rows");
  const nlohmann::json empty = nlohmann::json::array();
  const auto& l = m > 0 || j.contains("l") ? detail::qp_json_array(j, "l", source, m, true) : empty;
  const auto& u = m > 0 || j.contains("u") ? detail::qp_json_array(j, "u", source, m, true) : empty;

  Eigen::MatrixXd H(n, n);
  Eigen::VectorXd g(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& row = P[i];
    if (!row.is_array() || row.size() != n)
      qp_json_error(source,
                    "key 'P' row " + std::to_string(i) + ": expected an array of " + std::to_string(n) + " numbers");
    for (std::size_t k = 0; k < n; ++k) {
      const double v = qp_json_number(row[k], source, "P[" + std::to_string(i) + "][" + std::to_string(k) + "]", false);
      if (!std::isfinite(v))
        qp_json_error(source, "P[" + std::to_string(i) + "][" + std::to_string(k) + "]: not finite");
      H(Eigen::Index(i), Eigen::Index(k)) = v;
    }
    g(Eigen::Index(i)) = qp_json_number(q[i], source, "q[" + std::to_string(i) + "]", false);
    if (!std::isfinite(g(Eigen::Index(i)))) qp_json_error(source, "q[" + std::to_string(i) + "]: not finite");
  }
  Eigen::MatrixXd Am(m, n);
  Eigen::VectorXd lv(m), uv(m);
  for (std::size_t r = 0; r < m; ++r) {
    const auto& row = A[r];
    if (!row.is_array() || row.size() != n)
      qp_json_error(source,
                    "key 'A' row " + std::to_string(r) + ": expected an array of " + std::to_string(n) + " numbers");
    for (std::size_t k = 0; k < n; ++k) {
      const double v = qp_json_number(row[k], source, "A[" + std::to_string(r) + "][" + std::to_string(k) + "]", false);
      if (!std::isfinite(v))
        qp_json_error(source, "A[" + std::to_string(r) + "][" + std::to_string(k) + "]: not finite");
      Am(Eigen::Index(r), Eigen::Index(k)) = v;
    }
    double lo = qp_json_number(l[r], source, "l[" + std::to_string(r) + "]", true);
    double hi = qp_json_number(u[r], source, "u[" + std::to_string(r) + "]", true);
    if (std::isnan(lo)) lo = -inf;
    if (std::isnan(hi)) hi = inf;
    if (lo == inf) qp_json_error(source, "l[" + std::to_string(r) + "]: +infinity as a lower bound");
    if (hi == -inf) qp_json_error(source, "u[" + std::to_string(r) + "]: -infinity as an upper bound");
    if (lo > hi)
      qp_json_error(source,
                    "row " + std::to_string(r) + ": l = " + std::to_string(lo) + " > u = " + std::to_string(hi));
    lv(Eigen::Index(r)) = lo;
    uv(Eigen::Index(r)) = hi;
  }
  if (j.contains("r") && !j.at("r").is_null()) {
    f.r = qp_json_number(j.at("r"), source, "key 'r'", false);
    if (!std::isfinite(f.r)) qp_json_error(source, "key 'r': not finite");
  }
  if (j.contains("name") && j.at("name").is_string()) f.name = j.at("name").get<std::string>();
  if (j.contains("objective") && j.at("objective").is_number()) f.objective = j.at("objective").get<double>();
  if (j.contains("objective_tolerance_rel") && j.at("objective_tolerance_rel").is_number())
    f.objective_tolerance_rel = j.at("objective_tolerance_rel").get<double>();

  // variable bounds: rows with exactly one nonzero (kept as rows when merging would empty the box)
  Eigen::VectorXd lb = Eigen::VectorXd::Constant(n, -inf), ub = Eigen::VectorXd::Constant(n, inf);
  std::vector<char> is_bound(m, 0);
  if (rows_to_bounds) {
    for (Eigen::Index r = 0; r < Eigen::Index(m); ++r) {
      Eigen::Index nz = 0, col = -1;
      for (Eigen::Index k = 0; k < Eigen::Index(n); ++k)
        if (Am(r, k) != 0.0) {
          ++nz;
          col = k;
        }
      if (nz != 1) continue;
      const double a = Am(r, col);
      double lo = a > 0 ? lv(r) / a : uv(r) / a;
      double hi = a > 0 ? uv(r) / a : lv(r) / a;
      if (std::isnan(lo)) lo = -inf;
      if (std::isnan(hi)) hi = inf;
      const double nlo = std::max(lb(col), lo), nhi = std::min(ub(col), hi);
      if (nlo > nhi) continue;
      lb(col) = nlo;
      ub(col) = nhi;
      is_bound[std::size_t(r)] = 1;
      f.bound_rows.push_back(r);
    }
  }
  const Eigen::Index mk = Eigen::Index(m) - Eigen::Index(f.bound_rows.size());
  f.problem.resize(Eigen::Index(n), mk);
  f.problem.H = H;
  f.problem.g = g;
  f.problem.lb = lb;
  f.problem.ub = ub;
  for (Eigen::Index r = 0, o = 0; r < Eigen::Index(m); ++r) {
    if (is_bound[std::size_t(r)]) continue;
    f.problem.A.row(o) = Am.row(r);
    f.problem.lA(o) = lv(r);
    f.problem.uA(o) = uv(r);
    ++o;
  }
  return f;
}
#else
    ;
#endif

/// Parses a QP from JSON text; `source` names it in error messages (syntax
/// errors and overflowing numbers name the key being read).
PREDIK_INLINE QpJsonFile parse_qp_json_text(const std::string& text, const std::string& source,
                                            bool rows_to_bounds = true)
#if PREDIK_QP_JSON_DEFINITIONS
{
  detail::QpJsonPath path;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, [&path](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
      return path.on_event(event, parsed);
    });
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    const std::size_t tag = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && tag != std::string::npos) what = what.substr(tag + 2);
    const std::string at = path.str();
    throw std::runtime_error(source + ": invalid JSON" + (at.empty() ? std::string() : " at " + at) + ": " +
                             detail::qp_json_excerpt(what, 160));
  }
  return parse_qp_json(j, source, rows_to_bounds);
}
#else
    ;
#endif

/// Reads a QP JSON file; throws std::runtime_error naming `path` and the fault.
PREDIK_INLINE QpJsonFile read_qp_json(const std::string& path, bool rows_to_bounds = true)
#if PREDIK_QP_JSON_DEFINITIONS
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error(path + ": is a directory, not a QP file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::ostringstream text;
  try {
    text << in.rdbuf();
  } catch (const std::exception&) {
    throw std::runtime_error(path + ": cannot read the file");
  }
  if (in.bad()) throw std::runtime_error(path + ": cannot read the file");
  return parse_qp_json_text(text.str(), path, rows_to_bounds);
}
#else
    ;
#endif

}  // namespace predik
