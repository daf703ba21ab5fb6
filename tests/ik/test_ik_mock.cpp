// PredictiveIK through the IkModel concept: a mock analytic model gives the
// same steps as the equivalent SerialChain.
#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include "predik/ik/ik.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/trajectory.hpp"
#include "ik_test_chain.hpp"

using namespace predik;
using namespace predik_test;
using Planar2 = SerialChain<double, RevoluteZ, RevoluteZ>;

// A mock model (analytic 2-link planar arm) through the IkModel concept: the IK
// on it must match the IK on the equivalent SerialChain.
namespace mock {

struct Planar2Mock {
  using Scalar = double;
  static constexpr int NV = 2;
  using Vector = Eigen::Vector2d;
  struct Data {
    explicit Data(const Planar2Mock&) {}
    Eigen::Vector2d q, dq, ddq;
  };
  Eigen::Index nv() const { return 2; }
  int frame_index(const std::string& name) const {
    if (name != "tip") throw std::invalid_argument("unknown frame '" + name + "'");
    return 0;
  }
  Vector position_lower() const { return Vector::Constant(-INFINITY); }
  Vector position_upper() const { return Vector::Constant(INFINITY); }
  Vector velocity_limit() const { return Vector::Constant(0.7); }
  Vector acceleration_limit() const { return Vector::Constant(INFINITY); }
};

template <class A, class B, class C>
void forward_kinematics(const Planar2Mock&, Planar2Mock::Data& d, const A& q, const B& dq, const C& ddq) {
  d.q = q;
  d.dq = dq;
  d.ddq = ddq;
}

/// Tip of two unit links; J columns [0 0 1 | z x (p - p_j)] and their time derivatives, analytically.
template <int Order>
void frame_jacobians(const Planar2Mock&, const Planar2Mock::Data& d, int,
                     std::array<Eigen::Matrix<double, 6, 2>, Order + 1>& out) {
  const double t1 = d.q[0], t2 = d.q[0] + d.q[1];
  const double w1 = d.dq[0], w2 = d.dq[0] + d.dq[1];
  const double a1 = d.ddq[0], a2 = d.ddq[0] + d.ddq[1];
  // r_j = p_tip - p_j; for joint 1 both links, for joint 2 the second link only.
  // z x r = (-r_y, r_x). Link k contributes L (cos t_k, sin t_k).
  auto link = [](double t, double w, double a, int order) {
    Eigen::Vector2d c(std::cos(t), std::sin(t)), s(-std::sin(t), std::cos(t));
    if (order == 0) return c;
    if (order == 1) return Eigen::Vector2d(w * s);
    return Eigen::Vector2d(a * s - w * w * c);
  };
  for (int k = 0; k <= Order; ++k) {
    const Eigen::Vector2d r2 = link(t2, w2, a2, k), r1 = link(t1, w1, a1, k) + r2;
    out[std::size_t(k)].setZero();
    if (k == 0) out[0].row(2).setOnes();
    out[std::size_t(k)](3, 0) = -r1.y();
    out[std::size_t(k)](4, 0) = r1.x();
    out[std::size_t(k)](3, 1) = -r2.y();
    out[std::size_t(k)](4, 1) = r2.x();
  }
}

inline Transform<double> frame_placement(const Planar2Mock&, const Planar2Mock::Data& d, int) {
  Transform<double> T;
  const double t1 = d.q[0], t2 = d.q[0] + d.q[1];
  T.R = Eigen::AngleAxisd(t2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.p = Eigen::Vector3d(std::cos(t1) + std::cos(t2), std::sin(t1) + std::sin(t2), 0);
  return T;
}

}  // namespace mock

TEST_CASE("IkModel concept: a mock analytic model gives the same IK steps as the SerialChain") {
  static_assert(IkModel<mock::Planar2Mock>);
  static_assert(IkModel<Planar2>);
  Planar2::Placements pl;
  pl[0] = Transform<double>::Identity();
  pl[1] = Transform<double>::Identity();
  pl[1].p = Eigen::Vector3d(1, 0, 0);
  Planar2 chain(pl);
  Transform<double> tip = Transform<double>::Identity();
  tip.p = Eigen::Vector3d(1, 0, 0);
  chain.add_frame("tip", 1, tip);
  chain.set_velocity_limit(Eigen::Vector2d::Constant(0.7));
  const mock::Planar2Mock mock_model;
  const auto reference = [](const double& t, TaskReference<double>& out) {
    out.pose.p = Eigen::Vector3d(1.2 + 0.3 * std::cos(t), 0.8 + 0.3 * std::sin(t), 0);
    out.velocity.setZero();
    out.velocity.segment<2>(3) = Eigen::Vector2d(-0.3 * std::sin(t), 0.3 * std::cos(t));
  };
  Task<double> task("tip", TaskKind::position, reference, 10.0, 1000.0);
  task.axes = TaskAxes::linear("xy");
  using Param = CubicBSpline<5, 4>;
  PredictiveIK<Planar2, Param, Solver>::Settings s1;
  PredictiveIK<mock::Planar2Mock, Param, Solver>::Settings s2;
  s1.velocity_weight = s2.velocity_weight = Eigen::VectorXd::Constant(2, 1e-3);
  s1.acceleration_weight = s2.acceleration_weight = Eigen::VectorXd::Constant(2, 1e-4);
  PredictiveIK<Planar2, Param, Solver> a(chain, Param(0.01, 0.02), {task}, s1);
  PredictiveIK<mock::Planar2Mock, Param, Solver> b(mock_model, Param(0.01, 0.02), {task}, s2);
  const Eigen::Vector2d q0(0.3, 1.2);
  a.reset(0.0, q0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  b.reset(0.0, q0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  for (int k = 0; k < 200; ++k) {
    CAPTURE(k);
    REQUIRE(a.step().status == QpStatus::optimal);
    REQUIRE(b.step().status == QpStatus::optimal);
    REQUIRE((a.state().q - b.state().q).norm() < 1e-9);
    REQUIRE(a.state().dq.cwiseAbs().maxCoeff() <= 0.7 + 1e-7);
  }
  CHECK(a.task_error(0).segment<2>(3).norm() < 0.01);  // tracks the circle
}
