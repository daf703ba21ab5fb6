benchmark_dep = dependency('benchmark')
kdl_dep = dependency('orocos-kdl', required: get_option('kdl'))
bench_args = ['-DPREDIK_SOURCE_DIR="' + meson.project_source_root() + '"']
# bench executables are added below by each layer

# ---- kinematics: predik vs KDL vs a literal dense-CMTM route (bench/bench_kinematics.cpp)
if kdl_dep.found() and urdfdom_dep.found()
  executable('bench_kinematics', 'bench_kinematics.cpp',
    dependencies: [predik_urdf_dep, benchmark_dep, kdl_dep],
    cpp_args: bench_args)
endif

# ---- qp: ActiveSetSolver vs NLopt SLSQP, IK-shaped and Maros-Meszaros QPs (bench/bench_qp.cpp)
executable('bench_qp', 'bench_qp.cpp',
  dependencies: [predik_nlopt_dep, benchmark_dep, dependency('nlohmann_json')],
  cpp_args: bench_args)

# ---- retarget: IK step time on the shipped humanoid, 60 s clip throughput (bench/bench_retarget.cpp)
if urdfdom_dep.found()
  executable('bench_retarget', 'bench_retarget.cpp',
    dependencies: [predik_urdf_dep, benchmark_dep, dependency('nlohmann_json')],
    cpp_args: bench_args)
endif

# ---- ik: one PredictiveIK step per method (planar arm), 800-step planar run, Panda 6-D pose (bench/bench_ik.cpp)
executable('bench_ik', 'bench_ik.cpp',
  dependencies: [predik_urdf_dep, benchmark_dep],
  cpp_args: bench_args)

# ---- urdf: loading time against the document's size, and urdfdom's parse alone (bench/bench_urdf.cpp)
if urdfdom_dep.found()
  executable('bench_urdf', 'bench_urdf.cpp',
    dependencies: [predik_urdf_dep, benchmark_dep],
    cpp_args: bench_args)
endif

# ---- qp: dumps stretches of real IK QPs into tests/data/qp_sequences/ (bench/dump_ik_qps.cpp)
if urdfdom_dep.found()
  executable('dump_ik_qps', 'dump_ik_qps.cpp',
    include_directories: include_directories('../src'),
    dependencies: [predik_urdf_dep],
    cpp_args: bench_args)
endif
