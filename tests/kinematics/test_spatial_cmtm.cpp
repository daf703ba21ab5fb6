// The CMTM of orders 0..4 (Eq. 30, 33, 34 and their generalization in
// docs/corrections.md); the spatial algebra under it in test_spatial_algebra.cpp.
#include <ceres/jet.h>
#include <doctest/doctest.h>

#include "kinematics_test_utils.hpp"

using namespace predik;
using namespace predik::test;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

namespace {
/// A(t) = A0 * exp-motion, sampled analytically: a transform moving with
/// body velocity v(t) = sum v_k t^k / k! is not closed-form, so the block
/// derivative test integrates A' = A [v x6] with a fine RK4 and compares the
/// Taylor polynomial of the CMTM blocks.
Mat6 integrate(const Mat6& A0, const std::vector<Vec6>& v, double t, int steps) {
  auto vel = [&](double s) {
    Vec6 out = Vec6::Zero();
    double c = 1;
    for (std::size_t k = 0; k < v.size(); ++k) {
      out += c * v[k];
      c *= s / static_cast<double>(k + 1);
    }
    return out;
  };
  Mat6 A = A0;
  const double h = t / steps;
  for (int i = 0; i < steps; ++i) {
    const double s = i * h;
    const Mat6 k1 = A * cross6(vel(s));
    const Mat6 k2 = (A + h / 2 * k1) * cross6(vel(s + h / 2));
    const Mat6 k3 = (A + h / 2 * k2) * cross6(vel(s + h / 2));
    const Mat6 k4 = (A + h * k3) * cross6(vel(s + h));
    A += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return A;
}

template <int Order>
typename Cmtm<double, Order>::BodyVelocities random_velocities(Rng& rng) {
  typename Cmtm<double, Order>::BodyVelocities v;
  for (auto& x : v) x = random_vec6(rng);
  return v;
}

/// Body velocity derivatives of A B from those of A and B:
/// v_AB = Ad_{B^{-1}} v_A + v_B, with (Ad_{B^{-1}})' = -[v_B x6] Ad_{B^{-1}}.
template <int Order>
typename Cmtm<double, Order>::BodyVelocities composed_velocities(
    const Transform<double>& B, const typename Cmtm<double, Order>::BodyVelocities& va,
    const typename Cmtm<double, Order>::BodyVelocities& vb) {
  std::array<Mat6, Order + 1> Binv;  // derivatives of Ad_{B^{-1}}
  Binv[0] = B.inverse().matrix6();
  for (int m = 0; m < Order; ++m) {
    Mat6 acc = Mat6::Zero();
    for (int k = 0; k <= m; ++k) acc -= double(detail::binomial(m, k)) * cross6(vb[k]) * Binv[m - k];
    Binv[m + 1] = acc;
  }
  typename Cmtm<double, Order>::BodyVelocities out;
  for (int m = 0; m < Order; ++m) {
    Vec6 acc = vb[m];
    for (int k = 0; k <= m; ++k) acc += double(detail::binomial(m, k)) * Binv[k] * va[m - k];
    out[m] = acc;
  }
  return out;
}

template <int Order>
void check_group_properties(Rng& rng) {
  using C = Cmtm<double, Order>;
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(Order);
    CAPTURE(trial);
    const Transform<double> A = random_transform(rng, 1.0), B = random_transform(rng, 1.0),
                            D = random_transform(rng, 1.0);
    const auto va = random_velocities<Order>(rng), vb = random_velocities<Order>(rng),
               vd = random_velocities<Order>(rng);
    const C Ta(A, va), Tb(B, vb), Td(D, vd);
    // closure: T(A) T(B) == T(AB) built from the composed velocities
    const C Tab(A * B, composed_velocities<Order>(B, va, vb));
    CHECK(((Ta * Tb).dense() - Tab.dense()).cwiseAbs().maxCoeff() <= 1e-11);
    // associativity
    CHECK((((Ta * Tb) * Td).dense() - (Ta * (Tb * Td)).dense()).cwiseAbs().maxCoeff() <= 1e-11);
    // inverse: T(A) T(A)^{-1} = I, and T(A)^{-1} = T(A^{-1}) with body velocity -(A v)
    using Dense = typename C::Dense;
    CHECK(((Ta * Ta.inverse()).dense() - Dense::Identity(C::size, C::size)).cwiseAbs().maxCoeff() <= 1e-11);
    CHECK(((Ta.inverse() * Ta).dense() - Dense::Identity(C::size, C::size)).cwiseAbs().maxCoeff() <= 1e-11);
    CHECK((Ta.inverse().dense() - Ta.dense().inverse()).cwiseAbs().maxCoeff() <= 1e-9);
    typename C::BodyVelocities vinv;
    for (int m = 0; m < Order; ++m) {  // w^{(m)} = -(A v)^{(m)} = -sum binom(m,k) A^{(k)} v^{(m-k)}
      Vec6 acc = Vec6::Zero();
      for (int k = 0; k <= m; ++k) acc -= double(detail::binomial(m, k)) * Ta.derivative(k) * va[m - k];
      vinv[m] = acc;
    }
    CHECK((Ta.inverse().dense() - C(A.inverse(), vinv).dense()).cwiseAbs().maxCoeff() <= 1e-11);
    // the Toeplitz structure of dense(): block (r, c) = block(r - c)
    const Dense d = Ta.dense();
    for (int r = 0; r <= Order; ++r)
      for (int c = 0; c <= Order; ++c) {
        const Mat6 blk = d.block(6 * r, 6 * c, 6, 6);
        CHECK((blk - (r >= c ? Ta.block(r - c) : Mat6::Zero())).cwiseAbs().maxCoeff() == 0.0);
      }
  }
}
}  // namespace

