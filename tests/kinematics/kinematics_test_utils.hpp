#pragma once
// Shared helpers for the kinematics tests: random models, polynomial
// trajectories, a chain-to-tree converter and the literal dense-CMTM oracle
// (Eq. 30-35 with the corrected Eq. 31, docs/corrections.md), which never touches the structured code.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "predik/cmtm/cmtm.hpp"
#include "predik/multibody/multibody.hpp"
#include "predik/spatial/spatial.hpp"

namespace predik::test {

using Rng = std::mt19937_64;

inline double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

inline Eigen::Vector3d random_vector(Rng& rng, double scale = 1.0) {
  return Eigen::Vector3d(uniform(rng, -scale, scale), uniform(rng, -scale, scale), uniform(rng, -scale, scale));
}

/// A random spatial vector (angular part, then linear part), each part as random_vector.
inline Eigen::Matrix<double, 6, 1> random_vec6(Rng& rng, double scale = 1.0) {
  Eigen::Matrix<double, 6, 1> v;
  v << random_vector(rng, scale), random_vector(rng, scale);
  return v;
}

inline Eigen::Vector3d random_unit(Rng& rng) {
  Eigen::Vector3d v;
  do v = random_vector(rng);
  while (v.norm() < 0.1);
  return v.normalized();
}

inline Eigen::Matrix3d random_rotation(Rng& rng) { return exp_so3(random_vector(rng, 3.0)); }

inline Transform<double> random_transform(Rng& rng, double scale = 0.6) {
  return Transform<double>{random_rotation(rng), random_vector(rng, scale)};
}

/// A random rotation by multiples of 90 degrees about x, y and z, as a URDF
/// rpy gives it (entries like 6e-17 where 0 is meant).
inline Eigen::Matrix3d quarter_turns(Rng& rng) {
  const double h = 1.57079632679489661923;
  const auto turns = [&] { return h * std::uniform_int_distribution<int>(-2, 2)(rng); };
  return exp_so3(Eigen::Vector3d(turns(), 0, 0)) * exp_so3(Eigen::Vector3d(0, turns(), 0)) *
         exp_so3(Eigen::Vector3d(0, 0, turns()));
}

/// Random tree with n links: random parents (several branches), mixed joint
/// types, axis-aligned (+-e_k) and general axes, non-unit axes, placements
/// rotated by multiples of 90 degrees, by nothing or at random, chains of
/// fixed joints, and (optionally) mimic joints. Joints are added in a random order to exercise the topological sort.
inline KinematicTree<double> random_tree(Rng& rng, int n_links, bool with_mimic) {
  KinematicTree<double> tree;
  for (int l = 0; l < n_links; ++l) tree.add_link("link" + std::to_string(l));
  std::vector<int> parent(static_cast<std::size_t>(n_links), -1);
  for (int l = 1; l < n_links; ++l)
    parent[static_cast<std::size_t>(l)] = std::uniform_int_distribution<int>(0, l - 1)(rng);
  std::vector<int> order;
  for (int l = 1; l < n_links; ++l) order.push_back(l);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<std::size_t> movable;  // joint indices that may serve as mimic masters
  for (int l : order) {
    TreeJoint<double> j;
    j.name = "j" + std::to_string(l);
    const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
    j.type = kind < 5 ? JointType::revolute : kind < 8 ? JointType::prismatic : JointType::fixed;
    // +-e_k axes (the structured fast path, also non-unit), and general axes
    const int ax = std::uniform_int_distribution<int>(0, 6)(rng);
    j.axis = ax < 3   ? Eigen::Vector3d::Unit(ax)
             : ax < 6 ? Eigen::Vector3d(-1.7 * Eigen::Vector3d::Unit(ax - 3))
                      : Eigen::Vector3d(random_unit(rng) * uniform(rng, 0.5, 2.0));
    j.parent_link = static_cast<std::size_t>(parent[static_cast<std::size_t>(l)]);
    j.child_link = static_cast<std::size_t>(l);
    j.placement = random_transform(rng);
    // rotations by multiples of 90 degrees (URDF rpy="1.5708 0 0": the signed
    // permutation fast path; exp_so3 leaves 6e-17 where 0 is meant) and the identity
    const int rot = std::uniform_int_distribution<int>(0, 5)(rng);
    if (rot < 2) {
      j.placement.R = quarter_turns(rng);
    } else if (rot == 2) {
      j.placement.R.setIdentity();
    }
    if (with_mimic && j.type != JointType::fixed && !movable.empty() && uniform(rng, 0, 1) < 0.3) {
      const std::size_t m = movable[std::uniform_int_distribution<std::size_t>(0, movable.size() - 1)(rng)];
      j.mimic = MimicCoupling<double>{m, uniform(rng, -2, 2), uniform(rng, -0.5, 0.5)};
    }
    const std::size_t index = tree.add_joint(j);
    if (j.type != JointType::fixed && !j.mimic) movable.push_back(index);
  }
  tree.finalize();
  return tree;
}

/// The same kinematics as a KinematicTree (links "base", "link1".., extra frames as fixed joints).
template <class Chain>
KinematicTree<double> to_tree(const Chain& chain) {
  KinematicTree<double> tree;
  for (std::size_t f = 0; f < chain.num_frames(); ++f) tree.add_link(chain.frame_name(f));
  std::size_t i = 0;
  const auto add = [&](const auto& joint) {
    using J = std::decay_t<decltype(joint)>;
    TreeJoint<double> t;
    t.name = "joint" + std::to_string(i + 1);
    t.type = J::type;
    if constexpr (requires { joint.axis; }) {
      t.axis = joint.axis;
    } else if constexpr (J::type != JointType::fixed) {
      t.axis = J::template local_axis<double>();
    }
    t.parent_link = i;
    t.child_link = i + 1;
    t.placement = chain.placements()[i];
    tree.add_joint(t);
    ++i;
  };
  std::apply([&](const auto&... j) { (add(j), ...); }, chain.joints());
  for (std::size_t f = Chain::num_joints + 1; f < chain.num_frames(); ++f) {
    TreeJoint<double> t;
    t.name = "fixed_" + chain.frame_name(f);
    t.type = JointType::fixed;
    t.parent_link = static_cast<std::size_t>(chain.frame_parent_joint(f)) + 1;
    t.child_link = f;
    t.placement = chain.frame_offset(f);
    tree.add_joint(t);
  }
  tree.finalize();
  return tree;
}

/// q(t) = sum_i qd[i] t^i / i!: returns {q(t), q'(t), ...} (same length as qd).
inline std::vector<Eigen::VectorXd> shift_trajectory(const std::vector<Eigen::VectorXd>& qd, double t) {
  std::vector<Eigen::VectorXd> out(qd.size());
  for (std::size_t m = 0; m < qd.size(); ++m) {
    out[m] = Eigen::VectorXd::Zero(qd[0].size());
    double c = 1.0;
    for (std::size_t i = m; i < qd.size(); ++i) {
      out[m] += c * qd[i];
      c *= t / static_cast<double>(i - m + 1);
    }
  }
  return out;
}

inline std::vector<Eigen::VectorXd> random_derivatives(Rng& rng, Eigen::Index nv, int count, double scale) {
  std::vector<Eigen::VectorXd> qd;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd v(nv);
    for (Eigen::Index i = 0; i < nv; ++i) v[i] = scale * uniform(rng, -1.5, 1.5);
    qd.push_back(v);
  }
  return qd;
}

