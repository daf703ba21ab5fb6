#pragma once
/// \file
/// URDF to `KinematicTree<double>` through urdfdom.
///
///     auto robot = predik::load_urdf_file("panda.urdf");
///     auto robot = predik::load_urdf_string(xml, "my_robot.urdf");
///
/// Joint types: revolute, continuous (a revolute joint without position
/// limits), prismatic, fixed. `floating` and `planar` are rejected as
/// unsupported, naming the joint. `<limit>` gives the position (lower, upper),
/// velocity and effort limits (an absent attribute means no limit; URDF has no
/// acceleration limit, so it is +inf); `<mimic>` makes a joint follow
/// `q = multiplier * q_master + offset` without a coordinate of its own. Every
/// link is a frame. Coordinates follow the document order of the joints.
///
/// `<origin rpy="r p y">` is URDF's fixed-axis roll-pitch-yaw:
/// R = Rz(y) Ry(p) Rx(r); `placement = (R, xyz)` is parent_link_T_joint.
///
/// Before urdfdom sees it, the document is read by a small XML reader that
/// keeps line numbers (`urdf_xml.hpp`) and checked, so a bad description throws
/// `predik::UrdfError` with "source:line: joint 'name': what, value": missing
/// file, malformed XML, unknown or unsupported joint type, a link with two
/// parents, a cycle, several roots, a missing link, a zero axis, non-finite or
/// malformed numbers, a length, angle or mimic coefficient beyond 1e6 in
/// magnitude (`kUrdfMaxMagnitude`), a mimic of an unknown joint. The checks take
/// time linear in the size of the document. Defects outside what the
/// validator checks (e.g. a <robot> without a name) are reported in urdfdom's own
/// words, captured from console_bridge instead of printed.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "predik/config.hpp"
#include "predik/multibody/kinematic_tree.hpp"

namespace predik {

/// A URDF that cannot be loaded; the message names the source, the line and
/// the element (joint or link name, attribute and value) at fault.
struct UrdfError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Largest magnitude of an origin coordinate (m), an origin angle (rad) or a
/// mimic multiplier / offset the loader accepts: beyond it the kinematics would
/// lose every digit or overflow.
inline constexpr double kUrdfMaxMagnitude = 1e6;

/// Loads a URDF description held in `xml`; `source_name` (a file name, say)
/// prefixes every error message. Throws UrdfError.
PREDIK_INLINE KinematicTree<double> load_urdf_string(const std::string& xml,
                                                     const std::string& source_name = "<string>");

/// Loads the URDF file at `path`. Throws UrdfError naming the file.
PREDIK_INLINE KinematicTree<double> load_urdf_file(const std::string& path);

}  // namespace predik

// The definitions: here for header-only use, in libpredik (src/lib/urdf.cpp)
// with PREDIK_SEPARATE_COMPILATION (predik/config.hpp).
#if !defined(PREDIK_SEPARATE_COMPILATION) || defined(PREDIK_DEFINE_URDF)
#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "predik/multibody/urdf_xml.hpp"

namespace predik {

namespace detail {

/// `text` cut to `max` characters (with the full length said) for an error message.
inline std::string urdf_excerpt(const std::string& text, std::size_t max = 60) {
  if (text.size() <= max) return text;
  return text.substr(0, max) + "... (" + std::to_string(text.size()) + " characters)";
}

/// While alive, routes console_bridge's output (urdfdom's diagnostics) into
/// `errors` instead of the console; restores the previous handler and level.
/// console_bridge's state is global: do not parse URDFs from several threads.
class ConsoleBridgeCapture : public console_bridge::OutputHandler {
 public:
  ConsoleBridgeCapture()
      : saved_handler_(console_bridge::getOutputHandler()), saved_level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~ConsoleBridgeCapture() override {
    console_bridge::useOutputHandler(saved_handler_);
    console_bridge::setLogLevel(saved_level_);
  }
  ConsoleBridgeCapture(const ConsoleBridgeCapture&) = delete;
  ConsoleBridgeCapture& operator=(const ConsoleBridgeCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && errors.size() < 4) errors.push_back(text);
  }
  /// The captured errors joined by "; ".
  std::string joined() const {
    std::string out;
    for (const auto& e : errors) out += (out.empty() ? "" : "; ") + e;
    return out;
  }

  std::vector<std::string> errors;

