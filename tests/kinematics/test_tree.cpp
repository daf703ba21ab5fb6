// KinematicTree builder: validation messages, coordinates, topological
// order, limits, cast; SerialChain setup errors.
#include <doctest/doctest.h>

#include <limits>

#include "predik/multibody/multibody.hpp"

using namespace predik;

namespace {
TreeJoint<double> joint(std::string name, JointType type, std::size_t parent, std::size_t child) {
  TreeJoint<double> j;
  j.name = std::move(name);
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  return j;
}
}  // namespace

TEST_CASE("add_link / add_joint reject bad input naming the culprit") {
  KinematicTree<double> t;
  CHECK(t.add_link("base") == 0);
  CHECK(t.add_link("a") == 1);
  CHECK(t.add_link("b") == 2);
  CHECK_THROWS_WITH_AS(t.add_link("a"), doctest::Contains("'a'"), std::invalid_argument);
  CHECK(t.add_joint(joint("ja", JointType::revolute, 0, 1)) == 0);
  CHECK_THROWS_WITH_AS(t.add_joint(joint("ja", JointType::revolute, 0, 2)), doctest::Contains("'ja'"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(t.add_joint(joint("jx", JointType::revolute, 7, 2)), doctest::Contains("'jx'"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(t.add_joint(joint("jy", JointType::revolute, 0, 9)), doctest::Contains("'jy'"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(t.add_joint(joint("second_parent", JointType::revolute, 2, 1)),
                       doctest::Contains("already has parent joint 'ja'"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(t.add_joint(joint("to_root", JointType::revolute, 1, 0)), doctest::Contains("'to_root'"),
                       std::invalid_argument);
  auto z = joint("zero_axis", JointType::prismatic, 1, 2);
  z.axis.setZero();
  CHECK_THROWS_WITH_AS(t.add_joint(z), doctest::Contains("'zero_axis': zero axis"), std::invalid_argument);
  auto n = joint("nan_axis", JointType::revolute, 1, 2);
  n.axis.x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(t.add_joint(n), doctest::Contains("'nan_axis': non-finite axis"), std::invalid_argument);
  auto p = joint("nan_origin", JointType::revolute, 1, 2);
  p.placement.p.y() = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(t.add_joint(p), doctest::Contains("'nan_origin': non-finite placement"), std::invalid_argument);
  auto s = joint("scaled", JointType::revolute, 1, 2);
  s.axis = Eigen::Vector3d(0, 3, 4);
  t.add_joint(s);
  CHECK((t.joints()[1].axis - Eigen::Vector3d(0, 0.6, 0.8)).norm() <= 1e-15);
  t.finalize();
  CHECK(t.nv() == 2);
}

TEST_CASE("finalize checks reachability and mimic masters") {
  {
    KinematicTree<double> t;
    t.add_link("base");
    t.add_link("a");
    t.add_link("orphan");
    t.add_joint(joint("ja", JointType::revolute, 0, 1));
    CHECK_THROWS_WITH_AS(t.finalize(), doctest::Contains("'orphan' is not reachable"), std::invalid_argument);
  }
  {
    // a loop disconnected from the root: b -> c -> b
    KinematicTree<double> t;
    t.add_link("base");
    t.add_link("b");
    t.add_link("c");
    t.add_joint(joint("jbc", JointType::revolute, 1, 2));
    t.add_joint(joint("jcb", JointType::revolute, 2, 1));
    CHECK_THROWS_WITH_AS(t.finalize(), doctest::Contains("not reachable"), std::invalid_argument);
  }
  auto base = [] {
    KinematicTree<double> t;
    for (const char* l : {"base", "a", "b", "c"}) t.add_link(l);
    t.add_joint(joint("ja", JointType::revolute, 0, 1));
    t.add_joint(joint("jfixed", JointType::fixed, 1, 2));
    return t;
  };
  {
    auto t = base();
    auto m = joint("jm", JointType::revolute, 2, 3);
    m.mimic = MimicCoupling<double>{17, 1.0, 0.0};
    t.add_joint(m);
    CHECK_THROWS_WITH_AS(t.finalize(), doctest::Contains("'jm': mimic master index 17"), std::invalid_argument);
  }
  {
    auto t = base();
    auto m = joint("jm", JointType::revolute, 2, 3);
    m.mimic = MimicCoupling<double>{1, 1.0, 0.0};
    t.add_joint(m);
    CHECK_THROWS_WITH_AS(t.finalize(), doctest::Contains("master 'jfixed' is fixed"), std::invalid_argument);
  }
  {
    auto t = base();
    auto m = joint("jm", JointType::revolute, 2, 3);
    m.mimic = MimicCoupling<double>{2, 1.0, 0.0};
    t.add_joint(m);
    CHECK_THROWS_WITH_AS(t.finalize(), doctest::Contains("'jm': mimics itself"), std::invalid_argument);
  }
  {
    KinematicTree<double> t;
    for (const char* l : {"base", "a", "b", "c"}) t.add_link(l);
    t.add_joint(joint("ja", JointType::revolute, 0, 1));
    auto m1 = joint("m1", JointType::revolute, 1, 2);
    m1.mimic = MimicCoupling<double>{0, 2.0, 0.0};
    t.add_joint(m1);
    auto m2 = joint("m2", JointType::revolute, 2, 3);
    m2.mimic = MimicCoupling<double>{1, 2.0, 0.0};
    t.add_joint(m2);
    CHECK_THROWS_WITH_AS(t.finalize(), doctest::Contains("'m2': mimic master 'm1' is itself a mimic"),
                         std::invalid_argument);
  }
}

TEST_CASE("coordinates in insertion order, topological order, names, limits, cast") {
  KinematicTree<double> t;
  for (const char* l : {"base", "a", "b", "c", "d", "e"}) t.add_link(l);
  // added children-first: the topological order must still put parents first
  auto jd = joint("jd", JointType::prismatic, 3, 4);
  jd.limits.lower = -0.1;
  jd.limits.upper = 0.2;
  jd.limits.velocity = 0.5;
  t.add_joint(jd);
  t.add_joint(joint("jc", JointType::revolute, 1, 3));
  auto je = joint("je", JointType::revolute, 1, 5);
  je.mimic = MimicCoupling<double>{1, -1.0, 0.3};
  t.add_joint(je);
  t.add_joint(joint("jfix", JointType::fixed, 1, 2));
  auto ja = joint("ja", JointType::revolute, 0, 1);
  ja.limits.acceleration = 9.0;
  t.add_joint(ja);
  t.finalize();
  CHECK(t.nv() == 3);
  CHECK(t.joint_names() == std::vector<std::string>{"jd", "jc", "ja"});
  CHECK(t.joints()[0].coordinate == 0);
  CHECK(t.joints()[1].coordinate == 1);
  CHECK(t.joints()[2].coordinate == -1);
  CHECK(t.joints()[3].coordinate == -1);
  CHECK(t.joints()[4].coordinate == 2);
  std::vector<int> seen(t.links().size(), 0);
  seen[0] = 1;
  for (std::size_t j : t.topological_order()) {
    CHECK(seen[t.joints()[j].parent_link] == 1);
    seen[t.joints()[j].child_link] = 1;
  }
  CHECK(t.topological_order().size() == t.joints().size());
  CHECK(t.frame_index("d") == 4);
  CHECK_THROWS_WITH_AS(t.frame_index("nope"), "unknown frame 'nope'", std::invalid_argument);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(t.position_lower() == Eigen::Vector3d(-0.1, -inf, -inf));
  CHECK(t.position_upper() == Eigen::Vector3d(0.2, inf, inf));
  CHECK(t.velocity_limit() == Eigen::Vector3d(0.5, inf, inf));
  CHECK(t.acceleration_limit() == Eigen::Vector3d(inf, inf, 9.0));
  const KinematicTree<float> f = t.cast<float>();
  CHECK(f.nv() == 3);
  CHECK(f.joint_names() == t.joint_names());
  CHECK(f.position_lower()[0] == -0.1f);
  // float FK agrees with double to float precision
  KinematicTree<double>::Data dd(t);
  KinematicTree<float>::Data df(f);
  forward_kinematics(t, dd, Eigen::Vector3d(0.1, 0.7, -0.4));
  forward_kinematics(f, df, Eigen::Vector3f(0.1f, 0.7f, -0.4f));
  for (std::size_t l = 0; l < t.links().size(); ++l)
    CHECK((frame_placement(f, df, l).p.cast<double>() - frame_placement(t, dd, l).p).norm() <= 1e-5);
  // Data requires a finalized model
  KinematicTree<double> unfinished;
  unfinished.add_link("x");
  CHECK_THROWS_WITH_AS(KinematicTree<double>::Data{unfinished}, doctest::Contains("not finalized"),
                       std::invalid_argument);
}

TEST_CASE("SerialChain setup: frames, names, limits, errors") {
  using Chain = SerialChain<double, RevoluteZ, Fixed, Revolute, PrismaticX>;
  static_assert(Chain::NV == 3);
  static_assert(Chain::coordinate[0] == 0 && Chain::coordinate[1] == -1 && Chain::coordinate[2] == 1 &&
                Chain::coordinate[3] == 2);
  Chain::JointTuple joints;
  std::get<2>(joints).axis = Eigen::Vector3d(2, 0, 0);
  Chain c(Chain::Placements{}, joints);
  CHECK(std::get<2>(c.joints()).axis == Eigen::Vector3d(1, 0, 0));
  CHECK(c.joint_names() == std::vector<std::string>{"joint1", "joint3", "joint4"});
  CHECK(c.frame_index("base") == 0);
  CHECK(c.frame_index("link4") == 4);
  CHECK(c.add_frame("tool", 3, Transform<double>::Translation({0, 0, 0.1})) == 5);
  CHECK(c.frame_index("tool") == 5);
  CHECK_THROWS_WITH_AS(c.add_frame("tool", 1, Transform<double>{}), doctest::Contains("'tool'"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(c.add_frame("far", 4, Transform<double>{}), doctest::Contains("'far'"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(c.frame_index("missing"), "unknown frame 'missing'", std::invalid_argument);
  c.set_velocity_limit(Eigen::Vector3d(1, 2, 3));
  CHECK(c.velocity_limit() == Eigen::Vector3d(1, 2, 3));
  CHECK_THROWS_WITH_AS(c.set_velocity_limit(Eigen::Vector3d(1, 0, 3)), doctest::Contains("coordinate 1"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(c.set_position_limits(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 1)),
                       doctest::Contains("coordinate 1"), std::invalid_argument);
  CHECK(std::isinf(c.acceleration_limit()[0]));
  Chain::JointTuple bad;
  std::get<2>(bad).axis.setZero();
  CHECK_THROWS_WITH_AS(Chain(Chain::Placements{}, bad), doctest::Contains("joint3"), std::invalid_argument);
  Chain::Data data(c);
  std::array<Chain::Jacobian, 3> J;
  CHECK_THROWS_WITH_AS(frame_jacobians<2>(c, data, 5, J), doctest::Contains("order 2"), std::invalid_argument);
  forward_kinematics(c, data, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  CHECK_THROWS_WITH_AS(frame_jacobians<2>(c, data, 5, J), doctest::Contains("order 2"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(frame_placement(c, data, 6), doctest::Contains("6"), std::invalid_argument);
  // the tool frame sits 0.1 m along z of link4
  CHECK((frame_placement(c, data, 5).p - Eigen::Vector3d(0, 0, 0.1)).norm() <= 1e-15);
  const auto cf = c.cast<float>();
  CHECK(cf.frame_index("tool") == 5);
  CHECK(cf.velocity_limit()[2] == 3.0f);
}
