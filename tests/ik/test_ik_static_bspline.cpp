// The B-spline IKs of the test program test_ik_static (static in both slack forms, and the run-time
// path), compiled once here.
#include "ik_static_runs.hpp"

namespace predik_test {
template int run_static(const Chain6&, const CubicBSpline<5, 8>&, const PoseSet&, const IkSettings<double, 6>&);
template int run_static(const Chain6&, const CubicBSpline<5, 8>&, const EliminatedPoseSet&,
                        const IkSettings<double, 6>&);
template double static_vs_dynamic<false>(const CubicBSpline<5, 8>&, int, int&);
template double static_vs_dynamic<true>(const CubicBSpline<5, 8>&, int, int&);
}  // namespace predik_test