 private:
  console_bridge::OutputHandler* saved_handler_;
  console_bridge::LogLevel saved_level_;
};

/// What the validator learned about one <joint>, in document order.
struct UrdfJointRecord {
  const XmlElement* xml = nullptr;  ///< the element, while the validator runs
  int line = 0;                     ///< its line
  std::string name;
  std::string type;
  std::string parent;
  std::string child;
  std::size_t parent_index = 0, child_index = 0;  ///< the links' positions in document order
  bool has_lower = false, has_upper = false, has_velocity = false, has_effort = false;
};

/// Checks a URDF element tree and reports the first defect with its line.
class UrdfValidator {
 public:
  UrdfValidator(const XmlElement& robot, std::string source) : robot_(&robot), source_(std::move(source)) {}

  void run() {
    if (robot_->name != "robot") fail(*robot_, "the root element is <" + robot_->name + ">, expected <robot>");
    std::size_t num_links = 0, num_joints = 0;
    for (const auto& e : robot_->children) {
      num_links += e.name == "link";
      num_joints += e.name == "joint";
    }
    links_.reserve(num_links);
    link_order_.reserve(num_links);
    joints_.reserve(num_joints);
    joint_index_.reserve(num_joints);
    for (const auto& e : robot_->children) {
      if (e.name == "link") check_link(e);
    }
    if (links_.empty()) fail(*robot_, "<robot> has no <link>");
    for (const auto& e : robot_->children) {
      if (e.name == "joint") check_joint(e);
    }
    for (const auto& j : joints_) check_mimic(j);
    check_topology();
    // the records keep the lines, not the elements: the caller may release the
    // document before urdfdom parses it again
    for (auto& j : joints_) j.xml = nullptr;
    links_ = {};
    robot_ = nullptr;
  }

  const std::vector<std::string>& link_names() const { return link_order_; }
  const std::vector<UrdfJointRecord>& joints() const { return joints_; }
  const std::string& root() const { return link_order_[root_index_]; }
  /// The root link's position in link_names().
  std::size_t root_index() const { return root_index_; }
  /// The position of joint `name` in joints(), or joints().size() when there is none.
  std::size_t joint_index(const std::string& name) const {
    const auto it = joint_index_.find(name);
    return it == joint_index_.end() ? joints_.size() : it->second;
  }

  [[noreturn]] void fail(const XmlElement& at, const std::string& what) const { fail(at.line, what); }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw UrdfError(source_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  static std::string quoted(const std::string& s) {
    // appended piece by piece: `"'" + str + "'"` trips g++ 12's false -Wrestrict at -O3
    std::string out(1, '\'');
    out += urdf_excerpt(s);
    out += '\'';
    return out;
  }

  /// Parses `count` whitespace-separated finite numbers of attribute `key`,
  /// each at most `max_magnitude` in magnitude.
  std::vector<double> numbers(const XmlElement& e, const std::string& owner, const char* key, int count,
                              double max_magnitude = std::numeric_limits<double>::infinity()) const {
    const std::string* text = e.attribute(key);
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(count));
    // the message's head, built only when a value is refused
    const auto where = [&] {
      return owner + ": <" + e.name + "> attribute " + key + "=\"" + urdf_excerpt(*text) + "\"";
    };
    const char* p = text->data();
    const char* end = p + text->size();
    auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (p < end) {
      while (p < end && space(*p)) ++p;
      if (p == end) break;
      const char* tok_end = p;
      while (tok_end < end && !space(*tok_end)) ++tok_end;
      const auto token = [&] { return urdf_excerpt(std::string(p, tok_end)); };
      const char* num = p;
      if (num < tok_end && *num == '+') ++num;
      double v = 0;
      const auto [rest, ec] = std::from_chars(num, tok_end, v);
      if (ec != std::errc() || rest != tok_end) fail(e, where() + ": '" + token() + "' is not a number");
      if (!std::isfinite(v)) fail(e, where() + ": '" + token() + "' is not finite");
      if (std::abs(v) > max_magnitude)
        fail(e, where() + ": '" + token() +
                    "' is out of range (|value| <= " + urdf_excerpt(std::to_string(max_magnitude), 12) + ")");
      out.push_back(v);
      p = tok_end;
    }
    if (static_cast<int>(out.size()) != count)
      fail(e, where() + ": expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
                  std::to_string(out.size()));
    return out;
  }

