#pragma once
// Shared by the ik test TUs: a 6-DoF spatial chain with a tool frame, and helpers.
#include <Eigen/Geometry>
#include <random>
#include <stdexcept>
#include <string>

#include "ik_test_types.hpp"
#include "predik/ik/task.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/qp/active_set.hpp"

namespace predik_test {
using namespace predik;
using Solver = ActiveSetSolver<double>;

inline Chain6 make_chain6() {
  Chain6::Placements pl;
  const double offs[6][3] = {{0, 0, 0.3}, {0, 0, 0.1}, {0.4, 0, 0}, {0.05, 0, 0.35}, {0.3, 0, 0}, {0.1, 0.05, 0}};
  for (int i = 0; i < 6; ++i) {
    pl[std::size_t(i)] = Transform<double>::Identity();
    pl[std::size_t(i)].p = Eigen::Vector3d(offs[i][0], offs[i][1], offs[i][2]);
  }
  Chain6 c(pl);
  Transform<double> tool = Transform<double>::Identity();
  tool.p = Eigen::Vector3d(0.1, 0, 0.05);
  c.add_frame("tool", 5, tool);
  return c;
}

inline Eigen::Matrix3d random_rotation(std::mt19937& rng, double max_angle = 3.14159) {
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, max_angle);
  Eigen::Vector3d a(n(rng), n(rng), n(rng));
  return Eigen::AngleAxisd(u(rng), a.normalized()).toRotationMatrix();
}

/// A fixed target (zero reference velocity).
inline ReferenceFunction<double> fixed_target(const Transform<double>& target) {
  return [target](const double&, TaskReference<double>& out) {
    out.pose = target;
    out.velocity.setZero();
  };
}

template <class Model>
Transform<double> placement_at(const Model& model, const Eigen::VectorXd& q, const std::string& frame) {
  typename Model::Data d(model);
  forward_kinematics(model, d, typename Model::Vector(q));
  return frame_placement(model, d, model.frame_index(frame));
}

/// The message of the std::invalid_argument that f() throws, or "" when it throws none.
template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace predik_test
