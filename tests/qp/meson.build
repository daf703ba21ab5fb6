# tests of the qp layer
qp_json_dep = dependency('nlohmann_json')

test_qp_nomalloc = executable('test_qp_nomalloc', 'test_qp_nomalloc.cpp',
  link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('qp_nomalloc', test_qp_nomalloc, suite: 'qp')

# the warm-start fast path (guess and verify) against cold solves
test_qp_guess = executable('test_qp_guess', 'test_qp_warm_guess.cpp',
  link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('qp_guess', test_qp_guess, suite: 'qp', timeout: 300)

if nlopt_dep.found()
  test_qp = executable('test_qp', 'test_qp_random.cpp', 'test_qp_reference.cpp',
    link_with: test_main, dependencies: test_deps + [predik_nlopt_dep, qp_json_dep], cpp_args: test_args)
  test('qp', test_qp, suite: 'qp', timeout: 300)
endif

if get_option('cli')
  # `predik qp` on every Maros-Meszaros file, checked against the known optimum
  qp_cli_check = executable('qp_cli_check', 'qp_cli_check.cpp', dependencies: [qp_json_dep], cpp_args: test_args)
  mm_dir = qp_data_dir
  mm_names = ['DUAL4', 'DUALC1', 'GENHS28', 'HS118', 'HS21', 'HS35', 'HS35MOD', 'HS51', 'HS52', 'HS53',
              'HS76', 'LOTSCHD', 'TAME', 'ZECEVIC2']
  foreach name : mm_names
    test('qp_cli_' + name, qp_cli_check, args: [predik_exe, mm_dir / name + '.json', 'active-set'], suite: 'qp')
  endforeach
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

# IK-shaped families at n = 30..240: many active bounds, dependent equalities, infeasible boxes
test_qp_ik_families = executable('test_qp_ik_families', 'test_qp_ik_families.cpp',
  link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('qp_ik_families', test_qp_ik_families, suite: 'qp', timeout: 300)
