#pragma once
/// \file
/// Target-motion CSV: measured poses of named frames (e.g. a human's hands,
/// already expressed in the robot's base frame) at arbitrary, strictly
/// increasing times: its reader and writer. The resampling to the IK's time
/// step is in retarget/resample.hpp (`resample`).
///
/// Format (docs/retargeting.md):
///
///     t,l_hand.px,l_hand.py,l_hand.pz,l_hand.qw,l_hand.qx,l_hand.qy,l_hand.qz,r_hand.px,...
///     0.00,0.30,0.20,0.35,1,0,0,0,...
///
/// Positions in metres, orientations as unit quaternions (w first) giving
/// base_R_frame. Blank lines and lines starting with '#' are ignored. Every
/// error names the file, the line and, where it applies, the column.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "predik/config.hpp"
// The non-template functions below are defined here for header-only use, and in
// libpredik (src/lib/retarget_io.cpp) with PREDIK_SEPARATE_COMPILATION (predik/config.hpp).
#if !defined(PREDIK_SEPARATE_COMPILATION) || defined(PREDIK_DEFINE_TARGET_CSV)
#define PREDIK_TARGET_CSV_DEFINITIONS 1
#else
#define PREDIK_TARGET_CSV_DEFINITIONS 0
#endif

namespace predik {

/// Thrown for any malformed target-motion input (setup time, never in a loop).
struct TargetCsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Pose of one frame at one instant: base_p_frame (m) and base_R_frame.
struct FramePose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

/// Target motion as read from a CSV file: `poses[k][f]` is frame `frames[f]`
/// at time `t[k]`.
struct TargetMotion {
  std::vector<std::string> frames;
  std::vector<double> t;
  std::vector<std::vector<FramePose>> poses;

  std::size_t frame_count() const { return frames.size(); }
  std::size_t sample_count() const { return t.size(); }
  /// Index of a frame's column group; throws TargetCsvError naming the frame.
  std::size_t frame_index(const std::string& name) const {
    for (std::size_t f = 0; f < frames.size(); ++f)
      if (frames[f] == name) return f;
    throw TargetCsvError("target motion has no frame '" + name + "'");
  }
};

/// Relative deviation of a quaternion's norm from 1 beyond which the reader
/// warns (it always normalizes), and the ranges outside which it refuses a
/// value: a quaternion norm outside [zero_norm, max_norm], a position
/// coordinate beyond max_position (m), a time beyond max_time (s), or a time
/// less than min_time_step (s) after the previous one (the reference
/// velocities are differences over that step).
struct TargetCsvOptions {
  double unit_tolerance = 1e-3;
  double zero_norm = 1e-6;
  double max_norm = 1e6;
  double max_position = 1e6;
  double max_time = 1e9;
  double min_time_step = 1e-9;
};

namespace detail {

inline std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(trim(line.substr(start)));
      return out;
    }
    out.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

inline const char* pose_suffix(int i) {
  static const char* const suffixes[7] = {"px", "py", "pz", "qw", "qx", "qy", "qz"};
  return suffixes[i];
}

inline std::string where(const std::string& source, std::size_t line) {
  return source + ":" + std::to_string(line) + ": ";
}

/// `text` cut to `max` characters (with the full length said) for an error message.
inline std::string csv_excerpt(std::string_view text, std::size_t max = 40) {
  if (text.size() <= max) return std::string(text);
  return std::string(text.substr(0, max)) + "... (" + std::to_string(text.size()) + " characters)";
}

inline std::string column_label(std::size_t column, const std::string& name) {
  return "column " + std::to_string(column + 1) + " ('" + csv_excerpt(name) + "')";
}

/// Parses a whole field as a finite double, or throws naming line and column.
inline double parse_field(std::string_view field, const std::string& source, std::size_t line, std::size_t column,
                          const std::string& name) {
  if (field.empty()) throw TargetCsvError(where(source, line) + column_label(column, name) + ": empty field");
  double value = 0.0;
  const char* first = field.data();
  const char* last = field.data() + field.size();
  if (*first == '+') ++first;  // from_chars does not take a leading '+'
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range)
    throw TargetCsvError(where(source, line) + column_label(column, name) + ": value '" + csv_excerpt(field) +
                         "' is out of range");
  if (ec != std::errc() || ptr != last)
    throw TargetCsvError(where(source, line) + column_label(column, name) + ": cannot parse '" + csv_excerpt(field) +
                         "' as a number");
  if (!std::isfinite(value))
    throw TargetCsvError(where(source, line) + column_label(column, name) + ": value '" + csv_excerpt(field) +
                         "' is not finite");
  return value;
}

}  // namespace detail

