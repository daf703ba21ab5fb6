// URDF loading: the robots of data/robots load with the right coordinates, names,
// limits, mimic couplings and placements (placements checked against an
// independent reading of the XML through TinyXML2 when available and the URDF
// rpy formula R = Rz(y) Ry(p) Rx(r)); every bad-URDF case throws UrdfError
// naming the source, the line and the element; random corruptions of a real
// URDF never crash.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "predik/multibody/urdf.hpp"

#if defined(PREDIK_TEST_HAS_TINYXML2)
#include <tinyxml2.h>
#endif

namespace {

const std::string robots_dir = std::string(PREDIK_SOURCE_DIR) + "/data/robots/";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const predik::TreeJoint<double>& joint_named(const predik::KinematicTree<double>& t, const std::string& name) {
  for (const auto& j : t.joints())
    if (j.name == name) return j;
  FAIL("no joint " << name);
  return t.joints().front();
}

std::vector<std::string> seq(const std::string& prefix, int from, int to) {
  std::vector<std::string> out;
  for (int i = from; i <= to; ++i) out.push_back(prefix + std::to_string(i));
  return out;
}

}  // namespace

TEST_CASE("panda.urdf: 7 arm joints + 1 finger coordinate, the other finger mimics it") {
  const auto t = predik::load_urdf_file(robots_dir + "panda.urdf");
  auto names = seq("panda_joint", 1, 7);
  names.push_back("panda_finger_joint1");
  CHECK(t.nv() == 8);
  CHECK(t.joint_names() == names);
  CHECK(t.links().size() == 13);
  CHECK(t.links()[0].name == "panda_link0");
  // limits from the Franka description (panda.urdf lines 46, 339)
  CHECK(t.position_lower()[0] == doctest::Approx(-2.8973));
  CHECK(t.position_upper()[0] == doctest::Approx(2.8973));
  CHECK(t.velocity_limit()[0] == doctest::Approx(2.175));
  CHECK(joint_named(t, "panda_joint1").limits.effort == doctest::Approx(87.0));
  CHECK(t.position_lower()[3] == doctest::Approx(-3.0718));
  CHECK(t.position_upper()[3] == doctest::Approx(-0.0698));
  CHECK(t.position_lower()[7] == 0.0);
  CHECK(t.position_upper()[7] == doctest::Approx(0.04));
  CHECK(t.velocity_limit()[7] == doctest::Approx(0.2));
  CHECK(std::isinf(t.acceleration_limit()[0]));
  const auto& f2 = joint_named(t, "panda_finger_joint2");
  REQUIRE(f2.mimic.has_value());
  CHECK(t.joints()[f2.mimic->master].name == "panda_finger_joint1");
  CHECK(f2.mimic->multiplier == 1.0);
  CHECK(f2.mimic->offset == 0.0);
  CHECK(f2.coordinate == -1);
  CHECK(f2.type == predik::JointType::prismatic);
  CHECK(joint_named(t, "panda_hand_joint").type == predik::JointType::fixed);
  // every link is a frame
  for (const auto& l : t.links()) CHECK(t.links()[t.frame_index(l.name)].name == l.name);
  CHECK_THROWS_AS(t.frame_index("no_such_link"), std::invalid_argument);
}

TEST_CASE("ur5_robot.urdf: 6 revolute coordinates") {
  const auto t = predik::load_urdf_file(robots_dir + "ur5_robot.urdf");
  CHECK(t.nv() == 6);
  CHECK(t.joint_names() == std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                    "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"});
  CHECK(t.position_lower()[2] == doctest::Approx(-3.14159265359));
  CHECK(t.velocity_limit()[0] == doctest::Approx(3.15));
  CHECK(t.velocity_limit()[5] == doctest::Approx(3.2));
  CHECK(t.links()[0].name == "world");
  CHECK_NOTHROW(t.frame_index("tool0"));
}

