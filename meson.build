project('predik', 'cpp',
  version: '0.1.0',
  license: 'BSD-3-Clause',
  meson_version: '>=1.0.0',
  default_options: ['cpp_std=c++20', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

cpp = meson.get_compiler('cpp')

# ---- the header-only core -------------------------------------------------
eigen_dep = dependency('eigen3', version: '>=3.4', include_type: 'system')  # its warnings are not ours
inc = include_directories('include')

predik_dep = declare_dependency(include_directories: inc, dependencies: [eigen_dep])
meson.override_dependency('predik', predik_dep)

# ---- optional components, separate so the core stays light ---------------
urdfdom_dep = dependency('urdfdom', required: get_option('urdf'))
nlopt_dep = dependency('nlopt', required: get_option('nlopt'))
predik_urdf_dep = declare_dependency(dependencies: [predik_dep, urdfdom_dep],
  compile_args: urdfdom_dep.found() ? ['-DPREDIK_HAS_URDFDOM=1'] : [])
predik_nlopt_dep = declare_dependency(dependencies: [predik_dep, nlopt_dep],
  compile_args: nlopt_dep.found() ? ['-DPREDIK_HAS_NLOPT=1'] : [])
meson.override_dependency('predik-urdf', predik_urdf_dep)
meson.override_dependency('predik-nlopt', predik_nlopt_dep)

fs = import('fs')
if get_option('install_cpp')
  install_subdir('include/predik', install_dir: get_option('includedir'))
  if fs.exists('data/robots/hrp4_upper.urdf')
    install_data('data/robots/hrp4_upper.urdf', install_dir: get_option('datadir') / 'predik' / 'robots')
  endif

  pkg = import('pkgconfig')
  pkg.generate(name: 'predik',
    description: 'Predictive inverse kinematics (header-only C++20)',
    version: meson.project_version(),
    requires: ['eigen3'],
    subdirs: [])
endif

# Test data in the repository: real robot models (data/robots) and reference QPs (tests/data/qp).
robots_dir = meson.project_source_root() / 'data' / 'robots'
qp_data_dir = meson.project_source_root() / 'tests' / 'data' / 'qp'

# the compiled part (predik/config.hpp): the tool, most tests and users may link it
subdir('src/lib')

if get_option('cli')
  subdir('src')
endif
if get_option('tests')
  subdir('tests')
endif
if get_option('examples')
  subdir('examples')
endif
if get_option('benchmarks')
  subdir('bench')
endif
if not get_option('python').disabled()
  subdir('python')
endif