/// Reads a target motion from a stream; `source` names it in messages.
/// Non-unit quaternions are normalized; beyond `options.unit_tolerance` a
/// warning naming line and frame goes to `warnings` (if not null).
PREDIK_INLINE TargetMotion parse_target_csv(std::istream& in, const std::string& source,
                                            std::ostream* warnings = &std::cerr, const TargetCsvOptions& options = {})
#if PREDIK_TARGET_CSV_DEFINITIONS
{
  TargetMotion motion;
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> columns;

  // Header: the first line that is neither blank nor a comment.
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view s = detail::trim(line);
    if (s.empty() || s.front() == '#') continue;
    have_header = true;
    for (std::string_view c : detail::split_commas(s)) columns.emplace_back(c);
    break;
  }
  if (!have_header) throw TargetCsvError(source + ": no header line (expected 't,FRAME.px,...')");
  const std::size_t header_line = line_no;
  if (columns[0] != "t")
    throw TargetCsvError(detail::where(source, header_line) + "header column 1 is '" + detail::csv_excerpt(columns[0]) +
                         "', expected 't'");
  if (columns.size() < 8 || (columns.size() - 1) % 7 != 0)
    throw TargetCsvError(detail::where(source, header_line) + "header has " + std::to_string(columns.size()) +
                         " columns; expected 't' then 7 per frame (F.px,F.py,F.pz,F.qw,F.qx,F.qy,F.qz)");
  const std::size_t frame_count = (columns.size() - 1) / 7;
  for (std::size_t f = 0; f < frame_count; ++f) {
    const std::string& first = columns[1 + 7 * f];
    const std::size_t dot = first.rfind('.');
    if (dot == std::string::npos || dot == 0 || first.substr(dot + 1) != "px")
      throw TargetCsvError(detail::where(source, header_line) + "header column " + std::to_string(2 + 7 * f) + " is '" +
                           detail::csv_excerpt(first) + "', expected 'FRAME.px'");
    const std::string name = first.substr(0, dot);
    for (int i = 0; i < 7; ++i) {
      const std::string expected = name + "." + detail::pose_suffix(i);
      const std::string& got = columns[1 + 7 * f + static_cast<std::size_t>(i)];
      if (got != expected)
        throw TargetCsvError(detail::where(source, header_line) + "header column " +
                             std::to_string(2 + 7 * f + static_cast<std::size_t>(i)) + " is '" +
                             detail::csv_excerpt(got) + "', expected '" + detail::csv_excerpt(expected) + "'");
    }
    for (const std::string& other : motion.frames)
      if (other == name)
        throw TargetCsvError(detail::where(source, header_line) + "frame '" + detail::csv_excerpt(name) +
                             "' appears twice in the header");
    motion.frames.push_back(name);
  }

  std::size_t previous_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view s = detail::trim(line);
    if (s.empty() || s.front() == '#') continue;
    const std::vector<std::string_view> fields = detail::split_commas(s);
    if (fields.size() != columns.size())
      throw TargetCsvError(detail::where(source, line_no) + "expected " + std::to_string(columns.size()) +
                           " fields (as the header), found " + std::to_string(fields.size()));
    std::vector<double> values(fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c)
      values[c] = detail::parse_field(fields[c], source, line_no, c, columns[c]);
    if (!(std::abs(values[0]) <= options.max_time)) {
      std::ostringstream msg;
      msg << detail::where(source, line_no) << detail::column_label(0, columns[0]) << ": time " << values[0]
          << " is out of range (|t| <= " << options.max_time << " s)";
      throw TargetCsvError(msg.str());
    }
    if (!motion.t.empty() && values[0] > motion.t.back() && !(values[0] - motion.t.back() >= options.min_time_step)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << detail::where(source, line_no) << "time " << values[0] << " is only " << values[0] - motion.t.back()
          << " s after the previous time (line " << previous_line << "); samples must be at least ";
      msg.precision(6);
      msg << options.min_time_step << " s apart";
      throw TargetCsvError(msg.str());
    }
    if (!motion.t.empty() && !(values[0] > motion.t.back())) {
      std::ostringstream msg;
      msg.precision(17);
      msg << detail::where(source, line_no) << "time " << values[0] << " is not greater than the previous time "
          << motion.t.back() << " (line " << previous_line << "); times must increase strictly";
      throw TargetCsvError(msg.str());
    }
    std::vector<FramePose> poses(frame_count);
    for (std::size_t f = 0; f < frame_count; ++f) {
      const double* v = &values[1 + 7 * f];
      poses[f].p = Eigen::Vector3d(v[0], v[1], v[2]);
      for (std::size_t i = 0; i < 3; ++i)
        if (!(std::abs(v[i]) <= options.max_position)) {
          std::ostringstream msg;
          msg << detail::where(source, line_no) << detail::column_label(1 + 7 * f + i, columns[1 + 7 * f + i])
              << ": position " << v[i] << " m is out of range (|value| <= " << options.max_position << " m)";
          throw TargetCsvError(msg.str());
        }
      Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
      const double norm = q.norm();
      if (!(norm <= options.max_norm)) {
        std::ostringstream msg;
        msg << detail::where(source, line_no) << "frame '" << detail::csv_excerpt(motion.frames[f])
            << "': quaternion norm " << norm << " is too large (at most " << options.max_norm << "; columns "
            << 5 + 7 * f << "-" << 8 + 7 * f << ")";
        throw TargetCsvError(msg.str());
      }
      if (!(norm > options.zero_norm)) {
        std::ostringstream msg;
        msg << detail::where(source, line_no) << "frame '" << motion.frames[f] << "': quaternion norm " << norm
            << " is near zero (columns " << 5 + 7 * f << "-" << 8 + 7 * f << ")";
        throw TargetCsvError(msg.str());
      }
      if (std::abs(norm - 1.0) > options.unit_tolerance && warnings != nullptr)
        *warnings << "predik: warning: " << detail::where(source, line_no) << "frame '" << motion.frames[f]
                  << "': quaternion norm " << norm << " is not 1; normalized\n";
      q.coeffs() /= norm;
      poses[f].q = q;
    }
    motion.t.push_back(values[0]);
    motion.poses.push_back(std::move(poses));
    previous_line = line_no;
  }
  if (motion.t.size() < 2)
    throw TargetCsvError(source + ": " + std::to_string(motion.t.size()) + " sample(s); at least 2 are needed");
  return motion;
}
#else
    ;