TEST_CASE("kinova.urdf: continuous joints have no position limit but keep velocity and effort") {
  const auto t = predik::load_urdf_file(robots_dir + "kinova.urdf");
  CHECK(t.nv() == 6);
  CHECK(t.joint_names() == seq("j2s6s200_joint_", 1, 6));
  const auto& j1 = joint_named(t, "j2s6s200_joint_1");
  CHECK(j1.type == predik::JointType::revolute);
  CHECK(std::isinf(j1.limits.lower));
  CHECK(j1.limits.lower < 0);
  CHECK(std::isinf(j1.limits.upper));
  CHECK(j1.limits.velocity == doctest::Approx(0.628318530718));
  CHECK(j1.limits.effort == doctest::Approx(40.0));
  CHECK(std::isfinite(joint_named(t, "j2s6s200_joint_2").limits.lower));
}

TEST_CASE("jvrc1.urdf: 44 revolute joints, 10 finger mimics, 34 coordinates") {
  const auto t = predik::load_urdf_file(robots_dir + "jvrc1.urdf");
  CHECK(t.nv() == 34);
  int mimics = 0;
  for (const auto& j : t.joints())
    if (j.mimic) {
      ++mimics;
      const std::string master = t.joints()[j.mimic->master].name;
      CHECK((master == "R_UTHUMB" || master == "L_UTHUMB"));
      CHECK(std::abs(j.mimic->multiplier) == 2.0);
    }
  CHECK(mimics == 10);
  const auto& ll = joint_named(t, "L_LLITTLE");
  REQUIRE(ll.mimic.has_value());
  CHECK(ll.mimic->multiplier == -2.0);
  CHECK(t.joint_names().front() == "R_HIP_P");
}

#if defined(PREDIK_TEST_HAS_TINYXML2)
namespace {
Eigen::Vector3d triple(const tinyxml2::XMLElement* e, const char* key, const Eigen::Vector3d& fallback) {
  if (!e || !e->Attribute(key)) return fallback;
  std::istringstream in(e->Attribute(key));
  Eigen::Vector3d v;
  in >> v[0] >> v[1] >> v[2];
  return v;
}
}  // namespace

