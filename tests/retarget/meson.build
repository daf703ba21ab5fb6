# tests of the retarget layer (add executables with link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test_retarget_io = executable('test_retarget_io', 'test_target_io.cpp', 'odr_second_tu.cpp',
  link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('retarget_io', test_retarget_io, suite: 'retarget')

if urdfdom_dep.found()
  # links the compiled part (predik/config.hpp): the tree IK instantiations are not compiled again here
  test_retarget = executable('test_retarget', 'test_retarget.cpp',
    link_with: test_main, dependencies: [test_deps, predik_lib_dep], cpp_args: test_args)
  test('retarget', test_retarget, suite: 'retarget', timeout: 600)
endif

if urdfdom_dep.found()
  test_retarget_nomalloc = executable('test_retarget_nomalloc', 'test_retarget_nomalloc.cpp',
    link_with: test_main, dependencies: [test_deps, predik_urdf_dep], cpp_args: test_args)
  test('retarget_nomalloc', test_retarget_nomalloc, suite: 'retarget')
endif

# the command line: bad input fails with a message, a tiny clip runs through
if get_option('cli') and urdfdom_dep.found()
  hrp4_urdf = robots_dir / 'hrp4_upper.urdf'
  test('retarget_cli_bad_field', predik_exe, suite: 'retarget', should_fail: true,
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/bad_field.csv'), '--out', meson.current_build_dir() / 'cli_bad'])
  test('retarget_cli_unknown_frame', predik_exe, suite: 'retarget', should_fail: true,
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/unknown_frame.csv'), '--out', meson.current_build_dir() / 'cli_unknown'])
  test('retarget_cli_bad_method', predik_exe, suite: 'retarget', should_fail: true,
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/tiny.csv'), '--method', 'euler', '--out', meson.current_build_dir() / 'cli_method'])
  test('retarget_cli_tiny', predik_exe, suite: 'retarget',
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/tiny.csv'), '--pre-roll', '0.1', '--no-plots', '--out', meson.current_build_dir() / 'cli_tiny'])
  test('valve_demo_cli_bad_center', predik_exe, suite: 'retarget', should_fail: true,
    args: ['valve-demo', '--out', meson.current_build_dir() / 'bad.csv', '--center', '1,2'])
endif
