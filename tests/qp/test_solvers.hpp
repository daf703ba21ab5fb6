#pragma once
// The solver types that several test programs use, compiled once for all of them in the library
// test_solvers (test_solvers_*.cpp, tests/qp/meson.build) instead of in every test file that solves.
// The library, and every test file that includes this header, is compiled with Eigen's malloc check
// (EIGEN_RUNTIME_NO_MALLOC): the no-allocation tests watch this code too, and all the files of a
// program see the same Eigen functions.
#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "test_solvers.hpp: compile with -DEIGEN_RUNTIME_NO_MALLOC, as the library test_solvers is"
#endif
#include "predik/qp/active_set.hpp"

// The library's own files (PREDIK_TEST_SOLVERS_LIBRARY, tests/qp/meson.build) each define one of these types
// and skip the declarations of the others: each costs g++ about 0.1 s of instantiating the class.
#ifndef PREDIK_TEST_SOLVERS_LIBRARY
namespace predik {
extern template class ActiveSetSolver<double>;
// the fixed sizes of the static IK tests (13, 6: the Newmark QP of a 7-joint arm with a 6-D pose task)
extern template class ActiveSetSolver<double, 13, 6>;
extern template class ActiveSetSolver<double, 12, 6>;
extern template class ActiveSetSolver<double, 6, 1>;
extern template class ActiveSetSolver<double, 12, 192>;
extern template class ActiveSetSolver<double, 60, 240>;
// and those of the static B-spline IKs with limit kinds
extern template class ActiveSetSolver<double, 60, 144>;
extern template class ActiveSetSolver<double, 12, 96>;
extern template class ActiveSetSolver<double, 60, 192>;
extern template class ActiveSetSolver<double, 60, 48>;
// the static Newmark IK of test_ik_static_tasks.cpp (6 joints; 2 + 3 + 6 task rows, one slack each)
extern template class ActiveSetSolver<double, 17, 11>;
}  // namespace predik
#endif
