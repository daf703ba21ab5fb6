#pragma once
// The comparison shared by the vector-path tests (test_vector_path*.cpp): the
// double model (the vector path when built with AVX2) against the portable
// path, which every Scalar but double takes: ceres::Jet<double, 1> with zero
// derivative parts gives its values.
#include <algorithm>
#include <span>
#include <string>

#include <ceres/jet.h>
#include <doctest/doctest.h>

#include "kinematics_test_utils.hpp"

#ifndef PREDIK_EXPECT_SIMD
#error "PREDIK_EXPECT_SIMD must be set by the build (0 or 1)"
#endif

namespace predik::test {

using Jet = ceres::Jet<double, 1>;
inline constexpr int K = kMaxDerivativeOrder;

/// J to J^(4) and every FrameState field of `model` and of its Jet copy, at
/// every frame (or the `active` ones), within 1e-13.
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

}  // namespace predik::test
