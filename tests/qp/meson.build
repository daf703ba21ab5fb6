# tests of the qp layer
qp_json_dep = dependency('nlohmann_json')

# The solver types several test programs use (test_solvers.hpp), compiled once (one type per file), with
# Eigen's malloc check as every file that includes the header: the programs of tests/qp and tests/ik link it.
nomalloc_args = test_args + ['-DEIGEN_RUNTIME_NO_MALLOC']
# -O1 in the optimized pass, as the IK tests (tests/ik/meson.build): the fixed sizes take twice as long
# at -O2; the solver at -O2 is tested through libpredik (the CLI's and the Python package's tests).
test_solvers_light = static_library('test_solvers', 'test_solvers_13_6.cpp', 'test_solvers_12_6.cpp',
  'test_solvers_6_1.cpp', 'test_solvers_12_192.cpp', 'test_solvers_12_96.cpp', 'test_solvers_60_48.cpp',
  'test_solvers_17_11.cpp',
  # two per compiler call in the sanitizer pass only: a pair takes 18 s at -O1 (the sizes share little)
  override_options: test_build + (unity_san ? unity2 : []),
  dependencies: test_deps, cpp_args: nomalloc_args + ['-DPREDIK_TEST_SOLVERS_LIBRARY'])
# The sizes the IK tests solve most of their QPs with, at -O1 in the sanitizer pass too: there they take
# about 90 % of the run time of ik_static_limits, ik_static, ik_jerk and qp_guess, which run 2.5-3.5x
# faster (37 s against 102 s in all) for 7 s more compile time per file. Linked before the others: a
# function that both hold out of line (Eigen's) is taken from the first library that defines it, and the
# -O0 copies made the -O1 solver nearly as slow as at -O0.
test_solvers_hot = static_library('test_solvers_hot', 'test_solvers_dynamic.cpp', 'test_solvers_60_240.cpp',
  'test_solvers_60_144.cpp', 'test_solvers_60_192.cpp',
  override_options: ['optimization=1'],
  dependencies: test_deps, cpp_args: nomalloc_args + ['-DPREDIK_TEST_SOLVERS_LIBRARY'])
test_solvers = [test_solvers_hot, test_solvers_light]

test_qp_nomalloc = executable('test_qp_nomalloc', 'test_qp_nomalloc.cpp',
  override_options: test_build, link_with: [test_main, test_solvers], dependencies: test_deps, cpp_args: nomalloc_args)
test('qp_nomalloc', test_qp_nomalloc, suite: 'qp')

# the warm-start fast path (guess and verify) against cold solves
# (the tests that solve with ActiveSetSolver<double> link the compiled part, predik/config.hpp, and
# the fixed-size solvers of test_solvers)
test_qp_guess = executable('test_qp_guess', 'test_qp_warm_guess.cpp', 'test_qp_cold_guess.cpp',
  override_options: test_build + unity2, link_with: [test_main, test_solvers], dependencies: [test_deps, predik_lib_dep], cpp_args: nomalloc_args)
test('qp_guess', test_qp_guess, suite: 'qp', timeout: 300)
# the warm guess's diagonal-H path: every remainder of the vector width, huge finite bounds
# PREDIK_EXPECT_QP_AVX2: the kernel path the build must take (the default flags' AVX2 and FMA), checked by the test
qp_default_avx2 = cpp.get_define('__AVX2__', args: get_option('cpp_args')) != '' and cpp.get_define('__FMA__', args: get_option('cpp_args')) != '' ? '1' : '0'
test_qp_warm_diagonal = executable('test_qp_warm_diagonal', 'test_qp_warm_diagonal.cpp',
  override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep], cpp_args: test_args + ['-DPREDIK_EXPECT_QP_AVX2=' + qp_default_avx2])
test('qp_warm_diagonal', test_qp_warm_diagonal, suite: 'qp')
# and once more with AVX2 and FMA when the build machine runs them: the guess's vector kernels
# (active_set_guess.hpp); header-only, so that the solver is compiled with these flags too
qp_avx2_check = cpp.run('int main() { __builtin_cpu_init(); return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1; }',
  name: 'build machine runs AVX2 and FMA code')
if qp_avx2_check.compiled() and qp_avx2_check.returncode() == 0 and cpp.has_multi_arguments('-mavx2', '-mfma')
  test('qp_warm_diagonal_avx2', executable('test_qp_warm_diagonal_avx2', 'test_qp_warm_diagonal.cpp',
    override_options: test_build, link_with: test_main, dependencies: test_deps, cpp_args: test_args + ['-mavx2', '-mfma', '-DPREDIK_EXPECT_QP_AVX2=1']), suite: 'qp')
endif

if nlopt_dep.found()
  test_qp = executable('test_qp', 'test_qp_random.cpp', 'test_qp_reference.cpp', 'test_qp_invalid.cpp',
    override_options: test_build + unity2, link_with: [test_main, test_solvers], dependencies: test_deps + [predik_lib_dep, qp_json_dep],
    cpp_args: nomalloc_args)
  test('qp', test_qp, suite: 'qp', timeout: 300)
endif

