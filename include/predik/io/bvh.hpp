#pragma once
/// \file
/// Biovision hierarchy (BVH) motion capture files: reader, writer and the
/// skeleton's forward kinematics.
///
/// Supported: `HIERARCHY` with one `ROOT`, nested `JOINT`s and `End Site`s,
/// `OFFSET x y z`, `CHANNELS n c1 .. cn` with any subset of the six channels
/// `Xposition Yposition Zposition Xrotation Yrotation Zrotation` in any order
/// (3 and 6 are the usual counts, on any joint); then `MOTION`, `Frames: N`,
/// `Frame Time: T` and N rows of as many numbers as the hierarchy declares
/// channels, in declaration order (depth first).
///
/// Semantics (the common reading of the format):
/// - a joint's placement in its parent is the translation OFFSET + (its
///   position channels, if any) and the rotation R = R_c1 R_c2 ... of its
///   rotation channels *in the order listed* (angles in degrees): for
///   `Zrotation Xrotation Yrotation`, R = Rz(z) Rx(x) Ry(y);
/// - world_T_joint = world_T_parent [R | t]; an End Site is a joint without
///   channels, named `PARENT_end`;
/// - lengths (OFFSET, position channels) are multiplied by BvhOptions::scale
///   (e.g. 0.01 for a file in centimetres, to get metres).
///
/// Every error is a BvhError whose message starts with `file:line:` and names
/// the offending token.

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <numbers>
#include <ostream>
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
// libpredik (src/lib/bvh.cpp) with PREDIK_SEPARATE_COMPILATION (predik/config.hpp).
#if !defined(PREDIK_SEPARATE_COMPILATION) || defined(PREDIK_DEFINE_BVH)
#define PREDIK_BVH_DEFINITIONS 1
#else
#define PREDIK_BVH_DEFINITIONS 0
#endif

namespace predik {

/// Thrown for malformed BVH input (setup time, never in a loop).
struct BvhError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class BvhChannel { x_position, y_position, z_position, x_rotation, y_rotation, z_rotation };

inline const char* to_string(BvhChannel c) {
  switch (c) {
    case BvhChannel::x_position:
      return "Xposition";
    case BvhChannel::y_position:
      return "Yposition";
    case BvhChannel::z_position:
      return "Zposition";
    case BvhChannel::x_rotation:
      return "Xrotation";
    case BvhChannel::y_rotation:
      return "Yrotation";
    case BvhChannel::z_rotation:
      return "Zrotation";
  }
  return "?";
}

inline bool is_rotation(BvhChannel c) { return static_cast<int>(c) >= 3; }
/// 0, 1, 2 for the X, Y, Z channel of either kind.
inline int channel_axis(BvhChannel c) { return static_cast<int>(c) % 3; }

/// One joint of the skeleton (End Sites included, with no channels).
struct BvhJoint {
  std::string name;
  int parent = -1;                                   ///< index in BvhSkeleton::joints, -1 for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< in the parent's frame, scaled
  std::vector<BvhChannel> channels;                  ///< in file order
  std::size_t first_channel = 0;                     ///< column of channels[0] in a motion row
  bool end_site = false;
  std::size_t line = 0;  ///< where it is declared
};

/// A skeleton and its motion: `frames(k, c)` is channel c of frame k (degrees
/// for rotations, scaled lengths for positions).
struct BvhMotion {
  std::vector<BvhJoint> joints;  ///< parents before children (file order)
  std::size_t channel_count = 0;
  double frame_time = 0.0;  ///< s
  Eigen::MatrixXd frames;   ///< frame_count x channel_count

  std::size_t frame_count() const { return static_cast<std::size_t>(frames.rows()); }
  std::size_t joint_count() const { return joints.size(); }
  /// Index of a joint by name; throws BvhError naming it.
  std::size_t joint_index(std::string_view name) const {
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (joints[j].name == name) return j;
    throw BvhError("BVH skeleton has no joint '" + std::string(name) + "'");
  }
  bool has_joint(std::string_view name) const {
    for (const auto& j : joints)
      if (j.name == name) return true;
    return false;
  }
};

struct BvhOptions {
  double scale = 1.0;  ///< multiplies every length (OFFSET, position channels)
};

/// World pose of a joint: world_p_joint and world_R_joint (BVH world axes).
struct BvhPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

/// Local rotation of one joint from its channel values (degrees), composed in
/// the order the channels are listed.
inline Eigen::Matrix3d bvh_local_rotation(const BvhJoint& joint, const double* values) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (std::size_t i = 0; i < joint.channels.size(); ++i) {
    const BvhChannel c = joint.channels[i];
    if (!is_rotation(c)) continue;
    const double a = values[i] * std::numbers::pi / 180.0;
    R = R * Eigen::AngleAxisd(a, Eigen::Vector3d::Unit(channel_axis(c))).toRotationMatrix();
  }
  return R;
}

