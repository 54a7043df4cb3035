# SIMD code generation for targets that run the neural core (include/pamor/nn).
#
# xsimd picks its instruction set at compile time from the compiler's target flags, so the flags
# decide between SSE2 (the x86-64 default), AVX2 and AVX-512. PAMOR_NATIVE=ON (the default for the
# project's own build) compiles for the building machine with -march=native on x86. Cross builds
# (the Jetson, cmake/aarch64-toolchain.cmake) get nothing here: the toolchain's -mcpu already names
# the target and NEON is part of aarch64's baseline.
#
#   include(${PROJECT_SOURCE_DIR}/cmake/PamorSimd.cmake)
#   pamor_target_simd(<target> [PUBLIC])
#
# PUBLIC hands the flags on to whatever links the target (pamor::generator_presets: the layout of
# the Generator it compiles depends on them).
include_guard(GLOBAL)

option(PAMOR_NATIVE "Compile the neural core for this machine's CPU (-march=native on x86)" ON)

function(pamor_target_simd target)
  set(scope PRIVATE)
  if(ARGV1 STREQUAL "PUBLIC")
    set(scope PUBLIC)
  endif()
  if(NOT PAMOR_NATIVE OR CMAKE_CROSSCOMPILING)
    return()
  endif()
  if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i.86)$")
    return()
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    return()
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(${target} INTERFACE -march=native)
  else()
    target_compile_options(${target} ${scope} -march=native)
  endif()
endfunction()
