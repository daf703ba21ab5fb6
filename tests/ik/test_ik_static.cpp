// The static path of PredictiveIK (the equality with the run-time path is in
// test_ik_static_equal.cpp): a compile-time chain, a compile-time task set
// and a parameterization of fixed horizon give a QP whose every size is a
// compile-time constant, solved by the fixed-size active-set solver. It must
// give the same steps as the run-time path on the same problem, and allocate
// nothing at all, from construction on (global operator new is counted here).
#define EIGEN_RUNTIME_NO_MALLOC
#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "ik_static_common.hpp"
#include "predik/ik/ik.hpp"
#include "predik/trajectory/trajectory.hpp"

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
  auto set = tasks(PoseTask{.frame = "tool", .reference = c});
  const Eigen::Matrix<double, 6, 1> q0 = Eigen::Matrix<double, 6, 1>::Constant(0.2);
  bool set_eliminated = false;
  const auto eliminated = eliminate_slack(set);
  auto steps_of = [&](auto& ik) {
    ik.reset(0.0, q0);
    int optimal = 0;
    for (int k = 0; k < 200; ++k) optimal += ik.step().advanced ? 1 : 0;
    return optimal;
  };
  auto run = [&](auto param) {
    g_allocations = 0;
    g_counting = true;
    Eigen::internal::set_is_malloc_allowed(false);
    int optimal = 0;
    if (set_eliminated) {
      PredictiveIK ik(chain, param, eliminated, s);
      static_assert(decltype(ik)::kStatic && decltype(ik)::kEliminate);
      optimal = steps_of(ik);
    } else {
      PredictiveIK ik(chain, param, set, s);
      optimal = steps_of(ik);
    }
    Eigen::internal::set_is_malloc_allowed(true);
    g_counting = false;
    CHECK(optimal == 200);
    CHECK(g_allocations.load() == 0);
  };
  run(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0));
  run(CubicBSpline<5, 8>(0.005, 0.02));
  run(Euler<>(0.005));
  set_eliminated = true;
  run(NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0));
  run(CubicBSpline<5, 8>(0.005, 0.02));
  // the counter works: the run-time path allocates at construction
  g_allocations = 0;
  g_counting = true;
  {
    PredictiveIK<Chain6, NewmarkBeta<>, ActiveSetSolver<double>> dyn(chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0),
                                                                     {Task<double>("tool", TaskKind::pose, c)}, s);
  }
  g_counting = false;
  CHECK(g_allocations.load() > 0);
}

TEST_CASE("static path: position on chosen axes, orientation and posture tasks") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  PredictiveIK ik(
      chain, NewmarkBeta<>(0.005, 0.5, 11.0 / 12.0),
      tasks(PositionTask<Circle, axes::xz>{.frame = "tool", .reference = c},
            OrientationTask<Circle>{.frame = "tool", .reference = c, .gain = 5},
            PostureTask<Eigen::Matrix<double, 6, 1>>{.target = Eigen::Matrix<double, 6, 1>::Zero(), .weight = 1e-4}),
      {.velocity_weight = 1e-3});
  static_assert(decltype(ik)::M == 2 + 3 + 6);
  ik.reset(0.0, Eigen::Matrix<double, 6, 1>::Constant(0.2));
  for (int k = 0; k < 400; ++k) REQUIRE(ik.step().advanced);
  TaskReference<double> ref;
  c(ik.state().t, ref);
  const Transform<double> x = placement_at(chain, ik.state().q, "tool");
  CHECK(std::abs(x.p.x() - ref.pose.p.x()) < 2e-3);
  CHECK(std::abs(x.p.z() - ref.pose.p.z()) < 2e-3);
  CHECK(rotation_log(Eigen::Matrix3d(ref.pose.R * x.R.transpose())).norm() < 5e-3);

  // a posture task alone brings every joint to its target
  const Eigen::Matrix<double, 6, 1> target = (Eigen::Matrix<double, 6, 1>() << 0.1, -0.2, 0.3, 0, 0.5, -0.4).finished();
  PredictiveIK pose(chain, Euler<>(0.01), tasks(PostureTask<Eigen::Matrix<double, 6, 1>>{.target = target, .gain = 5}));
  pose.reset(0.0, Eigen::Matrix<double, 6, 1>::Zero());
  for (int k = 0; k < 300; ++k) REQUIRE(pose.step().advanced);
  CHECK((pose.state().q - target).norm() < 1e-4);
}

TEST_CASE("static path: errors name the task and the setting") {
  const Chain6 chain = make_chain6();
  const Circle c = circle(chain);
  auto message_of = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const NewmarkBeta<> nb(0.005, 0.5, 0.9);
  CHECK(message_of([&] { PredictiveIK(chain, nb, tasks(PoseTask{.frame = "nope", .reference = c})); }).find("nope") !=
        std::string::npos);
  CHECK(message_of([&] {
          PredictiveIK(chain, nb, tasks(PoseTask{.frame = "tool", .reference = c, .gain = -1}));
        }).find("task 0 (frame 'tool'): gain") != std::string::npos);
  CHECK(message_of([&] {
          PredictiveIK(chain, nb, tasks(PoseTask{.frame = "tool", .reference = c}), {.velocity_weight = -1.0});
        }).find("velocity_weight") != std::string::npos);
  CHECK(message_of([&] {
          PredictiveIK(chain, nb, tasks(PoseTask{.frame = "tool", .reference = c}), {.eliminate_slack = true});
        }).find("eliminate_slack(tasks(...))") != std::string::npos);
  CHECK(message_of([&] {
          PredictiveIK(chain, nb, tasks(PoseTask{.frame = "tool", .reference = c}),
                       {.jerk_limit = Eigen::VectorXd::Ones(4)});
        }).find("jerk_limit has 4 entries") != std::string::npos);
}