  void check_link(const XmlElement& e) {
    const std::string* name = e.attribute("name");
    if (!name || name->empty()) fail(e, "<link> without a name");
    const auto [it, inserted] = links_.emplace(*name, LinkEntry{&e, link_order_.size()});
    if (!inserted)
      fail(e,
           "link " + quoted(*name) + " is defined twice (first on line " + std::to_string(it->second.xml->line) + ")");
    link_order_.push_back(*name);
  }

  const XmlElement& link_ref(const XmlElement& joint, const std::string& owner, const char* which, std::string& out,
                             std::size_t& index) const {
    const XmlElement* ref = joint.child(which);
    if (!ref) fail(joint, owner + ": missing <" + which + " link=\"...\"/>");
    const std::string* link = ref->attribute("link");
    if (!link || link->empty()) fail(*ref, owner + ": <" + which + "> without a link attribute");
    const auto found = links_.find(*link);
    if (found == links_.end()) fail(*ref, owner + ": " + which + " link " + quoted(*link) + " does not exist");
    out = *link;
    index = found->second.index;
    return *ref;
  }

  void check_joint(const XmlElement& e) {
    UrdfJointRecord r;
    r.xml = &e;
    r.line = e.line;
    const std::string* name = e.attribute("name");
    if (!name || name->empty()) fail(e, "<joint> without a name");
    r.name = *name;
    const std::string owner = "joint " + quoted(r.name);
    if (const auto it = joint_index_.find(r.name); it != joint_index_.end())
      fail(e, owner + " is defined twice (first on line " + std::to_string(joints_[it->second].line) + ")");
    const std::string* type = e.attribute("type");
    if (!type) fail(e, owner + ": no type attribute");
    r.type = *type;
    if (r.type == "floating" || r.type == "planar")
      fail(e, owner + ": unsupported joint type " + quoted(r.type) +
                  " (supported: revolute, continuous, prismatic, fixed)");
    if (r.type != "revolute" && r.type != "continuous" && r.type != "prismatic" && r.type != "fixed")
      fail(e,
           owner + ": unknown joint type " + quoted(r.type) + " (supported: revolute, continuous, prismatic, fixed)");
    link_ref(e, owner, "parent", r.parent, r.parent_index);
    const XmlElement& child = link_ref(e, owner, "child", r.child, r.child_index);
    if (r.parent == r.child) fail(child, owner + ": parent and child are the same link " + quoted(r.child));
    if (const XmlElement* origin = e.child("origin")) {
      if (origin->attribute("xyz")) numbers(*origin, owner, "xyz", 3, kUrdfMaxMagnitude);
      if (origin->attribute("rpy")) numbers(*origin, owner, "rpy", 3, kUrdfMaxMagnitude);
    }
    const bool movable = r.type != "fixed";
    if (const XmlElement* axis = e.child("axis")) {
      if (!axis->attribute("xyz")) fail(*axis, owner + ": <axis> without an xyz attribute");
      const auto a = numbers(*axis, owner, "xyz", 3);
      if (movable && std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) < 1e-12)
        fail(*axis, owner + ": zero axis xyz=\"" + urdf_excerpt(*axis->attribute("xyz")) + "\"");
    }
    const XmlElement* limit = e.child("limit");
    if (!limit && (r.type == "revolute" || r.type == "prismatic"))
      fail(e, owner + ": a " + r.type + " joint needs a <limit> element");
    if (limit) {
      auto one = [&](const char* key, bool& has) {
        has = limit->attribute(key) != nullptr;
        return has ? numbers(*limit, owner, key, 1)[0] : 0.0;
      };
      const double lower = one("lower", r.has_lower);
      const double upper = one("upper", r.has_upper);
      const double velocity = one("velocity", r.has_velocity);
      const double effort = one("effort", r.has_effort);
      // an absent lower or upper is 0 (URDF's default)
      const auto shown = [&](const char* key) {
        const std::string* text = limit->attribute(key);
        return text ? "=\"" + urdf_excerpt(*text) + "\"" : std::string(" (absent: 0)");
      };
      if (r.type != "continuous" && lower > upper)
        fail(*limit, owner + ": <limit> lower" + shown("lower") + " is above upper" + shown("upper"));
      if (velocity < 0)
        fail(*limit, owner + ": <limit> velocity=\"" + urdf_excerpt(*limit->attribute("velocity")) + "\" is negative");
      if (effort < 0)
        fail(*limit, owner + ": <limit> effort=\"" + urdf_excerpt(*limit->attribute("effort")) + "\" is negative");
    }
    joint_index_.emplace(r.name, joints_.size());
    joints_.push_back(std::move(r));
  }

