// The retargeting run that the allocation test of test_retarget_nomalloc.cpp
// starts from (its limits and first posture), in a file of its own. The IKs
// that retarget() needs are in test_retarget_nomalloc_methods.cpp (standard,
// B-spline) and test_retarget_nomalloc_newmark.cpp (Newmark, the one the test
// steps), the solver in the library test_solvers. Compiled with
// EIGEN_RUNTIME_NO_MALLOC, as every file of the program.
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

#include "../qp/test_solvers.hpp"
#include "predik/ik/predictive_ik.hpp"
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/trajectory/trajectory.hpp"

namespace predik {
extern template class PredictiveIK<KinematicTree<double>, Euler<double>, ActiveSetSolver<double>>;
extern template class PredictiveIK<KinematicTree<double>, NewmarkBeta<double>, ActiveSetSolver<double>>;
extern template class PredictiveIK<KinematicTree<double>, CubicBSpline<5, 8, double>, ActiveSetSolver<double>>;
}  // namespace predik

#include "predik/retarget/driver.hpp"

namespace predik::test {

RetargetResult nomalloc_pre_roll_run(const KinematicTree<double>& robot, const ResampledMotion& targets,
                                     const RetargetOptions& o) {
  return retarget(robot, targets, o);
}

}  // namespace predik::test
