# libpredik: the common double instantiations and the non-template functions,
# compiled once (include/predik/config.hpp). The files build in parallel; instantiations that share most
# of their code (the four parameterizations of one IK) are in one file.
predik_lib_src = ['active_set_13_6.cpp', 'predictive_ik_tree.cpp', 'planar4.cpp',
                  'retarget.cpp', 'retarget_io.cpp', 'bvh.cpp', 'qp_json.cpp']
# The parts the tests run hardest, at -O1 at least (predik_o1_part): in an unoptimized build (the test
# command's sanitizer pass) they run 1.3-2x faster for a few seconds more of compile time each: the
# active-set solver with run-time sizes (thousands of QPs; 10 s more), the URDF reader and the tree's
# kinematics (test_urdf_hostile's 100,000-link files: 26.5 s -> 16.7 s; retarget 31.8 s -> 26.2 s;
# 2.9 s and 6.6 s more).
predik_o1_src = ['active_set.cpp', 'kinematic_tree.cpp']
predik_lib_deps = [predik_dep, dependency('nlohmann_json')]
if urdfdom_dep.found()
  predik_o1_src += 'urdf.cpp'
  predik_lib_deps += predik_urdf_dep
endif
if nlopt_dep.found()
  predik_lib_src += 'nlopt_slsqp.cpp'
  predik_lib_deps += predik_nlopt_dep
endif
predik_o1_part = static_library('predik_o1', predik_o1_src,
  override_options: get_option('optimization') == '0' ? ['optimization=1'] : [],
  cpp_args: ['-DPREDIK_SEPARATE_COMPILATION=1'],
  dependencies: predik_lib_deps)
predik_lib = static_library('predik', predik_lib_src,
  link_whole: predik_o1_part,
  cpp_args: ['-DPREDIK_SEPARATE_COMPILATION=1'],
  dependencies: predik_lib_deps,
  install: get_option('install_cpp'))
# Link this instead of predik_dep for the compiled part: it sets the macro for
# every file of the program (and brings urdfdom / NLopt when they were found).
predik_lib_dep = declare_dependency(link_with: predik_lib, compile_args: ['-DPREDIK_SEPARATE_COMPILATION=1'],
  dependencies: predik_lib_deps)
meson.override_dependency('predik-lib', predik_lib_dep)
