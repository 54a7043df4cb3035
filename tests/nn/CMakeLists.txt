# The neural building blocks against PyTorch (golden files from make_golden.py in data/) and the
# kernel's weight formats against a double-precision reference.

pamor_add_test(test_nn test_nn_parity.cpp test_linear_formats.cpp)
set(_pamor_nn_tests test_nn)
if(PAMOR_STATIC)
  # It counts allocations by defining malloc; a fully static link has libc's malloc in the same link.
  pamor_add_skipped_test(test_nn_no_alloc "PAMOR_STATIC: malloc cannot be interposed in a fully static link (the native build runs it)")
else()
  pamor_add_test(test_nn_no_alloc test_no_alloc.cpp)
  list(APPEND _pamor_nn_tests test_nn_no_alloc)
  pamor_target_simd(test_nn_no_alloc)
endif()

# The same parity tests at the other x86 vector widths and instruction sets, so each kernel (and not
# only the build machine's) is checked: SSE2 (x86-64 baseline, 4 lanes), AVX2 + FMA (8 lanes), and
# the two below.
# (Not in sanitizer builds: the native variant already runs there, and these double the compile time.)
if(NOT PAMOR_SANITIZE AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  pamor_add_test(test_nn_sse2 test_nn_parity.cpp test_linear_formats.cpp)
  pamor_add_test(test_nn_avx2 test_nn_parity.cpp test_linear_formats.cpp)
  target_compile_options(test_nn_avx2 PRIVATE -mavx2 -mfma)
  list(APPEND _pamor_nn_tests test_nn_sse2 test_nn_avx2)

  # Builds at flags the build machine's CPU may lack: compiled on every x86-64 machine, so the code
  # always compiles, but run only where /proc/cpuinfo lists every feature; elsewhere ctest lists
  # them as skipped, never as passed.
  #   AVX2 + AVX-VNNI (int8 on 256-bit vpdpbusd): Intel since Alder Lake, AMD since Zen 5.
  #   AVX-512 F/BW/CD/DQ/VL without VNNI or BF16 (Skylake-SP / X: int8 on vpmaddubsw, bf16 widened
  #   to fp32, in the panels of 32), where the native build of an AVX-512 machine with VNNI and
  #   BF16 runs the other two AVX-512 kernels.
  function(pamor_nn_isa_test name what flags cpu_flags)
    set(cpu "")
    if(EXISTS /proc/cpuinfo)
      file(STRINGS /proc/cpuinfo cpu REGEX "^flags" LIMIT_COUNT 1)
    endif()
    set(have ON)
    foreach(f IN LISTS cpu_flags)
      if(NOT cpu MATCHES "[ \t]${f}( |$)")
        set(have OFF)
      endif()
    endforeach()
    if(have)
      pamor_add_test(${name} test_nn_parity.cpp test_linear_formats.cpp)
    else()
      add_executable(${name} test_nn_parity.cpp test_linear_formats.cpp)
      target_link_libraries(${name} PRIVATE pamor::core GTest::gtest_main)
      target_compile_definitions(${name} PRIVATE PAMOR_ASSETS_DIR="${PAMOR_ASSETS_DIR}" PAMOR_TEST_DATA_DIR="${PAMOR_TEST_DATA_DIR}")
      pamor_target_warnings(${name})
      pamor_add_skipped_test(${name} "this CPU lacks ${what} (built, not run)")
    endif()
    target_compile_definitions(${name} PRIVATE PAMOR_NN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    target_compile_options(${name} PRIVATE ${flags})
  endfunction()

  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mavxvnni PAMOR_CXX_HAS_MAVXVNNI)
  if(PAMOR_CXX_HAS_MAVXVNNI)
    pamor_nn_isa_test(test_nn_avxvnni "AVX-VNNI" "-mavx2;-mfma;-mavxvnni" "avx_vnni")
  else()
    pamor_add_skipped_test(test_nn_avxvnni "the compiler has no -mavxvnni")
  endif()
  pamor_nn_isa_test(test_nn_avx512 "AVX-512 F/BW/CD/DQ/VL" "-mavx2;-mfma;-mavx512f;-mavx512bw;-mavx512cd;-mavx512dq;-mavx512vl"
                    "avx512f;avx512bw;avx512cd;avx512dq;avx512vl")
endif()

foreach(t IN LISTS _pamor_nn_tests)
  target_compile_definitions(${t} PRIVATE PAMOR_NN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()
pamor_target_simd(test_nn)
