# The CPU variants of a dispatching pamor (PAMOR_CPU_DISPATCH=ON, x86-64 Linux with GCC or Clang):
# the whole tool is compiled once per variant into pamor-cli-<variant>.so, and `pamor` is a launcher
# (tools/pamor/launcher.cpp) that loads the fastest one the CPU runs. tools/pamor/cpu_variants.hpp
# lists the CPU features each variant's flags below let the compiler use; the two must agree (the
# dispatch tests run every variant under qemu on CPUs without the higher ones).
#
#   pamor_cpu_variant_flags(<variant> <out-var>)
include_guard(GLOBAL)

option(PAMOR_CPU_DISPATCH "x86-64: build the pamor tool once per CPU variant and pick one at start-up (docs/performance.md)" OFF)
set(PAMOR_CPU_VARIANTS "x86-64;avx2;avx2-vnni;avx512;avx512-vnni;avx512-bf16" CACHE STRING
    "With PAMOR_CPU_DISPATCH: the variants to compile (x86-64, avx2, avx2-vnni, avx512, avx512-vnni, avx512-bf16); x86-64 should stay, it runs everywhere")

function(pamor_cpu_variant_flags variant out)
  set(avx2 -mavx2 -mfma)
  set(avx512 ${avx2} -mavx512f -mavx512bw -mavx512cd -mavx512dq -mavx512vl)
  if(variant STREQUAL "x86-64")
    set(flags -march=x86-64)
  elseif(variant STREQUAL "avx2")
    set(flags -march=x86-64 ${avx2})
  elseif(variant STREQUAL "avx2-vnni")
    set(flags -march=x86-64 ${avx2} -mavxvnni)
  elseif(variant STREQUAL "avx512")
    set(flags -march=x86-64 ${avx512})
  elseif(variant STREQUAL "avx512-vnni")
    set(flags -march=x86-64 ${avx512} -mavx512vnni)
  elseif(variant STREQUAL "avx512-bf16")
    set(flags -march=x86-64 ${avx512} -mavx512vnni -mavx512bf16)
  else()
    message(FATAL_ERROR "PAMOR_CPU_VARIANTS: unknown variant '${variant}' (x86-64, avx2, avx2-vnni, avx512, avx512-vnni, avx512-bf16)")
  endif()
  set(${out} ${flags} PARENT_SCOPE)
endfunction()

if(PAMOR_CPU_DISPATCH)
  if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" OR CMAKE_CROSSCOMPILING)
    message(FATAL_ERROR "PAMOR_CPU_DISPATCH is for x86-64 hosts (an aarch64 build has one kernel: NEON)")
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" OR NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
    message(FATAL_ERROR "PAMOR_CPU_DISPATCH needs GCC or Clang on Linux (a version script keeps each variant's symbols apart)")
  endif()
  if(PAMOR_STATIC)
    message(FATAL_ERROR "PAMOR_CPU_DISPATCH loads its variants as shared modules: it cannot be combined with PAMOR_STATIC")
  endif()
  if(NOT PAMOR_CPU_VARIANTS)
    message(FATAL_ERROR "PAMOR_CPU_VARIANTS is empty")
  endif()
  foreach(v IN LISTS PAMOR_CPU_VARIANTS)
    pamor_cpu_variant_flags(${v} _unused)  # checks the name
  endforeach()
  # Each variant is a shared module, and the plugin libraries are linked into every one.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
