// The explicit next-step IKs of the test program test_ik_static (static in the slack form, and the
// run-time path), compiled once here.
#include "ik_static_runs.hpp"

namespace predik_test {
template double static_vs_dynamic<false>(const ExplicitNextStep<>&, int, int&);
}  // namespace predik_test
