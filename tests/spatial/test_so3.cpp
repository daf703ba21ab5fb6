// The SO(3) toolbox (predik/spatial/so3.hpp): exp, log and angle on matrices and
// quaternions, at zero, tiny, generic and near-pi angles, against references
// computed independently in long double (the matrix-exponential series, the
// half-angle quaternion), the left/right Jacobians of SO(3) for the Jet
// derivatives, and central differences.
#include <ceres/jet.h>
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "predik/spatial/spatial.hpp"

using namespace predik;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec3L = Eigen::Matrix<long double, 3, 1>;
using Mat3L = Eigen::Matrix<long double, 3, 3>;
using Jet = ceres::Jet<double, 1>;
using Vec3J = Eigen::Matrix<Jet, 3, 1>;
using Mat3J = Eigen::Matrix<Jet, 3, 3>;

namespace {

constexpr long double kPiL = 3.141592653589793238462643383279502884L;

/// exp([w]) by summing the series sum_n [w]^n / n! in long double.
Mat3L exp_series(const Vec3L& w) {
  Mat3L K;
  K << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
  Mat3L sum = Mat3L::Identity(), term = Mat3L::Identity();
  for (int n = 1; n < 200; ++n) {
    term = (term * K) / static_cast<long double>(n);
    sum += term;
    if (term.cwiseAbs().maxCoeff() < 1e-40L) break;
  }
  return sum;
}

Mat3 exp_reference(const Vec3& w) { return exp_series(w.cast<long double>()).cast<double>(); }

/// (cos(t/2), sin(t/2) w / t) in long double.
Eigen::Quaterniond quaternion_reference(const Vec3& w) {
  const Vec3L wl = w.cast<long double>();
  const long double t = wl.norm();
  const long double h = t == 0 ? 0.5L : std::sin(t / 2) / t;
  return Eigen::Quaterniond(static_cast<double>(std::cos(t / 2)), static_cast<double>(h * wl[0]),
                            static_cast<double>(h * wl[1]), static_cast<double>(h * wl[2]));
}

/// Left Jacobian of SO(3): exp(w + d) = exp(J_l(w) d) exp(w) to first order in d;
/// J_r(w) = J_l(-w) = J_l(w)^T. In long double, with the series near 0.
Mat3 left_jacobian(const Vec3& w) {
  const Vec3L wl = w.cast<long double>();
  const long double t = wl.norm();
  Mat3L K;
  K << 0, -wl[2], wl[1], wl[2], 0, -wl[0], -wl[1], wl[0], 0;
  const long double h = t == 0 ? 0.5L : std::sin(t / 2) / t;
  const long double b = 2 * h * h;  // (1 - cos t) / t^2
  const long double c = t < 1e-2L ? 1.0L / 6 - t * t / 120 + t * t * t * t / 5040 : (t - std::sin(t)) / (t * t * t);
  return (Mat3L::Identity() + b * K + c * K * K).cast<double>();
}

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

Vec3J jet_line(const Vec3& w, const Vec3& u) {  // w + t u with t the Jet's variable
  Vec3J out;
  for (int i = 0; i < 3; ++i) out[i] = Jet(w[i]) + Jet(0.0, 0) * u[i];
  return out;
}

Vec3 derivative(const Vec3J& x) { return Vec3(x[0].v[0], x[1].v[0], x[2].v[0]); }
Mat3 derivative(const Mat3J& x) {
  Mat3 d;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d(i, j) = x(i, j).v[0];
  return d;
}
Mat3 value(const Mat3J& x) {
  Mat3 d;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d(i, j) = x(i, j).a;
  return d;
}

/// Angles in every regime: zero, tiny, both sides of the series threshold,
/// generic, near pi and pi.
std::vector<double> test_angles() {
  return {0.0,
          1e-12,
          1e-9,
          1e-7,
          1e-5,
          0.999e-3,
          1.001e-3,
          0.01,
          0.3,
          1.0,
          2.0,
          2.0943,
          2.0945,
          2.5,
          3.0,
          3.1415,
          kPiL - 1e-6,
          static_cast<double>(kPiL - 1e-9L),
          static_cast<double>(kPiL - 1e-12L)};
}

std::vector<Vec3> test_vectors(std::mt19937& rng) {
  std::vector<Vec3> ws;
  for (const double t : test_angles())
    for (int k = 0; k < 4; ++k) ws.push_back(t * random_unit(rng));
  for (const double t : {1e-9, 0.5, static_cast<double>(kPiL - 1e-9L)})
    for (int a = 0; a < 3; ++a) ws.push_back(t * Vec3::Unit(a));  // axis-aligned
  std::uniform_real_distribution<double> u(0.0, 3.14);
  for (int k = 0; k < 200; ++k) ws.push_back(u(rng) * random_unit(rng));
  return ws;
}

}  // namespace

