// No heap allocation in PredictiveIK::step() (kinematics, assembly, solve, advance)
// once constructed: Eigen's runtime malloc check is armed around the hot call.
#include <doctest/doctest.h>

#include "ik_test_chain.hpp"
#include "predik/experiments/planar4.hpp"
#include "predik/ik/ik.hpp"
#include "predik/trajectory/trajectory.hpp"

using namespace predik;

namespace {

template <class Model, class Param>
void run_without_malloc(const Model& model, Param param, Task<double> task, const Eigen::VectorXd& q0, bool eliminate) {
  using IK = PredictiveIK<Model, Param, ActiveSetSolver<double>>;
  typename IK::Settings s;
  s.eliminate_slack = eliminate;
  s.velocity_weight = Eigen::VectorXd::Constant(model.nv(), 1e-3);
  s.acceleration_weight = Eigen::VectorXd::Constant(model.nv(), 1e-4);
  s.velocity_limit = Eigen::VectorXd::Constant(model.nv(), 0.5);
  IK ik(model, std::move(param), {std::move(task)}, s);
  ik.reset(0.0, q0, Eigen::VectorXd::Zero(model.nv()), Eigen::VectorXd::Zero(model.nv()));
  int optimal = 0;
  for (int k = 0; k < 60; ++k) {
    Eigen::internal::set_is_malloc_allowed(false);
    const auto r = ik.step();
    Eigen::internal::set_is_malloc_allowed(true);
    optimal += r.status == QpStatus::optimal ? 1 : 0;
  }
  CHECK(optimal == 60);
  CHECK(ik.state().t > 0.0);
}

}  // namespace

TEST_CASE("PredictiveIK::step does not allocate (planar arm, Newmark and B-spline, both QP forms)") {
  const auto chain = planar4::make_chain();
  const Eigen::Vector2d r0 = planar4::tip_position(chain, planar4::initial_q());
  const planar4::Reference ref(r0);
  Task<double> task("tip", TaskKind::position, [ref](const double& t, TaskReference<double>& out) {
    out.pose.p << ref.position(t), 0.0;
    out.velocity.setZero();
    out.velocity.segment<2>(3) = ref.velocity(t);
  });
  task.axes = TaskAxes::linear("xy");
  const Eigen::VectorXd q0 = planar4::initial_q();
  for (bool eliminate : {false, true}) {
    CAPTURE(eliminate);
    run_without_malloc(chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), task, q0, eliminate);
    run_without_malloc(chain, CubicBSpline<5, 8>(0.005, 0.02), task, q0, eliminate);
    run_without_malloc(chain, Euler<>(0.005), task, q0, eliminate);
  }
}

TEST_CASE("PredictiveIK::step does not allocate (6-DoF chain, pose task)") {
  const auto chain = predik_test::make_chain6();
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(6, 0.2);
  {
    predik_test::Chain6::Data d(chain);
    forward_kinematics(chain, d, predik_test::Chain6::Vector::Constant(0.5));
    const Transform<double> target = frame_placement(chain, d, chain.frame_index("tool"));
    for (bool eliminate : {false, true}) {
      CAPTURE(eliminate);
      run_without_malloc(chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0),
                         Task<double>("tool", TaskKind::pose, predik_test::fixed_target(target)), q0, eliminate);
      run_without_malloc(chain, CubicBSpline<5, 8>(0.005, 0.02),
                         Task<double>("tool", TaskKind::pose, predik_test::fixed_target(target)), q0, eliminate);
    }
  }
}