  void check_mimic(const UrdfJointRecord& r) const {
    const XmlElement* mimic = r.xml->child("mimic");
    if (!mimic) return;
    const std::string owner = "joint " + quoted(r.name);
    const std::string* master = mimic->attribute("joint");
    if (!master || master->empty()) fail(*mimic, owner + ": <mimic> without a joint attribute");
    if (*master == r.name) fail(*mimic, owner + ": <mimic joint=\"" + *master + "\"> mimics itself");
    const auto found = joint_index_.find(*master);
    if (found == joint_index_.end())
      fail(*mimic, owner + ": <mimic joint=\"" + urdf_excerpt(*master) + "\">: no joint of that name");
    const UrdfJointRecord& m = joints_[found->second];
    if (r.type == "fixed") fail(*mimic, owner + ": a fixed joint cannot mimic " + quoted(*master));
    if (m.type == "fixed") fail(*mimic, owner + ": mimics the fixed joint " + quoted(*master));
    if (mimic->attribute("multiplier")) numbers(*mimic, owner, "multiplier", 1, kUrdfMaxMagnitude);
    if (mimic->attribute("offset")) numbers(*mimic, owner, "offset", 1, kUrdfMaxMagnitude);
  }

  void check_topology() {
    // links by index; parent[l]: the joint whose child is l (-1 for none)
    std::vector<long> parent(link_order_.size(), -1);
    for (std::size_t k = 0; k < joints_.size(); ++k) {
      const UrdfJointRecord& j = joints_[k];
      long& p = parent[j.child_index];
      if (p >= 0) {
        const UrdfJointRecord& first = joints_[static_cast<std::size_t>(p)];
        fail(*j.xml, "joint " + quoted(j.name) + ": link " + quoted(j.child) + " already has the parent joint " +
                         quoted(first.name) + " (line " + std::to_string(first.line) +
                         "); a link with two parents makes a loop, which a tree cannot hold");
      }
      p = static_cast<long>(k);
    }
    std::vector<std::size_t> roots;
    for (std::size_t l = 0; l < link_order_.size(); ++l)
      if (parent[l] < 0) roots.push_back(l);
    if (roots.empty()) fail(*robot_, "no root link: every link has a parent joint, so the joints form a cycle");
    if (roots.size() > 1) {
      std::string names;
      for (std::size_t i = 0; i < roots.size() && i < 8; ++i)
        names += (names.empty() ? "" : ", ") + quoted(link_order_[roots[i]]);
      if (roots.size() > 8) names += ", ... (" + std::to_string(roots.size()) + " in all)";
      fail(*links_.at(link_order_[roots[1]]).xml,
           "several root links (" + names + "): the links are not connected into one tree");
    }
    root_index_ = roots[0];
    // every link must reach the root by walking up; otherwise it sits on a
    // cycle. Each link is walked once: 0 = not seen, 1 = on the current walk,
    // 2 = reaches the root.
    std::vector<char> state(link_order_.size(), 0);
    state[roots[0]] = 2;
    std::vector<std::size_t> walk;
    for (std::size_t l = 0; l < link_order_.size(); ++l) {
      std::size_t at = l;
      walk.clear();
      while (state[at] == 0) {
        state[at] = 1;
        walk.push_back(at);
        at = joints_[static_cast<std::size_t>(parent[at])].parent_index;
      }
      if (state[at] == 1) {
        const UrdfJointRecord& j = joints_[static_cast<std::size_t>(parent[at])];
        fail(*j.xml, "joint " + quoted(j.name) + ": the joints form a cycle through link " + quoted(link_order_[at]));
      }
      for (const std::size_t w : walk) state[w] = 2;
    }
  }

  const XmlElement* robot_;  ///< the document, during run() only
  std::string source_;
  struct LinkEntry {
    const XmlElement* xml;
    std::size_t index;  ///< position in link_order_
  };
  std::unordered_map<std::string, LinkEntry> links_;
  std::vector<std::string> link_order_;
  std::vector<UrdfJointRecord> joints_;
  std::unordered_map<std::string, std::size_t> joint_index_;  ///< name -> index in joints_
  std::size_t root_index_ = 0;
};

inline Eigen::Matrix3d rotation_from_urdf(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

}  // namespace detail

