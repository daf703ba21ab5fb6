// The vector path (detail/simd_kinematics.hpp, double with AVX2) against the
// portable one, on compile-time chains (trees: test_vector_path_tree.cpp).
// Each file is built twice (tests/kinematics/meson.build):
// with the default flags, and with -mavx2 when the build machine has AVX2;
// PREDIK_EXPECT_SIMD says which path the build must have taken, so that the
// AVX2 build cannot silently test the portable code.
#include "vector_path_checks.hpp"

using namespace predik;
using namespace predik::test;

using Mixed = SerialChain<double, RevoluteX, Revolute, PrismaticY, Fixed, RevoluteZ, Prismatic, RevoluteY>;
using PandaLike = SerialChain<double, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ>;

TEST_CASE("the build takes the path it was configured for") {
  CHECK(detail::kSimdKinematics == (PREDIK_EXPECT_SIMD != 0));
}

TEST_CASE("compile-time chains: every joint kind, placements general and by quarter turns, all orders to 4") {
  Rng rng(20261214);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    Mixed::Placements pl;
    for (auto& p : pl) {
      p = random_transform(rng);
      if (trial % 2 == 1) p.R = quarter_turns(rng);
      if (trial % 5 == 0) p.R.setIdentity();
    }
    Mixed::JointTuple joints;
    std::get<1>(joints).axis = random_unit(rng);
    std::get<5>(joints).axis = random_unit(rng);
    Mixed chain(pl, joints);
    chain.add_frame("tip", Mixed::num_joints - 1, random_transform(rng));
    compare_paths(chain, {}, rng, trial % 3 == 0 ? 1e-3 : 2.0);
    PandaLike::Placements pp;
    for (auto& p : pp) p = random_transform(rng);
    PandaLike panda(pp);
    compare_paths(panda, {}, rng, 2.0);
  }
}
