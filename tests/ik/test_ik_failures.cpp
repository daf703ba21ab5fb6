// PredictiveIK: a failed QP is a status (state not advanced, the QP dumped as
// predik qp JSON and read back).
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>

#include "predik/ik/ik.hpp"
#include "predik/io/qp_json.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/trajectory/trajectory.hpp"
#include "ik_test_chain.hpp"

using namespace predik;
using namespace predik_test;

TEST_CASE("a failed QP is a status: the state is not advanced, the QP can be written as predik qp JSON") {
  const Chain6 chain = make_chain6();
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.2);
  const Transform<double> target = placement_at(chain, Eigen::VectorXd::Constant(6, 0.5), "tool");
  // The joint velocity already exceeds the limit and the acceleration limit cannot bring it back in one step.
  const Eigen::VectorXd dq = Eigen::VectorXd::Constant(6, 0.6);
  auto check_failed = [&](auto& ik, const std::string& name, bool box_infeasible) {
    CAPTURE(name);
    ik.reset(0.0, q, dq, Eigen::VectorXd::Zero(6));
    const auto res = ik.step();
    CHECK(res.status != QpStatus::optimal);
    CHECK_FALSE(res.advanced);
    CHECK(ik.state().t == 0.0);
    CHECK((ik.state().q - q).norm() == 0.0);
    CHECK((ik.state().dq - dq).norm() == 0.0);
    CHECK(ik.state().ddq.allFinite());
    const std::string path = std::string("ik_failed_qp_") + name + ".json";
    write_qp_json(path, ik.problem());
    const auto& p = ik.problem();
    if (box_infeasible) {
      // lb > ub: the IK reports infeasible without calling the solver; read_qp_json rightly
      // refuses such a file (l > u), so check the raw JSON.
      std::ifstream in(path);
      const auto j = nlohmann::json::parse(in);
      CHECK(j.at("P").size() == std::size_t(p.num_variables()));
      CHECK(j.at("q").size() == std::size_t(p.num_variables()));
      CHECK(j.at("A").size() == j.at("l").size());
    } else {
      const QpJsonFile f = read_qp_json(path, false);
      CHECK(f.problem.num_variables() == p.num_variables());
      CHECK((f.problem.H - p.H).norm() == doctest::Approx(0.0));
      CHECK((f.problem.g - p.g).norm() == doctest::Approx(0.0));
      REQUIRE(f.problem.num_rows() >= p.num_rows());
      CHECK((f.problem.A.topRows(p.num_rows()) - p.A).norm() == doctest::Approx(0.0));
      CHECK((f.problem.lA.head(p.num_rows()) - p.lA).norm() == doctest::Approx(0.0));
    }
    std::remove(path.c_str());
    // A later step from a feasible state works again (no stale warm start).
    ik.reset(0.0, q, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
    CHECK(ik.step().status == QpStatus::optimal);
  };
  auto settings = [](auto& s) {
    s.velocity_limit = Eigen::VectorXd::Constant(6, 0.5);
    s.acceleration_limit = Eigen::VectorXd::Constant(6, 1.0);
    s.velocity_weight = Eigen::VectorXd::Constant(6, 1e-3);
    s.acceleration_weight = Eigen::VectorXd::Constant(6, 1e-4);
  };
  {
    using IK = PredictiveIK<Chain6, NewmarkBeta<>, Solver>;
    IK::Settings s;
    settings(s);
    IK ik(chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), {Task<double>("tool", TaskKind::pose, fixed_target(target))},
          s);
    check_failed(ik, "newmark", true);
  }
  {
    using IK = PredictiveIK<Chain6, CubicBSpline<5, 8>, Solver>;
    IK::Settings s;
    settings(s);
    IK ik(chain, CubicBSpline<5, 8>(0.005, 0.02), {Task<double>("tool", TaskKind::pose, fixed_target(target))}, s);
    check_failed(ik, "bspline", false);
  }
  {
    // A non-finite state is invalid input, never a NaN step.
    using IK = PredictiveIK<Chain6, NewmarkBeta<>, Solver>;
    IK ik(chain, NewmarkBeta<>(0.005, 0.5, 0.9), {Task<double>("tool", TaskKind::pose, fixed_target(target))});
    Eigen::VectorXd qn = q;
    qn[2] = std::nan("");
    ik.reset(0.0, qn, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
    const auto r = ik.step();
    CHECK(r.status == QpStatus::invalid_input);
    CHECK_FALSE(r.advanced);
  }
}
