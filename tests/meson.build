doctest_dep = dependency('doctest')
ceres_inc = declare_dependency(include_directories: include_directories('/usr/include'))  # ceres/jet.h is header-only
test_main = static_library('test_main', 'main.cpp', dependencies: doctest_dep)
test_deps = [predik_dep, doctest_dep]
test_args = ['-DPREDIK_SOURCE_DIR="' + meson.project_source_root() + '"']
# The test programs build at -O1 in an optimized build: 12-20 % less compile time than -O2 (g++), and they
# still run in seconds. The library code at -O2 is what libpredik, the CLI, the Python package and the
# examples hold, and their tests run it. The sanitizer pass (-O0) keeps its level, except where a
# fragment says otherwise (tests/qp/meson.build).
test_build = get_option('b_sanitize') == 'none' ? ['optimization=1'] : []
# The files of a program of several files build N at a time (meson's unity build: test_build + unityN):
# files that test the same types instantiate much of the same code, and a chunk of two compiles in about
# 1.1-1.6x the time of one file. The programs that check the one-definition rule across two files
# (kinematics_odr, urdf_load, retarget_io) keep their files apart, and no chunk takes more than 15 s.
# The sanitizer pass (clang, -O0) compiles these files in about 60 % of the release pass's time, and takes
# larger chunks where the files share their IK types (unity_san ? ... : ..., tests/ik and tests/retarget).
unity2 = ['unity=on', 'unity_size=2']
unity3 = ['unity=on', 'unity_size=3']
unity4 = ['unity=on', 'unity_size=4']
unity5 = ['unity=on', 'unity_size=5']
unity8 = ['unity=on', 'unity_size=8']
unity_san = get_option('b_sanitize') != 'none'

# One fragment per layer; each defines its own test executables.
test('umbrella', executable('test_umbrella', 'test_umbrella.cpp', override_options: test_build, link_with: test_main, dependencies: test_deps, cpp_args: test_args))

# the C++ files stay formatted as .clang-format says (scripts/test.sh installs clang-format)
if find_program('clang-format', required: false).found()
  test('format', find_program('../scripts/check_format.sh'), args: [meson.project_source_root()])
endif

subdir('spatial')
subdir('kinematics')
subdir('urdf')
subdir('qp')
subdir('ik')
subdir('retarget')
subdir('io')
