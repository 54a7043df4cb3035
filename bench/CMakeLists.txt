# Benchmarks (executables, not tests). Add to the top-level CMakeLists.txt:
#   option(PAMOR_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
#   if(PAMOR_BUILD_BENCHMARKS) add_subdirectory(bench) endif()
include(${PROJECT_SOURCE_DIR}/cmake/PamorSimd.cmake)

add_executable(bench_linear bench_linear.cpp)
target_link_libraries(bench_linear PRIVATE pamor::core)
pamor_target_warnings(bench_linear)
pamor_target_simd(bench_linear)

add_executable(bench_primitive_layers bench_primitive_layers.cpp)
target_link_libraries(bench_primitive_layers PRIVATE pamor::core)
pamor_target_warnings(bench_primitive_layers)
pamor_target_simd(bench_primitive_layers)
