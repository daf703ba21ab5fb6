# numbered examples, compiled by the build (and run as tests, so they cannot rot)
foreach ex : ['01_forward_kinematics', '02_jacobian_derivatives']
  exe = executable(ex, ex + '.cpp', dependencies: predik_dep)
  test('example_' + ex, exe, suite: 'examples')
endforeach