if get_option('cli')
  # `predik qp` on every Maros-Meszaros file, checked against the known optimum
  qp_cli_check = executable('qp_cli_check', 'qp_cli_check.cpp', override_options: test_build, dependencies: [qp_json_dep], cpp_args: test_args)
  mm_dir = qp_data_dir
  mm_names = ['DUAL4', 'DUALC1', 'GENHS28', 'HS118', 'HS21', 'HS35', 'HS35MOD', 'HS51', 'HS52', 'HS53',
              'HS76', 'LOTSCHD', 'TAME', 'ZECEVIC2']
  foreach name : mm_names
    test('qp_cli_' + name, qp_cli_check, args: [predik_exe, mm_dir / name + '.json', 'active-set'], suite: 'qp')
  endforeach
  # P = diag(1e19, 1e-19): solved after equilibration, to the known optimum -1
  test('qp_cli_badly_scaled', qp_cli_check,
    args: [predik_exe, meson.current_source_dir() / 'data' / 'badly_scaled.json', 'active-set'], suite: 'qp')
  if nlopt_dep.found()
    test('qp_cli_slsqp_HS21', qp_cli_check, args: [predik_exe, mm_dir / 'HS21.json', 'slsqp'], suite: 'qp')
  endif
  # bad inputs: predik must exit non-zero
  test('qp_cli_missing_file', predik_exe, args: ['qp', '/nonexistent/qp.json'], should_fail: true, suite: 'qp')
  test('qp_cli_bad_json', predik_exe, args: ['qp', meson.current_source_dir() / 'data' / 'bad_size.json'],
    should_fail: true, suite: 'qp')
  test('qp_cli_not_json', predik_exe, args: ['qp', meson.current_source_dir() / 'meson.build'],
    should_fail: true, suite: 'qp')
  test('qp_cli_bad_solver', predik_exe, args: ['qp', mm_dir / 'HS21.json', '--solver', 'simplex'],
    should_fail: true, suite: 'qp')
endif

# IK-shaped families at n = 30..240: many active bounds, dependent equalities, infeasible boxes.
# At -O1 in the sanitizer pass too, as libpredik's solver that it calls there: the functions that both
# hold out of line (Eigen's) are linked from the program's own file, and at -O0 they made the optimized
# solver run 3x slower (30 s against 10 s under ASan + UBSan, for 2 s more compile time).
test_qp_ik_families = executable('test_qp_ik_families', 'test_qp_ik_families.cpp',
  override_options: ['optimization=1'],
  link_with: test_main, dependencies: [test_deps, predik_lib_dep], cpp_args: test_args)
test('qp_ik_families', test_qp_ik_families, suite: 'qp', timeout: 300)

# the QP validation (qp/validate.hpp) and the JSON reader on hostile files
# (links the compiled part: the JSON reader is compiled once there; header-only use of io/qp_json.hpp is
# compiled by the CLI and the Python package)
test_qp_validate = executable('test_qp_validate', 'test_qp_validate.cpp',
  override_options: test_build, link_with: test_main, dependencies: test_deps + [predik_lib_dep, qp_json_dep], cpp_args: test_args)
test('qp_validate', test_qp_validate, suite: 'qp')
# `predik qp` says why a problem is refused (one 'predik: error:' line, exit 1), for either solver
if get_option('cli') and is_variable('check_cli_kinematics')
  qp_bad_dir = meson.current_source_dir() / 'data'
  qp_cli_bad = {
    'nonsymmetric': ['nonsymmetric.json: invalid problem: H is not symmetric: H[0][1] = 1 but H[1][0] = 2', [qp_bad_dir / 'nonsymmetric.json']],
    'nonconvex': ['nonconvex.json: invalid problem: H is not positive semi-definite (the QP is not convex): its smallest eigenvalue is -1', [qp_bad_dir / 'nonconvex.json']],
    'nonconvex_slsqp': ['H is not positive semi-definite', [qp_bad_dir / 'nonconvex.json', '--solver', 'slsqp']],
    'empty_row': ['empty_row.json: row 0: l = 2', [qp_bad_dir / 'empty_row.json']],
    'overflow': ['overflow.json: invalid JSON at P[0][1]: number overflow parsing \'1e999\'', [qp_bad_dir / 'overflow.json']],
    'directory': ['is a directory', [qp_bad_dir]],
  }
  foreach name, spec : qp_cli_bad
    test('qp_cli_bad_' + name, check_cli_kinematics, args: ['--expect-error', spec[0], predik_exe, 'qp'] + spec[1], suite: 'qp')
  endforeach
endif
if get_option('cli')
  # a solve that stops short of optimal prints its JSON and exits 1 with one line saying so
  test('qp_cli_not_optimal', predik_exe, args: ['qp', mm_dir / 'HS118.json', '--max-iterations', '3'],
    should_fail: true, suite: 'qp')
endif

# QP sequences dumped from real IK runs (tests/data/qp_sequences/, bench/dump_ik_qps.cpp)
test_qp_sequences = executable('test_qp_sequences', 'test_qp_sequences.cpp',
  override_options: test_build, link_with: test_main, dependencies: test_deps + [predik_lib_dep, qp_json_dep], cpp_args: test_args)
test('qp_sequences', test_qp_sequences, suite: 'qp', timeout: 300)
