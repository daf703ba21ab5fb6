# The Python package `predik` (a pybind11 module linking libpredik) and its
# pytest suite. Built with -Dpython=enabled; -Dpython_interpreter=PATH chooses
# the interpreter (default: the one meson-python gives, else the one running meson).
pymod = import('python')
if get_option('python_interpreter') == ''
  py = pymod.find_installation(required: get_option('python'))
else
  py = pymod.find_installation(get_option('python_interpreter'), required: get_option('python'))
endif
pybind11_dep = dependency('pybind11', required: get_option('python'))
if get_option('python').enabled() and not urdfdom_dep.found()
  error('the Python module needs URDF support (urdfdom, -Durdf=enabled)')
endif
if py.found() and pybind11_dep.found() and urdfdom_dep.found()
  subdir('predik')
  if get_option('tests')
    subdir('tests')
  endif
endif