/// Forward kinematics of the skeleton for one row of channel values:
/// `out[j]` is the world pose of joints[j]. `values` has channel_count entries
/// (all zero: the rest pose of the HIERARCHY).
inline void bvh_forward_kinematics(const BvhMotion& m, const double* values, std::vector<BvhPose>& out) {
  out.resize(m.joints.size());
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const BvhJoint& joint = m.joints[j];
    const double* v = values + joint.first_channel;
    Eigen::Vector3d t = joint.offset;
    for (std::size_t i = 0; i < joint.channels.size(); ++i)
      if (!is_rotation(joint.channels[i])) t[channel_axis(joint.channels[i])] += v[i];
    const Eigen::Matrix3d R = bvh_local_rotation(joint, v);
    if (joint.parent < 0) {
      out[j].R = R;
      out[j].p = t;
    } else {
      const BvhPose& parent = out[static_cast<std::size_t>(joint.parent)];
      out[j].R = parent.R * R;
      out[j].p = parent.p + parent.R * t;
    }
  }
}

/// World poses of every joint at frame k.
inline std::vector<BvhPose> bvh_forward_kinematics(const BvhMotion& m, std::size_t k) {
  if (k >= m.frame_count())
    throw std::out_of_range("BVH frame " + std::to_string(k) + " of " + std::to_string(m.frame_count()));
  const Eigen::RowVectorXd row = m.frames.row(static_cast<Eigen::Index>(k));
  std::vector<BvhPose> out;
  bvh_forward_kinematics(m, row.data(), out);
  return out;
}

/// World poses of every joint in the rest pose (all channels zero).
inline std::vector<BvhPose> bvh_rest_pose(const BvhMotion& m) {
  const std::vector<double> zero(m.channel_count, 0.0);
  std::vector<BvhPose> out;
  bvh_forward_kinematics(m, zero.data(), out);
  return out;
}

namespace detail {

struct BvhToken {
  std::string_view text;
  std::size_t line = 0;
};

/// Splits the text into whitespace-separated tokens with their line numbers;
/// '{' and '}' are tokens of their own even without surrounding spaces.
inline std::vector<BvhToken> bvh_tokenize(std::string_view text) {
  std::vector<BvhToken> out;
  std::size_t line = 1, i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line, ++i;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '{' || c == '}') {
      out.push_back({text.substr(i, 1), line});
      ++i;
    } else {
      const std::size_t start = i;
      while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' && text[i] != '\n' &&
             text[i] != '{' && text[i] != '}')
        ++i;
      out.push_back({text.substr(start, i - start), line});
    }
  }
  return out;
}

/// Largest magnitude of a BVH value (an OFFSET, a position in file units, an
/// angle in degrees) the reader accepts: beyond it the skeleton's forward
/// kinematics would lose every digit or overflow.
inline constexpr double kBvhMaxMagnitude = 1e6;

