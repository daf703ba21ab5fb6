// Frame Jacobians and their time derivatives (orders 0..4) of SerialChain and
// KinematicTree: against Ceres Jets, central finite differences, the literal
// dense CMTM product (Eq. 30-35), closed forms, and each other.
#include <ceres/jet.h>
#include <doctest/doctest.h>

#include "kinematics_test_utils.hpp"

using namespace predik;
using namespace predik::test;
using Jet = ceres::Jet<double, 1>;

namespace {

template <class S>
using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;

/// {J, ..., J^{(K)}} at `frame` after forward_kinematics<K> with qd[0..K].
template <int K, class Model>
std::array<typename Model::Jacobian, K + 1> jacobians_at(const Model& model,
                                                         const std::vector<VecX<typename Model::Scalar>>& qd,
                                                         std::size_t frame) {
  typename Model::Data data(model);
  std::array<typename Model::Vector, K + 1> a;
  for (int i = 0; i <= K; ++i) a[static_cast<std::size_t>(i)] = qd[static_cast<std::size_t>(i)];
  forward_kinematics<K>(model, data, a);
  std::array<typename Model::Jacobian, K + 1> J;
  frame_jacobians<K>(model, data, frame, J);
  return J;
}

template <int... K, class F>
void for_orders(std::integer_sequence<int, K...>, F&& f) {
  (f(std::integral_constant<int, K>{}), ...);
}

/// Each J^{(k+1)} (analytic) equals the Jet derivative of the analytic J^{(k)}
/// along (q, dq, ...)(t); J equals the Jet derivative of the frame placement.
template <class Model>
void check_against_jets(const Model& model, const std::vector<Eigen::VectorXd>& qd, std::size_t frame) {
  const auto J = jacobians_at<4>(model, qd, frame);
  const auto model_jet = model.template cast<Jet>();
  for_orders(std::make_integer_sequence<int, 4>{}, [&](auto order) {
    constexpr int k = decltype(order)::value;
    std::vector<VecX<Jet>> qj(k + 1);
    for (int i = 0; i <= k; ++i) {
      qj[static_cast<std::size_t>(i)].resize(model.nv());
      // q_i + eps * q_{i+1}
      for (Eigen::Index c = 0; c < model.nv(); ++c) {
        Jet x(qd[static_cast<std::size_t>(i)][c]);
        x.v[0] = qd[static_cast<std::size_t>(i + 1)][c];
        qj[static_cast<std::size_t>(i)][c] = x;
      }
    }
    const auto Jj = jacobians_at<k>(model_jet, qj, frame);
    Eigen::MatrixXd value(6, model.nv()), deriv(6, model.nv());
    for (int r = 0; r < 6; ++r)
      for (Eigen::Index c = 0; c < model.nv(); ++c) {
        value(r, c) = Jj[k](r, c).a;
        deriv(r, c) = Jj[k](r, c).v[0];
      }
    CAPTURE(k);
    CHECK(rel_err(value, Eigen::MatrixXd(J[k])) <= 1e-12);
    CHECK(rel_err(deriv, Eigen::MatrixXd(J[k + 1])) <= 1e-10);
  });
  // J from the FK: dp/dq_i and (dR/dq_i) R^T = [omega_i]
  for (Eigen::Index i = 0; i < model.nv(); ++i) {
    VecX<Jet> q(model.nv());
    for (Eigen::Index c = 0; c < model.nv(); ++c) q[c] = Jet(qd[0][c]);
    q[i].v[0] = 1.0;
    typename decltype(model_jet)::Data data(model_jet);
    forward_kinematics(model_jet, data, q);
    const Transform<Jet>& T = frame_placement(model_jet, data, frame);
    Eigen::Matrix3d R, dR;
    Eigen::Vector3d dp;
    for (int a = 0; a < 3; ++a) {
      dp[a] = T.p[a].v[0];
      for (int b = 0; b < 3; ++b) {
        R(a, b) = T.R(a, b).a;
        dR(a, b) = T.R(a, b).v[0];
      }
    }
    Eigen::Matrix<double, 6, 1> col;
    col << unskew(Eigen::Matrix3d(dR * R.transpose())), dp;
    CAPTURE(i);
    CHECK(rel_err(col, Eigen::Matrix<double, 6, 1>(J[0].col(i))) <= 1e-12);
    CHECK((dR * R.transpose() + (dR * R.transpose()).transpose()).cwiseAbs().maxCoeff() <= 1e-12);
  }
}

/// J^{(k+1)} against central differences of J^{(k)} along the polynomial
/// trajectory q(t) = sum qd[i] t^i / i!.
template <class Model>
void check_against_finite_differences(const Model& model, const std::vector<Eigen::VectorXd>& qd, std::size_t frame) {
  const double h = 1e-4;
  const auto J = jacobians_at<4>(model, qd, frame);
  const auto Jp = jacobians_at<3>(model, shift_trajectory(qd, h), frame);
  const auto Jm = jacobians_at<3>(model, shift_trajectory(qd, -h), frame);
  for (int k = 0; k < 4; ++k) {
    CAPTURE(k);
    const Eigen::MatrixXd fd = (Jp[k] - Jm[k]) / (2 * h);
    CHECK(rel_err(fd, Eigen::MatrixXd(J[k + 1])) <= 1e-6);
  }
  // and the FK itself: frame velocity = J dq, acceleration = J ddq + Jdot dq
  typename Model::Data data(model);
  forward_kinematics(model, data, typename Model::Vector(qd[0]), typename Model::Vector(qd[1]),
                     typename Model::Vector(qd[2]));
  const FrameState<double>& f = frame_state(model, data, frame);
  CHECK(rel_err(f.velocity(), Eigen::Matrix<double, 6, 1>(J[0] * qd[1])) <= 1e-12);
  CHECK(rel_err(f.acceleration(), Eigen::Matrix<double, 6, 1>(J[0] * qd[2] + J[1] * qd[1])) <= 1e-12);
}

// A compile-time chain mixing every joint kind and axis.
using Mixed = SerialChain<double, RevoluteX, Revolute, PrismaticY, Fixed, RevoluteZ, Prismatic, RevoluteY, Revolute,
                          PrismaticZ, PrismaticX>;

Mixed random_mixed_chain(Rng& rng) {
  Mixed::Placements pl;
  for (auto& p : pl) p = random_transform(rng);
  Mixed::JointTuple joints;
  std::get<1>(joints).axis = random_unit(rng) * 1.7;   // normalized by the constructor
  std::get<5>(joints).axis = random_unit(rng);
  std::get<7>(joints).axis = random_unit(rng);
  Mixed chain(pl, joints);
  chain.add_frame("tip", Mixed::num_joints - 1, random_transform(rng));
  chain.add_frame("mid", 3, random_transform(rng));
  return chain;
}

enum class InputKind { zero, tiny, random };

std::vector<Eigen::VectorXd> inputs(Rng& rng, Eigen::Index nv, InputKind kind) {
  switch (kind) {
    case InputKind::zero: return std::vector<Eigen::VectorXd>(5, Eigen::VectorXd::Zero(nv));
    case InputKind::tiny: return random_derivatives(rng, nv, 5, 1e-7);
    default: return random_derivatives(rng, nv, 5, 1.0);
  }
}

}  // namespace

