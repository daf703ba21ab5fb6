// The kinematics' fast paths, each against the plain computation it replaces:
// the in-line sincos against libm, the rotation classifier and its signed
// column permutation against the 3x3 product, axis-aligned tree joints
// against the general Rodrigues path, anchored (collapsed) fixed joints and
// restricted forward kinematics (set_active_frames) against the full pass.
#include <bit>
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <cstdint>
#include <random>
#include <vector>

#include <ceres/jet.h>

#include "kinematics_test_utils.hpp"
#include "predik/multibody/multibody.hpp"
#include "predik/spatial/sincos.hpp"

using namespace predik;
using namespace predik::test;

namespace {

double sincos_error(double x) {
  double s = 0, c = 0;
  detail::sincos(x, s, c);
  return std::max(std::abs(s - std::sin(x)), std::abs(c - std::cos(x)));
}

template <int Order>
std::array<Eigen::MatrixXd, Order + 1> full_jacobians(const KinematicTree<double>& tree,
                                                      const std::vector<Eigen::VectorXd>& qd, std::size_t frame) {
  KinematicTree<double>::Data d(tree);
  forward_kinematics(tree, d, qd[0], qd[1], qd[2]);
  std::array<KinematicTree<double>::Jacobian, 3> J;
  frame_jacobians<2>(tree, d, frame, J);
  std::array<Eigen::MatrixXd, Order + 1> out;
  for (int k = 0; k <= Order; ++k) out[k] = J[k];
  return out;
}

}  // namespace

TEST_CASE("sincos: within 4e-16 of libm on a million seeded angles, libm beyond 1e5, NaN stays NaN") {
  std::mt19937_64 rng(2026);
  double worst = 0, worst_at = 0;
  for (double range : {1.0, 10.0, 1000.0, 1e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 250000; ++i) {
      const double x = u(rng);
      const double e = sincos_error(x);
      if (e > worst) {
        worst = e;
        worst_at = x;
      }
    }
  }
  CAPTURE(worst_at);
  CHECK(worst <= 4e-16);
  // quadrant boundaries, tiny and signed angles, the edge of the fast range
  const double h = 1.57079632679489661923;
  for (int k = -40; k <= 40; ++k)
    for (double d : {0.0, 1e-300, -1e-17, 1e-9, -1e-9, 0.7853981633974483, -0.7853981633974483}) {
      CAPTURE(k);
      CAPTURE(d);
      CHECK(sincos_error(k * h + d) <= 4e-16);
    }
  for (double x : {0.0, -0.0, 1e5, -1e5, std::nextafter(1e5, 2e5), 3e7, -1e300}) {
    CAPTURE(x);
    CHECK(sincos_error(x) <= 4e-16);
  }
  double s = 0, c = 0;
  detail::sincos(-0.0, s, c);
  CHECK(s == 0.0);  // (its sign is not kept: sin(-0) gives +0)
  CHECK(c == 1.0);
  for (double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    detail::sincos(x, s, c);
    CHECK(std::isnan(s));
    CHECK(std::isnan(c));
  }
}

TEST_CASE("sincos_block: the same bits as sincos lane by lane, out-of-range lanes through libm") {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (std::size_t n :
       {std::size_t(1), std::size_t(3), std::size_t(4), std::size_t(7), std::size_t(8), std::size_t(33)}) {
    CAPTURE(n);
    std::vector<double> x(n), s(n), c(n);
    for (auto& v : x) v = u(rng);
    if (n >= 7) {  // lanes the branch-free core cannot take, among ordinary ones
      x[1] = std::numeric_limits<double>::quiet_NaN();
      x[3] = 3e7;
      x[5] = -std::numeric_limits<double>::infinity();
    }
    detail::sincos_block(x.data(), s.data(), c.data(), n);
    for (std::size_t l = 0; l < n; ++l) {
      CAPTURE(x[l]);
      double sr = 0, cr = 0;
      detail::sincos(x[l], sr, cr);
      if (std::isnan(sr)) {
        CHECK(std::isnan(s[l]));
        CHECK(std::isnan(c[l]));
      } else {
        CHECK(std::bit_cast<std::uint64_t>(s[l]) == std::bit_cast<std::uint64_t>(sr));
        CHECK(std::bit_cast<std::uint64_t>(c[l]) == std::bit_cast<std::uint64_t>(cr));
      }
    }
  }
}

