#pragma once
// The run-time path's IK types on the test chain that several test files use, compiled once for all
// of them in the library ik_test_types (ik_types_*.cpp, tests/ik/meson.build), with Eigen's malloc
// check as every file of tests/ik (see ../qp/test_solvers.hpp).
#include "../qp/test_solvers.hpp"
#include "predik/ik/predictive_ik.hpp"
#include "predik/multibody/serial_chain.hpp"
#include "predik/trajectory/trajectory.hpp"

namespace predik_test {
using Chain6 = predik::SerialChain<double, predik::RevoluteZ, predik::RevoluteY, predik::RevoluteY, predik::RevoluteX,
                                   predik::RevoluteY, predik::RevoluteX>;
}  // namespace predik_test

namespace predik {
extern template class PredictiveIK<predik_test::Chain6, Euler<double>, ActiveSetSolver<double>>;
extern template class PredictiveIK<predik_test::Chain6, ExplicitNextStep<double>, ActiveSetSolver<double>>;
extern template class PredictiveIK<predik_test::Chain6, NewmarkBeta<double>, ActiveSetSolver<double>>;
extern template class PredictiveIK<predik_test::Chain6, CubicBSpline<5, 8, double>, ActiveSetSolver<double>>;
}  // namespace predik
