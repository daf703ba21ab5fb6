// qp_problem_defect (qp/validate.hpp) on seeded random convex and nonconvex
// problems and on each kind of defect; the QP JSON reader on hostile files
// (an overflowing number, a directory, a 100 KB value).
#include <doctest/doctest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "predik/io/qp_json.hpp"
#include "predik/qp/validate.hpp"

namespace {

predik::QpProblem<double> with_hessian(const Eigen::MatrixXd& H) {
  predik::QpProblem<double> p(H.rows(), 0);
  p.H = H;
  return p;
}

std::string json_error(const std::string& text) {
  try {
    (void)predik::parse_qp_json_text(text, "t.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("qp validate: random PSD Hessians (full rank and rank-deficient) pass, indefinite ones are named") {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 12;
    const int rank = trial % 3 == 0 ? std::max(1, n / 2) : n;
    Eigen::MatrixXd B(n, rank);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < rank; ++k) B(i, k) = normal(rng);
    const Eigen::MatrixXd H = B * B.transpose();
    CAPTURE(trial);
    CHECK(predik::qp_problem_defect(with_hessian(H)).empty());
    // a negative eigenvalue of -0.1 max|H| along a random direction
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = normal(rng);
    v.normalize();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
    Eigen::MatrixXd D = eig.eigenvalues().asDiagonal();
    D(0, 0) = -0.1 * std::max(1.0, H.cwiseAbs().maxCoeff());
    const Eigen::MatrixXd indefinite = eig.eigenvectors() * D * eig.eigenvectors().transpose();
    const Eigen::MatrixXd sym = 0.5 * (indefinite + indefinite.transpose());
    const std::string why = predik::qp_problem_defect(with_hessian(sym));
    CAPTURE(why);
    CHECK(why.find("not positive semi-definite") != std::string::npos);
  }
}

TEST_CASE("qp validate: each defect is named") {
  predik::QpProblem<double> p(2, 1);
  p.H.setIdentity();
  p.A << 1, 1;
  p.lA << -1;
  p.uA << 1;
  REQUIRE(predik::qp_problem_defect(p).empty());
  SUBCASE("not symmetric") {
    p.H(0, 1) = 1;
    p.H(1, 0) = 2;
    CHECK(predik::qp_problem_defect(p).find("H is not symmetric: H[0][1] = 1 but H[1][0] = 2") == 0);
  }
  SUBCASE("a saddle: P = diag(-1, 1)") {
    p.H(0, 0) = -1;
    CHECK(predik::qp_problem_defect(p).find("smallest eigenvalue is -1") != std::string::npos);
  }
  SUBCASE("l > u at a row") {
    p.lA << 2;
    CHECK(predik::qp_problem_defect(p).find("row 0: lA = 2 > uA = 1") == 0);
  }
  SUBCASE("lb > ub at a variable") {
    p.lb << 0, 3;
    p.ub << 1, 2;
    CHECK(predik::qp_problem_defect(p).find("variable 1: lb = 3 > ub = 2") == 0);
  }
  SUBCASE("NaN bound") {
    p.ub(0) = std::nan("");
    CHECK(predik::qp_problem_defect(p).find("variable 0: a bound is NaN") == 0);
  }
  SUBCASE("+inf lower bound") {
    p.lA(0) = std::numeric_limits<double>::infinity();
    p.uA(0) = std::numeric_limits<double>::infinity();
    CHECK(predik::qp_problem_defect(p).find("row 0: lA = inf is an empty bound") == 0);
  }
  SUBCASE("non-finite g and A") {
    p.g(1) = std::numeric_limits<double>::infinity();
    CHECK(predik::qp_problem_defect(p).find("g[1]") == 0);
    p.g(1) = 0;
    p.A(0, 1) = std::nan("");
    CHECK(predik::qp_problem_defect(p).find("A[0][1]") == 0);
  }
  SUBCASE("sizes") {
    p.g.resize(3);
    CHECK(predik::qp_problem_defect(p).find("inconsistent sizes") == 0);
  }
  SUBCASE("badly scaled but positive semi-definite: diag(1e19, 1e-19)") {
    p.H(0, 0) = 1e19;
    p.H(1, 1) = 1e-19;
    CHECK(predik::qp_problem_defect(p).empty());
  }
}

TEST_CASE("qp json: hostile files") {
  SUBCASE("a number that overflows a double names the key") {
    const std::string what =
        json_error(R"({"P": [[1, 0], [0, 1]], "q": [1, 2], "A": [[1, 1e999]], "l": [0], "u": [1]})");
    CAPTURE(what);
    CHECK(what.find("t.json: invalid JSON at A[0][1]: number overflow parsing '1e999'") == 0);
  }
  SUBCASE("a syntax error names the key") {
    const std::string what = json_error(R"({"P": [[1]], "q": [oops]})");
    CAPTURE(what);
    CHECK(what.find("t.json: invalid JSON at q[0]: ") == 0);
  }
  SUBCASE("a 100 KB value is cut in the message") {
    const std::string what = json_error(R"({"P": [[1]], "q": [")" + std::string(100000, 'x') + R"("]})");
    CAPTURE(what.substr(0, 200));
    CHECK(what.find("q[0]: expected a number") != std::string::npos);
    CHECK(what.find("characters)") != std::string::npos);
    CHECK(what.size() < 300);
  }
  SUBCASE("a directory") {
    try {
      (void)predik::read_qp_json(std::string(PREDIK_SOURCE_DIR) + "/tests");
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).find("is a directory") != std::string::npos);
    }
  }
}