TEST_CASE("SerialChain (all joint kinds): J..J^(4) against Jets and finite differences at zero, tiny, random inputs") {
  Rng rng(20261213);
  for (int trial = 0; trial < 12; ++trial) {
    const Mixed chain = random_mixed_chain(rng);
    for (InputKind kind : {InputKind::zero, InputKind::tiny, InputKind::random}) {
      const auto qd = inputs(rng, chain.nv(), kind);
      for (const char* frame : {"tip", "mid", "link5", "base"}) {
        CAPTURE(trial);
        CAPTURE(static_cast<int>(kind));
        CAPTURE(frame);
        const std::size_t f = chain.frame_index(frame);
        check_against_jets(chain, qd, f);
        check_against_finite_differences(chain, qd, f);
      }
    }
  }
}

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

TEST_CASE("structured Jacobian derivatives == literal dense CMTM product (Eq. 30-35) to 1e-12") {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const KinematicTree<double> tree = random_tree(rng, 2 + trial % 11, trial % 2 == 0);
    const auto qd = random_derivatives(rng, tree.nv(), 5, 1.0);
    for (std::size_t f = 0; f < tree.links().size(); ++f) {
      CAPTURE(trial);
      CAPTURE(f);
      double defect2 = 1, defect4 = 1;
      const auto D2 = dense_cmtm_jacobians<2>(tree, qd, f, &defect2);
      const auto D4 = dense_cmtm_jacobians<4>(tree, qd, f, &defect4);
      const auto J = jacobians_at<4>(tree, qd, f);
      CHECK(defect2 <= 1e-12);   // Eq. 31 (corrected) is block Toeplitz
      CHECK(defect4 <= 1e-12);
      for (int k = 0; k <= 2; ++k) CHECK(rel_err(Eigen::MatrixXd(J[k]), D2[k]) <= 1e-12);
      for (int k = 0; k <= 4; ++k) {
        CAPTURE(k);
        CHECK(rel_err(Eigen::MatrixXd(J[k]), D4[k]) <= 1e-12);
      }
    }
  }
  // and a compile-time chain through its equivalent tree
  for (int trial = 0; trial < 6; ++trial) {
    const Mixed chain = random_mixed_chain(rng);
    const KinematicTree<double> tree = to_tree(chain);
    const auto qd = random_derivatives(rng, chain.nv(), 5, 1.0);
    for (const char* frame : {"tip", "mid", "link7"}) {
      CAPTURE(trial);
      CAPTURE(frame);
      const auto D = dense_cmtm_jacobians<3>(tree, qd, tree.frame_index(frame));
      const auto Jc = jacobians_at<3>(chain, qd, chain.frame_index(frame));
      const auto Jt = jacobians_at<3>(tree, qd, tree.frame_index(frame));
      for (int k = 0; k <= 3; ++k) {
        CAPTURE(k);
        CHECK(rel_err(Eigen::MatrixXd(Jc[k]), D[k]) <= 1e-12);
        CHECK(rel_err(Eigen::MatrixXd(Jc[k]), Eigen::MatrixXd(Jt[k])) <= 1e-13);
      }
      const Mixed::Data dummy(chain);
      (void)dummy;
    }
  }
}