TEST_CASE("exp_so3 and quaternion_exp agree with the long double series, from 0 to beyond pi") {
  std::mt19937 rng(11);
  auto ws = test_vectors(rng);
  for (const double t : {3.5, 5.0, 2 * 3.14159, 9.0}) ws.push_back(t * random_unit(rng));
  for (const Vec3& w : ws) {
    CAPTURE(w.transpose());
    CAPTURE(w.norm());
    const Mat3 R = exp_so3(w);
    const Mat3 ref = exp_reference(w);
    CHECK((R - ref).cwiseAbs().maxCoeff() <= 4e-16 * std::max(1.0, w.norm()));
    // tiny angles: the off-diagonal entries (which carry w) to relative precision
    if (w.norm() < 1e-3) CHECK((unskew(R) - unskew(ref)).norm() <= 4e-16 * w.norm() + 1e-300);
    const Eigen::Quaterniond q = quaternion_exp(w);
    const Eigen::Quaterniond qr = quaternion_reference(w);
    CHECK((q.coeffs() - qr.coeffs()).cwiseAbs().maxCoeff() <= 4e-16 * std::max(1.0, w.norm()));
    CHECK(std::abs(q.norm() - 1.0) <= 4e-16);
    CHECK((q.toRotationMatrix() - R).cwiseAbs().maxCoeff() <= 1e-15 * std::max(1.0, w.norm()));
  }
}

TEST_CASE("log_so3, quaternion_log and rotation_angle invert exp for |w| < pi, to rounding") {
  std::mt19937 rng(12);
  for (const Vec3& w : test_vectors(rng)) {
    CAPTURE(w.transpose());
    CAPTURE(w.norm());
    const Mat3 R = exp_reference(w);
    const double tol = 4e-15 * w.norm() + 1e-300;  // relative at every angle (log is well conditioned up to pi)
    CHECK((log_so3(R) - w).norm() <= tol);
    CHECK(std::abs(rotation_angle(R) - w.norm()) <= tol);
    const Eigen::Quaterniond q = quaternion_reference(w);
    CHECK((quaternion_log(q) - w).norm() <= tol);
    CHECK(std::abs(rotation_angle(q) - w.norm()) <= tol);
    // either sign of q, any positive scale: the same rotation vector
    const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    CHECK((quaternion_log(minus_q) - quaternion_log(q)).norm() <= 1e-15);
    const Eigen::Quaterniond scaled(Eigen::Vector4d(3.0 * q.coeffs()));
    CHECK((quaternion_log(scaled) - quaternion_log(q)).norm() <= 2e-15 * std::max(1.0, w.norm()));
    // matrix and quaternion forms agree
    CHECK((log_so3(q.toRotationMatrix()) - quaternion_log(q)).norm() <= 4e-15 * std::max(1.0, w.norm()));
    // and the round trip the other way
    CHECK((exp_so3(log_so3(R)) - R).cwiseAbs().maxCoeff() <= 2e-15);
    CHECK((quaternion_exp(quaternion_log(q)).coeffs() - q.coeffs()).cwiseAbs().maxCoeff() <= 2e-15);
  }
}

