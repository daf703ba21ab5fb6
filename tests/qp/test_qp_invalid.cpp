// Seeded random QPs, second file: invalid input reported as such by both
// solvers, nonconvex H refused, float scalars and tiny problems (the KKT,
// SLSQP-agreement and warm-start families are in test_qp_random.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "predik/qp/active_set.hpp"
#include "predik/qp/nlopt_slsqp.hpp"
#include "qp_test_support.hpp"

using predik::ActiveSetSolver;
using predik::NloptSlsqpSolver;
using predik::QpProblem;
using predik::QpResult;
using predik::QpStatus;
using predik::test::QpKind;

TEST_CASE("invalid input is reported as invalid_input by both solvers") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto base = [inf] {
    QpProblem<double> p(3, 2);
    p.H = Eigen::MatrixXd::Identity(3, 3);
    p.g << 1, 2, 3;
    p.A << 1, 1, 1, 1, -1, 0;
    p.lA << -1, -inf;
    p.uA << 1, 2;
    p.lb.setConstant(-5);
    p.ub.setConstant(5);
    return p;
  };
  struct Case {
    const char* what;
    QpProblem<double> p;
  };
  std::vector<Case> cases;
  {
    auto p = base();
    p.H(1, 1) = nan;
    cases.push_back({"NaN in H", p});
  }
  {
    auto p = base();
    p.H(0, 2) = inf;
    p.H(2, 0) = inf;
    cases.push_back({"inf in H", p});
  }
  {
    auto p = base();
    p.g(0) = nan;
    cases.push_back({"NaN in g", p});
  }
  {
    auto p = base();
    p.g(2) = -inf;
    cases.push_back({"inf in g", p});
  }
  {
    auto p = base();
    p.A(1, 1) = nan;
    cases.push_back({"NaN in A", p});
  }
  {
    auto p = base();
    p.lb(1) = nan;
    cases.push_back({"NaN lower bound", p});
  }
  {
    auto p = base();
    p.ub(2) = nan;
    cases.push_back({"NaN upper bound", p});
  }
  {
    auto p = base();
    p.lA(0) = nan;
    cases.push_back({"NaN row bound", p});
  }
  {
    auto p = base();
    p.lb(0) = 2;
    p.ub(0) = 1;
    cases.push_back({"lb > ub", p});
  }
  {
    auto p = base();
    p.lA(0) = 2;
    p.uA(0) = 1;
    cases.push_back({"lA > uA", p});
  }
  {
    auto p = base();
    p.lb(1) = inf;
    p.ub(1) = inf;
    cases.push_back({"lb = +inf", p});
  }
  {
    auto p = base();
    p.H(0, 1) = 0.5;
    cases.push_back({"non-symmetric H", p});
  }
  {
    auto p = base();
    p.g.resize(2);
    cases.push_back({"g of wrong size", p});
  }
  {
    auto p = base();
    p.lb.resize(4);
    p.lb.setZero();
    cases.push_back({"lb of wrong size", p});
  }
  {
    auto p = base();
    p.A.resize(2, 2);
    p.A.setZero();
    cases.push_back({"A of wrong width", p});
  }
  {
    auto p = base();
    p.uA.resize(1);
    p.uA.setZero();
    cases.push_back({"uA of wrong size", p});
  }
  {
    auto p = base();
    p.H.resize(3, 2);
    p.H.setZero();
    cases.push_back({"H not square", p});
  }
  for (const auto& c : cases) {
    CAPTURE(c.what);
    ActiveSetSolver<double> as;
    NloptSlsqpSolver<double> sq;
    QpResult<double> ra, rs;
    CHECK(as.solve(c.p, ra) == QpStatus::invalid_input);
    CHECK(ra.status == QpStatus::invalid_input);
    CHECK(sq.solve(c.p, rs) == QpStatus::invalid_input);
  }
  // the base problem itself is fine (the cases above differ from it in one thing)
  ActiveSetSolver<double> as;
  QpResult<double> r;
  CHECK(as.solve(base(), r) == QpStatus::optimal);
  // a symmetric H up to round-off is accepted
  auto p = base();
  p.H(0, 1) = 1e-14;
  CHECK(as.solve(p, r) == QpStatus::optimal);
}

TEST_CASE("nonconvex H is reported, not solved") {
  QpProblem<double> p(2, 0);
  p.H << 1, 0, 0, -1;
  p.lb.setConstant(-1);
  p.ub.setConstant(1);
  ActiveSetSolver<double> as;
  QpResult<double> r;
  CHECK(as.solve(p, r) == QpStatus::unbounded_or_nonconvex);
}

TEST_CASE("float scalar and tiny problems") {
  QpProblem<float, 2, 1> p;
  p.H << 2, 0, 0, 2;
  p.g << -2, -4;
  p.A << 1, 1;
  p.uA << 1;
  ActiveSetSolver<float, 2, 1> s;
  s.settings().tolerance = 1e-6;
  QpResult<float, 2, 1> r;
  REQUIRE(s.solve(p, r) == QpStatus::optimal);
  // min (x-1)^2 + (y-2)^2 s.t. x + y <= 1  ->  (0, 1), multiplier 2
  CHECK(r.x(0) == doctest::Approx(0.0).epsilon(1e-5));
  CHECK(r.x(1) == doctest::Approx(1.0).epsilon(1e-5));
  CHECK(r.y_rows(0) == doctest::Approx(2.0).epsilon(1e-5));
  CHECK(r.active_rows(0) == predik::ActiveSide::upper);
  // n = 1, m = 0
  QpProblem<double> q(1, 0);
  q.H(0, 0) = 1;
  q.g(0) = -3;
  q.ub(0) = 2;
  ActiveSetSolver<double> s1;
  QpResult<double> r1;
  REQUIRE(s1.solve(q, r1) == QpStatus::optimal);
  CHECK(r1.x(0) == doctest::Approx(2.0));
  CHECK(r1.y_bounds(0) == doctest::Approx(1.0));
  CHECK(r1.active_bounds(0) == predik::ActiveSide::upper);
}