TEST_CASE("mimic joints match the independent-coordinate model through the chain rule") {
  Rng rng(99);
  int mimics_seen = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const KinematicTree<double> tree = random_tree(rng, 4 + trial % 8, true);
    // the same tree with each mimic joint given its own coordinate
    KinematicTree<double> free_tree;
    for (const auto& l : tree.links()) free_tree.add_link(l.name);
    for (auto j : tree.joints()) {
      j.mimic.reset();
      free_tree.add_joint(j);
    }
    free_tree.finalize();
    // E: dq_free = E dq
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(free_tree.nv(), tree.nv());
    Eigen::VectorXd offset = Eigen::VectorXd::Zero(free_tree.nv());
    for (std::size_t j = 0; j < tree.joints().size(); ++j) {
      const auto& jt = tree.joints()[j];
      const int cf = free_tree.joints()[j].coordinate;
      if (cf < 0) continue;
      if (jt.mimic) {
        ++mimics_seen;
        E(cf, tree.joints()[jt.mimic->master].coordinate) = jt.mimic->multiplier;
        offset[cf] = jt.mimic->offset;
      } else {
        E(cf, jt.coordinate) = 1.0;
      }
    }
    const auto qd = random_derivatives(rng, tree.nv(), 4, 1.0);
    std::vector<Eigen::VectorXd> qf;
    for (const auto& v : qd) qf.push_back(E * v);
    qf[0] += offset;
    for (std::size_t f = 1; f < tree.links().size(); ++f) {
      CAPTURE(trial);
      CAPTURE(f);
      const auto J = jacobians_at<3>(tree, qd, f);
      const auto Jf = jacobians_at<3>(free_tree, qf, f);
      for (int k = 0; k <= 3; ++k) CHECK(rel_err(Eigen::MatrixXd(J[k]), Eigen::MatrixXd(Jf[k] * E)) <= 1e-12);
      KinematicTree<double>::Data d(tree), df(free_tree);
      forward_kinematics(tree, d, qd[0]);
      forward_kinematics(free_tree, df, qf[0]);
      CHECK(rel_err(frame_placement(tree, d, f).p, frame_placement(free_tree, df, f).p) <= 1e-13);
    }
  }
  CHECK(mimics_seen > 10);
}

