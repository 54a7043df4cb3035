# SIMD code generation for targets that run the neural core (include/pamor/nn).
#
# xsimd picks its instruction set at compile time from the compiler's target flags, so the flags
# decide between SSE2 (the x86-64 default), AVX2 and AVX-512. PAMOR_NATIVE=ON (the default for the
# project's own build) compiles for the building machine: -march=native on x86, -mcpu=native on
# aarch64 (NEON is baseline there; native adds the dot products the int8 kernel uses). Cross
# builds (the Jetson, cmake/aarch64-toolchain.cmake) get nothing here: the toolchain's -mcpu
# already names the target.
#
#   include(${PROJECT_SOURCE_DIR}/cmake/PamorSimd.cmake)
#   pamor_target_simd(<target> [PUBLIC])
#
# PUBLIC hands the flags on to whatever links the target (pamor::generator_presets: the layout of
# the Generator it compiles depends on them).
include_guard(GLOBAL)

option(PAMOR_NATIVE "Compile the neural core for this machine's CPU (-march=native on x86, -mcpu=native on aarch64)" ON)

function(pamor_target_simd target)
  set(scope PRIVATE)
  if(ARGV1 STREQUAL "PUBLIC")
    set(scope PUBLIC)
  endif()
  if(NOT PAMOR_NATIVE OR CMAKE_CROSSCOMPILING)
    return()
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    return()
  endif()
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i.86)$")
    set(flag -march=native)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
    set(flag -mcpu=native)  # NEON is baseline; this adds e.g. the dot products (int8 on sdot)
  else()
    return()
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(${target} INTERFACE ${flag})
  else()
    target_compile_options(${target} ${scope} ${flag})
  endif()
endfunction()
