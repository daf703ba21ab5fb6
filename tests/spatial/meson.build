# tests of the spatial layer (the SO(3) toolbox: include/predik/spatial/so3.hpp)
test('spatial_so3', executable('test_spatial_so3', 'test_so3.cpp', override_options: test_build, link_with: test_main,
  dependencies: test_deps, cpp_args: test_args), suite: 'spatial')
