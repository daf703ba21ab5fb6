// The vector path (detail/simd_kinematics.hpp, double with AVX2) against the
// portable one, on trees and the shipped robots (chains: test_vector_path.cpp).
// Each file is built twice (tests/kinematics/meson.build):
// with the default flags, and with -mavx2 when the build machine has AVX2;
// PREDIK_EXPECT_SIMD says which path the build must have taken, so that the
// AVX2 build cannot silently test the portable code.
#include <string>

#include "predik/multibody/urdf.hpp"
#include "vector_path_checks.hpp"

using namespace predik;
using namespace predik::test;

TEST_CASE("the build takes the path it was configured for") {
  CHECK(detail::kSimdKinematics == (PREDIK_EXPECT_SIMD != 0));
}

TEST_CASE("trees: random branched trees with mimic joints, and every shipped robot, full and restricted") {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const KinematicTree<double> tree = random_tree(rng, 4 + trial % 9, trial % 2 == 1);
    compare_paths(tree, {}, rng, 2.0);
    compare_paths(tree, {tree.num_frames() - 1}, rng, 2.0);
  }
  for (const char* file : {"panda.urdf", "ur5_robot.urdf", "kinova.urdf", "jvrc1.urdf"}) {
    CAPTURE(file);
    const KinematicTree<double> tree = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/" + file);
    compare_paths(tree, {}, rng, 2.0);
    compare_paths(tree, {tree.num_frames() - 1, tree.num_frames() / 2}, rng, 2.0);
  }
}
