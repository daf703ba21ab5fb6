# tests of the retarget layer (add executables with link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test_retarget_io = executable('test_retarget_io', 'test_target_io.cpp', 'odr_second_tu.cpp',
  override_options: test_build, link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('retarget_io', test_retarget_io, suite: 'retarget')

if urdfdom_dep.found()
  # links the compiled part (predik/config.hpp): the tree IK instantiations are not compiled again here
  test_retarget = executable('test_retarget', 'test_retarget.cpp',
    override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep], cpp_args: test_args)
  test('retarget', test_retarget, suite: 'retarget', timeout: 600)
endif

if urdfdom_dep.found()
  # in this order: in one unity chunk (the sanitizer pass) an extern template declaration of
  # test_retarget_nomalloc_run.cpp must precede the definitions of the last two files
  test_retarget_nomalloc = executable('test_retarget_nomalloc',
    'test_retarget_nomalloc.cpp', 'test_retarget_nomalloc_run.cpp', 'test_retarget_nomalloc_methods.cpp',
    'test_retarget_nomalloc_newmark.cpp',
    override_options: test_build + (unity_san ? unity4 : unity2), link_with: [test_main, test_solvers], dependencies: [test_deps, predik_urdf_dep], cpp_args: test_args)
  test('retarget_nomalloc', test_retarget_nomalloc, suite: 'retarget')
endif