inline bool bvh_parse_number(std::string_view s, double& value) {
  if (s.empty()) return false;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (*first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last && std::isfinite(value);
}

class BvhParser {
 public:
  BvhParser(std::string_view text, std::string source, const BvhOptions& options)
      : tokens_(bvh_tokenize(text)), source_(std::move(source)), options_(options) {}

  BvhMotion parse() {
    expect("HIERARCHY");
    const BvhToken& root = next("'ROOT'");
    if (root.text != "ROOT") fail(root, "expected 'ROOT', found '" + std::string(root.text) + "'");
    parse_joint(-1, false, root.line);
    if (at_end()) fail_end("'MOTION' (the file ends after the HIERARCHY)");
    const BvhToken& motion = peek();
    if (motion.text == "}") fail(motion, "unbalanced '}': no joint is open here");
    if (motion.text != "MOTION")
      fail(motion, "expected 'MOTION' after the root joint's closing '}', found '" + std::string(motion.text) + "'");
    ++pos_;
    expect("Frames:");
    const BvhToken& count = next("the frame count after 'Frames:'");
    double n = 0;
    if (!bvh_parse_number(count.text, n) || n < 0 || n != std::floor(n) || n > 1e8)
      fail(count, "'Frames:' needs a non-negative integer, found '" + std::string(count.text) + "'");
    const auto frame_count = static_cast<std::size_t>(n);
    expect("Frame");
    expect("Time:");
    const BvhToken& ft = next("the frame time after 'Frame Time:'");
    if (!bvh_parse_number(ft.text, m_.frame_time))
      fail(ft, "'Frame Time:' needs a number, found '" + std::string(ft.text) + "'");
    if (!(m_.frame_time > 0) || m_.frame_time > kBvhMaxMagnitude)
      fail(ft,
           "'Frame Time:' must be positive and at most 1e6 (seconds per frame), found '" + std::string(ft.text) + "'");
    const std::size_t header_line = ft.line;
    m_.frames.resize(static_cast<Eigen::Index>(frame_count), static_cast<Eigen::Index>(m_.channel_count));
    // Rows: the tokens of each following line form one frame.
    std::size_t k = 0;
    while (!at_end()) {
      const std::size_t line = peek().line;
      std::size_t start = pos_;
      while (!at_end() && peek().line == line) ++pos_;
      const std::size_t values = pos_ - start;
      if (k >= frame_count)
        fail(tokens_[start], "more motion rows than 'Frames: " + std::to_string(frame_count) + "' declares (row " +
                                 std::to_string(k + 1) + " starts with '" + std::string(tokens_[start].text) + "')");
      if (values != m_.channel_count)
        fail(tokens_[start], "frame " + std::to_string(k + 1) + " has " + std::to_string(values) +
                                 " values, the HIERARCHY declares " + std::to_string(m_.channel_count) + " channels");
      for (std::size_t c = 0; c < values; ++c) {
        const BvhToken& tok = tokens_[start + c];
        double v = 0;
        if (!bvh_parse_number(tok.text, v))
          fail(tok, "cannot parse '" + std::string(tok.text) + "' as a finite number (frame " + std::to_string(k + 1) +
                        ", channel " + channel_label(c) + ")");
        if (std::abs(v) > kBvhMaxMagnitude)
          fail(tok, "value '" + std::string(tok.text) + "' (frame " + std::to_string(k + 1) + ", channel " +
                        channel_label(c) + ") is beyond 1e6 in magnitude");
        m_.frames(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) =
            is_rotation(channel_kind(c)) ? v : options_.scale * v;
      }
      ++k;
    }
    if (k < frame_count)
      throw BvhError(source_ + ":" + std::to_string(tokens_.empty() ? header_line : tokens_.back().line) +
                     ": truncated file: 'Frames: " + std::to_string(frame_count) + "' declared but only " +
                     std::to_string(k) + " motion rows found");
    return std::move(m_);
  }

 private:
  [[noreturn]] void fail(const BvhToken& t, const std::string& what) const {
    throw BvhError(source_ + ":" + std::to_string(t.line) + ": " + what);
  }
  [[noreturn]] void fail_end(const std::string& expected) const {
    const std::size_t line = tokens_.empty() ? 1 : tokens_.back().line;
    std::string open;
    if (!open_.empty())
      open = " (joint '" + m_.joints[open_.back()].name + "' opened on line " +
             std::to_string(m_.joints[open_.back()].line) + " is not closed: unbalanced braces)";
    throw BvhError(source_ + ":" + std::to_string(line) + ": unexpected end of file, expected " + expected + open);
  }
  bool at_end() const { return pos_ >= tokens_.size(); }
  const BvhToken& peek() const { return tokens_[pos_]; }
  const BvhToken& next(const std::string& expected) {
    if (at_end()) fail_end(expected);
    return tokens_[pos_++];
  }
  void expect(std::string_view word) {
    const BvhToken& t = next("'" + std::string(word) + "'");
    if (t.text != word) fail(t, "expected '" + std::string(word) + "', found '" + std::string(t.text) + "'");
  }
  double number(const std::string& what) {
    const BvhToken& t = next(what);
    double v = 0;
    if (!bvh_parse_number(t.text, v)) fail(t, "cannot parse '" + std::string(t.text) + "' as a number (" + what + ")");
    if (std::abs(v) > kBvhMaxMagnitude)
      fail(t, "value '" + std::string(t.text) + "' (" + what + ") is beyond 1e6 in magnitude");
    return v;
  }

  /// Which joint and channel a motion column belongs to.
  std::string channel_label(std::size_t c) const {
    for (const auto& j : m_.joints)
      if (c >= j.first_channel && c < j.first_channel + j.channels.size())
        return "'" + j.name + "." + to_string(j.channels[c - j.first_channel]) + "'";
    return std::to_string(c + 1);
  }
  BvhChannel channel_kind(std::size_t c) const {
    for (const auto& j : m_.joints)
      if (c >= j.first_channel && c < j.first_channel + j.channels.size()) return j.channels[c - j.first_channel];
    return BvhChannel::x_position;
  }

  /// After ROOT / JOINT (or End): name, '{', OFFSET, CHANNELS, children, '}'.
  void parse_joint(int parent, bool end_site, std::size_t keyword_line) {
    BvhJoint joint;
    joint.parent = parent;
    joint.end_site = end_site;
    joint.line = keyword_line;
    if (end_site) {
      const BvhToken& site = next("'Site' after 'End'");
      if (site.text != "Site") fail(site, "expected 'Site' after 'End', found '" + std::string(site.text) + "'");
      joint.name = m_.joints[static_cast<std::size_t>(parent)].name + "_end";
    } else {
      const BvhToken& name = next("a joint name");
      if (name.text == "{" || name.text == "}")
        fail(name, "missing joint name before '" + std::string(name.text) + "'");
      joint.name = std::string(name.text);
      joint.line = name.line;
    }
    for (const auto& other : m_.joints)
      if (other.name == joint.name)
        fail(tokens_[pos_ - 1],
             "joint name '" + joint.name + "' is used twice (first on line " + std::to_string(other.line) + ")");
    const BvhToken& open = next("'{'");
    if (open.text != "{") fail(open, "expected '{' after '" + joint.name + "', found '" + std::string(open.text) + "'");
    const std::size_t index = m_.joints.size();
    joint.first_channel = m_.channel_count;
    m_.joints.push_back(joint);
    open_.push_back(index);
    expect("OFFSET");
    for (int i = 0; i < 3; ++i) m_.joints[index].offset[i] = options_.scale * number("OFFSET of '" + joint.name + "'");
    if (!end_site) {
      const BvhToken& ch = next("'CHANNELS'");
      if (ch.text != "CHANNELS")
        fail(ch, "expected 'CHANNELS' for joint '" + joint.name + "', found '" + std::string(ch.text) + "'");
      const BvhToken& count_tok = next("the channel count");
      double n = 0;
      if (!bvh_parse_number(count_tok.text, n) || n < 0 || n > 6 || n != std::floor(n))
        fail(count_tok, "channel count of '" + joint.name + "' must be an integer from 0 to 6, found '" +
                            std::string(count_tok.text) + "'");
      std::vector<BvhChannel> channels;
      for (int i = 0; i < static_cast<int>(n); ++i) {
        const BvhToken& c = next("a channel name");
        static const std::array<std::string_view, 6> names = {"Xposition", "Yposition", "Zposition",
                                                              "Xrotation", "Yrotation", "Zrotation"};
        int kind = -1;
        for (int k = 0; k < 6; ++k)
          if (c.text == names[static_cast<std::size_t>(k)]) kind = k;
        if (kind < 0)
          fail(c, "unknown channel '" + std::string(c.text) + "' of joint '" + joint.name +
                      "' (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation; " +
                      std::to_string(static_cast<int>(n)) + " declared)");
        for (BvhChannel prev : channels)
          if (static_cast<int>(prev) == kind)
            fail(c, "channel '" + std::string(c.text) + "' of joint '" + joint.name + "' is listed twice");
        channels.push_back(static_cast<BvhChannel>(kind));
      }
      m_.joints[index].channels = channels;
      m_.channel_count += channels.size();
    }
    for (;;) {
      const BvhToken& t = next("'}' closing joint '" + joint.name + "'");
      if (t.text == "}") break;
      if (end_site)
        fail(t, "expected '}' closing the End Site of '" + joint.name + "', found '" + std::string(t.text) + "'");
      if (t.text == "JOINT")
        parse_joint(static_cast<int>(index), false, t.line);
      else if (t.text == "End")
        parse_joint(static_cast<int>(index), true, t.line);
      else if (t.text == "MOTION")
        fail(t, "'MOTION' inside joint '" + m_.joints[open_.back()].name + "' (opened on line " +
                    std::to_string(m_.joints[open_.back()].line) + "): unbalanced braces, a '}' is missing");
      else
        fail(t, "expected 'JOINT', 'End' or '}' in joint '" + joint.name + "', found '" + std::string(t.text) + "'");
    }
    open_.pop_back();
  }

  std::vector<BvhToken> tokens_;
  std::size_t pos_ = 0;
  std::string source_;
  BvhOptions options_;
  BvhMotion m_;
  std::vector<std::size_t> open_;
};

}  // namespace detail

