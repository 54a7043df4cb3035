# The launcher's CPU detection, in every x86-64 build; and, in a PAMOR_CPU_DISPATCH build, the
# dispatching pamor itself: each variant natively and under qemu on CPUs without the higher ones.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT CMAKE_CROSSCOMPILING)
  pamor_add_test(test_cpu_variants test_cpu_variants.cpp)
  target_include_directories(test_cpu_variants PRIVATE ${PROJECT_SOURCE_DIR}/tools/pamor)
endif()

if(PAMOR_CPU_DISPATCH AND TARGET pamor)
  # An AVX-512 instruction, so the test can show that qemu's CPU really lacks what it says.
  add_executable(avx512_probe avx512_probe.cpp)
  target_compile_options(avx512_probe PRIVATE -mavx512f)
  find_program(PAMOR_QEMU_X86_64 qemu-x86_64)
  string(REPLACE ";" "," _variants "${PAMOR_CPU_VARIANTS}")
  add_test(NAME dispatch_variants
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dispatch_test.sh $<TARGET_FILE:pamor> ${_variants} ${PROJECT_SOURCE_DIR}/weights/pamor-small
            $<TARGET_FILE:avx512_probe> "${PAMOR_QEMU_X86_64}" ${CMAKE_BINARY_DIR})
  set_tests_properties(dispatch_variants PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)
endif()
