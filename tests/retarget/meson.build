# tests of the retarget layer (add executables with link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test_retarget_io = executable('test_retarget_io', 'test_target_io.cpp',
  link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('retarget_io', test_retarget_io, suite: 'retarget')

if urdfdom_dep.found()
  test_retarget = executable('test_retarget', 'test_retarget.cpp',
    link_with: test_main, dependencies: [test_deps, predik_urdf_dep], cpp_args: test_args)
  test('retarget', test_retarget, suite: 'retarget', timeout: 600)
endif

if urdfdom_dep.found()
  test_retarget_nomalloc = executable('test_retarget_nomalloc', 'test_retarget_nomalloc.cpp',
    link_with: test_main, dependencies: [test_deps, predik_urdf_dep], cpp_args: test_args)
  test('retarget_nomalloc', test_retarget_nomalloc, suite: 'retarget')
endif
