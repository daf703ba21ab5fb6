// The static path of PredictiveIK: a compile-time chain, a compile-time task set and a parameterization
// of fixed horizon give a QP whose every size is a compile-time constant, solved by the fixed-size
// active-set solver. It must allocate nothing at all, from construction on (global operator new is
// counted here, for the whole program). The other files of this test program: the equality with the
// run-time path (test_ik_static_equal.cpp), the other task kinds (test_ik_static_tasks.cpp), and the two
// files that compile the IKs: test_ik_static_one_step.cpp (Newmark, Euler, explicit; also the errors) and
// test_ik_static_bspline.cpp. EIGEN_RUNTIME_NO_MALLOC is set for every file of the program (meson.build).
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "ik_static_common.hpp"

namespace {
std::atomic<long> g_allocations{0};
bool g_counting = false;
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace predik;
using namespace predik_test;

TEST_CASE("static path: no allocation at all, from construction on") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  const auto s = settings_for<NewmarkBeta<>>();
  const PoseSet set = tasks(PoseTask{.frame = "tool", .reference = c});
  const EliminatedPoseSet eliminated = eliminate_slack(set);
  auto run = [&](const auto& param, const auto& task_set) {
    g_allocations = 0;
    g_counting = true;
    Eigen::internal::set_is_malloc_allowed(false);
    const int optimal = run_static(chain, param, task_set, s);
    Eigen::internal::set_is_malloc_allowed(true);
    g_counting = false;
    CHECK(optimal == 200);
    CHECK(g_allocations.load() == 0);
  };
  run(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), set);
  run(CubicBSpline<5, 8>(0.005, 0.02), set);
  run(Euler<>(0.005), set);
  run(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0), eliminated);
  run(CubicBSpline<5, 8>(0.005, 0.02), eliminated);
  // the counter works: the run-time path allocates at construction
  g_allocations = 0;
  g_counting = true;
  construct_dynamic_newmark(chain, c, s);
  g_counting = false;
  CHECK(g_allocations.load() > 0);
}
