// Kinematics of the URDF robots in data/robots: at seeded random
// states, J, J', J'' (and J''') of every end frame match
//  - ceres::Jet derivatives along the trajectory (first-order Jets applied to
//    the analytic derivative one order lower), relative error <= 1e-10;
//  - central finite differences (about sqrt(eps));
//  - J matches finite differences of frame_placement (position, and
//    orientation through log_so3);
// and, as an independent implementation, FK, J and J' of the Panda and UR5
// chains match KDL (ChainFkSolverPos_recursive, ChainJntToJacSolver,
// ChainJntToJacDotSolver).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <ceres/jet.h>

#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"
#include "predik/spatial/rotation.hpp"

#if defined(PREDIK_TEST_HAS_KDL)
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#endif

namespace {

using Tree = predik::KinematicTree<double>;
using Jet = ceres::Jet<double, 1>;
using JetTree = predik::KinematicTree<Jet>;
using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

const std::string robots_dir = std::string(PREDIK_SOURCE_DIR) + "/data/robots/";
const char* const robot_files[] = {"panda.urdf", "ur5_robot.urdf", "kinova.urdf", "jvrc1.urdf"};

/// Links without a child joint (the end frames).
std::vector<std::size_t> end_frames(const Tree& t) {
  std::vector<char> has_child(t.links().size(), 0);
  for (const auto& j : t.joints()) has_child[j.parent_link] = 1;
  std::vector<std::size_t> out;
  for (std::size_t l = 0; l < t.links().size(); ++l)
    if (!has_child[l]) out.push_back(l);
  return out;
}

double rel_error(const Mat& a, const Mat& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

Vec random_vec(std::mt19937& rng, Eigen::Index n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

/// Analytic J^(0..K) at a frame for the state qd[0..K] (double).
template <int K>
std::array<Mat, K + 1> jacobians(const Tree& t, std::size_t frame, const std::array<Vec, K + 1>& qd) {
  Tree::Data data(t);
  predik::forward_kinematics<K>(t, data, qd);
  std::array<Tree::Jacobian, K + 1> out;
  for (auto& j : out) j.setZero(6, t.nv());
  predik::frame_jacobians<K>(t, data, frame, out);
  std::array<Mat, K + 1> m;
  for (int k = 0; k <= K; ++k) m[k] = out[k];
  return m;
}

/// The same with Jets: qd[k] = value + derivative * eps; returns the eps part of J^(K).
template <int K>
Mat jet_derivative_of_top(const JetTree& t, std::size_t frame, const std::array<Vec, K + 1>& value,
                          const std::array<Vec, K + 1>& slope) {
  using JetVec = JetTree::VectorX;
  JetTree::Data data(t);
  std::array<JetVec, K + 1> qd;
  for (int k = 0; k <= K; ++k) {
    qd[k].resize(t.nv());
    for (Eigen::Index i = 0; i < t.nv(); ++i) {
      qd[k][i] = Jet(value[k][i]);
      qd[k][i].v[0] = slope[k][i];
    }
  }
  predik::forward_kinematics<K>(t, data, qd);
  std::array<JetTree::Jacobian, K + 1> out;
  for (auto& j : out) j.setZero(6, t.nv());
  predik::frame_jacobians<K>(t, data, frame, out);
  Mat d(6, t.nv());
  for (int r = 0; r < 6; ++r)
    for (Eigen::Index c = 0; c < t.nv(); ++c) d(r, c) = out[K](r, c).v[0];
  return d;
}

predik::Transform<double> placement(const Tree& t, std::size_t frame, const Vec& q) {
  Tree::Data data(t);
  predik::forward_kinematics(t, data, q);
  return predik::frame_placement(t, data, frame);
}

}  // namespace

TEST_CASE("URDF robots: J, J', J'', J''' match Jet derivatives along the trajectory and finite differences") {
  std::mt19937 rng(42);
  for (const char* file : robot_files) {
    CAPTURE(file);
    const Tree t = predik::load_urdf_file(robots_dir + file);
    const JetTree tj = t.cast<Jet>();
    const Eigen::Index n = t.nv();
    const auto frames = end_frames(t);
    REQUIRE(!frames.empty());
    for (int trial = 0; trial < 4; ++trial) {
      CAPTURE(trial);
      // zero, tiny and random states
      const double scale = trial == 0 ? 0.0 : trial == 1 ? 1e-7 : 1.5;
      const std::array<Vec, 4> s = {random_vec(rng, n, scale), random_vec(rng, n, std::max(scale, 0.3)),
                                    random_vec(rng, n, 1.0), random_vec(rng, n, 1.0)};
      for (std::size_t frame : frames) {
        CAPTURE(t.links()[frame].name);
        const auto J = jacobians<3>(t, frame, {s[0], s[1], s[2], s[3]});
        // Jets: d/dt J^(k-1)(q(t), ..., q^(k-1)(t)) = J^(k)
        const Mat d1 = jet_derivative_of_top<0>(tj, frame, {s[0]}, {s[1]});
        const Mat d2 = jet_derivative_of_top<1>(tj, frame, {s[0], s[1]}, {s[1], s[2]});
        const Mat d3 = jet_derivative_of_top<2>(tj, frame, {s[0], s[1], s[2]}, {s[1], s[2], s[3]});
        CHECK(rel_error(J[1], d1) <= 1e-10);
        CHECK(rel_error(J[2], d2) <= 1e-10);
        CHECK(rel_error(J[3], d3) <= 1e-10);
        // central differences along q(t) = q + dq t + ddq t^2/2 + dddq t^3/6
        const double h = 1e-5;
        auto at = [&](double tau) {
          std::array<Vec, 3> x;
          x[0] = s[0] + s[1] * tau + s[2] * (tau * tau / 2) + s[3] * (tau * tau * tau / 6);
          x[1] = s[1] + s[2] * tau + s[3] * (tau * tau / 2);
          x[2] = s[2] + s[3] * tau;
          return jacobians<2>(t, frame, x);
        };
        const auto plus = at(h), minus = at(-h);
        for (int k = 0; k < 3; ++k) {
          CAPTURE(k);
          const Mat fd = (plus[k] - minus[k]) / (2 * h);
          CHECK(rel_error(J[k + 1], fd) <= 1e-6);
        }
      }
    }
  }
}

TEST_CASE("URDF robots: J of every end frame matches finite differences of frame_placement") {
  std::mt19937 rng(7);
  for (const char* file : robot_files) {
    CAPTURE(file);
    const Tree t = predik::load_urdf_file(robots_dir + file);
    const Eigen::Index n = t.nv();
    for (int trial = 0; trial < 3; ++trial) {
      const Vec q = random_vec(rng, n, trial == 0 ? 0.0 : 1.5);
      for (std::size_t frame : end_frames(t)) {
        CAPTURE(t.links()[frame].name);
        const Mat J = jacobians<0>(t, frame, {q})[0];
        Mat fd(6, n);
        const double h = 1e-6;
        for (Eigen::Index i = 0; i < n; ++i) {
          Vec qp = q, qm = q;
          qp[i] += h;
          qm[i] -= h;
          const auto Tp = placement(t, frame, qp), Tm = placement(t, frame, qm);
          const Eigen::Matrix3d dR = Tp.R * Tm.R.transpose();
          fd.col(i).head<3>() = predik::log_so3(dR) / (2 * h);
          fd.col(i).tail<3>() = (Tp.p - Tm.p) / (2 * h);
        }
        CHECK(rel_error(J, fd) <= 1e-7);
      }
    }
  }
}

TEST_CASE("the mimic finger of the Panda moves with its master coordinate") {
  const Tree t = predik::load_urdf_file(robots_dir + "panda.urdf");
  const std::size_t left = t.frame_index("panda_leftfinger"), right = t.frame_index("panda_rightfinger");
  Vec q = Vec::Zero(t.nv());
  const auto l0 = placement(t, left, q), r0 = placement(t, right, q);
  q[7] = 0.03;
  const auto l1 = placement(t, left, q), r1 = placement(t, right, q);
  // the fingers open symmetrically (axes +y and -y of the hand)
  CHECK((l1.p - l0.p).norm() == doctest::Approx(0.03));
  CHECK((r1.p - r0.p).norm() == doctest::Approx(0.03));
  CHECK((l1.p - r1.p).norm() == doctest::Approx(0.06));
  const Mat J = jacobians<0>(t, right, {q})[0];
  CHECK(J.col(7).tail<3>().norm() == doctest::Approx(1.0));
}

#if defined(PREDIK_TEST_HAS_KDL)
namespace {

/// The KDL chain root -> frame built from the loaded tree, and for each KDL
/// joint the coordinate it drives.
struct KdlChain {
  KDL::Chain chain;
  std::vector<int> coordinate;
};

KdlChain kdl_chain(const Tree& t, std::size_t frame) {
  std::vector<std::size_t> path;  // joint indices root -> frame
  for (int l = static_cast<int>(frame); t.links()[static_cast<std::size_t>(l)].parent_joint >= 0;) {
    const auto j = static_cast<std::size_t>(t.links()[static_cast<std::size_t>(l)].parent_joint);
    path.insert(path.begin(), j);
    l = static_cast<int>(t.joints()[j].parent_link);
  }
  KdlChain out;
  for (std::size_t ji : path) {
    const auto& j = t.joints()[ji];
    REQUIRE(!j.mimic);
    const Eigen::Matrix3d& R = j.placement.R;
    const Eigen::Vector3d& p = j.placement.p;
    const KDL::Frame tip(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                         KDL::Vector(p[0], p[1], p[2]));
    const Eigen::Vector3d a = R * j.axis;  // joint axis in the parent link frame
    KDL::Joint joint(j.name, KDL::Joint::None);
    if (j.type == predik::JointType::revolute)
      joint = KDL::Joint(j.name, KDL::Vector(p[0], p[1], p[2]), KDL::Vector(a[0], a[1], a[2]), KDL::Joint::RotAxis);
    else if (j.type == predik::JointType::prismatic)
      joint = KDL::Joint(j.name, KDL::Vector(p[0], p[1], p[2]), KDL::Vector(a[0], a[1], a[2]), KDL::Joint::TransAxis);
    out.chain.addSegment(KDL::Segment(t.links()[j.child_link].name, joint, tip));
    if (j.type != predik::JointType::fixed) out.coordinate.push_back(j.coordinate);
  }
  return out;
}

}  // namespace

TEST_CASE("Panda and UR5: FK, J and J' agree with KDL") {
  struct Case {
    const char* file;
    const char* frame;
  };
  std::mt19937 rng(3);
  for (const Case c : {Case{"panda.urdf", "panda_hand_tcp"}, Case{"panda.urdf", "panda_link8"},
                       Case{"ur5_robot.urdf", "tool0"}, Case{"ur5_robot.urdf", "ee_link"}}) {
    CAPTURE(c.file);
    CAPTURE(c.frame);
    const Tree t = predik::load_urdf_file(robots_dir + c.file);
    const std::size_t frame = t.frame_index(c.frame);
    const KdlChain kc = kdl_chain(t, frame);
    const auto nj = kc.chain.getNrOfJoints();
    REQUIRE(nj == kc.coordinate.size());
    REQUIRE(nj >= 6);
    KDL::ChainFkSolverPos_recursive fk(kc.chain);
    KDL::ChainJntToJacSolver jac(kc.chain);
    KDL::ChainJntToJacDotSolver jacdot(kc.chain);
    for (int trial = 0; trial < 10; ++trial) {
      CAPTURE(trial);
      const Vec q = random_vec(rng, t.nv(), 2.0), dq = random_vec(rng, t.nv(), 1.0);
      KDL::JntArray kq(nj), kdq(nj);
      for (unsigned i = 0; i < nj; ++i) {
        kq(i) = q[kc.coordinate[i]];
        kdq(i) = dq[kc.coordinate[i]];
      }
      KDL::Frame f;
      REQUIRE(fk.JntToCart(kq, f) >= 0);
      KDL::Jacobian kJ(nj), kJd(nj);
      REQUIRE(jac.JntToJac(kq, kJ) >= 0);
      REQUIRE(jacdot.JntToJacDot(KDL::JntArrayVel(kq, kdq), kJd) >= 0);

      Tree::Data data(t);
      predik::forward_kinematics(t, data, q, dq);
      std::array<Tree::Jacobian, 2> J;
      for (auto& j : J) j.setZero(6, t.nv());
      predik::frame_jacobians<1>(t, data, frame, J);
      const auto& T = predik::frame_placement(t, data, frame);
      for (int r = 0; r < 3; ++r) {
        CHECK(T.p[r] == doctest::Approx(f.p(r)).epsilon(1e-12).scale(1.0));
        for (int k = 0; k < 3; ++k) CHECK(T.R(r, k) == doctest::Approx(f.M(r, k)).epsilon(1e-12).scale(1.0));
      }
      // KDL rows are (vx vy vz wx wy wz), ours (wx wy wz vx vy vz)
      Mat ours(6, nj), ours_dot(6, nj), kdl(6, nj), kdl_dot(6, nj);
      for (unsigned i = 0; i < nj; ++i) {
        ours.col(i) = J[0].col(kc.coordinate[i]);
        ours_dot.col(i) = J[1].col(kc.coordinate[i]);
        for (int r = 0; r < 6; ++r) {
          kdl((r + 3) % 6, i) = kJ(static_cast<unsigned>(r), i);
          kdl_dot((r + 3) % 6, i) = kJd(static_cast<unsigned>(r), i);
        }
      }
      CHECK(rel_error(ours, kdl) <= 1e-12);
      CHECK(rel_error(ours_dot, kdl_dot) <= 1e-11);
    }
  }
}
#endif