TEST_CASE("planar 4R arm: FK, J and Jdot against the closed form; the errata's r0") {
  using Arm = SerialChain<double, RevoluteZ, RevoluteZ, RevoluteZ, RevoluteZ>;
  Arm::Placements pl;
  pl[0] = Transform<double>::Identity();
  for (int i = 1; i < 4; ++i) pl[static_cast<std::size_t>(i)] = Transform<double>::Translation({1, 0, 0});
  Arm arm(pl);
  const auto tip = arm.add_frame("tip", 3, Transform<double>::Translation({1, 0, 0}));
  Arm::Data data(arm);
  Rng rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector4d q, dq, ddq;
    if (trial == 0) {
      q = Eigen::Vector4d(20, -10, -70, 120) * (M_PI / 180);
    } else {
      for (int i = 0; i < 4; ++i) q[i] = uniform(rng, -3, 3);
    }
    for (int i = 0; i < 4; ++i) dq[i] = uniform(rng, -1, 1), ddq[i] = uniform(rng, -1, 1);
    forward_kinematics(arm, data, q, dq, ddq);
    std::array<Arm::Jacobian, 3> J;
    frame_jacobians<2>(arm, data, tip, J);
    // closed form: theta_i = q_1 + .. + q_i, p = sum (cos theta_i, sin theta_i)
    Eigen::Vector4d th, dth;
    double t = 0, dt = 0;
    for (int i = 0; i < 4; ++i) th[i] = (t += q[i]), dth[i] = (dt += dq[i]);
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    Eigen::Matrix<double, 2, 4> Jp = Eigen::Matrix<double, 2, 4>::Zero(), Jpdot = Jp;
    for (int i = 0; i < 4; ++i) {
      p += Eigen::Vector2d(std::cos(th[i]), std::sin(th[i]));
      for (int j = 0; j <= i; ++j) {
        Jp.col(j) += Eigen::Vector2d(-std::sin(th[i]), std::cos(th[i]));
        Jpdot.col(j) += dth[i] * Eigen::Vector2d(-std::cos(th[i]), -std::sin(th[i]));
      }
    }
    CAPTURE(trial);
    CHECK((frame_placement(arm, data, tip).p.head<2>() - p).norm() <= 1e-13);
    CHECK((J[0].block<2, 4>(3, 0) - Jp).norm() <= 1e-13);
    CHECK((J[1].block<2, 4>(3, 0) - Jpdot).norm() <= 1e-13);
    CHECK((J[0].row(2) - Eigen::RowVector4d::Ones()).norm() == 0.0);
    CHECK(J[1].row(2).norm() == 0.0);
    if (trial == 0) {
      CHECK(frame_placement(arm, data, tip).p.x() == doctest::Approx(2.9245).epsilon(1e-4));
      CHECK(frame_placement(arm, data, tip).p.y() == doctest::Approx(0.5157).epsilon(1e-3));
    }
  }
}

