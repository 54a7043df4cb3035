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
endif()

foreach(t IN LISTS _pamor_nn_tests)
  target_compile_definitions(${t} PRIVATE PAMOR_NN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()
pamor_target_simd(test_nn)