TEST_CASE("every joint of every robot matches an independent TinyXML2 reading of the file") {
  for (const char* file : {"panda.urdf", "ur5_robot.urdf", "kinova.urdf", "jvrc1.urdf"}) {
    CAPTURE(file);
    const auto t = predik::load_urdf_file(robots_dir + file);
    tinyxml2::XMLDocument doc;
    REQUIRE(doc.LoadFile((robots_dir + file).c_str()) == tinyxml2::XML_SUCCESS);
    std::size_t count = 0;
    int coordinate = 0;
    for (auto* x = doc.RootElement()->FirstChildElement("joint"); x; x = x->NextSiblingElement("joint"), ++count) {
      const std::string name = x->Attribute("name");
      CAPTURE(name);
      REQUIRE(count < t.joints().size());
      const auto& j = t.joints()[count];  // document order
      CHECK(j.name == name);
      CHECK(t.links()[j.parent_link].name == std::string(x->FirstChildElement("parent")->Attribute("link")));
      CHECK(t.links()[j.child_link].name == std::string(x->FirstChildElement("child")->Attribute("link")));
      const auto* origin = x->FirstChildElement("origin");
      const Eigen::Vector3d xyz = triple(origin, "xyz", Eigen::Vector3d::Zero());
      const Eigen::Vector3d rpy = triple(origin, "rpy", Eigen::Vector3d::Zero());
      const Eigen::Matrix3d R =
          (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
      CHECK((j.placement.R - R).norm() < 1e-12);
      CHECK((j.placement.p - xyz).norm() < 1e-15);
      const std::string type = x->Attribute("type");
      if (type != "fixed") {
        const Eigen::Vector3d axis = triple(x->FirstChildElement("axis"), "xyz", Eigen::Vector3d::UnitX());
        CHECK((j.axis - axis.normalized()).norm() < 1e-15);
      }
      const auto* limit = x->FirstChildElement("limit");
      if (limit && type != "fixed") {
        CHECK(j.limits.velocity == limit->DoubleAttribute("velocity"));
        CHECK(j.limits.effort == limit->DoubleAttribute("effort"));
        if (type == "continuous") {
          CHECK(std::isinf(j.limits.upper));
        } else {
          CHECK(j.limits.lower == limit->DoubleAttribute("lower"));
          CHECK(j.limits.upper == limit->DoubleAttribute("upper"));
        }
      }
      const auto* mimic = x->FirstChildElement("mimic");
      CHECK(j.mimic.has_value() == (mimic != nullptr));
      if (mimic && j.mimic) {
        CHECK(t.joints()[j.mimic->master].name == std::string(mimic->Attribute("joint")));
        CHECK(j.mimic->multiplier == mimic->DoubleAttribute("multiplier", 1.0));
        CHECK(j.mimic->offset == mimic->DoubleAttribute("offset", 0.0));
      }
      if (type == "fixed" || mimic) {
        CHECK(j.coordinate == -1);
      } else {
        CHECK(j.coordinate == coordinate++);
      }
    }
    CHECK(count == t.joints().size());
    CHECK(coordinate == t.nv());
  }
}
#endif

// ---- bad URDFs ------------------------------------------------------------

namespace {

/// A small valid robot: base -> j1 (revolute) -> l1 -> j2 (prismatic) -> l2 -> j3 (mimic of j1) -> l3.
std::vector<std::string> good_lines() {
  return {
      R"(<?xml version="1.0"?>)",
      R"(<robot name="small">)",
      R"(  <link name="base"/>)",
      R"(  <link name="l1"/>)",
      R"(  <link name="l2"/>)",
      R"(  <link name="l3"/>)",
      R"(  <joint name="j1" type="revolute">)",
      R"(    <parent link="base"/>)",
      R"(    <child link="l1"/>)",
      R"(    <origin xyz="0 0 0.5" rpy="0 0 0"/>)",
      R"(    <axis xyz="0 0 1"/>)",
      R"(    <limit lower="-1" upper="1" velocity="2" effort="10"/>)",
      R"(  </joint>)",
      R"(  <joint name="j2" type="prismatic">)",
      R"(    <parent link="l1"/>)",
      R"(    <child link="l2"/>)",
      R"(    <origin xyz="0.1 0 0" rpy="0.1 0.2 0.3"/>)",
      R"(    <axis xyz="1 0 0"/>)",
      R"(    <limit lower="0" upper="0.5" velocity="1" effort="5"/>)",
      R"(  </joint>)",
      R"(  <joint name="j3" type="revolute">)",
      R"(    <parent link="l2"/>)",
      R"(    <child link="l3"/>)",
      R"(    <axis xyz="0 1 0"/>)",
      R"(    <limit lower="-1" upper="1" velocity="2" effort="10"/>)",
      R"(    <mimic joint="j1" multiplier="0.5" offset="0.1"/>)",
      R"(  </joint>)",
      R"(</robot>)",
  };
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

/// Replaces the first occurrence of `from` (searching from line `hint`) and
/// returns the 1-based line it was on.
int replace(std::vector<std::string>& lines, const std::string& from, const std::string& to, std::size_t hint = 0) {
  for (std::size_t i = hint; i < lines.size(); ++i) {
    const auto at = lines[i].find(from);
    if (at != std::string::npos) {
      lines[i].replace(at, from.size(), to);
      return static_cast<int>(i) + 1;
    }
  }
  FAIL("test bug: '" << from << "' not found");
  return -1;
}

int line_of(const std::vector<std::string>& lines, const std::string& needle) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find(needle) != std::string::npos) return static_cast<int>(i) + 1;
  FAIL("test bug: '" << needle << "' not found");
  return -1;
}

/// Loads `xml` as "bad.urdf", expects UrdfError, returns its message.
std::string error_of(const std::string& xml) {
  try {
    (void)predik::load_urdf_string(xml, "bad.urdf");
  } catch (const predik::UrdfError& e) {
    return e.what();
  } catch (const std::exception& e) {
    FAIL("not a UrdfError: " << e.what());
  }
  FAIL("loaded without an error");
  return {};
}

void check_names(const std::string& message, std::initializer_list<std::string> parts) {
  CAPTURE(message);
  CHECK(message.find("bad.urdf") != std::string::npos);
  for (const auto& p : parts) {
    CAPTURE(p);
    CHECK(message.find(p) != std::string::npos);
  }
}

std::string at_line(int line) { return "bad.urdf:" + std::to_string(line) + ":"; }

}  // namespace