# the command line: bad input fails with a message, a tiny clip runs through
if get_option('cli') and urdfdom_dep.found()
  hrp4_urdf = robots_dir / 'hrp4_upper.urdf'
  test('retarget_cli_bad_field', predik_exe, suite: 'retarget', should_fail: true,
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/bad_field.csv'), '--out', meson.current_build_dir() / 'cli_bad'])
  test('retarget_cli_unknown_frame', predik_exe, suite: 'retarget', should_fail: true,
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/unknown_frame.csv'), '--out', meson.current_build_dir() / 'cli_unknown'])
  test('retarget_cli_bad_method', predik_exe, suite: 'retarget', should_fail: true,
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/tiny.csv'), '--method', 'euler', '--out', meson.current_build_dir() / 'cli_method'])
  test('retarget_cli_tiny', predik_exe, suite: 'retarget',
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/tiny.csv'), '--pre-roll', '0.1', '--no-plots', '--out', meson.current_build_dir() / 'cli_tiny'])
  test('retarget_cli_sweep_tiny', predik_exe, suite: 'retarget',
    args: ['retarget', '--urdf', hrp4_urdf, '--targets', files('data/tiny.csv'), '--pre-roll', '0.1', '--sweep', '--no-plots',
           '--sweep-vel-weights', '1e-3', '--sweep-acc-weights', '1e-3,1e-2', '--out', meson.current_build_dir() / 'cli_sweep'])
  test('valve_demo_cli_bad_center', predik_exe, suite: 'retarget', should_fail: true,
    args: ['valve-demo', '--out', meson.current_build_dir() / 'bad.csv', '--center', '1,2'])
endif

# hostile input: the readers, the valve demo, the driver and the metrics
if urdfdom_dep.found()
  test_retarget_hostile = executable('test_retarget_hostile', 'test_hostile_input.cpp',
    override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep], cpp_args: test_args)
  test('retarget_hostile', test_retarget_hostile, suite: 'retarget')
endif
# each refused before any work, with one 'predik: error:' line naming the option or file (exit 1)
if get_option('cli') and is_variable('check_cli_kinematics')
  rdata = meson.current_source_dir() / 'data'
  tiny_csv = rdata / 'tiny.csv'
  rout = meson.current_build_dir() / 'cli_hostile'
  rt_bad = {
    'zero_dof': ['fixed_only.urdf: the robot has no moving joint', ['--urdf', rdata / 'fixed_only.urdf', '--targets', rdata / 'unknown_frame.csv']],
    'pre_roll': ['--pre-roll 1e+300: must be in [0, 1e+06] s', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--pre-roll', '1e300']],
    'long_span': ['long_span.csv: 10000 s of motion and a 3 s pre-roll at --dt 0.005 s make 2.0006e+06 IK steps per run, more than --max-steps 100000', ['--urdf', hrp4_urdf, '--targets', rdata / 'long_span.csv']],
    'tiny_dt': ['--dt 1e-09: must be in [1e-06, 1] s', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--dt', '1e-9']],
    'snapshots_0': ['--snapshots 0: must be at least 1', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--snapshots', '0']],
    'snapshots_many': ['--snapshots 1000000: more than the 5 instants of the run', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--snapshots', '1000000']],
    'knot_spacing': ['--knot-spacing 1e-09: must be in [4 dt, 1000] s', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--method', 'bspline', '--knot-spacing', '1e-9']],
    'vel_weight': ['--vel-weight -1: must be in [0, 1e+12]', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--vel-weight=-1']],
    'acc_weight': ['--acc-weight -1: must be in [0, 1e+12]', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--acc-weight=-1']],
    'posture_weight': ['--posture-weight -1: must be in [0, 1e+12]', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--posture-weight=-1']],
    'gain': ['--gain 1e+300: must be in [0, 1e+06] 1/s', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--gain', '1e300']],
    'huge_quaternion': ['huge_quaternion.csv:3: frame \'l_hand\': quaternion norm inf is too large', ['--urdf', hrp4_urdf, '--targets', rdata / 'huge_quaternion.csv']],
    'huge_position': ['huge_position.csv:3: column 3 (\'l_hand.py\'): position 1e+300 m is out of range', ['--urdf', hrp4_urdf, '--targets', rdata / 'huge_position.csv']],
    'joints_unknown': ['--joints: the robot has no joint \'R_ELBOW\' (its moving joints: CHEST_P,', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--joints', 'R_ELBOW_P,R_ELBOW']],
    'joints_empty': ['--joints \'R_ELBOW_P,\': an empty joint name', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--joints', 'R_ELBOW_P,']],
    'time_scale_zero': ['--time-scale 0: must be in [0.001, 1000]', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--time-scale', '0']],
    'time_scale_nan': ['--time-scale nan: must be in [0.001, 1000]', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--time-scale', 'nan']],
    'sweep_bad_weight': ['--sweep-acc-weights: \'x\' is not a finite number', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--sweep', '--sweep-acc-weights', '1e-3,x']],
    'sweep_negative_weight': ['--sweep-vel-weights -1: must be in [0, 1e+12]', ['--urdf', hrp4_urdf, '--targets', tiny_csv, '--sweep', '--sweep-vel-weights=-1']],
    'targets_directory': ['it is a directory', ['--urdf', hrp4_urdf, '--targets', rdata]],
  }
  foreach name, spec : rt_bad
    test('retarget_cli_bad_' + name, check_cli_kinematics, suite: 'retarget',
      args: ['--expect-error', spec[0], predik_exe, 'retarget', '--out', rout] + spec[1])
  endforeach
  test('retarget_cli_bad_out_is_file', check_cli_kinematics, suite: 'retarget',
    args: ['--expect-error', '--out \'' + tiny_csv + '\': exists and is not a directory', predik_exe, 'retarget',
           '--urdf', hrp4_urdf, '--targets', tiny_csv, '--out', tiny_csv])
  vd_bad = {
    'amplitude_nan': ['--amplitude nan: must be in', ['--amplitude', 'nan']],
    'cycles_inf': ['--cycles inf: must be in', ['--cycles', 'inf']],
    'duration': ['--duration 1e+06 s at --rate 100 Hz: 1e+08 samples, more than --max-samples 1e+06', ['--duration', '1e6']],
  }
  foreach name, spec : vd_bad
    test('valve_demo_cli_bad_' + name, check_cli_kinematics, suite: 'retarget',
      args: ['--expect-error', spec[0], predik_exe, 'valve-demo', '--out', meson.current_build_dir() / 'vd_bad.csv'] + spec[1])
  endforeach
endif

# only the joints on the task frames' root paths (or a list) are QP variables
if urdfdom_dep.found()
  test_retarget_joints = executable('test_retarget_joints', 'test_joint_selection.cpp',
    override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep], cpp_args: test_args)
  test('retarget_joints', test_retarget_joints, suite: 'retarget')
endif

# feasibility of a target motion before solving: reach of each frame's chain, peak speeds against the limits
if urdfdom_dep.found()
  test_retarget_feasibility = executable('test_retarget_feasibility', 'test_feasibility.cpp',
    override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep, dependency('nlohmann_json')], cpp_args: test_args)
  test('retarget_feasibility', test_retarget_feasibility, suite: 'retarget')
endif

# the weight sweep (tracking error against smoothness per method and weight)
if urdfdom_dep.found()
  test_retarget_sweep = executable('test_retarget_sweep', 'test_sweep.cpp',
    override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep], cpp_args: test_args)
  test('retarget_sweep', test_retarget_sweep, suite: 'retarget')
endif
