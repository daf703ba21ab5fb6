# numbered examples, compiled by the build (and run as tests, so they cannot rot)
# 01 and 02 header-only; 03, 05 and 06 link the compiled part of predik (predik/config.hpp): the solver
# types they use (ActiveSetSolver<double, 13, 6> and <double>) come from libpredik, not from their own file
foreach ex : ['01_forward_kinematics', '02_jacobian_derivatives']
  exe = executable(ex, ex + '.cpp', dependencies: predik_dep)
  test('example_' + ex, exe, suite: 'examples')
endforeach
foreach ex : ['03_predictive_ik', '06_bspline_jerk']
  exe = executable(ex, ex + '.cpp', dependencies: predik_lib_dep)
  test('example_' + ex, exe, suite: 'examples')
endforeach
if urdfdom_dep.found()
  # links the compiled part of predik (predik/config.hpp)
  exe = executable('04_urdf_pose_ik', '04_urdf_pose_ik.cpp', dependencies: predik_lib_dep)
  test('example_04_urdf_pose_ik', exe, args: [robots_dir / 'panda.urdf'], suite: 'examples')
endif
if nlopt_dep.found()
  exe = executable('05_swap_solver', '05_swap_solver.cpp', dependencies: predik_lib_dep)  # with NLopt
  test('example_05_swap_solver', exe, suite: 'examples')
endif
