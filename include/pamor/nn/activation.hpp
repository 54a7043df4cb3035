// Element-wise activations, in place over n contiguous floats (vectorised with xsimd):
//
//   gelu(x, n)         x * 0.5 * (1 + erf(x / sqrt 2))    torch's exact GELU (approximate="none")
//   quick_gelu(x, n)   x * sigmoid(1.702 x)              CLIP's QuickGELU
//   silu(x, n)         x * sigmoid(x)                    torch.nn.SiLU
//
// apply(Activation, x, n) picks one at run time for layers that are configured by an enum.
#pragma once

#include <cmath>
#include <cstddef>

#include "pamor/nn/simd.hpp"

PAMOR_SIMD_BEGIN
namespace pamor::nn {

enum class Activation : unsigned char { gelu, quick_gelu, silu };

namespace detail {

/// Runs f on full batches and on the scalar tail with the same formula (f is generic).
template <class F> inline void map_in_place(float* x, std::size_t n, F f) noexcept {
  using Batch = xsimd::batch<float>;
  const std::size_t full = n / Batch::size * Batch::size;
  for (std::size_t i = 0; i < full; i += Batch::size) f(Batch::load_unaligned(x + i)).store_unaligned(x + i);
  for (std::size_t i = full; i < n; ++i) x[i] = f(x[i]);
}

}  // namespace detail

inline void gelu(float* x, std::size_t n) noexcept {
  detail::map_in_place(x, n, [](auto v) {
    using std::erf;
    using xsimd::erf;
    return v * 0.5f * (1.0f + erf(v * 0.70710678118654752440f));
  });
}

inline void quick_gelu(float* x, std::size_t n) noexcept {
  detail::map_in_place(x, n, [](auto v) {
    using std::exp;
    using xsimd::exp;
    return v / (1.0f + exp(-1.702f * v));
  });
}

inline void silu(float* x, std::size_t n) noexcept {
  detail::map_in_place(x, n, [](auto v) {
    using std::exp;
    using xsimd::exp;
    return v / (1.0f + exp(-v));
  });
}

inline void apply(Activation a, float* x, std::size_t n) noexcept {
  switch (a) {
    case Activation::gelu: gelu(x, n); break;
    case Activation::quick_gelu: quick_gelu(x, n); break;
    case Activation::silu: silu(x, n); break;
  }
}

}  // namespace pamor::nn
PAMOR_SIMD_END
