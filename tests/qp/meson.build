# tests of the qp layer (add executables with link_with: test_main, dependencies: test_deps, cpp_args: test_args)
