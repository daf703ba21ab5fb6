# One meson test: the pytest suite, on the package in the build tree.
py_test_env = environment()
py_test_env.set('PYTHONPATH', meson.current_build_dir() / '..')
py_test_env.set('PYTHONDONTWRITEBYTECODE', '1')
py_test_env.set('PREDIK_SOURCE_DIR', meson.project_source_root())
py_test_env.set('PREDIK_BUILD_ROOT', meson.project_build_root())  # examples/04_urdf_pose_ik, when built
py_test_deps = [predik_ext, predik_init]
if get_option('cli')
  py_test_env.set('PREDIK_CLI', predik_exe.full_path())
  py_test_deps += predik_exe
endif
test('python', py, args: ['-m', 'pytest', '-q', '-p', 'no:cacheprovider', meson.current_source_dir()],
  env: py_test_env, depends: py_test_deps, timeout: 120, suite: 'python')
# the two Python examples run as tests too, so that they cannot rot
test('python_example_planar4', py,
  args: [meson.project_source_root() / 'python' / 'examples' / 'planar4.py', meson.current_build_dir() / 'planar4.png'],
  env: py_test_env, depends: py_test_deps, timeout: 300, suite: 'python')
test('python_example_panda_pose', py,
  args: [meson.project_source_root() / 'python' / 'examples' / 'panda_pose.py',
         meson.project_source_root() / 'data' / 'robots' / 'panda.urdf'],
  env: py_test_env, depends: py_test_deps, timeout: 300, suite: 'python')