TEST_CASE("the small reference robot loads (so the bad cases below fail for their own reason)") {
  const auto t = predik::load_urdf_string(join(good_lines()), "good.urdf");
  CHECK(t.nv() == 2);
  CHECK(t.joint_names() == std::vector<std::string>{"j1", "j2"});
  REQUIRE(t.joints()[2].mimic.has_value());
  CHECK(t.joints()[2].mimic->multiplier == 0.5);
  CHECK(t.joints()[2].mimic->offset == 0.1);
  CHECK(t.joints()[2].mimic->master == 0);
}

TEST_CASE("missing file") {
  try {
    (void)predik::load_urdf_file("/nonexistent/dir/robot.urdf");
    FAIL("loaded");
  } catch (const predik::UrdfError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/dir/robot.urdf") != std::string::npos);
  }
}

TEST_CASE("malformed XML names the line") {
  SUBCASE("unclosed element") {
    auto l = good_lines();
    const int line = replace(l, "</joint>", "", 14);  // j2 never closed
    (void)line;
    check_names(error_of(join(l)), {"malformed XML", "joint"});
  }
  SUBCASE("mismatched closing tag") {
    auto l = good_lines();
    const int line = replace(l, "</joint>", "</link>");
    check_names(error_of(join(l)), {at_line(line), "malformed XML", "</link>", "<joint>"});
  }
  SUBCASE("unquoted attribute") {
    auto l = good_lines();
    const int line = replace(l, R"(name="l2")", "name=l2");
    check_names(error_of(join(l)), {at_line(line), "malformed XML", "quoted"});
  }
  SUBCASE("garbage after the root") {
    auto l = good_lines();
    l.push_back("<robot/>");
    check_names(error_of(join(l)), {at_line(static_cast<int>(l.size())), "malformed XML", "after the root"});
  }
  SUBCASE("empty document") { check_names(error_of(""), {"malformed XML", "no root element"}); }
  SUBCASE("not a robot") { check_names(error_of("<world/>"), {at_line(1), "<world>", "<robot>"}); }
  SUBCASE("duplicate attribute") {
    auto l = good_lines();
    const int line = replace(l, R"(<child link="l1"/>)", R"(<child link="l1" link="l2"/>)");
    check_names(error_of(join(l)), {at_line(line), "duplicate attribute 'link'"});
  }
}

TEST_CASE("unknown and unsupported joint types name the joint") {
  SUBCASE("unknown") {
    auto l = good_lines();
    const int line = replace(l, R"(type="prismatic")", R"(type="screw")");
    check_names(error_of(join(l)), {at_line(line), "joint 'j2'", "unknown joint type 'screw'"});
  }
  SUBCASE("floating") {
    auto l = good_lines();
    const int line = replace(l, R"(type="prismatic")", R"(type="floating")");
    check_names(error_of(join(l)), {at_line(line), "joint 'j2'", "unsupported joint type 'floating'"});
  }
  SUBCASE("planar") {
    auto l = good_lines();
    const int line = replace(l, R"(type="revolute")", R"(type="planar")");
    check_names(error_of(join(l)), {at_line(line), "joint 'j1'", "unsupported joint type 'planar'"});
  }
  SUBCASE("no type") {
    auto l = good_lines();
    const int line = replace(l, R"( type="prismatic")", "");
    check_names(error_of(join(l)), {at_line(line), "joint 'j2'", "type"});
  }
}

