// The QP binding: predik.solve_qp (the active-set solver or NLopt's SLSQP on a dense QP).
#include <cmath>
#include <limits>
#include <string>

#include "common.hpp"
#include "predik/qp/active_set.hpp"
#include "predik/qp/validate.hpp"

#if defined(PREDIK_HAS_NLOPT) && PREDIK_HAS_NLOPT
#include "predik/qp/nlopt_slsqp.hpp"
#endif

namespace predik::python {

namespace {

/// |value| >= 1e20 is an infinite bound (as in the QP JSON format).
Eigen::VectorXd bound_vector(py::handle obj, const char* name, Eigen::Index n, double fill, const std::string& what) {
  if (obj.is_none()) return Eigen::VectorXd::Constant(n, fill);
  const ArrayIn a(obj, name);
  Eigen::VectorXd v = a.vector(n, what);
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::abs(v[i]) >= 1e20) v[i] = v[i] > 0 ? inf : -inf;
  return v;
}

template <class Solver>
py::dict run_qp(Solver& solver, const QpProblem<double>& p, int max_iterations, double tolerance, double r) {
  solver.settings().max_iterations = max_iterations;
  solver.settings().tolerance = tolerance;
  QpResult<double> result;
  QpStatus status;
  {
    py::gil_scoped_release release;
    status = solver.solve(p, result);
  }
  py::dict out;
  out["status"] = std::string(to_string(status));
  out["x"] = Eigen::VectorXd(result.x);
  out["objective"] = result.objective + r;
  out["iterations"] = result.iterations;
  out["y_bounds"] = Eigen::VectorXd(result.y_bounds);
  out["y_rows"] = Eigen::VectorXd(result.y_rows);
  return out;
}

py::dict solve_qp(py::handle P, py::handle q, py::handle A, py::handle l, py::handle u, py::handle lb, py::handle ub,
                  double r, const std::string& solver, int max_iterations, double tolerance, bool check) {
  const ArrayIn Pa(P, "P");
  if (Pa.ndim() != 2 || Pa.rows() != Pa.cols())
    throw BadValue("P: expected a square 2-D array (n x n), got shape " + Pa.shape());
  const Eigen::Index n = Pa.rows();
  const std::string by_n = "P is " + std::to_string(n) + " x " + std::to_string(n);
  QpProblem<double> p;
  Eigen::Index m = 0;
  std::optional<ArrayIn> Aa;
  if (!A.is_none()) {
    Aa.emplace(A, "A");
    if (Aa->ndim() != 2) throw BadValue("A: expected a 2-D array (m x n), got shape " + Aa->shape());
    m = Aa->rows();
    if (Aa->cols() != n && m > 0) throw BadValue("A has " + std::to_string(Aa->cols()) + " columns, " + by_n);
  } else if (!l.is_none() || !u.is_none()) {
    throw BadValue(std::string(l.is_none() ? "u" : "l") + " given without A");
  }
  p.resize(n, m);
  p.H = Pa.matrix();
  p.g = ArrayIn(q, "q").vector(n, by_n);
  if (Aa && m > 0) p.A = Aa->matrix();
  const std::string by_m = "A has " + std::to_string(m) + " rows";
  const double inf = std::numeric_limits<double>::infinity();
  p.lA = bound_vector(l, "l", m, -inf, by_m);
  p.uA = bound_vector(u, "u", m, inf, by_m);
  p.lb = bound_vector(lb, "lb", n, -inf, by_n);
  p.ub = bound_vector(ub, "ub", n, inf, by_n);
  if (check) {
    // first the checks of the QP JSON reader, in its words (the names are those of the arguments) ...
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index k = 0; k < n; ++k)
        if (!std::isfinite(p.H(i, k)))
          throw BadValue("P[" + std::to_string(i) + "][" + std::to_string(k) + "]: not finite");
      if (!std::isfinite(p.g[i])) throw BadValue("q[" + std::to_string(i) + "]: not finite");
    }
    for (Eigen::Index r = 0; r < m; ++r) {
      for (Eigen::Index k = 0; k < n; ++k)
        if (!std::isfinite(p.A(r, k)))
          throw BadValue("A[" + std::to_string(r) + "][" + std::to_string(k) + "]: not finite");
      const double lo = p.lA[r], hi = p.uA[r];
      if (lo == inf) throw BadValue("l[" + std::to_string(r) + "]: +infinity as a lower bound");
      if (hi == -inf) throw BadValue("u[" + std::to_string(r) + "]: -infinity as an upper bound");
      if (lo > hi)
        throw BadValue("row " + std::to_string(r) + ": l = " + std::to_string(lo) + " > u = " + std::to_string(hi));
    }
    // ... then those of `predik qp` (qp_problem_defect: NaN bounds, lb <= ub, symmetry, convexity)
    const std::string defect = qp_problem_defect(p);
    if (!defect.empty()) throw BadValue("invalid problem: " + defect);
  }
  if (max_iterations < 0) throw BadValue("max_iterations " + std::to_string(max_iterations) + ": must be >= 0");
  if (!(tolerance > 0)) throw BadValue("tolerance: must be positive");
  const long long automatic = 1000 + 10 * (static_cast<long long>(n) + m);
  const int iterations =
      max_iterations > 0 ? max_iterations : static_cast<int>(std::min<long long>(automatic, 1 << 30));
  py::dict out;
  if (solver == "active-set") {
    ActiveSetSolver<double> s(n, m);
    out = run_qp(s, p, iterations, tolerance, r);
  } else if (solver == "slsqp") {
#if defined(PREDIK_HAS_NLOPT) && PREDIK_HAS_NLOPT
    NloptSlsqpSolver<double> s;
    out = run_qp(s, p, iterations, tolerance, r);
#else
    throw BadValue("solver 'slsqp': this predik was built without NLopt");
#endif
  } else {
    throw BadValue("unknown solver '" + solver + "' (expected active-set or slsqp)");
  }
  out["solver"] = solver;
  return out;
}

}  // namespace

void bind_qp(py::module_& m) {
  m.def("solve_qp", &solve_qp, py::arg("P"), py::arg("q"), py::arg("A") = py::none(), py::arg("l") = py::none(),
        py::arg("u") = py::none(), py::arg("lb") = py::none(), py::arg("ub") = py::none(), py::arg("r") = 0.0,
        py::arg("solver") = "active-set", py::arg("max_iterations") = 0, py::arg("tolerance") = 1e-9,
        py::arg("check") = true,
        "minimize 1/2 x'Px + q'x + r s.t. l <= Ax <= u, lb <= x <= ub: {'status', 'x', 'objective', 'iterations', "
        "'y_bounds', 'y_rows', 'solver'}.");
}

}  // namespace predik::python
