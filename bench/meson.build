benchmark_dep = dependency('benchmark')
kdl_dep = dependency('orocos-kdl', required: get_option('kdl'))
bench_args = ['-DPREDIK_SHARED_DIR="' + shared_dir + '"']
# bench executables are added below by each layer

# ---- kinematics: predik vs KDL vs a literal dense-CMTM route (bench/bench_kinematics.cpp)
if kdl_dep.found() and urdfdom_dep.found()
  executable('bench_kinematics', 'bench_kinematics.cpp',
    dependencies: [predik_urdf_dep, benchmark_dep, kdl_dep],
    cpp_args: bench_args)
endif