TEST_CASE("classify_rotation: every signed permutation, the identity, near misses and general rotations") {
  Rng rng(11);
  int perms = 0;
  const int p3[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : p3)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
      for (int j = 0; j < 3; ++j) R(p[j], j) = (signs >> j) & 1 ? -1.0 : 1.0;
      const auto pat = detail::classify_rotation(R);
      const bool identity = R == Eigen::Matrix3d::Identity();
      CHECK(pat.kind == (identity ? detail::RotationKind::identity : detail::RotationKind::signed_permutation));
      const Eigen::Matrix3d A = random_rotation(rng);
      Eigen::Matrix3d out;
      CHECK((detail::apply_rotation(A, R, pat, out) - A * R).cwiseAbs().maxCoeff() == 0.0);
      ++perms;
    }
  CHECK(perms == 48);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Matrix3d Q = quarter_turns(rng);  // entries of 6e-17 where 0 is meant
    const auto pat = detail::classify_rotation(Q);
    CHECK(pat.kind != detail::RotationKind::general);
    const Eigen::Matrix3d A = random_rotation(rng);
    Eigen::Matrix3d out;
    CHECK((detail::apply_rotation(A, Q, pat, out) - A * Q).cwiseAbs().maxCoeff() <= 1e-15);
  }
  // a rotation 1e-10 away from a quarter turn, and random ones, stay general
  Eigen::Matrix3d near = exp_so3(Eigen::Vector3d(1.57079632679489661923 + 1e-10, 0, 0));
  CHECK(detail::classify_rotation(near).kind == detail::RotationKind::general);
  for (int i = 0; i < 50; ++i)
    CHECK(detail::classify_rotation(random_rotation(rng)).kind == detail::RotationKind::general);
  // Jets: identity only when exact, never a permutation (derivative parts must flow)
  using Jet = ceres::Jet<double, 2>;
  Matrix3<Jet> Rj = Matrix3<Jet>::Identity();
  CHECK(detail::classify_rotation(Rj).kind == detail::RotationKind::identity);
  Rj << Jet(0), Jet(-1), Jet(0), Jet(1), Jet(0), Jet(0), Jet(0), Jet(0), Jet(1);
  CHECK(detail::classify_rotation(Rj).kind == detail::RotationKind::general);
}

TEST_CASE("axis-aligned tree joints (+-e_k) equal the general Rodrigues path") {
  Rng rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const KinematicTree<double> tree = random_tree(rng, 4 + trial % 9, trial % 2 == 1);
    // the Jet copy of the tree never takes the fast paths (aligned axes,
    // signed permutations): its values are the general computation
    using Jet = ceres::Jet<double, 1>;
    const KinematicTree<Jet> jt = tree.cast<Jet>();
    int aligned = 0;
    for (std::size_t j = 0; j < tree.joints().size(); ++j) {
      aligned += tree.aligned_axis_index(j) >= 0;
      CHECK(jt.aligned_axis_index(j) == -1);
    }
    const auto qd = random_derivatives(rng, tree.nv(), 3, 1.0);
    KinematicTree<double>::Data d(tree);
    KinematicTree<Jet>::Data dj(jt);
    std::array<KinematicTree<Jet>::Vector, 3> qj;
    for (int k = 0; k < 3; ++k) qj[k] = qd[k].cast<Jet>();
    forward_kinematics(tree, d, qd[0], qd[1], qd[2]);
    forward_kinematics<2>(jt, dj, qj);
    for (std::size_t f = 0; f < tree.links().size(); ++f) {
      CAPTURE(trial);
      CAPTURE(f);
      std::array<KinematicTree<double>::Jacobian, 3> J;
      std::array<KinematicTree<Jet>::Jacobian, 3> Jj;
      frame_jacobians<2>(tree, d, f, J);
      frame_jacobians<2>(jt, dj, f, Jj);
      for (int k = 0; k < 3; ++k) {
        Eigen::MatrixXd a(6, tree.nv());
        for (Eigen::Index r = 0; r < 6; ++r)
          for (Eigen::Index c = 0; c < tree.nv(); ++c) a(r, c) = Jj[k](r, c).a;
        CHECK(rel_err(Eigen::MatrixXd(J[k]), a) <= 1e-13);
      }
      const auto& T = frame_placement(tree, d, f);
      const auto& Tj = frame_placement(jt, dj, f);
      for (int r = 0; r < 3; ++r) {
        CHECK(std::abs(T.p[r] - Tj.p[r].a) <= 1e-13);
        for (int c = 0; c < 3; ++c) CHECK(std::abs(T.R(r, c) - Tj.R(r, c).a) <= 1e-13);
      }
    }
    if (trial == 0) CHECK(aligned > 0);
  }
}

