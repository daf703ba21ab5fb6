// Frame Jacobians and their time derivatives of KinematicTree: the chain rule for
// mimic joints and the run-time-order front ends (part of the test program
// kinematics_jacobians_tree_cmtm, with test_jacobians_tree_cmtm.cpp).
#include "jacobian_checks.hpp"

using namespace predik;
using namespace predik::test;

TEST_CASE("mimic joints match the independent-coordinate model through the chain rule") {
  Rng rng(99);
  int mimics_seen = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const KinematicTree<double> tree = random_tree(rng, 4 + trial % 8, true);
    // the same tree with each mimic joint given its own coordinate
    KinematicTree<double> free_tree;
    for (const auto& l : tree.links()) free_tree.add_link(l.name);
    for (auto j : tree.joints()) {
      j.mimic.reset();
      free_tree.add_joint(j);
    }
    free_tree.finalize();
    // E: dq_free = E dq
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(free_tree.nv(), tree.nv());
    Eigen::VectorXd offset = Eigen::VectorXd::Zero(free_tree.nv());
    for (std::size_t j = 0; j < tree.joints().size(); ++j) {
      const auto& jt = tree.joints()[j];
      const int cf = free_tree.joints()[j].coordinate;
      if (cf < 0) continue;
      if (jt.mimic) {
        ++mimics_seen;
        E(cf, tree.joints()[jt.mimic->master].coordinate) = jt.mimic->multiplier;
        offset[cf] = jt.mimic->offset;
      } else {
        E(cf, jt.coordinate) = 1.0;
      }
    }
    const auto qd = random_derivatives(rng, tree.nv(), 4, 1.0);
    std::vector<Eigen::VectorXd> qf;
    for (const auto& v : qd) qf.push_back(E * v);
    qf[0] += offset;
    for (std::size_t f = 1; f < tree.links().size(); ++f) {
      CAPTURE(trial);
      CAPTURE(f);
      const auto J = jacobians_at<3>(tree, qd, f);
      const auto Jf = jacobians_at<3>(free_tree, qf, f);
      for (int k = 0; k <= 3; ++k) CHECK(rel_err(Eigen::MatrixXd(J[k]), Eigen::MatrixXd(Jf[k] * E)) <= 1e-12);
      KinematicTree<double>::Data d(tree), df(free_tree);
      forward_kinematics(tree, d, qd[0]);
      forward_kinematics(free_tree, df, qf[0]);
      CHECK(rel_err(frame_placement(tree, d, f).p, frame_placement(free_tree, df, f).p) <= 1e-13);
    }
  }
  CHECK(mimics_seen > 10);
}

TEST_CASE("runtime-order front ends agree with the compile-time ones; misuse throws with a message") {
  Rng rng(12);
  const KinematicTree<double> tree = random_tree(rng, 8, true);
  const auto qd = random_derivatives(rng, tree.nv(), 4, 1.0);
  KinematicTree<double>::Data data(tree);
  forward_kinematics(tree, data, std::vector<Eigen::VectorXd>(qd.begin(), qd.begin() + 4));
  std::vector<KinematicTree<double>::Jacobian> Jv;
  frame_jacobians(tree, data, 7, 3, Jv);
  const auto J = jacobians_at<3>(tree, qd, 7);
  REQUIRE(Jv.size() == 4);
  for (int k = 0; k <= 3; ++k) CHECK(rel_err(Jv[static_cast<std::size_t>(k)], J[k]) == 0.0);
  CHECK_THROWS_WITH_AS(frame_jacobians(tree, data, 7, 4, Jv), doctest::Contains("order 4"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(frame_jacobians(tree, data, 7, 9, Jv), doctest::Contains("out of range"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(frame_jacobians(tree, data, 99, 1, Jv), doctest::Contains("99"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(forward_kinematics(tree, data, Eigen::VectorXd(tree.nv() + 1)), doctest::Contains("size"),
                       std::invalid_argument);
}