TEST_CASE("loops: a link with two parents, a cycle, several roots") {
  SUBCASE("two parents") {
    auto l = good_lines();
    replace(l, R"(<child link="l3"/>)", R"(<child link="l1"/>)");
    check_names(error_of(join(l)), {at_line(line_of(l, R"(<joint name="j3")")), "joint 'j3'", "link 'l1'",
                                    "already has the parent joint 'j1'"});
  }
  SUBCASE("cycle without a root") {
    const std::string xml = join({
        R"(<robot name="loop">)",
        R"(  <link name="a"/>)",
        R"(  <link name="b"/>)",
        R"(  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>)",
        R"(  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>)",
        R"(</robot>)",
    });
    check_names(error_of(xml), {at_line(1), "cycle"});
  }
  SUBCASE("cycle beside a root") {
    const std::string xml = join({
        R"(<robot name="loop">)",
        R"(  <link name="root"/>)",
        R"(  <link name="a"/>)",
        R"(  <link name="b"/>)",
        R"(  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>)",
        R"(  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>)",
        R"(</robot>)",
    });
    const std::string m = error_of(xml);
    check_names(m, {"cycle"});
    CHECK((m.find("joint 'ab'") != std::string::npos || m.find("joint 'ba'") != std::string::npos));
  }
  SUBCASE("several roots") {
    auto l = good_lines();
    l.insert(l.begin() + 6, R"(  <link name="island"/>)");
    check_names(error_of(join(l)), {at_line(7), "several root links", "'island'", "'base'"});
  }
  SUBCASE("a joint whose parent is its child") {
    auto l = good_lines();
    const int line = replace(l, R"(<parent link="l1"/>)", R"(<parent link="l2"/>)");
    check_names(error_of(join(l)), {at_line(line + 1), "joint 'j2'", "same link 'l2'"});
  }
}

TEST_CASE("missing links and elements") {
  SUBCASE("child link not defined") {
    auto l = good_lines();
    const int line = replace(l, R"(<child link="l2"/>)", R"(<child link="ghost"/>)");
    check_names(error_of(join(l)), {at_line(line), "joint 'j2'", "child link 'ghost' does not exist"});
  }
  SUBCASE("parent link not defined") {
    auto l = good_lines();
    const int line = replace(l, R"(<parent link="base"/>)", R"(<parent link="nowhere"/>)");
    check_names(error_of(join(l)), {at_line(line), "joint 'j1'", "parent link 'nowhere' does not exist"});
  }
  SUBCASE("no <child>") {
    auto l = good_lines();
    replace(l, R"(<child link="l1"/>)", "");
    check_names(error_of(join(l)), {at_line(line_of(l, R"(<joint name="j1")")), "joint 'j1'", "<child"});
  }
  SUBCASE("revolute without <limit>") {
    auto l = good_lines();
    replace(l, R"(<limit lower="-1" upper="1" velocity="2" effort="10"/>)", "");
    check_names(error_of(join(l)), {at_line(line_of(l, R"(<joint name="j1")")), "joint 'j1'", "<limit>"});
  }
  SUBCASE("duplicate link") {
    auto l = good_lines();
    const int line = replace(l, R"(<link name="l3"/>)", R"(<link name="l2"/>)");
    check_names(error_of(join(l)), {at_line(line), "link 'l2' is defined twice"});
  }
  SUBCASE("duplicate joint") {
    auto l = good_lines();
    const int line = replace(l, R"(<joint name="j3")", R"(<joint name="j2")");
    check_names(error_of(join(l)), {at_line(line), "joint 'j2' is defined twice"});
  }
}

TEST_CASE("zero axis") {
  auto l = good_lines();
  const int line = replace(l, R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="0 0 0"/>)");
  check_names(error_of(join(l)), {at_line(line), "joint 'j2'", "zero axis", "0 0 0"});
}

TEST_CASE("non-finite and malformed numbers name the attribute and the value") {
  struct Case {
    std::string from, to, attribute, token;
  };
  const std::vector<Case> cases = {
      {R"(xyz="0 0 0.5")", R"(xyz="0 nan 0.5")", "xyz", "nan"},
      {R"(rpy="0.1 0.2 0.3")", R"(rpy="0.1 inf 0.3")", "rpy", "inf"},
      {R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 -inf"/>)", "xyz", "-inf"},
      {R"(lower="-1")", R"(lower="-nan")", "lower", "-nan"},
      {R"(upper="0.5")", R"(upper="infinity")", "upper", "infinity"},
      {R"(velocity="2")", R"(velocity="NaN")", "velocity", "NaN"},
      {R"(effort="5")", R"(effort="1e999")", "effort", "1e999"},
      {R"(multiplier="0.5")", R"(multiplier="nan")", "multiplier", "nan"},
      {R"(offset="0.1")", R"(offset="0.1x")", "offset", "0.1x"},
      {R"(xyz="0.1 0 0")", R"(xyz="0.1 0")", "xyz", "expected 3 numbers"},
      {R"(xyz="0.1 0 0")", R"(xyz="0.1 , 0")", "xyz", "','"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.to);
    auto l = good_lines();
    const int line = replace(l, c.from, c.to);
    check_names(error_of(join(l)), {at_line(line), c.attribute, c.token});
  }
}

