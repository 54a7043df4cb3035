// xsimd for the neural core, and one work-around around it.
//
// The instruction set is xsimd's compile-time default (cmake/PamorSimd.cmake sets -march). GCC
// 12.1/12.2 warn "'__Y' is used uninitialized" inside their own AVX-512 intrinsics (the
// deliberately undefined vectors of _mm512_undefined_*; GCC bug 105593, fixed in 12.3) wherever
// such an intrinsic is inlined, which -Werror turns into a failed build. Code that calls xsimd sits
// between PAMOR_SIMD_BEGIN and PAMOR_SIMD_END, which silence exactly those two warnings there; the
// include itself is wrapped too, for xsimd's out-of-line helpers (erf, exp); that holds whether or
// not Eigen has pulled in the intrinsic headers first.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#define PAMOR_SIMD_BEGIN                                          \
  _Pragma("GCC diagnostic push")                                  \
  _Pragma("GCC diagnostic ignored \"-Wuninitialized\"")           \
  _Pragma("GCC diagnostic ignored \"-Wmaybe-uninitialized\"")
#define PAMOR_SIMD_END _Pragma("GCC diagnostic pop")
#else
#define PAMOR_SIMD_BEGIN
#define PAMOR_SIMD_END
#endif

PAMOR_SIMD_BEGIN
#include <xsimd/xsimd.hpp>
PAMOR_SIMD_END
