// The control-loop path on URDF-loaded models does not allocate: with Data and
// the Jacobian arrays prepared at setup, forward_kinematics + frame_jacobians +
// frame_placement run with Eigen's heap allocation forbidden
// (EIGEN_RUNTIME_NO_MALLOC makes any Eigen allocation assert).
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

#include <doctest/doctest.h>

#include <array>
#include <string>

#include "predik/multibody/multibody.hpp"
#include "predik/multibody/urdf.hpp"

TEST_CASE("URDF robots: FK and J..J''' at a frame allocate nothing") {
  for (const char* file : {"panda.urdf", "ur5_robot.urdf", "kinova.urdf", "jvrc1.urdf"}) {
    CAPTURE(file);
    const auto t = predik::load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/" + file);
    predik::KinematicTree<double>::Data data(t);
    std::array<Eigen::VectorXd, 4> qd;
    for (int k = 0; k < 4; ++k) qd[k] = Eigen::VectorXd::LinSpaced(t.nv(), 0.1 * (k + 1), -0.2 * (k + 1));
    std::array<predik::KinematicTree<double>::Jacobian, 4> J;
    for (auto& m : J) m.setZero(6, t.nv());
    const std::size_t frame = t.links().size() - 1;
    double sum = 0;
    Eigen::internal::set_is_malloc_allowed(false);
    for (int rep = 0; rep < 3; ++rep) {
      predik::forward_kinematics<3>(t, data, qd);
      predik::frame_jacobians<3>(t, data, frame, J);
      sum += predik::frame_placement(t, data, frame).p.norm() + J[3].squaredNorm();
    }
    Eigen::internal::set_is_malloc_allowed(true);
    CHECK(std::isfinite(sum));
    CHECK(J[0].squaredNorm() > 0);
  }
}
