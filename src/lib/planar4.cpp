// libpredik (for the tool, tests and benchmarks): the planar experiment's four IKs. One file: they
// share most of what they instantiate, and compile in about 1.2x the time of one alone.
#include "predik/experiments/planar4.hpp"

namespace predik {
template class PredictiveIK<planar4::Chain, Euler<double>, planar4::Solver>;
template class PredictiveIK<planar4::Chain, ExplicitNextStep<double>, planar4::Solver>;
template class PredictiveIK<planar4::Chain, NewmarkBeta<double>, planar4::Solver>;
template class PredictiveIK<planar4::Chain, CubicBSpline<5, 8, double>, planar4::Solver>;
}  // namespace predik
