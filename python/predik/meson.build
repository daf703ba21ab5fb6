# build/python/predik/ holds the module and a copy of __init__.py, so that the
# tests import the package from the build tree (PYTHONPATH=build/python).
predik_ext = py.extension_module('_predik',
  files('../src/module.cpp', '../src/qp.cpp', '../src/ik.cpp', '../src/retarget.cpp'),
  dependencies: [predik_lib_dep, pybind11_dep, py.dependency()],
  gnu_symbol_visibility: 'hidden',
  install: true,
  subdir: 'predik')
py.install_sources('__init__.py', subdir: 'predik')
predik_init = fs.copyfile('__init__.py')