TEST_CASE("fixed joints: a chain with a fixed joint equals the chain with the placements merged") {
  Rng rng(8);
  using WithFixed = SerialChain<double, RevoluteZ, Fixed, Revolute, Fixed, PrismaticX>;
  using Merged = SerialChain<double, RevoluteZ, Revolute, PrismaticX>;
  for (int trial = 0; trial < 20; ++trial) {
    WithFixed::Placements p;
    for (auto& x : p) x = random_transform(rng);
    WithFixed::JointTuple jw;
    const Eigen::Vector3d axis = random_unit(rng);
    std::get<2>(jw).axis = axis;
    Merged::JointTuple jm;
    std::get<1>(jm).axis = axis;
    const WithFixed a(p, jw);
    const Merged b(Merged::Placements{p[0], p[1] * p[2], p[3] * p[4]}, jm);
    static_assert(WithFixed::NV == 3 && Merged::NV == 3);
    const auto qd = random_derivatives(rng, 3, 5, 1.0);
    const auto Ja = jacobians_at<4>(a, qd, a.frame_index("link5"));
    const auto Jb = jacobians_at<4>(b, qd, b.frame_index("link3"));
    CAPTURE(trial);
    for (int k = 0; k <= 4; ++k) CHECK(rel_err(Ja[k], Jb[k]) <= 1e-12);
    CHECK(a.joint_names() == std::vector<std::string>{"joint1", "joint3", "joint5"});
  }
}

TEST_CASE("prismatic-only chain: J = [0; z] constant, derivatives vanish") {
  using Cart = SerialChain<double, PrismaticX, PrismaticY, PrismaticZ>;
  Rng rng(3);
  const Eigen::Matrix3d R0 = random_rotation(rng);
  Cart cart(Cart::Placements{Transform<double>{R0, random_vector(rng)}, Transform<double>::Translation(random_vector(rng)),
                             Transform<double>::Translation(random_vector(rng))});
  const auto qd = random_derivatives(rng, 3, 5, 1.0);
  const auto J = jacobians_at<3>(cart, qd, cart.frame_index("link3"));
  CHECK(J[0].topRows<3>().norm() == 0.0);
  CHECK((J[0].bottomRows<3>() - R0).norm() <= 1e-15);
  for (int k = 1; k <= 3; ++k) CHECK(J[k].norm() == 0.0);
}

TEST_CASE("runtime-order front ends agree with the compile-time ones; misuse throws with a message") {
  Rng rng(12);
  const KinematicTree<double> tree = random_tree(rng, 8, true);
  const auto qd = random_derivatives(rng, tree.nv(), 4, 1.0);
  KinematicTree<double>::Data data(tree);
  forward_kinematics(tree, data, std::vector<Eigen::VectorXd>(qd.begin(), qd.begin() + 4));
  std::vector<KinematicTree<double>::Jacobian> Jv;
  frame_jacobians(tree, data, 7, 3, Jv);
  const auto J = jacobians_at<3>(tree, qd, 7);
  REQUIRE(Jv.size() == 4);
  for (int k = 0; k <= 3; ++k) CHECK(rel_err(Jv[static_cast<std::size_t>(k)], J[k]) == 0.0);
  CHECK_THROWS_WITH_AS(frame_jacobians(tree, data, 7, 4, Jv), doctest::Contains("order 4"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(frame_jacobians(tree, data, 7, 9, Jv), doctest::Contains("out of range"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(frame_jacobians(tree, data, 99, 1, Jv), doctest::Contains("99"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(forward_kinematics(tree, data, Eigen::VectorXd(tree.nv() + 1)), doctest::Contains("size"),
                       std::invalid_argument);
}
