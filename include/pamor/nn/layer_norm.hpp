// torch.nn.LayerNorm over the last dimension (eps 1e-5, biased variance, learned weight and bias).
//
//   LayerNorm<Width> norm({weight, bias});       // views of Width floats each
//   norm.forward<Rows>(x, y);                    // Rows x Width; y may be x (in place)
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "pamor/nn/simd.hpp"
#include "pamor/util/error.hpp"

PAMOR_SIMD_BEGIN
namespace pamor::nn {

struct LayerNormWeights {
  const float* weight = nullptr;  ///< [width]
  const float* bias = nullptr;    ///< [width]
};

template <std::size_t Width> class LayerNorm {
 public:
  static constexpr float kEps = 1e-5f;

  LayerNorm() = default;
  explicit LayerNorm(const LayerNormWeights& w, const std::string& what = "layer norm") : w_(w) {
    if (!w.weight || !w.bias) throw Error(what + ": weight and bias are both required");
  }

  template <std::size_t Rows> void forward(const float* x, float* y) const noexcept {
    for (std::size_t r = 0; r < Rows; ++r) normalize_row(x + r * Width, y + r * Width);
  }

 private:
  // Two passes (mean, then squared deviations), lane-parallel partial sums: as exact as torch's
  // float statistics without the cancellation of the one-pass E[x^2] - E[x]^2.
  void normalize_row(const float* x, float* y) const noexcept {
    using Batch = xsimd::batch<float>;
    constexpr std::size_t kFull = Width / Batch::size * Batch::size;
    Batch acc(0.0f);
    float sum = 0.0f;
    for (std::size_t i = 0; i < kFull; i += Batch::size) acc += Batch::load_unaligned(x + i);
    for (std::size_t i = kFull; i < Width; ++i) sum += x[i];
    const float mean = (xsimd::hadd(acc) + sum) / float(Width);

    acc = Batch(0.0f);
    sum = 0.0f;
    for (std::size_t i = 0; i < kFull; i += Batch::size) {
      const Batch d = Batch::load_unaligned(x + i) - mean;
      acc = xsimd::fma(d, d, acc);
    }
    for (std::size_t i = kFull; i < Width; ++i) sum += (x[i] - mean) * (x[i] - mean);
    const float variance = (xsimd::hadd(acc) + sum) / float(Width);
    const float rstd = 1.0f / std::sqrt(variance + kEps);

    for (std::size_t i = 0; i < kFull; i += Batch::size) {
      const Batch v = (Batch::load_unaligned(x + i) - mean) * rstd;
      xsimd::fma(v, Batch::load_unaligned(w_.weight + i), Batch::load_unaligned(w_.bias + i)).store_unaligned(y + i);
    }
    for (std::size_t i = kFull; i < Width; ++i) y[i] = (x[i] - mean) * rstd * w_.weight[i] + w_.bias[i];
  }

  LayerNormWeights w_{};
};

}  // namespace pamor::nn
PAMOR_SIMD_END