PREDIK_INLINE KinematicTree<double> load_urdf_string(const std::string& xml, const std::string& source_name) {
  using detail::XmlElement;
  constexpr double inf = std::numeric_limits<double>::infinity();

  // our own reading (with line numbers) and the checks; the element tree is
  // released before urdfdom reads the text again, so that the two never take
  // memory at the same time
  std::optional<detail::UrdfValidator> checked;
  {
    XmlElement robot;
    try {
      robot = detail::parse_xml(xml);
    } catch (const detail::XmlSyntaxError& e) {
      throw UrdfError(source_name + ":" + std::to_string(e.line) +
                      ": malformed XML: " + detail::urdf_excerpt(e.what(), 200));
    }
    checked.emplace(robot, source_name);
    checked->run();
  }
  const detail::UrdfValidator& check = *checked;

  urdf::ModelInterfaceSharedPtr model;
  // urdfdom's links own their children (shared_ptr), so releasing the root
  // of a long chain recurses once per link and overflows the stack (about
  // 150,000 links): cut the child lists first, the links map owns them all
  struct ReleaseFlat {
    urdf::ModelInterfaceSharedPtr& model;
    ~ReleaseFlat() {
      if (!model) return;
      for (auto& entry : model->links_)
        if (entry.second) {
          entry.second->child_links.clear();
          entry.second->child_joints.clear();
        }
    }
  } release_flat{model};
  std::string urdfdom_says;
  {
    detail::ConsoleBridgeCapture capture;
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      capture.errors.push_back(e.what());
    }
    urdfdom_says = capture.joined();
  }
  if (!model)
    throw UrdfError(source_name + ": urdfdom rejected the description: " +
                    (urdfdom_says.empty() ? std::string("(it gives no reason)") : urdfdom_says));

  // the tree's links: the root first, then the others in document order;
  // tree_link[l] is the tree index of the validator's link l
  KinematicTree<double> tree;
  const auto& link_names = check.link_names();
  std::vector<std::size_t> tree_link(link_names.size());
  tree_link[check.root_index()] = tree.add_link(check.root());
  for (std::size_t l = 0; l < link_names.size(); ++l)
    if (l != check.root_index()) tree_link[l] = tree.add_link(link_names[l]);

  for (const auto& rec : check.joints()) {
    const auto joint = model->getJoint(rec.name);
    if (!joint) check.fail(rec.line, "joint '" + rec.name + "': urdfdom dropped it");
    TreeJoint<double> j;
    j.name = rec.name;
    j.parent_link = tree_link[rec.parent_index];
    j.child_link = tree_link[rec.child_index];
    const auto& pose = joint->parent_to_joint_origin_transform;
    j.placement.R = detail::rotation_from_urdf(pose.rotation);
    j.placement.p = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::revolute;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::prismatic;
        break;
      case urdf::Joint::FIXED:
        j.type = JointType::fixed;
        break;
      default:
        check.fail(rec.line, "joint '" + rec.name + "': unsupported joint type '" + rec.type + "'");
    }
    if (joint->limits) {
      const auto& lim = *joint->limits;
      if (joint->type != urdf::Joint::CONTINUOUS) {
        j.limits.lower = rec.has_lower ? lim.lower : 0.0;  // URDF's default is 0
        j.limits.upper = rec.has_upper ? lim.upper : 0.0;
      }
      j.limits.velocity = rec.has_velocity ? lim.velocity : inf;
      j.limits.effort = rec.has_effort ? lim.effort : inf;
    }
    if (joint->mimic) {
      const std::size_t master = check.joint_index(joint->mimic->joint_name);
      if (master == check.joints().size())
        check.fail(rec.line, "joint '" + rec.name + "': mimic of unknown joint '" + joint->mimic->joint_name + "'");
      j.mimic = MimicCoupling<double>{master, joint->mimic->multiplier, joint->mimic->offset};
    }
    try {
      tree.add_joint(std::move(j));
    } catch (const std::invalid_argument& e) {
      check.fail(rec.line, e.what());
    }
  }
  try {
    tree.finalize();
  } catch (const std::invalid_argument& e) {
    throw UrdfError(source_name + ": " + e.what());
  }
  return tree;
}

PREDIK_INLINE KinematicTree<double> load_urdf_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw UrdfError("cannot read URDF file '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UrdfError("cannot open URDF file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UrdfError("cannot read URDF file '" + path + "'");
  return load_urdf_string(text.str(), path);
}

}  // namespace predik
#endif  // definitions
