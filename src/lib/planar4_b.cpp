// libpredik (for the tool, tests and benchmarks): the planar experiment's IK, the
// Newmark and B-spline methods (planar4_a.cpp: standard and explicit).
#include "predik/experiments/planar4.hpp"

namespace predik {
template class PredictiveIK<planar4::Chain, NewmarkBeta<double>, planar4::Solver>;
template class PredictiveIK<planar4::Chain, CubicBSpline<5, 8, double>, planar4::Solver>;
}  // namespace predik