TEST_CASE("log at pi exactly, and beyond pi: the angle stays in [0, pi]") {
  std::mt19937 rng(13);
  std::vector<Vec3> axes = {Vec3::UnitX(),
                            Vec3::UnitY(),
                            Vec3::UnitZ(),
                            -Vec3::UnitZ(),
                            Vec3(1, 1, 0).normalized(),
                            Vec3(1, -2, 3).normalized()};
  for (int k = 0; k < 10; ++k) axes.push_back(random_unit(rng));
  for (const Vec3& n : axes) {
    CAPTURE(n.transpose());
    // R = 2 n n^T - I is a half turn; exact in double for the aligned axes
    const Mat3 R = 2.0 * n * n.transpose() - Mat3::Identity();
    const Vec3 l = log_so3(R);
    CHECK(std::abs(l.norm() - M_PI) <= 4e-15);
    CHECK(std::min((l - M_PI * n).norm(), (l + M_PI * n).norm()) <= 1e-14);
    CHECK((exp_so3(l) - R).cwiseAbs().maxCoeff() <= 4e-15);
    CHECK(std::abs(rotation_angle(R) - M_PI) <= 4e-15);
    const Eigen::Quaterniond q(0.0, n.x(), n.y(), n.z());
    CHECK(std::abs(quaternion_log(q).norm() - M_PI) <= 4e-15);
    CHECK((quaternion_exp(quaternion_log(q)).toRotationMatrix() - R).cwiseAbs().maxCoeff() <= 4e-15);
    // beyond pi: theta in (pi, 2 pi) comes back as 2 pi - theta about -n
    for (const double t : {M_PI + 1e-9, M_PI + 0.3, 5.0}) {
      const Vec3 expect = -(2 * M_PI - t) * n;
      CHECK((log_so3(exp_so3(Vec3(t * n))) - expect).norm() <= 1e-14);
      CHECK((quaternion_log(quaternion_exp(Vec3(t * n))) - expect).norm() <= 1e-14);
    }
  }
}

TEST_CASE("sign conventions: right-handed active rotations, q.w() >= 0, Eigen's AngleAxis") {
  const double a = 0.7;
  CHECK((exp_so3(Vec3(0, 0, a)) * Vec3::UnitX() - Vec3(std::cos(a), std::sin(a), 0)).norm() <= 1e-15);
  CHECK((exp_so3(Vec3(a, 0, 0)) * Vec3::UnitY() - Vec3(0, std::cos(a), std::sin(a))).norm() <= 1e-15);
  const Eigen::Quaterniond q = quaternion_exp(Vec3(0, 0, a));
  CHECK(q.w() == doctest::Approx(std::cos(a / 2)).epsilon(1e-15));
  CHECK(q.z() == doctest::Approx(std::sin(a / 2)).epsilon(1e-15));
  CHECK(q.x() == 0.0);
  std::mt19937 rng(14);
  for (int k = 0; k < 50; ++k) {
    const Vec3 n = random_unit(rng);
    const double t = std::uniform_real_distribution<double>(-6, 6)(rng);
    const Vec3 w = t * n;
    CHECK((exp_so3(w) - Eigen::AngleAxisd(t, n).toRotationMatrix()).cwiseAbs().maxCoeff() <= 2e-15);
    CHECK((exp_so3(w) * w - w).norm() <= 1e-14);  // the axis is fixed
    if (std::abs(t) <= M_PI) CHECK(quaternion_exp(w).w() >= 0.0);
    CHECK(log_so3(exp_so3(w)).norm() <= M_PI + 1e-15);
  }
}

TEST_CASE("R orthonormal only to 1e-10: log stays finite and close, in every regime") {
  std::mt19937 rng(15);
  std::normal_distribution<double> noise(0.0, 1e-10);
  std::vector<Vec3> ws;
  for (const double t : test_angles()) ws.push_back(t * random_unit(rng));
  ws.push_back(M_PI * Vec3::UnitY());
  for (const Vec3& w : ws) {
    CAPTURE(w.transpose());
    Mat3 R = exp_reference(w);
    for (int i = 0; i < 9; ++i) R.data()[i] += noise(rng);
    const Vec3 l = log_so3(R);
    CHECK(l.allFinite());
    CHECK(l.norm() <= M_PI + 1e-9);
    // near pi the vector may flip to the opposite half turn
    CHECK(std::min((l - w).norm(), (l + w * (2 * M_PI - w.norm()) / std::max(w.norm(), 1e-300)).norm()) <= 1e-9);
    CHECK((exp_so3(l) - R).cwiseAbs().maxCoeff() <= 1e-9);
    CHECK(std::isfinite(rotation_angle(R)));
    CHECK(std::abs(rotation_angle(R) - l.norm()) <= 1e-9);
  }
}

