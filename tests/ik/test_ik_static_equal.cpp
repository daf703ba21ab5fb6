// The static path of PredictiveIK gives the same steps as the run-time path on
// the same problem, for every parameterization and both slack forms (the runs:
// ik_static_runs.hpp, compiled in test_ik_static_one_step.cpp and test_ik_static_bspline.cpp).
#include <doctest/doctest.h>

#include "ik_static_common.hpp"

using namespace predik;
using namespace predik_test;

TEST_CASE("static path: the same steps as the run-time path (all four parameterizations)") {
  int engaged = 0;
  // q, dq and dt ddq after one step from the same state agree to 1e-12 on every step
  CHECK(static_vs_dynamic<false>(Euler<>(0.005), 300, engaged) < 1e-12);
  CHECK(static_vs_dynamic<false>(ExplicitNextStep<>(0.005), 300, engaged) < 1e-12);
  CHECK(static_vs_dynamic<false>(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), 300, engaged) < 1e-12);
  CHECK(engaged > 0);  // the velocity limit was active on some steps
  CHECK(static_vs_dynamic<false>(CubicBSpline<5, 8>(0.005, 0.02), 300, engaged) < 1e-12);
  // the slack-eliminated form (a box-only QP for the one-step maps)
  CHECK(static_vs_dynamic<true>(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), 300, engaged) < 1e-12);
  CHECK(engaged > 0);
  CHECK(static_vs_dynamic<true>(Euler<>(0.005), 300, engaged) < 1e-12);
  CHECK(static_vs_dynamic<true>(CubicBSpline<5, 8>(0.005, 0.02), 300, engaged) < 1e-12);
}
