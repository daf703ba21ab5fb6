// The retargeting hot path does not touch the heap: the task reference read
// from the resampled motion, and a whole Newmark IK step on the shipped humanoid
// with it. (A dedicated program: EIGEN_RUNTIME_NO_MALLOC changes Eigen's inline
// functions, so it must not share a binary with files compiled without it; the
// retargeting run it starts from is in test_retarget_nomalloc_run.cpp, the IKs
// in test_retarget_nomalloc_{newmark,methods}.cpp, the solver in the library
// test_solvers.)
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

#include <doctest/doctest.h>

#include "../qp/test_solvers.hpp"

#include "predik/multibody/urdf.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/retarget_ik.hpp"
#include "predik/retarget/valve_demo.hpp"

using namespace predik;

namespace predik {
extern template class PredictiveIK<KinematicTree<double>, NewmarkBeta<double>, ActiveSetSolver<double>>;
}
namespace predik::test {
RetargetResult nomalloc_pre_roll_run(const KinematicTree<double>& robot, const ResampledMotion& targets,
                                     const RetargetOptions& o);
}

TEST_CASE("retarget hot path: the reference and a Newmark step do not allocate") {
  const KinematicTree<double> robot = load_urdf_file(std::string(PREDIK_SOURCE_DIR) + "/data/robots/hrp4_upper.urdf");
  ValveDemoOptions v;
  v.duration = 2.0;
  const ResampledMotion targets = resample(valve_demo(v), 0.005);
  RetargetOptions o;
  o.pre_roll = 0.5;
  const RetargetResult limits = test::nomalloc_pre_roll_run(robot, targets, o);
  const Eigen::VectorXd q0 = limits.q.row(0).transpose();

  detail::ResampledReference ref{&targets, 1, false};
  TaskReference<double> out;
  Eigen::internal::set_is_malloc_allowed(false);
  for (double t = -0.1; t < 2.2; t += 0.0049) ref(t, out);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(out.pose.p == targets.samples.back()[1].p);  // held at the end
  CHECK(out.velocity.isZero());

  auto ik = detail::make_retarget_ik(robot, targets, {0, 1}, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), o, false, false,
                                     limits, q0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.nv());
  ik.reset(targets.t.front(), q0, zero, zero);
  REQUIRE(ik.step().advanced);  // first step outside: warm-up of any lazily sized workspace
  int advanced = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 100; ++k) advanced += ik.step().advanced ? 1 : 0;
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(advanced == 100);
}
