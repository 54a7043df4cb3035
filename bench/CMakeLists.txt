# Micro-benchmarks (executables, not tests; PAMOR_BUILD_BENCHMARKS): the Linear kernel per weight
# format, and a primitive-sized layer stack, each against a read bandwidth measured in the same run.

add_executable(bench_linear bench_linear.cpp)
target_link_libraries(bench_linear PRIVATE pamor::core)
pamor_target_warnings(bench_linear)
pamor_target_simd(bench_linear)

add_executable(bench_primitive_layers bench_primitive_layers.cpp)
target_link_libraries(bench_primitive_layers PRIVATE pamor::core)
pamor_target_warnings(bench_primitive_layers)
pamor_target_simd(bench_primitive_layers)
