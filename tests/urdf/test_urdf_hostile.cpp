// The URDF loader on hostile input: very long chains (time linear in the size
// of the document), cycles, absurd magnitudes and oversized attributes. Every
// rejection is a UrdfError with a short message; every accepted model is sane.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"

namespace {

/// A chain l0 - l1 - ... of `links` links, 1 cm apart along z; joint k (child
/// l_k) is revolute about y when k is a multiple of `moving_every`, else fixed.
/// With `cycle`, the last link is the parent of l1 as well (two parents).
std::string chain_urdf(std::size_t links, std::size_t moving_every) {
  std::string x = "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
  x.reserve(links * 220);
  for (std::size_t l = 0; l < links; ++l) x += "<link name=\"l" + std::to_string(l) + "\"/>\n";
  for (std::size_t l = 1; l < links; ++l) {
    const bool moving = moving_every > 0 && l % moving_every == 0;
    x += "<joint name=\"j" + std::to_string(l) + "\" type=\"" + (moving ? "revolute" : "fixed") +
         "\"><parent link=\"l" + std::to_string(l - 1) + "\"/><child link=\"l" + std::to_string(l) +
         "\"/><origin xyz=\"0 0 0.01\"/>" +
         (moving ? "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>" : "") +
         "</joint>\n";
  }
  return x + "</robot>\n";
}

std::string error_of(const std::string& xml) {
  try {
    (void)predik::load_urdf_string(xml, "gen.urdf");
  } catch (const predik::UrdfError& e) {
    return e.what();
  }
  return "";
}

const std::string two_links_head =
    "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
    "<child link=\"b\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>";

}  // namespace

TEST_CASE("urdf hostile: a 100,000-link chain loads (the checks are linear in its length)") {
  const std::size_t links = 100000;
  const auto tree = predik::load_urdf_string(chain_urdf(links, 5000), "chain.urdf");
  CHECK(tree.num_frames() == links);
  CHECK(tree.joints().size() == links - 1);
  CHECK(tree.nv() == 19);  // joints 5000, 10000, ..., 95000
  CHECK(tree.max_depth() == links - 1);
  CHECK(tree.frame_index("l99999") == links - 1);
  CHECK(tree.support(links - 1).size() == 19);
  predik::KinematicTreeData<double> data(tree);
  predik::forward_kinematics(tree, data, Eigen::VectorXd::Zero(tree.nv()).eval());
  CHECK(predik::frame_placement(tree, data, links - 1).p.z() == doctest::Approx(0.01 * double(links - 1)));
}

TEST_CASE("urdf hostile: a chain too long for its Jacobian supports is refused at once") {
  const std::string what = error_of(chain_urdf(100000, 1));  // 99,999 moving joints: 5e9 support entries
  CAPTURE(what);
  CHECK(what.find("gen.urdf: ") == 0);
  CHECK(what.find("too deep") != std::string::npos);
  CHECK(what.size() < 400);
}

TEST_CASE("urdf hostile: a 100,000-link cycle beside the root is found in linear time") {
  const std::size_t links = 100000;
  std::string x = "<robot name=\"c\">\n";
  for (std::size_t l = 0; l < links; ++l) x += "<link name=\"l" + std::to_string(l) + "\"/>\n";
  for (std::size_t l = 1; l < links; ++l) {  // l1 -> l2 -> ... -> l_{n-1} -> l1; l0 stays alone
    const std::size_t child = l + 1 < links ? l + 1 : 1;
    x += "<joint name=\"j" + std::to_string(l) + "\" type=\"fixed\"><parent link=\"l" + std::to_string(l) +
         "\"/><child link=\"l" + std::to_string(child) + "\"/></joint>\n";
  }
  x += "</robot>\n";
  const std::string what = error_of(x);
  CAPTURE(what);
  CHECK(what.find("form a cycle") != std::string::npos);
}

TEST_CASE("urdf hostile: absurd magnitudes") {
  SUBCASE("an origin of 1e300 m is out of range") {
    const std::string what = error_of(two_links_head + "<origin xyz=\"0 1e300 0\"/></joint></robot>");
    CAPTURE(what);
    CHECK(what.find("gen.urdf:1: joint 'j'") == 0);
    CHECK(what.find("out of range") != std::string::npos);
  }
  SUBCASE("a mimic multiplier of 1e300 is out of range") {
    const std::string what = error_of(
        "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
        "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>"
        "<joint name=\"k\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/>"
        "<mimic joint=\"j\" multiplier=\"1e300\"/></joint></robot>");
    CAPTURE(what);
    CHECK(what.find("out of range") != std::string::npos);
  }
  SUBCASE("an axis of (1e200, 1e200, 1e200) is the unit axis (1, 1, 1) / sqrt(3)") {
    const auto tree = predik::load_urdf_string(two_links_head + "<axis xyz=\"1e200 1e200 1e200\"/></joint></robot>");
    const Eigen::Vector3d axis = tree.joints()[0].axis;
    CHECK(axis.isApprox(Eigen::Vector3d::Ones() / std::sqrt(3.0), 1e-15));
    predik::KinematicTreeData<double> data(tree);
    predik::forward_kinematics(tree, data, Eigen::VectorXd::Constant(1, 0.3).eval());
    std::array<predik::KinematicTree<double>::Jacobian, 1> J;
    J[0].setZero(6, 1);
    predik::frame_jacobians<0>(tree, data, 1, J);
    CHECK(J[0].col(0).head<3>().isApprox(axis, 1e-15));
  }
}

TEST_CASE("urdf hostile: a 100 KB attribute is not echoed back in full") {
  const std::string what =
      error_of(two_links_head + "<origin xyz=\"0 0 " + std::string(100000, '7') + "\"/></joint></robot>");
  CAPTURE(what.substr(0, 300));
  CHECK(what.find("joint 'j'") != std::string::npos);
  CHECK(what.find("100004 characters") != std::string::npos);
  CHECK(what.size() < 400);
}

TEST_CASE("urdf hostile: a robot with only fixed joints loads with no coordinate") {
  const auto tree = predik::load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/tests/retarget/data/fixed_only.urdf");
  CHECK(tree.nv() == 0);
  CHECK(tree.num_frames() == 2);
}

TEST_CASE("urdf hostile: an upper limit below the absent lower one (0) is named, not dereferenced") {
  // found by fuzz/fuzz_urdf (fuzz/regressions/urdf/)
  const std::string what = error_of(
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
      "<child link=\"b\"/><limit upper=\"-1\" velocity=\"1\" effort=\"1\"/></joint></robot>");
  CAPTURE(what);
  CHECK(what.find("gen.urdf:1: joint 'j': <limit> lower (absent: 0) is above upper=\"-1\"") == 0);
}
