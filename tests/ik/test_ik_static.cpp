// The static path of PredictiveIK: a compile-time chain, a compile-time task set and a parameterization of
// fixed horizon give a QP whose every size is a compile-time constant, solved by the fixed-size active-set
// solver. It must allocate nothing at all, from construction on (every global operator new is counted, for
// the whole program: alloc_counter.cpp). The other files of this test program: the equality with the
// run-time path (test_ik_static_equal.cpp), the other task kinds (test_ik_static_tasks.cpp), and the two
// files that compile the IKs: test_ik_static_one_step.cpp (Newmark, Euler, explicit; also the errors) and
// test_ik_static_bspline.cpp. EIGEN_RUNTIME_NO_MALLOC is set for every file of the program (meson.build).
#include <doctest/doctest.h>

#include "alloc_counter.hpp"
#include "ik_static_common.hpp"

using namespace predik;
using namespace predik_test;

// The short form of the README, `PoseTask{.frame = ..., .reference = f}`, deduces the reference's type from a
// designated initializer (C++20's aggregate deduction: g++ 11, clang 17). The tests spell the type out, so
// that they also compile with clang 14 (the sanitizer pass); where the compiler deduces, the short form must
// give the same task types.
#if __cpp_deduction_guides >= 201907L
static_assert(
    std::is_same_v<decltype(PoseTask{.frame = "tool", .reference = std::declval<Circle>()}), PoseTask<Circle>>);
static_assert(std::is_same_v<decltype(PositionTask{.frame = "tool", .reference = std::declval<Circle>(), .weight = 1}),
                             PositionTask<Circle, axes::xyz>>);
static_assert(std::is_same_v<decltype(OrientationTask{.frame = "tool", .reference = std::declval<Circle>()}),
                             OrientationTask<Circle>>);
#endif

TEST_CASE("static path: no allocation at all, from construction on") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  const auto s = settings_for<NewmarkBeta<>>();
  const PoseSet set = tasks(PoseTask<Circle>{.frame = "tool", .reference = c});
  const EliminatedPoseSet eliminated = eliminate_slack(set);
  auto run = [&](const auto& param, const auto& task_set) {
    int optimal = 0;
    const long allocations = allocation_counter().during([&] {
      Eigen::internal::set_is_malloc_allowed(false);
      optimal = run_static(chain, param, task_set, s);
      Eigen::internal::set_is_malloc_allowed(true);
    });
    CHECK(optimal == 200);
    CHECK(allocations == 0);
  };
  run(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), set);
  run(CubicBSpline<5, 8>(0.005, 0.02), set);
  run(Euler<>(0.005), set);
  run(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), eliminated);
  run(CubicBSpline<5, 8>(0.005, 0.02), eliminated);
  // the counter works: the run-time path allocates at construction
  CHECK(allocation_counter().during([&] { construct_dynamic_newmark(chain, c, s); }) > 0);
}
