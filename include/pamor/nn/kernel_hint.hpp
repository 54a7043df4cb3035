// Whether the CPU running this code could run a faster Linear kernel than the one this translation
// unit was compiled with (nn::linear_kernel_name()), and what to do about it.
//
//   if (const char* hint = pamor::nn::faster_kernel_hint()) std::fprintf(stderr, "%s\n", hint);
//
// The kernels are chosen at compile time from the target flags (detail/linear_panels.hpp), so a
// program built with the compiler's default x86-64 flags runs the SSE2 row kernels, about half the
// speed of the AVX2 / AVX-512 panels, on a CPU that has those. Asked at run time of the CPU
// (GCC / Clang's __builtin_cpu_supports, x86 only); elsewhere, and where nothing faster exists, nullptr.
#pragma once

#include "pamor/nn/linear.hpp"

namespace pamor::nn {

inline const char* faster_kernel_hint() noexcept {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(PAMOR_NN_PORTABLE_ONLY)
#if !defined(PAMOR_NN_PANELS512)
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw"))
    return "pamor: this CPU has AVX-512 but the neural core was compiled without it; compile with -march=native "
           "(CMake: link pamor::native) for the AVX-512 panel kernels";
#endif
#if !defined(PAMOR_NN_PANELS512) && !defined(PAMOR_NN_PANELS_VECTOR)
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    return "pamor: this CPU has AVX2 and FMA but the neural core was compiled without them; compile with -march=native "
           "(CMake: link pamor::native) for the AVX2 panel kernels";
#endif
#endif
  return nullptr;
}

}  // namespace pamor::nn
