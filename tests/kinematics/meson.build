# tests of the kinematics layer (add executables with link_with: test_main, dependencies: test_deps, cpp_args: test_args)
kinematics_tests = {
  'kinematics_jacobians': ['test_jacobians.cpp'],
}
foreach name, sources : kinematics_tests
  test(name, executable(name, sources, link_with: test_main, dependencies: test_deps, cpp_args: test_args),
    suite: 'kinematics', timeout: 300)
endforeach
