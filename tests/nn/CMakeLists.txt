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

# The same parity tests at the other x86 vector widths, so each lane count's code path (and not only
# the build machine's) is checked: SSE2 (x86-64 baseline, 4 lanes) and AVX2 + FMA (8 lanes).
# (Not in sanitizer builds: the native variant already runs there, and these double the compile time.)
if(NOT PAMOR_SANITIZE AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  pamor_add_test(test_nn_sse2 test_nn_parity.cpp test_linear_formats.cpp)
  pamor_add_test(test_nn_avx2 test_nn_parity.cpp test_linear_formats.cpp)
  target_compile_options(test_nn_avx2 PRIVATE -mavx2 -mfma)
  list(APPEND _pamor_nn_tests test_nn_sse2 test_nn_avx2)

  # AVX2 + AVX-VNNI (int8 on 256-bit vpdpbusd). It is built on every x86-64 machine, so the code
  # always compiles, but run only where the CPU has AVX-VNNI (Intel since Alder Lake, AMD since
  # Zen 5); elsewhere ctest lists it as skipped, never as passed.
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mavxvnni PAMOR_CXX_HAS_MAVXVNNI)
  if(PAMOR_CXX_HAS_MAVXVNNI)
    set(_pamor_cpu_avxvnni OFF)
    if(EXISTS /proc/cpuinfo)
      file(STRINGS /proc/cpuinfo _pamor_flags REGEX "^flags" LIMIT_COUNT 1)
      if(_pamor_flags MATCHES "[ \t]avx_vnni( |$)")
        set(_pamor_cpu_avxvnni ON)
      endif()
    endif()
    if(_pamor_cpu_avxvnni)
      pamor_add_test(test_nn_avxvnni test_nn_parity.cpp test_linear_formats.cpp)
      list(APPEND _pamor_nn_tests test_nn_avxvnni)
    else()
      add_executable(test_nn_avxvnni test_nn_parity.cpp test_linear_formats.cpp)
      target_link_libraries(test_nn_avxvnni PRIVATE pamor::core GTest::gtest_main)
      target_compile_definitions(test_nn_avxvnni PRIVATE PAMOR_ASSETS_DIR="${PAMOR_ASSETS_DIR}" PAMOR_TEST_DATA_DIR="${PAMOR_TEST_DATA_DIR}"
                                 PAMOR_NN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
      pamor_target_warnings(test_nn_avxvnni)
      pamor_add_skipped_test(test_nn_avxvnni "this CPU lacks AVX-VNNI (built, not run)")
    endif()
    target_compile_options(test_nn_avxvnni PRIVATE -mavx2 -mfma -mavxvnni)
  else()
    pamor_add_skipped_test(test_nn_avxvnni "the compiler has no -mavxvnni")
  endif()
endif()

foreach(t IN LISTS _pamor_nn_tests)
  target_compile_definitions(${t} PRIVATE PAMOR_NN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()
pamor_target_simd(test_nn)
