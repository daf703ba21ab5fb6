benchmark_dep = dependency('benchmark')
kdl_dep = dependency('orocos-kdl', required: get_option('kdl'))
bench_args = ['-DPREDIK_SHARED_DIR="' + shared_dir + '"']
# bench executables are added below by each layer
