// 01: forward kinematics of a compile-time 7-DoF chain (Franka Panda), then the
// flange Jacobian J and its time derivatives J-dot, J-ddot (Eq. 24-25, 32).
#include <cstdio>
#include <iostream>

#include "panda_chain.hpp"

int main() {
  using examples::Panda;
  const Panda panda = examples::make_panda();
  Panda::Data data(panda);  // preallocated workspace, fixed size
  const auto flange = panda.frame_index("flange");

  Panda::Vector q, dq, ddq;
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // the usual "ready" posture
  dq << 0.1, -0.2, 0.3, 0.1, -0.1, 0.2, 0.5;
  ddq << 0.5, 0.1, -0.2, 0.3, 0.0, -0.4, 0.2;

  // placements, world velocities and accelerations of every frame
  predik::forward_kinematics(panda, data, q, dq, ddq);
  const predik::Transform<double>& world_T_flange = predik::frame_placement(panda, data, flange);

  // out[k] = d^k J / dt^k, 6 x 7, rows (wx wy wz vx vy vz), world-aligned at the flange
  std::array<Panda::Jacobian, 3> J;
  predik::frame_jacobians<2>(panda, data, flange, J);

  const Eigen::IOFormat fmt(5, 0, "  ", "\n", "  [", "]");
  std::cout << "flange position (m): " << world_T_flange.p.transpose().format(Eigen::IOFormat(5)) << "\n";
  std::cout << "flange rotation:\n" << world_T_flange.R.format(fmt) << "\n";
  std::cout << "flange twist [w; v] = J dq: " << (J[0] * dq).transpose().format(Eigen::IOFormat(5)) << "\n";
  std::cout << "J:\n"
            << J[0].format(fmt) << "\nJ-dot:\n"
            << J[1].format(fmt) << "\nJ-ddot:\n"
            << J[2].format(fmt) << "\n";

  // a consistency check any reader can run: the frame acceleration from the FK
  // equals J ddq + J-dot dq
  const auto& motion = predik::frame_state(panda, data, flange);
  const double err = (motion.acceleration() - (J[0] * ddq + J[1] * dq)).norm();
  std::printf("|a_fk - (J ddq + Jdot dq)| = %.2e\n", err);
  return err < 1e-12 ? 0 : 1;
}
