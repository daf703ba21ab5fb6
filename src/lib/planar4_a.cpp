// libpredik (for the tool, tests and benchmarks): the planar experiment's IK, the
// standard and explicit methods (planar4_b.cpp: Newmark and B-splines).
#include "predik/experiments/planar4.hpp"

namespace predik {
template class PredictiveIK<planar4::Chain, Euler<double>, planar4::Solver>;
template class PredictiveIK<planar4::Chain, ExplicitNextStep<double>, planar4::Solver>;
}  // namespace predik
