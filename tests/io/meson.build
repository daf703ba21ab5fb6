# tests of the io layer: BVH motion capture files
test_bvh = executable('test_bvh', 'test_bvh.cpp',
  override_options: test_build, link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('bvh', test_bvh, suite: 'io')

# the synthetic upper-body motion-capture clip (include/predik/retarget/human_clip.hpp)
test_human_clip = executable('test_human_clip', 'test_human_clip.cpp',
  override_options: test_build, link_with: test_main, dependencies: test_deps, cpp_args: test_args)
test('human_clip', test_human_clip, suite: 'io')

# the human-to-robot map (needs urdfdom for the robots, nlohmann-json for the map files);
# this and the failed-step test link the compiled part (predik/config.hpp)
if urdfdom_dep.found()
  test_bvh_map = executable('test_bvh_map', 'test_bvh_map.cpp',
    override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep, dependency('nlohmann_json')], cpp_args: test_args)
  test('bvh_map', test_bvh_map, suite: 'io')
endif

# the command line on the shipped robots with the shipped clip; bad map files fail with a message
if get_option('cli') and urdfdom_dep.found()
  check_bvh_cli = executable('check_bvh_cli', 'check_bvh_cli.cpp')
  clip = meson.project_source_root() / 'data' / 'motions' / 'upper_body_reach.bvh'
  foreach robot : ['hrp4_upper', 'jvrc1']
    test('bvh_cli_' + robot, check_bvh_cli, suite: 'io', timeout: 300, depends: predik_exe,
      args: [predik_exe.full_path(), robots_dir / robot + '.urdf', robots_dir / robot + '.map.json', clip,
             meson.current_build_dir() / 'cli_' + robot])
  endforeach
  foreach bad : ['missing_anchor', 'bad_axis', 'unknown_link', 'not_json']
    test('bvh_cli_bad_map_' + bad, predik_exe, suite: 'io', should_fail: true,
      args: ['bvh-targets', '--bvh', clip, '--map', files('data/maps/' + bad + '.json'), '--urdf', robots_dir / 'hrp4_upper.urdf',
             '--out', meson.current_build_dir() / 'bad_' + bad + '.csv'])
  endforeach
  test('bvh_cli_retarget_no_map', predik_exe, suite: 'io', should_fail: true,
    args: ['retarget', '--urdf', robots_dir / 'hrp4_upper.urdf', '--bvh', clip, '--out', meson.current_build_dir() / 'no_map'])
endif

# retargeting with failing IK steps: braking within the limits, listed failures, replayable QP files
if urdfdom_dep.found()
  test_retarget_failures = executable('test_retarget_failures', 'test_retarget_failures.cpp',
    override_options: test_build, link_with: test_main, dependencies: [test_deps, predik_lib_dep, dependency('nlohmann_json')], cpp_args: test_args)
  test('retarget_failures', test_retarget_failures, suite: 'io', timeout: 300)
endif
