# tests of the ik layer (trajectory parameterizations, future Jacobians, error dynamics, PredictiveIK)
test('ik_trajectory',
  executable('test_ik_trajectory', 'test_trajectory.cpp',
    link_with: test_main, dependencies: test_deps, cpp_args: test_args),
  suite: 'ik')