TEST_CASE("set_active_frames: the requested frames as in the full pass, the others refused by name") {
  Rng rng(19);
  for (int trial = 0; trial < 40; ++trial) {
    const KinematicTree<double> tree = random_tree(rng, 5 + trial % 12, trial % 3 != 0);
    const auto qd = random_derivatives(rng, tree.nv(), 3, 1.0);
    const std::size_t nl = tree.links().size();
    std::vector<std::size_t> frames{std::uniform_int_distribution<std::size_t>(0, nl - 1)(rng)};
    if (trial % 2) frames.push_back(std::uniform_int_distribution<std::size_t>(0, nl - 1)(rng));
    KinematicTree<double>::Data d(tree);
    d.set_active_frames(tree, frames);
    forward_kinematics(tree, d, qd[0], qd[1], qd[2]);
    for (const std::size_t f : frames) {
      CAPTURE(trial);
      CAPTURE(f);
      CHECK(d.is_active(f));
      const auto full = full_jacobians<2>(tree, qd, f);
      std::array<KinematicTree<double>::Jacobian, 3> J;
      frame_jacobians<2>(tree, d, f, J);
      for (int k = 0; k < 3; ++k) CHECK((Eigen::MatrixXd(J[k]) - full[k]).cwiseAbs().maxCoeff() == 0.0);
    }
    // frames off the requested paths are refused, naming the frame
    for (std::size_t f = 0; f < nl; ++f) {
      if (d.is_active(f)) continue;
      const std::string quoted = "'" + tree.links()[f].name + "'";
      CHECK_THROWS_WITH_AS(frame_placement(tree, d, f), doctest::Contains(quoted.c_str()), std::invalid_argument);
      std::array<KinematicTree<double>::Jacobian, 1> J;
      CHECK_THROWS_AS(frame_jacobians<0>(tree, d, f, J), std::invalid_argument);
    }
    d.clear_active_frames();
    forward_kinematics(tree, d, qd[0], qd[1], qd[2]);
    for (std::size_t f = 0; f < nl; ++f) CHECK_NOTHROW(frame_placement(tree, d, f));
  }
  KinematicTree<double> t = random_tree(rng, 4, false);
  KinematicTree<double>::Data d(t);
  const std::size_t bad[1] = {99};
  CHECK_THROWS_WITH_AS(d.set_active_frames(t, bad), doctest::Contains("99"), std::invalid_argument);
}

TEST_CASE("chains of fixed joints collapse onto their moving anchor") {
  KinematicTree<double> t;
  for (const char* n : {"base", "a", "b", "c", "d", "e"}) t.add_link(n);
  auto add = [&](const char* name, JointType type, std::size_t p, std::size_t c, const Transform<double>& X) {
    TreeJoint<double> j;
    j.name = name;
    j.type = type;
    j.parent_link = p;
    j.child_link = c;
    j.placement = X;
    j.axis = Eigen::Vector3d::UnitZ();
    t.add_joint(j);
  };
  Rng rng(4);
  add("fix_root", JointType::fixed, 0, 1, random_transform(rng));  // base -> a rigid
  add("rev", JointType::revolute, 1, 2, random_transform(rng));    // a -> b moves
  add("fix1", JointType::fixed, 2, 3, random_transform(rng));      // b -> c -> d rigid
  add("fix2", JointType::fixed, 3, 4, random_transform(rng));
  add("pri", JointType::prismatic, 4, 5, random_transform(rng));  // d -> e moves
  t.finalize();
  CHECK(t.anchor(1) == 0);
  CHECK(t.anchor(2) == 2);
  CHECK(t.anchor(3) == 2);
  CHECK(t.anchor(4) == 2);
  CHECK(t.anchor(5) == 5);
  CHECK(t.moving_joints().size() == 2);
  CHECK(t.attached_links().size() == 3);
  // d's offset from b is the product of the two fixed placements
  const Transform<double> X = t.joints()[2].placement * t.joints()[3].placement;
  CHECK((t.anchor_offset(4).R - X.R).cwiseAbs().maxCoeff() <= 1e-15);
  CHECK((t.anchor_offset(4).p - X.p).cwiseAbs().maxCoeff() <= 1e-15);
  // and every frame agrees with the composition of the joint transforms
  KinematicTree<double>::Data d(t);
  Eigen::VectorXd q(2);
  q << 0.7, -0.3;
  forward_kinematics(t, d, q);
  Transform<double> T = t.joints()[0].placement;
  T = T * t.joints()[1].placement * Transform<double>{exp_so3(Eigen::Vector3d(0, 0, 0.7)), Eigen::Vector3d::Zero()};
  T = T * t.joints()[2].placement * t.joints()[3].placement * t.joints()[4].placement;
  const Transform<double>& e = frame_placement(t, d, 5);
  CHECK((e.R - T.R).cwiseAbs().maxCoeff() <= 1e-14);
  CHECK((e.p - (T.p + T.R.col(2) * -0.3)).cwiseAbs().maxCoeff() <= 1e-14);
}
