# tests of the kinematics layer (add executables with link_with: test_main, dependencies: test_deps, cpp_args: test_args)
# They build at -O1: the Jet instantiations are what costs, and -O1 compiles them
# about a fifth faster than -O2 while the suites still run in seconds. The heavy
# files are split (one test case family per file) so that none takes long.
# -O1 in the optimized pass (test_build, tests/meson.build); the sanitizer pass compiles at -O0 (a third of
# the compile time of -O1)
kinematics_tests = {
  'kinematics_spatial_cmtm': ['test_spatial_cmtm.cpp', 'test_spatial_algebra.cpp'],
  'kinematics_jacobians_chain': ['test_jacobians_chain.cpp', 'test_jacobians_chain_closed_form.cpp'],
  'kinematics_jacobians_tree': ['test_jacobians_tree.cpp'],
  'kinematics_jacobians_tree_cmtm': ['test_jacobians_tree_cmtm.cpp', 'test_jacobians_tree_mimic.cpp'],
  'kinematics_tree': ['test_tree.cpp'],
  'kinematics_fast_paths': ['test_fast_paths.cpp'],
  'kinematics_no_malloc': ['test_no_malloc.cpp'],
  'kinematics_odr': ['test_odr_a.cpp', 'test_odr_b.cpp'],
}
foreach name, sources : kinematics_tests
  test(name, executable(name, sources, override_options: name == 'kinematics_odr' ? test_build : test_build + unity2,
    link_with: test_main, dependencies: test_deps, cpp_args: test_args),
    suite: 'kinematics', timeout: 300)
endforeach

# the vector path of the kinematics (include/predik/multibody/detail/simd_kinematics.hpp):
# test_vector_path compares it with the portable path and checks which one was built;
# with the default flags it runs the portable code, and when the build machine
# has AVX2 the Jacobian tests are built once more with -mavx2 to run the vector code
if urdfdom_dep.found()
  default_simd = cpp.get_define('__AVX2__', args: get_option('cpp_args')) != '' ? '1' : '0'
  foreach name, source : {'kinematics_vector_path': 'test_vector_path.cpp', 'kinematics_vector_path_tree': 'test_vector_path_tree.cpp'}
    test(name, executable(name, source, override_options: test_build, link_with: test_main,
      dependencies: [test_deps, predik_urdf_dep], cpp_args: test_args + ['-DPREDIK_EXPECT_SIMD=' + default_simd]),
      suite: 'kinematics', timeout: 300)
  endforeach
  avx2_check = cpp.run('int main() { __builtin_cpu_init(); return __builtin_cpu_supports("avx2") ? 0 : 1; }',
    name: 'build machine runs AVX2 code')
  if avx2_check.compiled() and avx2_check.returncode() == 0 and cpp.has_argument('-mavx2')
    avx2_tests = {
      'kinematics_vector_path_avx2': ['test_vector_path.cpp'],
      'kinematics_vector_path_tree_avx2': ['test_vector_path_tree.cpp'],
      'kinematics_jacobians_chain_avx2': ['test_jacobians_chain.cpp', 'test_jacobians_chain_closed_form.cpp'],
      'kinematics_jacobians_tree_avx2': ['test_jacobians_tree.cpp'],
      'kinematics_jacobians_tree_cmtm_avx2': ['test_jacobians_tree_cmtm.cpp', 'test_jacobians_tree_mimic.cpp'],
      'kinematics_fast_paths_avx2': ['test_fast_paths.cpp'],
      'kinematics_no_malloc_avx2': ['test_no_malloc.cpp'],
    }
    foreach name, sources : avx2_tests
      test(name, executable(name, sources, override_options: test_build + unity2, link_with: test_main,
        dependencies: [test_deps, predik_urdf_dep],
        cpp_args: test_args + ['-mavx2', '-DPREDIK_EXPECT_SIMD=1']), suite: 'kinematics', timeout: 300)
    endforeach
  endif
endif