TEST_CASE("Jets: d/dt exp(w + t u) = [J_l(w) u] exp(w), at zero, tiny, generic and near pi") {
  std::mt19937 rng(16);
  for (const double t : test_angles()) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 w = t * random_unit(rng), u = random_unit(rng);
      CAPTURE(w.transpose());
      CAPTURE(t);
      const Vec3J wj = jet_line(w, u);
      const Mat3J Rj = exp_so3(wj);
      const Mat3 R = exp_reference(w);
      CHECK((value(Rj) - R).cwiseAbs().maxCoeff() <= 1e-15);
      const Mat3 expect = skew(Vec3(left_jacobian(w) * u)) * R;
      CHECK((derivative(Rj) - expect).cwiseAbs().maxCoeff() <= 2e-15);
      // the quaternion: dq/dt = (0, J_l(w) u / 2) q
      const Eigen::Quaternion<Jet> qj = quaternion_exp(wj);
      const Vec3 g = 0.5 * left_jacobian(w) * u;
      const Eigen::Quaterniond q = quaternion_reference(w);
      const Eigen::Quaterniond dq = Eigen::Quaterniond(0.0, g.x(), g.y(), g.z()) * q;
      for (int i = 0; i < 4; ++i) CHECK(std::abs(qj.coeffs()[i].v[0] - dq.coeffs()[i]) <= 2e-15);
    }
  }
}

TEST_CASE("Jets: d/dt log(exp(t u) R0) = J_l(w0)^-1 u and d/dt log(R0 exp(t u)) = J_r(w0)^-1 u") {
  std::mt19937 rng(17);
  for (const double t : test_angles()) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 w0 = t * random_unit(rng), u = random_unit(rng);
      CAPTURE(w0.transpose());
      CAPTURE(t);
      const Mat3 R0 = exp_reference(w0);
      const Mat3J E = exp_so3(jet_line(Vec3::Zero(), u));
      const Mat3 Jl = left_jacobian(w0), Jr = Jl.transpose();
      const double tol = 4e-15 * Jl.inverse().norm();
      const Vec3J left = log_so3(Mat3J(E * R0.cast<Jet>()));
      CHECK((Jl * derivative(left) - u).norm() <= tol);
      const Vec3J right = log_so3(Mat3J(R0.cast<Jet>() * E));
      CHECK((Jr * derivative(right) - u).norm() <= tol);
      // quaternion form
      const Eigen::Quaternion<Jet> qe = quaternion_exp(jet_line(Vec3::Zero(), u));
      const Eigen::Quaternion<Jet> q0 = quaternion_reference(w0).cast<Jet>();
      CHECK((Jl * derivative(quaternion_log(Eigen::Quaternion<Jet>(qe * q0))) - u).norm() <= tol);
      CHECK((Jr * derivative(quaternion_log(Eigen::Quaternion<Jet>(q0 * qe))) - u).norm() <= tol);
      // the angle: d|w|/dt along the left perturbation is (w0/|w0|)^T J_l^-1 u = (w0/|w0|)^T u
      if (t > 1e-5) {
        const Jet a = rotation_angle(Mat3J(E * R0.cast<Jet>()));
        CHECK(std::abs(a.v[0] - w0.normalized().dot(u)) <= 1e-13 / std::min(1.0, t));
      }
    }
  }
}

TEST_CASE("Jets against central differences on the composition log(exp(w) R0)") {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> angle(0.1, 2.9);
  for (int k = 0; k < 40; ++k) {
    const Vec3 w = angle(rng) * random_unit(rng), u = random_unit(rng);
    const Mat3 R0 = exp_so3(Vec3(0.4 * random_unit(rng)));
    CAPTURE(w.transpose());
    const auto f = [&](double s) { return Vec3(log_so3(Mat3(exp_so3(Vec3(w + s * u)) * R0))); };
    const Vec3J lj = log_so3(Mat3J(exp_so3(jet_line(w, u)) * R0.cast<Jet>()));
    if (log_so3(Mat3(exp_so3(w) * R0)).norm() > 3.0) continue;  // too close to the cut at pi for h
    const double h = 1e-5;
    const Vec3 fd = (f(h) - f(-h)) / (2 * h);
    CHECK((derivative(lj) - fd).norm() <= 1e-8);
    const auto g = [&](double s) {
      return quaternion_log(Eigen::Quaterniond(quaternion_exp(Vec3(w + s * u)) * Eigen::Quaterniond(R0)));
    };
    const Vec3J qj =
        quaternion_log(Eigen::Quaternion<Jet>(quaternion_exp(jet_line(w, u)) * Eigen::Quaterniond(R0).cast<Jet>()));
    CHECK((derivative(qj) - (g(h) - g(-h)) / (2 * h)).norm() <= 1e-8);
  }
}
