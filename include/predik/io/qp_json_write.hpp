#pragma once
/// \file
/// Writes a QpProblem in the `predik qp` JSON format (docs/qp.md, "JSON format"),
/// with no dependency: the IK dumps the QP of a failed step with it, and
/// `predik::qp_to_json` (qp_json.hpp) reads back what it writes.
///
///   { "n": n, "m": rows, "P": [[..]], "q": [..], "r": r, "A": [[..]], "l": [..], "u": [..] }
///
/// Variable bounds become identity rows of A after the general rows (a bound
/// with both sides infinite is left out); an infinite or NaN number is `null`.
/// Numbers are written in the shortest form that reads back to the same double.

#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>

#include "predik/qp/problem.hpp"

namespace predik {

namespace detail {

inline void write_json_number(std::ostream& out, double v) {
  if (!std::isfinite(v)) {
    out << "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, r.ptr - buf);
}

inline void write_json_string(std::ostream& out, const std::string& s) {
  out << '"';
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out << '\\' << c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      const char* hex = "0123456789abcdef";
      out << "\\u00" << hex[(c >> 4) & 0xf] << hex[c & 0xf];
    } else {
      out << c;
    }
  }
  out << '"';
}

}  // namespace detail

/// Writes `p` as one JSON object to `out` (r: the objective's constant; name: optional).
template <class Scalar, int N, int M>
void write_qp_json(std::ostream& out, const QpProblem<Scalar, N, M>& p, double r = 0.0, const std::string& name = "") {
  using detail::write_json_number;
  const Eigen::Index n = p.num_variables(), m = p.num_rows();
  auto bounded = [&](Eigen::Index i) { return std::isfinite(double(p.lb[i])) || std::isfinite(double(p.ub[i])); };
  Eigen::Index rows = m;
  for (Eigen::Index i = 0; i < n; ++i) rows += bounded(i) ? 1 : 0;
  out << "{\n";
  if (!name.empty()) {
    out << "  \"name\": ";
    detail::write_json_string(out, name);
    out << ",\n";
  }
  out << "  \"n\": " << n << ",\n  \"m\": " << rows << ",\n  \"P\": [";
  for (Eigen::Index i = 0; i < n; ++i) {
    out << (i ? ",\n    [" : "\n    [");
    for (Eigen::Index k = 0; k < n; ++k) {
      if (k) out << ", ";
      write_json_number(out, double(p.H(i, k)));
    }
    out << ']';
  }
  out << "],\n  \"q\": [";
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i) out << ", ";
    write_json_number(out, double(p.g[i]));
  }
  out << "],\n  \"r\": ";
  write_json_number(out, r);
  out << ",\n  \"A\": [";
  bool first = true;
  auto open_row = [&] {
    out << (first ? "\n    [" : ",\n    [");
    first = false;
  };
  for (Eigen::Index row = 0; row < m; ++row) {
    open_row();
    for (Eigen::Index k = 0; k < n; ++k) {
      if (k) out << ", ";
      write_json_number(out, double(p.A(row, k)));
    }
    out << ']';
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!bounded(i)) continue;
    open_row();
    for (Eigen::Index k = 0; k < n; ++k) out << (k ? ", " : "") << (k == i ? '1' : '0');
    out << ']';
  }
  auto side = [&](const char* key, const auto& rows_side, const auto& bounds_side) {
    out << "],\n  \"" << key << "\": [";
    bool f = true;
    auto item = [&](double v) {
      if (!f) out << ", ";
      f = false;
      write_json_number(out, v);
    };
    for (Eigen::Index row = 0; row < m; ++row) item(double(rows_side[row]));
    for (Eigen::Index i = 0; i < n; ++i)
      if (bounded(i)) item(double(bounds_side[i]));
  };
  side("l", p.lA, p.lb);
  side("u", p.uA, p.ub);
  out << "]\n}\n";
}

/// Writes `p` to the file `path` (e.g. a failed IK QP, to replay with `predik qp`).
/// Throws std::runtime_error naming the path when it cannot be written.
template <class Scalar, int N, int M>
void write_qp_json(const std::string& path, const QpProblem<Scalar, N, M>& p, double r = 0.0,
                   const std::string& name = "") {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open file for writing");
  write_qp_json(out, p, r, name);
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace predik
