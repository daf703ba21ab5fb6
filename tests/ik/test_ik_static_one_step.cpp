// The IKs of the one-step parameterizations (Newmark, Euler, explicit next step) of the test program
// test_ik_static, static in both slack forms and on the run-time path, compiled once here, and the errors
// of the static path, which take the Newmark type. One file for the three: their QPs have the same sizes,
// so that they share the fixed-size solver's instantiations (most of their compile time).
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "ik_static_runs.hpp"

using namespace predik;

namespace predik_test {
template int run_static(const Chain6&, const NewmarkBeta<>&, const PoseSet&, const IkSettings<double, 6>&);
template int run_static(const Chain6&, const NewmarkBeta<>&, const EliminatedPoseSet&, const IkSettings<double, 6>&);
template double static_vs_dynamic<false>(const NewmarkBeta<>&, int, int&);
template double static_vs_dynamic<true>(const NewmarkBeta<>&, int, int&);
template int run_static(const Chain6&, const Euler<>&, const PoseSet&, const IkSettings<double, 6>&);
template double static_vs_dynamic<false>(const Euler<>&, int, int&);
template double static_vs_dynamic<true>(const Euler<>&, int, int&);
template double static_vs_dynamic<false>(const ExplicitNextStep<>&, int, int&);

void construct_dynamic_newmark(const Chain6& chain, const Circle& c, const IkSettings<double, 6>& s) {
  PredictiveIK<Chain6, NewmarkBeta<>, ActiveSetSolver<double>> dyn(chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0),
                                                                   {Task<double>("tool", TaskKind::pose, c)}, s);
}
}  // namespace predik_test

using namespace predik_test;

TEST_CASE("static path: errors name the task and the setting") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  const NewmarkBeta<> nb(0.005, 0.5, 0.9);
  CHECK(invalid_argument_message([&] {
          PredictiveIK(chain, nb, tasks(PoseTask<Circle>{.frame = "nope", .reference = c}));
        }).find("nope") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          PredictiveIK(chain, nb, tasks(PoseTask<Circle>{.frame = "tool", .reference = c, .gain = -1}));
        }).find("task 0 (frame 'tool'): gain") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          PredictiveIK(chain, nb, tasks(PoseTask<Circle>{.frame = "tool", .reference = c}), {.velocity_weight = -1.0});
        }).find("velocity_weight") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          PredictiveIK(chain, nb, tasks(PoseTask<Circle>{.frame = "tool", .reference = c}), {.eliminate_slack = true});
        }).find("eliminate_slack(tasks(...))") != std::string::npos);
  CHECK(invalid_argument_message([&] {
          PredictiveIK(chain, nb, tasks(PoseTask<Circle>{.frame = "tool", .reference = c}),
                       {.jerk_limit = Eigen::VectorXd::Ones(4)});
        }).find("jerk_limit has 4 entries") != std::string::npos);
}
