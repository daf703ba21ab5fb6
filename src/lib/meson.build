# libpredik: the common double instantiations and the non-template functions,
# compiled once (include/predik/config.hpp). The files build in parallel; instantiations that share most
# of their code (the four parameterizations of one IK) are in one file.
predik_lib_src = ['kinematic_tree.cpp', 'active_set_13_6.cpp', 'predictive_ik_tree.cpp', 'planar4.cpp',
                  'retarget.cpp', 'retarget_io.cpp', 'bvh.cpp', 'qp_json.cpp']
predik_lib_deps = [predik_dep, dependency('nlohmann_json')]
if urdfdom_dep.found()
  predik_lib_src += 'urdf.cpp'
  predik_lib_deps += predik_urdf_dep
endif
if nlopt_dep.found()
  predik_lib_src += 'nlopt_slsqp.cpp'
  predik_lib_deps += predik_nlopt_dep
endif
# The active-set solver with run-time sizes, at -O1 at least: in an unoptimized build (the test command's
# sanitizer pass) the test programs that solve thousands of QPs through it run about twice as fast, for 10 s
# more of compile time.
predik_qp_part = static_library('predik_qp', 'active_set.cpp',
  override_options: get_option('optimization') == '0' ? ['optimization=1'] : [],
  cpp_args: ['-DPREDIK_SEPARATE_COMPILATION=1'],
  dependencies: predik_lib_deps)
predik_lib = static_library('predik', predik_lib_src,
  link_whole: predik_qp_part,
  cpp_args: ['-DPREDIK_SEPARATE_COMPILATION=1'],
  dependencies: predik_lib_deps,
  install: get_option('install_cpp'))
# Link this instead of predik_dep for the compiled part: it sets the macro for
# every file of the program (and brings urdfdom / NLopt when they were found).
predik_lib_dep = declare_dependency(link_with: predik_lib, compile_args: ['-DPREDIK_SEPARATE_COMPILATION=1'],
  dependencies: predik_lib_deps)
meson.override_dependency('predik-lib', predik_lib_dep)