TEST_CASE("CMTM blocks are the Taylor coefficients of A(t) (A' = A [v x6])") {
  Rng rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const Transform<double> A = random_transform(rng, 1.0);
    const auto v = random_velocities<4>(rng);
    const Cmtm<double, 4> T(A, v);
    std::vector<Vec6> vv(v.begin(), v.end());
    // A(t) - sum_k block_k t^k = O(t^5): the ratio of the remainders at t and t/2 is ~32
    const double t = 0.02;
    auto remainder = [&](double s) {
      Mat6 taylor = Mat6::Zero();
      double c = 1;
      for (int k = 0; k <= 4; ++k, c *= s) taylor += c * T.block(k);
      return (integrate(A.matrix6(), vv, s, 400) - taylor).cwiseAbs().maxCoeff();
    };
    const double r1 = remainder(t), r2 = remainder(t / 2);
    CAPTURE(trial);
    CHECK(r1 < 1e-6);
    CHECK(r1 / r2 > 20.0);
    CHECK(r1 / r2 < 45.0);
  }
}

TEST_CASE("CMTM order 2 matches Eq. 30 and Eq. 34 literally") {
  Rng rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const Transform<double> A = random_transform(rng, 1.0);
    const auto v = random_velocities<2>(rng);
    const Cmtm<double, 2> T(A, v);
    const Mat6 a = A.matrix6(), X = cross6(v[0]), Xd = cross6(v[1]);
    Eigen::MatrixXd eq30 = Eigen::MatrixXd::Zero(18, 18);
    for (int i = 0; i < 3; ++i) eq30.block(6 * i, 6 * i, 6, 6) = a;
    eq30.block(6, 0, 6, 6) = eq30.block(12, 6, 6, 6) = a * X;
    eq30.block(12, 0, 6, 6) = 0.5 * a * (Xd + X * X);
    CHECK((T.dense() - eq30).cwiseAbs().maxCoeff() <= 1e-13);
    const Mat6 ai = a.inverse();
    Eigen::MatrixXd eq34 = Eigen::MatrixXd::Zero(18, 18);
    for (int i = 0; i < 3; ++i) eq34.block(6 * i, 6 * i, 6, 6) = ai;
    eq34.block(6, 0, 6, 6) = eq34.block(12, 6, 6, 6) = -X * ai;
    eq34.block(12, 0, 6, 6) = -0.5 * (Xd - X * X) * ai;
    CAPTURE(trial);
    CHECK((T.inverse().dense() - eq34).cwiseAbs().maxCoeff() <= 1e-11);
  }
}

TEST_CASE("CMTM group properties at orders 1..4: closure, associativity, inverse") {
  Rng rng(5);
  check_group_properties<1>(rng);
  check_group_properties<2>(rng);
  check_group_properties<3>(rng);
  check_group_properties<4>(rng);
}
