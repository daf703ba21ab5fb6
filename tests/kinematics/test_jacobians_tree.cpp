// Frame Jacobians and their time derivatives of KinematicTree (branches, mimic):
// against Ceres Jets and finite differences (test_jacobians_tree_cmtm.cpp: the
// literal dense CMTM product and the chain rule for mimic joints).
#include "jacobian_checks.hpp"

using namespace predik;
using namespace predik::test;

TEST_CASE("KinematicTree (branches, mimic, all joint kinds): J..J^(4) against Jets and finite differences") {
  Rng rng(77);
  for (int trial = 0; trial < 16; ++trial) {
    const KinematicTree<double> tree = random_tree(rng, 3 + trial % 10, true);
    for (InputKind kind : {InputKind::zero, InputKind::tiny, InputKind::random}) {
      const auto qd = inputs(rng, tree.nv(), kind);
      for (std::size_t f = 0; f < tree.links().size(); f += 1 + tree.links().size() / 4) {
        CAPTURE(trial);
        CAPTURE(static_cast<int>(kind));
        CAPTURE(f);
        check_against_jets(tree, qd, f);
        check_against_finite_differences(tree, qd, f);
      }
    }
  }
}
