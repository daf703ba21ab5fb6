// Frame Jacobians and their time derivatives of SerialChain (all joint kinds):
// against Ceres Jets and central finite differences (the closed forms are in
// test_jacobians_chain_closed_form.cpp).
#include "jacobian_checks.hpp"

using namespace predik;
using namespace predik::test;

TEST_CASE("SerialChain (all joint kinds): J..J^(4) against Jets and finite differences at zero, tiny, random inputs") {
  Rng rng(20261213);
  for (int trial = 0; trial < 12; ++trial) {
    const Mixed chain = random_mixed_chain(rng);
    for (InputKind kind : {InputKind::zero, InputKind::tiny, InputKind::random}) {
      const auto qd = inputs(rng, chain.nv(), kind);
      for (const char* frame : {"tip", "mid", "link5", "base"}) {
        CAPTURE(trial);
        CAPTURE(static_cast<int>(kind));
        CAPTURE(frame);
        const std::size_t f = chain.frame_index(frame);
        check_against_jets(chain, qd, f);
        check_against_finite_differences(chain, qd, f);
      }
    }
  }
}
