// The vector path (detail/simd_kinematics.hpp, double with AVX2) against the
// portable one. This file is built twice (tests/kinematics/meson.build):
// with the default flags, and with -mavx2 when the build machine has AVX2;
// PREDIK_EXPECT_SIMD says which path the build must have taken, so that the
// AVX2 build cannot silently test the portable code. The portable path is
// the one every Scalar but double takes: ceres::Jet<double, 1> with zero
// derivative parts gives its values.
#include <algorithm>
#include <span>
#include <string>

#include <ceres/jet.h>
#include <doctest/doctest.h>

#include "kinematics_test_utils.hpp"
#include "predik/multibody/urdf.hpp"

using namespace predik;
using namespace predik::test;
using Jet = ceres::Jet<double, 1>;

#ifndef PREDIK_EXPECT_SIMD
#error "PREDIK_EXPECT_SIMD must be set by the build (0 or 1)"
#endif

TEST_CASE("the build takes the path it was configured for") {
  CHECK(detail::kSimdKinematics == (PREDIK_EXPECT_SIMD != 0));
}

namespace {

constexpr int K = kMaxDerivativeOrder;

template <class Model>
void compare_paths(const Model& model, const std::vector<std::size_t>& active, Rng& rng, double scale) {
  const auto model_jet = model.template cast<Jet>();
  typename Model::Data data(model);
  typename decltype(model_jet)::Data data_jet(model_jet);
  if constexpr (requires { data.set_active_frames(model, std::span<const std::size_t>(active)); })
    if (!active.empty()) {
      data.set_active_frames(model, std::span<const std::size_t>(active));
      data_jet.set_active_frames(model_jet, std::span<const std::size_t>(active));
    }
  const auto qd = random_derivatives(rng, model.nv(), K + 1, scale);
  std::array<typename Model::Vector, K + 1> a;
  std::array<typename decltype(model_jet)::Vector, K + 1> aj;
  for (std::size_t k = 0; k <= static_cast<std::size_t>(K); ++k) {
    a[k] = qd[k];
    aj[k] = qd[k].template cast<Jet>();
  }
  forward_kinematics<K>(model, data, a);
  forward_kinematics<K>(model_jet, data_jet, aj);
  const std::size_t frames = model.num_frames();
  int compared = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    if (!active.empty() && std::find(active.begin(), active.end(), f) == active.end()) continue;
    std::string name;
    if constexpr (requires { model.frame_name(f); })
      name = model.frame_name(f);
    else
      name = model.links()[f].name;
    CAPTURE(name);
    std::array<typename Model::Jacobian, K + 1> J;
    std::array<typename decltype(model_jet)::Jacobian, K + 1> Jj;
    frame_jacobians<K>(model, data, f, J);
    frame_jacobians<K>(model_jet, data_jet, f, Jj);
    for (int k = 0; k <= K; ++k) {
      CAPTURE(k);
      Eigen::MatrixXd value(6, model.nv());
      for (int r = 0; r < 6; ++r)
        for (Eigen::Index c = 0; c < model.nv(); ++c) value(r, c) = Jj[static_cast<std::size_t>(k)](r, c).a;
      CHECK(rel_err(Eigen::MatrixXd(J[static_cast<std::size_t>(k)]), value) <= 1e-13);
    }
    const FrameState<double>& s = frame_state(model, data, f);
    const FrameState<Jet>& sj = frame_state(model_jet, data_jet, f);
    for (int r = 0; r < 3; ++r) {
      CHECK(s.pose.p[r] == doctest::Approx(sj.pose.p[r].a).epsilon(1e-13));
      for (int c = 0; c < 3; ++c) CHECK(std::abs(s.pose.R(r, c) - sj.pose.R(r, c).a) <= 1e-13);
      for (std::size_t k = 0; k < static_cast<std::size_t>(K); ++k) {
        const double tol = 1e-13 * (1.0 + std::abs(sj.dp[k][r].a) + std::abs(sj.w[k][r].a));
        CHECK(std::abs(s.dp[k][r] - sj.dp[k][r].a) <= tol);
        CHECK(std::abs(s.w[k][r] - sj.w[k][r].a) <= tol);
      }
    }
    ++compared;
  }
  CHECK(compared > 0);
}

using Mixed = SerialChain<double, RevoluteX, Revolute, PrismaticY, Fixed, RevoluteZ, Prismatic, RevoluteY>;
using PandaLike = SerialChain<double, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ>;

}  // namespace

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
