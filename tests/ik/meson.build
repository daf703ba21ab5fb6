# tests of the ik layer (trajectory parameterizations, future Jacobians, error dynamics, PredictiveIK)
test('ik_trajectory',
  executable('test_ik_trajectory', 'test_trajectory.cpp',
    link_with: test_main, dependencies: test_deps, cpp_args: test_args),
  suite: 'ik')
ik_src_inc = include_directories('../../src')
test('ik_planar4',
  executable('test_ik_planar4', 'test_planar4.cpp',
    include_directories: ik_src_inc,
    link_with: test_main, dependencies: test_deps, cpp_args: test_args),
  suite: 'ik', timeout: 300)