/// max |a - b| / max(1, max |b|)
template <class A, class B>
double rel_err(const A& a, const B& b) {
  if (b.size() == 0)
    return a.size() == 0 ? 0.0 : std::numeric_limits<double>::infinity();  // a tree of fixed joints only
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

// ---- literal dense CMTM oracle --------------------------------------------

/// J, Jdot, ..., J^{(Order)} at link `frame` from 6(Order+1)-square CMTMs:
/// X_child = X_parent T(placement, 0) T(motion(q), v_rel) (Eq. 30, 33);
/// Jtilde_j = X_{n+}^{-1} X_j G_j (Eq. 32, 34, 35), whose block (k, 0) is
/// J_j^{(k)} / k! (the corrected Eq. 31). Also checks that Jtilde_j is block Toeplitz.
template <int Order>
std::array<Eigen::MatrixXd, Order + 1> dense_cmtm_jacobians(const KinematicTree<double>& tree,
                                                            const std::vector<Eigen::VectorXd>& qd, std::size_t frame,
                                                            double* toeplitz_defect = nullptr) {
  using C = Cmtm<double, Order>;
  using V6 = Eigen::Matrix<double, 6, 1>;
  const auto& joints = tree.joints();
  std::vector<C> X(tree.links().size());
  const typename C::BodyVelocities zero_v = [] {
    typename C::BodyVelocities v;
    for (auto& x : v) x.setZero();
    return v;
  }();
  auto joint_q = [&](std::size_t j, int k) {
    const auto& jt = joints[j];
    const int c = tree.driving_coordinate(j);
    if (c < 0) return 0.0;
    const double v = qd[static_cast<std::size_t>(k)][c];
    if (!jt.mimic) return v;
    return jt.mimic->multiplier * v + (k == 0 ? jt.mimic->offset : 0.0);
  };
  for (std::size_t j : tree.topological_order()) {
    const auto& jt = joints[j];
    C Xj = X[jt.parent_link] * C(jt.placement, zero_v);
    if (jt.type != JointType::fixed) {
      typename C::BodyVelocities v;
      for (int k = 0; k < Order; ++k) {
        v[static_cast<std::size_t>(k)].setZero();
        if (jt.type == JointType::revolute)
          v[static_cast<std::size_t>(k)].template head<3>() = jt.axis * joint_q(j, k + 1);
        else
          v[static_cast<std::size_t>(k)].template tail<3>() = jt.axis * joint_q(j, k + 1);
      }
      Transform<double> motion;
      if (jt.type == JointType::revolute)
        motion.R = rotation_about(jt.axis, joint_q(j, 0));
      else
        motion.p = jt.axis * joint_q(j, 0);
      Xj = Xj * C(motion, v);
    }
    X[jt.child_link] = Xj;
  }
  // p_n^{(k)} from the blocks of X_n: A^{(k)} = [[R^{(k)}, 0], [([p] R)^{(k)}, R^{(k)}]]
  const C& Xn = X[frame];
  std::array<Eigen::Matrix3d, Order + 1> Rk, pxRk;
  std::array<Eigen::Vector3d, Order + 1> pk;
  for (int k = 0; k <= Order; ++k) {
    const Eigen::Matrix<double, 6, 6> D = Xn.derivative(k);
    Rk[static_cast<std::size_t>(k)] = D.template topLeftCorner<3, 3>();
    pxRk[static_cast<std::size_t>(k)] = D.template bottomLeftCorner<3, 3>();
  }
  for (int k = 0; k <= Order; ++k) {
    Eigen::Matrix3d m = pxRk[static_cast<std::size_t>(k)];
    for (int i = 0; i < k; ++i)
      m -= double(detail::binomial(k, i)) * skew(pk[static_cast<std::size_t>(i)]) * Rk[static_cast<std::size_t>(k - i)];
    pk[static_cast<std::size_t>(k)] = unskew(m * Rk[0].transpose());
  }
  typename C::BodyVelocities vn;
  for (int k = 0; k < Order; ++k) {
    vn[static_cast<std::size_t>(k)].setZero();
    vn[static_cast<std::size_t>(k)].template tail<3>() = pk[static_cast<std::size_t>(k + 1)];
  }
  const C Xndag(Transform<double>::Translation(pk[0]), vn);  // frame n+: no rotation (docs/corrections.md, Eq. 32)
  const Eigen::MatrixXd Xndag_inv = Xndag.inverse().dense();

  std::array<Eigen::MatrixXd, Order + 1> J;
  for (auto& m : J) m = Eigen::MatrixXd::Zero(6, tree.nv());
  double defect = 0.0;
  for (int j = tree.links()[frame].parent_joint; j >= 0;
       j = tree.links()[joints[static_cast<std::size_t>(j)].parent_link].parent_joint) {
    const auto& jt = joints[static_cast<std::size_t>(j)];
    const int c = tree.driving_coordinate(static_cast<std::size_t>(j));
    if (c < 0) continue;
    V6 K = V6::Zero();
    if (jt.type == JointType::revolute)
      K.head<3>() = jt.axis;
    else
      K.tail<3>() = jt.axis;                                                // Eq. 29
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(6 * (Order + 1), Order + 1);  // Eq. 35
    for (int k = 0; k <= Order; ++k) G.block(6 * k, k, 6, 1) = K;
    const Eigen::MatrixXd Jt = Xndag_inv * X[jt.child_link].dense() * G;  // Eq. 32
    const double factor = jt.mimic ? jt.mimic->multiplier : 1.0;
    for (int k = 0; k <= Order; ++k)
      J[static_cast<std::size_t>(k)].col(c) += factor * double(detail::factorial(k)) * Jt.block(6 * k, 0, 6, 1);
    for (int r = 0; r <= Order; ++r)
      for (int cc = 0; cc <= Order; ++cc) {
        const Eigen::MatrixXd expect =
            r >= cc ? Eigen::MatrixXd(Jt.block(6 * (r - cc), 0, 6, 1)) : Eigen::MatrixXd::Zero(6, 1);
        defect = std::max(defect, (Jt.block(6 * r, cc, 6, 1) - expect).cwiseAbs().maxCoeff());
      }
  }
  if (toeplitz_defect) *toeplitz_defect = defect;
  return J;
}

}  // namespace predik::test