/// Parses BVH text; `source` names it in messages.
PREDIK_INLINE BvhMotion parse_bvh(std::string_view text, const std::string& source, const BvhOptions& options = {})
#if PREDIK_BVH_DEFINITIONS
{
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    throw BvhError(source + ": the length scale must be positive and finite");
  return detail::BvhParser(text, source, options).parse();
}
#else
    ;
#endif

/// Reads a BVH file (see parse_bvh).
PREDIK_INLINE BvhMotion read_bvh(const std::string& path, const BvhOptions& options = {})
#if PREDIK_BVH_DEFINITIONS
{
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BvhError("cannot open BVH file '" + path + "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_bvh(text, path, options);
}
#else
    ;
#endif

/// Writes a motion as BVH (lengths divided by `scale`, so that reading with
/// the same scale gives it back); `decimals` digits after the point.
PREDIK_INLINE void write_bvh(std::ostream& out, const BvhMotion& m, double scale = 1.0, int decimals = 6)
#if PREDIK_BVH_DEFINITIONS
{
  std::vector<int> depth(m.joints.size(), 0);
  out << "HIERARCHY\n";
  out.setf(std::ios::fixed);
  out.precision(decimals);
  const auto indent = [&](int d) { return std::string(2 * static_cast<std::size_t>(d), ' '); };
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const BvhJoint& joint = m.joints[j];
    const int d = joint.parent < 0 ? 0 : depth[static_cast<std::size_t>(joint.parent)] + 1;
    depth[j] = d;
    if (joint.parent < 0)
      out << "ROOT " << joint.name << "\n";
    else if (joint.end_site)
      out << indent(d) << "End Site\n";
    else
      out << indent(d) << "JOINT " << joint.name << "\n";
    out << indent(d) << "{\n"
        << indent(d + 1) << "OFFSET " << joint.offset.x() / scale << ' ' << joint.offset.y() / scale << ' '
        << joint.offset.z() / scale << "\n";
    if (!joint.end_site) {
      out << indent(d + 1) << "CHANNELS " << joint.channels.size();
      for (BvhChannel c : joint.channels) out << ' ' << to_string(c);
      out << "\n";
    }
    // Close this joint and its ancestors that have no further children.
    const int next_depth =
        j + 1 < m.joints.size()
            ? (m.joints[j + 1].parent < 0 ? 0 : depth[static_cast<std::size_t>(m.joints[j + 1].parent)] + 1)
            : 0;
    for (int c = d; c >= next_depth; --c) out << indent(c) << "}\n";
  }
  out << "MOTION\nFrames: " << m.frame_count() << "\n";
  out.precision(10);
  out << "Frame Time: " << m.frame_time << "\n";
  out.precision(decimals);
  std::vector<bool> is_length(m.channel_count, false);
  for (const auto& joint : m.joints)
    for (std::size_t i = 0; i < joint.channels.size(); ++i)
      is_length[joint.first_channel + i] = !is_rotation(joint.channels[i]);
  for (Eigen::Index k = 0; k < m.frames.rows(); ++k) {
    for (Eigen::Index c = 0; c < m.frames.cols(); ++c) {
      if (c > 0) out << ' ';
      out << (is_length[static_cast<std::size_t>(c)] ? m.frames(k, c) / scale : m.frames(k, c));
    }
    out << '\n';
  }
}
#else
    ;
#endif

PREDIK_INLINE void write_bvh(const std::string& path, const BvhMotion& m, double scale = 1.0, int decimals = 6)
#if PREDIK_BVH_DEFINITIONS
{
  std::ofstream out(path);
  if (!out) throw BvhError("cannot write BVH file '" + path + "'");
  write_bvh(out, m, scale, decimals);
  if (!out) throw BvhError("error while writing BVH file '" + path + "'");
}
#else
    ;
#endif

}  // namespace predik
