// libFuzzer target: the URDF loader (predik's XML reader, validator, urdfdom,
// KinematicTree::finalize). A rejected description must be a UrdfError; an
// accepted one must give finite forward kinematics and Jacobians at q = 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  predik::KinematicTree<double> tree;
  try {
    tree = predik::load_urdf_string(xml, "fuzz.urdf");
  } catch (const predik::UrdfError&) {
    return 0;
  }
  if (tree.num_frames() == 0) std::abort();
  predik::KinematicTreeData<double> d(tree);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.nv());
  const Eigen::VectorXd dq = Eigen::VectorXd::Ones(tree.nv());
  predik::forward_kinematics<1>(tree, d, std::array<Eigen::VectorXd, 2>{q, dq});
  std::array<predik::KinematicTree<double>::Jacobian, 2> jac;
  for (auto& j : jac) j.setZero(6, tree.nv());
  for (std::size_t f = 0; f < tree.num_frames(); ++f) {
    const auto& X = predik::frame_placement(tree, d, f);
    if (!X.p.allFinite() || !X.R.allFinite()) std::abort();
    predik::frame_jacobians<1>(tree, d, f, jac);
    if (!jac[0].allFinite() || !jac[1].allFinite()) std::abort();
  }
  return 0;
}
