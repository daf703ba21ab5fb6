# tests of the kinematics layer (add executables with link_with: test_main, dependencies: test_deps, cpp_args: test_args)
kinematics_tests = {
  'kinematics_spatial_cmtm': ['test_spatial_cmtm.cpp'],
  'kinematics_jacobians_chain': ['test_jacobians_chain.cpp'],
  'kinematics_jacobians_tree': ['test_jacobians_tree.cpp'],
  'kinematics_tree': ['test_tree.cpp'],
  'kinematics_fast_paths': ['test_fast_paths.cpp'],
  'kinematics_no_malloc': ['test_no_malloc.cpp'],
  'kinematics_odr': ['test_odr_a.cpp', 'test_odr_b.cpp'],
}
foreach name, sources : kinematics_tests
  test(name, executable(name, sources, link_with: test_main, dependencies: test_deps, cpp_args: test_args),
    suite: 'kinematics', timeout: 300)
endforeach