TEST_CASE("inconsistent limits") {
  auto l = good_lines();
  const int line = replace(l, R"(lower="0" upper="0.5")", R"(lower="0.6" upper="0.5")");
  check_names(error_of(join(l)), {at_line(line), "joint 'j2'", "lower=\"0.6\"", "upper=\"0.5\""});
  auto m = good_lines();
  const int line2 = replace(m, R"(velocity="1")", R"(velocity="-1")");
  check_names(error_of(join(m)), {at_line(line2), "joint 'j2'", "velocity=\"-1\"", "negative"});
}

TEST_CASE("mimic errors") {
  SUBCASE("unknown joint") {
    auto l = good_lines();
    const int line = replace(l, R"(<mimic joint="j1")", R"(<mimic joint="j9")");
    check_names(error_of(join(l)), {at_line(line), "joint 'j3'", "j9", "no joint of that name"});
  }
  SUBCASE("itself") {
    auto l = good_lines();
    const int line = replace(l, R"(<mimic joint="j1")", R"(<mimic joint="j3")");
    check_names(error_of(join(l)), {at_line(line), "joint 'j3'", "mimics itself"});
  }
  SUBCASE("a mimic of a mimic (not supported by the tree)") {
    auto l = good_lines();
    replace(l, R"(<limit lower="0" upper="0.5" velocity="1" effort="5"/>)",
            R"(<limit lower="0" upper="0.5" velocity="1" effort="5"/><mimic joint="j3"/>)");
    check_names(error_of(join(l)), {"joint 'j2'", "j3"});
  }
  SUBCASE("no joint attribute") {
    auto l = good_lines();
    const int line = replace(l, R"(<mimic joint="j1")", R"(<mimic)");
    check_names(error_of(join(l)), {at_line(line), "joint 'j3'", "<mimic>"});
  }
}

TEST_CASE("corrupted copies of panda.urdf either load or throw UrdfError, never crash") {
  const std::string original = read_text(robots_dir + "panda.urdf");
  REQUIRE(original.size() > 1000);
  std::mt19937 rng(20261213);
  const std::string alphabet = "<>/=\"' \nabcxyz0123456789.-e&;!?[]";
  int loaded = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string s = original;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % s.size();
      switch (rng() % 4) {
        case 0:
          s.erase(at, 1 + rng() % 20);
          break;
        case 1:
          s.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        case 2:
          s[at] = alphabet[rng() % alphabet.size()];
          break;
        default:
          s.resize(at);
          break;
      }
    }
    CAPTURE(trial);
    try {
      const auto t = predik::load_urdf_string(s, "corrupt.urdf");
      ++loaded;
      CHECK(t.nv() >= 0);
    } catch (const predik::UrdfError& e) {
      ++rejected;
      CHECK(std::string(e.what()).rfind("corrupt.urdf", 0) == 0);
    }
  }
  CHECK(loaded + rejected == 300);
  CHECK(rejected > 100);  // the edits do break most copies
}

TEST_CASE("defects only urdfdom detects are reported in urdfdom's words, not printed") {
  // a <robot> without a name passes the pre-validation; urdfdom rejects it and
  // its console_bridge message ends up in the exception
  const std::string m = error_of(R"(<robot><link name="a"/></robot>)");
  check_names(m, {"urdfdom rejected", "name"});
  CHECK(m.find("(it gives no reason)") == std::string::npos);
}

namespace predik_test {
std::size_t links_from_second_tu(const std::string& xml);
}

TEST_CASE("urdf.hpp in two translation units (ODR)") {
  CHECK(predik_test::links_from_second_tu(join(good_lines())) == 4);
}
