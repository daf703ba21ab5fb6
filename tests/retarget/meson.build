# tests of the retarget layer (add executables with link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test_retarget_io = executable('test_retarget_io', 'test_target_io.cpp',
  link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('retarget_io', test_retarget_io, suite: 'retarget')