#endif

/// Reads a target-motion CSV file (see parse_target_csv).
PREDIK_INLINE TargetMotion read_target_csv(const std::string& path, std::ostream* warnings = &std::cerr,
                                           const TargetCsvOptions& options = {})
#if PREDIK_TARGET_CSV_DEFINITIONS
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw TargetCsvError("cannot read target CSV '" + path + "': it is a directory");
  std::ifstream in(path);
  if (!in) throw TargetCsvError("cannot open target CSV '" + path + "'");
  return parse_target_csv(in, path, warnings, options);
}
#else
    ;
#endif

/// Writes a target motion in the format read by parse_target_csv (17
/// significant digits, so a round trip is exact).
PREDIK_INLINE void write_target_csv(std::ostream& out, const TargetMotion& motion)
#if PREDIK_TARGET_CSV_DEFINITIONS
{
  out << "t";
  for (const std::string& name : motion.frames)
    for (int i = 0; i < 7; ++i) out << ',' << name << '.' << detail::pose_suffix(i);
  out << '\n';
  out.precision(17);
  for (std::size_t k = 0; k < motion.t.size(); ++k) {
    out << motion.t[k];
    for (const FramePose& pose : motion.poses[k]) {
      out << ',' << pose.p.x() << ',' << pose.p.y() << ',' << pose.p.z() << ',' << pose.q.w() << ',' << pose.q.x()
          << ',' << pose.q.y() << ',' << pose.q.z();
    }
    out << '\n';
  }
}
#else
    ;
#endif

PREDIK_INLINE void write_target_csv(const std::string& path, const TargetMotion& motion)
#if PREDIK_TARGET_CSV_DEFINITIONS
{
  std::ofstream out(path);
  if (!out) throw TargetCsvError("cannot write target CSV '" + path + "'");
  write_target_csv(out, motion);
  if (!out) throw TargetCsvError("error while writing target CSV '" + path + "'");
}
#else
    ;
#endif

}  // namespace predik
