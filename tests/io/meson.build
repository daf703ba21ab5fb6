# tests of the io layer: BVH motion capture files
test_bvh = executable('test_bvh', 'test_bvh.cpp',
  link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('bvh', test_bvh, suite: 'io')
