cli11_dep = dependency('CLI11')
fmt_dep = dependency('fmt')
json_dep = dependency('nlohmann_json')

predik_exe = executable('predik',
  'main.cpp', 'cmd_kinematics.cpp', 'cmd_qp.cpp', 'cmd_planar4.cpp', 'cmd_retarget.cpp', 'cmd_bvh.cpp',
  dependencies: [predik_lib_dep, cli11_dep, fmt_dep, json_dep],
  install: true)
