// 02: a run-time kinematic tree (a torso with two arms and a two-finger gripper
// whose second finger mimics the first), built with the KinematicTree builder;
// Jacobian derivatives up to J-dddot at both hands, and a finite-difference
// check of J-ddot.
#include <cstdio>
#include <iostream>
#include <string>

#include "predik/multibody/multibody.hpp"
#include "predik/spatial/spatial.hpp"

namespace {

predik::TreeJoint<double> revolute(std::string name, std::size_t parent, std::size_t child, Eigen::Vector3d axis,
                                   Eigen::Vector3d offset) {
  predik::TreeJoint<double> j;
  j.name = std::move(name);
  j.type = predik::JointType::revolute;
  j.parent_link = parent;
  j.child_link = child;
  j.axis = axis;
  j.placement = predik::Transform<double>::Translation(offset);
  return j;
}

predik::KinematicTree<double> make_torso() {
  predik::KinematicTree<double> tree;
  const auto base = tree.add_link("base");
  const auto torso = tree.add_link("torso");
  tree.add_joint(revolute("waist", base, torso, {0, 0, 1}, {0, 0, 0.8}));
  for (const char* side : {"left", "right"}) {
    const double s = std::string(side) == "left" ? 1.0 : -1.0;
    const std::string p = side;
    const auto shoulder = tree.add_link(p + "_upper_arm");
    const auto elbow = tree.add_link(p + "_forearm");
    const auto wrist = tree.add_link(p + "_hand");
    tree.add_joint(revolute(p + "_shoulder", torso, shoulder, {0, 1, 0}, {0, s * 0.2, 0.4}));
    tree.add_joint(revolute(p + "_elbow", shoulder, elbow, {0, 1, 0}, {0.3, 0, 0}));
    tree.add_joint(revolute(p + "_wrist", elbow, wrist, {1, 0, 0}, {0.25, 0, 0}));
  }
  // gripper on the right hand: a prismatic finger and a mimic finger moving the other way
  const auto hand = tree.frame_index("right_hand");
  const auto f1 = tree.add_link("finger1");
  const auto f2 = tree.add_link("finger2");
  predik::TreeJoint<double> finger;
  finger.name = "finger1_joint";
  finger.type = predik::JointType::prismatic;
  finger.axis = {0, 1, 0};
  finger.parent_link = hand;
  finger.child_link = f1;
  finger.placement = predik::Transform<double>::Translation({0.05, 0, 0});
  finger.limits.lower = 0.0;
  finger.limits.upper = 0.04;
  const std::size_t master = tree.add_joint(finger);
  finger.name = "finger2_joint";
  finger.child_link = f2;
  finger.mimic = predik::MimicCoupling<double>{master, -1.0, 0.0};
  tree.add_joint(finger);
  tree.finalize();
  return tree;
}

}  // namespace

int main() {
  const predik::KinematicTree<double> tree = make_torso();
  predik::KinematicTree<double>::Data data(tree);  // sized once; the algorithms do not allocate
  std::cout << "coordinates (" << tree.nv() << "):";
  for (const auto& n : tree.joint_names()) std::cout << " " << n;
  std::cout << "\n";

  Eigen::VectorXd q(tree.nv()), dq(tree.nv()), ddq(tree.nv()), dddq(tree.nv());
  for (Eigen::Index i = 0; i < tree.nv(); ++i) {
    q[i] = 0.3 * std::sin(1.0 + i);
    dq[i] = 0.5 * std::cos(2.0 + i);
    ddq[i] = 0.2 * std::sin(3.0 * i);
    dddq[i] = 0.1 * std::cos(0.5 * i);
  }
  predik::forward_kinematics(tree, data, q, dq, ddq, dddq);  // three derivatives: Jacobians up to J-dddot

  const Eigen::IOFormat fmt(4, 0, "  ", "\n", "  [", "]");
  for (const char* frame : {"left_hand", "finger2"}) {
    const auto f = tree.frame_index(frame);
    std::array<predik::KinematicTree<double>::Jacobian, 4> J;
    predik::frame_jacobians<3>(tree, data, f, J);
    std::cout << "\n== " << frame << " at " << predik::frame_placement(tree, data, f).p.transpose() << "\n";
    const char* names[] = {"J", "J-dot", "J-ddot", "J-dddot"};
    for (int k = 0; k < 4; ++k) std::cout << names[k] << ":\n" << J[static_cast<std::size_t>(k)].format(fmt) << "\n";
  }

  // J-ddot of finger2 against a central difference of J-dot along q(t)
  const auto f = tree.frame_index("finger2");
  const double h = 1e-5;
  auto jdot_at = [&](double t) {
    predik::KinematicTree<double>::Data d(tree);
    const Eigen::VectorXd qt = q + t * dq + t * t / 2 * ddq + t * t * t / 6 * dddq;
    const Eigen::VectorXd dqt = dq + t * ddq + t * t / 2 * dddq;
    predik::forward_kinematics(tree, d, qt, dqt);
    std::array<predik::KinematicTree<double>::Jacobian, 2> J;
    predik::frame_jacobians<1>(tree, d, f, J);
    return Eigen::MatrixXd(J[1]);
  };
  std::array<predik::KinematicTree<double>::Jacobian, 3> J;
  predik::frame_jacobians<2>(tree, data, f, J);
  const double err = ((jdot_at(h) - jdot_at(-h)) / (2 * h) - J[2]).cwiseAbs().maxCoeff();
  std::printf("\nmax |J-ddot - central difference of J-dot| = %.2e\n", err);
  return err < 1e-6 ? 0 : 1;
}
