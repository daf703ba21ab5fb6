// Frame Jacobians and their time derivatives of KinematicTree against the
// literal dense CMTM product (Eq. 30-35); the chain rule for mimic joints and the
// run-time-order front ends in test_jacobians_tree_mimic.cpp (test_jacobians_tree.cpp:
// Jets, finite differences).
#include "jacobian_checks.hpp"

using namespace predik;
using namespace predik::test;

TEST_CASE("structured Jacobian derivatives == literal dense CMTM product (Eq. 30-35) to 1e-12") {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const KinematicTree<double> tree = random_tree(rng, 2 + trial % 11, trial % 2 == 0);
    const auto qd = random_derivatives(rng, tree.nv(), 5, 1.0);
    for (std::size_t f = 0; f < tree.links().size(); ++f) {
      CAPTURE(trial);
      CAPTURE(f);
      double defect2 = 1, defect4 = 1;
      const auto D2 = dense_cmtm_jacobians<2>(tree, qd, f, &defect2);
      const auto D4 = dense_cmtm_jacobians<4>(tree, qd, f, &defect4);
      const auto J = jacobians_at<4>(tree, qd, f);
      CHECK(defect2 <= 1e-12);  // Eq. 31 (corrected) is block Toeplitz
      CHECK(defect4 <= 1e-12);
      for (int k = 0; k <= 2; ++k) CHECK(rel_err(Eigen::MatrixXd(J[k]), D2[k]) <= 1e-12);
      for (int k = 0; k <= 4; ++k) {
        CAPTURE(k);
        CHECK(rel_err(Eigen::MatrixXd(J[k]), D4[k]) <= 1e-12);
      }
    }
  }
  // and a compile-time chain through its equivalent tree
  for (int trial = 0; trial < 6; ++trial) {
    const Mixed chain = random_mixed_chain(rng);
    const KinematicTree<double> tree = to_tree(chain);
    const auto qd = random_derivatives(rng, chain.nv(), 5, 1.0);
    for (const char* frame : {"tip", "mid", "link7", "link3"}) {
      CAPTURE(trial);
      CAPTURE(frame);
      const auto D = dense_cmtm_jacobians<4>(tree, qd, tree.frame_index(frame));
      const auto Jc = jacobians_at<4>(chain, qd, chain.frame_index(frame));
      const auto Jt = jacobians_at<4>(tree, qd, tree.frame_index(frame));
      for (int k = 0; k <= 4; ++k) {
        CAPTURE(k);
        CHECK(rel_err(Eigen::MatrixXd(Jc[k]), D[k]) <= 1e-12);
        CHECK(rel_err(Eigen::MatrixXd(Jc[k]), Eigen::MatrixXd(Jt[k])) <= 1e-13);
      }
      const Mixed::Data dummy(chain);
      (void)dummy;
    }
  }
}
