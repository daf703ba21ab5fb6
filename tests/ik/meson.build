# tests of the ik layer (trajectory parameterizations, future Jacobians, error dynamics, PredictiveIK)
# The PredictiveIK TUs build with -O1: half the compile time of -O2 (about 35 s instead of 72 s of CPU
# for test_ik.cpp), and the suites still run in about a second.
# -O1 in the optimized pass (test_build, tests/meson.build); the sanitizer pass compiles at -O0 (a third of
# the compile time of -O1)
# The IK types that several test programs build (ik_test_types.hpp, ik_static_common.hpp), compiled once,
# one type per file, with Eigen's malloc check as every test file of tests/ik (nomalloc_args, tests/qp);
# the files build four at a time (unity4, tests/meson.build): the run-time path's four types, then the
# static path's four, each group in 1.1-1.4x the time of one file (all eight at once in the sanitizer pass)
ik_test_types = static_library('ik_test_types', 'ik_types_euler.cpp', 'ik_types_explicit.cpp',
  'ik_types_newmark.cpp', 'ik_types_bspline.cpp', 'ik_types_static_newmark.cpp',
  'ik_types_static_newmark_eliminated.cpp', 'ik_types_static_bspline.cpp',
  'ik_types_static_bspline_eliminated.cpp',
  override_options: test_build + (unity_san ? unity8 : unity4), dependencies: test_deps, cpp_args: nomalloc_args)
ik_test_libs = [test_main, ik_test_types, test_solvers]
test('ik_trajectory',
  executable('test_ik_trajectory', 'test_trajectory.cpp',
    override_options: test_build, link_with: test_main, dependencies: test_deps, cpp_args: test_args),
  suite: 'ik')
# links the compiled part (predik/config.hpp), which holds the planar experiment's IK
test('ik_planar4',
  executable('test_ik_planar4', 'test_planar4.cpp',
    override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep], cpp_args: test_args),
  suite: 'ik', timeout: 300)
ik_json_dep = dependency('nlohmann_json')
test('ik_predictive',
  executable('test_ik_predictive', 'test_ik.cpp',
    override_options: test_build,
    link_with: ik_test_libs, dependencies: test_deps, cpp_args: nomalloc_args),
  suite: 'ik', timeout: 300)
test('ik_failures',
  executable('test_ik_failures', 'test_ik_failures.cpp',
    override_options: test_build,
    link_with: ik_test_libs, dependencies: test_deps + [ik_json_dep], cpp_args: nomalloc_args),
  suite: 'ik', timeout: 300)
test('ik_mock_model',
  executable('test_ik_mock_model', 'test_ik_mock.cpp',
    override_options: test_build,
    link_with: ik_test_libs, dependencies: test_deps, cpp_args: nomalloc_args),
  suite: 'ik', timeout: 300)
test('ik_elimination',
  executable('test_ik_elimination', 'test_ik_elimination.cpp',
    override_options: test_build,
    link_with: ik_test_libs, dependencies: test_deps, cpp_args: nomalloc_args),
  suite: 'ik', timeout: 300)
test('ik_noalloc',
  executable('test_ik_noalloc', 'test_ik_noalloc.cpp',
    override_options: test_build,
    link_with: ik_test_libs, dependencies: test_deps, cpp_args: nomalloc_args),
  suite: 'ik', timeout: 300)
# the static path: each IK type compiled in one file only (ik_static_common.hpp), the one-step maps together;
# every file of tests/ik watches Eigen's allocations (EIGEN_RUNTIME_NO_MALLOC changes Eigen's inline functions)
test('ik_static',
  executable('test_ik_static', 'test_ik_static.cpp', 'test_ik_static_equal.cpp', 'test_ik_static_tasks.cpp', 'test_ik_static_posture.cpp',
    'test_ik_static_one_step.cpp', 'test_ik_static_bspline.cpp', 'alloc_counter.cpp',
    override_options: test_build + (unity_san ? unity8 : unity4),
    link_with: ik_test_libs, dependencies: test_deps, cpp_args: nomalloc_args),
  suite: 'ik', timeout: 300)
# its own executable: it counts the program's allocations (alloc_counter.cpp replaces the global operator new);
# each compared IK type in a file of its own (ik_static_limits_compare.hpp)
test('ik_static_limits',
  executable('test_ik_static_limits', 'test_ik_static_limits.cpp', 'alloc_counter.cpp',
    'test_ik_static_limits_bspline.cpp', 'test_ik_static_limits_bspline_eliminated.cpp',
    'test_ik_static_limits_bspline_jerk.cpp', 'test_ik_static_limits_bspline_position.cpp',
    'test_ik_static_limits_newmark.cpp', 'test_ik_static_limits_newmark_eliminated.cpp',
    'test_ik_static_limits_refused.cpp',
    override_options: test_build + (unity_san ? unity5 : unity3),
    link_with: ik_test_libs, dependencies: test_deps, cpp_args: nomalloc_args),
  suite: 'ik', timeout: 300)
test('ik_jerk',
  executable('test_ik_jerk', 'test_ik_jerk.cpp',
    override_options: test_build,
    link_with: ik_test_libs, dependencies: test_deps, cpp_args: nomalloc_args),
  suite: 'ik', timeout: 300)

# `predik planar4`: an option out of its stated range is one 'predik: error:' line naming it (exit 1)
if get_option('cli') and is_variable('check_cli_kinematics')
  p4out = meson.current_build_dir() / 'planar4_hostile'
  p4_bad = {
    'K': ['--K 1e+300: must be in [0, 10000]', ['--K', '1e300']],
    'lambda': ['--lambda 1e+308: must be in (0, 1e+09]', ['--lambda', '1e308']],
    'w_acc': ['--w-acc 1e+308: must be in [0, 1e+06]', ['--w-acc', '1e308']],
    'gamma': ['--gamma 1e+308: must be in (0, 10]', ['--gamma', '1e308']],
  }
  foreach name, spec : p4_bad
    test('planar4_cli_bad_' + name, check_cli_kinematics, suite: 'ik',
      args: ['--expect-error', spec[0], predik_exe, 'planar4', '--method', 'newmark', '--out', p4out] + spec[1])
  endforeach
endif
