// Spatial algebra: skew, [v x6], A of Eq. 26-27 and SO(3) exp/log (part of the
// test program kinematics_spatial_cmtm, with the CMTM in test_spatial_cmtm.cpp).
#include <ceres/jet.h>
#include <doctest/doctest.h>

#include "kinematics_test_utils.hpp"

using namespace predik;
using namespace predik::test;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

TEST_CASE("skew, cross6, motion_cross, A (Eq. 26) and its inverse (Eq. 27)") {
  Rng rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    CAPTURE(trial);
    const Eigen::Vector3d x = random_vector(rng), y = random_vector(rng);
    CHECK((skew(x) * y - x.cross(y)).norm() <= 1e-15);
    CHECK((unskew(skew(x)) - x).norm() == 0.0);
    const Vec6 v = random_vec6(rng), u = random_vec6(rng);
    CHECK((cross6(v) * u - motion_cross(v, u)).norm() <= 1e-14);
    const Transform<double> T = random_transform(rng), S = random_transform(rng);
    const Mat6 A = T.matrix6();
    CHECK((A * u - T.act_motion(u)).norm() <= 1e-14);
    CHECK((T.inverse().matrix6() - A.inverse()).cwiseAbs().maxCoeff() <= 1e-12);
    CHECK((T.inverse_act_motion(u) - A.inverse() * u).norm() <= 1e-12);
    CHECK(((T * S).matrix6() - A * S.matrix6()).cwiseAbs().maxCoeff() <= 1e-14);
    // Eq. 27 literally
    Mat6 Ainv = Mat6::Zero();
    Ainv.topLeftCorner<3, 3>() = T.R.transpose();
    Ainv.bottomRightCorner<3, 3>() = T.R.transpose();
    Ainv.bottomLeftCorner<3, 3>() = -T.R.transpose() * skew(T.p);
    CHECK((T.inverse().matrix6() - Ainv).cwiseAbs().maxCoeff() <= 1e-14);
    // A [v x6] A^{-1} = [(A v) x6]
    CHECK((A * cross6(v) * A.inverse() - cross6(A * v)).cwiseAbs().maxCoeff() <= 1e-12);
  }
}

TEST_CASE("exp_so3 / log_so3: round trip near 0, near pi and at random; Jets through log") {
  Rng rng(2);
  std::vector<Eigen::Vector3d> ws;
  for (int i = 0; i < 40; ++i) ws.push_back(random_unit(rng) * uniform(rng, 0, 3.1));
  for (double t : {0.0, 1e-12, 1e-8, 1e-5, 1e-3, 0.5, 2.8, 3.1, M_PI - 1e-4, M_PI - 1e-7, M_PI - 1e-10})
    ws.push_back(random_unit(rng) * t);
  ws.push_back(Eigen::Vector3d::UnitX() * M_PI);
  ws.push_back(Eigen::Vector3d(1, 1, 0).normalized() * M_PI);
  for (const auto& w : ws) {
    CAPTURE(w.transpose());
    const Eigen::Matrix3d R = exp_so3(w);
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() <= 1e-14);
    CHECK(R.determinant() == doctest::Approx(1.0).epsilon(1e-14));
    // against Eigen's AngleAxis
    if (w.norm() > 0) CHECK((R - Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()).norm() <= 1e-14);
    const Eigen::Vector3d l = log_so3(R);
    CHECK((exp_so3(l) - R).norm() <= 1e-12);
    CHECK(l.norm() <= M_PI + 1e-12);
    if (w.norm() < M_PI - 1e-6) CHECK((l - w).norm() <= 1e-9 * std::max(1.0, 1.0 / (M_PI - w.norm())));
  }
  // derivative of log at a random rotation, by Jets, against central differences
  using Jet = ceres::Jet<double, 3>;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d w = random_unit(rng) * uniform(rng, 0.01, 3.0);
    const Eigen::Vector3d d = random_vector(rng);
    Eigen::Matrix<Jet, 3, 1> wj;
    for (int i = 0; i < 3; ++i) wj[i] = Jet(w[i], i);
    const Eigen::Matrix<Jet, 3, 1> lj = log_so3(exp_so3(wj));
    const double h = 1e-6;
    const Eigen::Vector3d fd =
        (log_so3(exp_so3(Eigen::Vector3d(w + h * d))) - log_so3(exp_so3(Eigen::Vector3d(w - h * d)))) / (2 * h);
    Eigen::Vector3d jd;
    for (int i = 0; i < 3; ++i) jd[i] = lj[i].v.dot(d);
    CAPTURE(trial);
    CHECK((jd - fd).norm() <= 1e-6);
    CHECK((jd - d).norm() <= 1e-8);  // log(exp(w)) = w for |w| < pi
  }
  // rotation_about equals exp of angle * axis
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d a = random_unit(rng);
    const double t = uniform(rng, -4, 4);
    CHECK((rotation_about(a, t) - exp_so3(Eigen::Vector3d(a * t))).norm() <= 1e-14);
  }
}
