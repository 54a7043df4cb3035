// Multi-head self-attention, as torch.nn.MultiheadAttention computes it (batch_first, eval, no
// dropout, q = k = v = x):
//
//   [q | k | v] = x * in_proj_weight^T + in_proj_bias          in_proj packs q, k, v: [3 W, W]
//   per head h (columns h*hd .. (h+1)*hd, hd = W / Heads):
//     a = softmax(q_h k_h^T / sqrt(hd) + mask)                   causal mask: key j > query i is -inf
//     c_h = a v_h
//   y = [c_0 .. c_{H-1}] * out_proj.weight^T + out_proj.bias
//
//   SelfAttention<Batch, Tokens, Width, Heads, AttentionMask::causal> attn(weights);
//   attn.forward(x, y, scratch);      // x, y: (Batch*Tokens) x Width; sequences never mix
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "pamor/nn/linear.hpp"
#include "pamor/nn/matrix.hpp"
#include "pamor/nn/simd.hpp"

PAMOR_SIMD_BEGIN
namespace pamor::nn {

enum class AttentionMask : unsigned char { none, causal };

struct SelfAttentionWeights {
  LinearWeights in_proj;   ///< [3 W, W] with bias [3 W]
  LinearWeights out_proj;  ///< [W, W] with bias [W]
};

/// Scratch shared by every attention of one shape; the caller owns it (one per model, reused).
template <std::size_t Rows, std::size_t Width> struct SelfAttentionScratch {
  FixedMatrix<Rows, 3 * Width> qkv;
  FixedMatrix<Rows, Width> context;
};

namespace detail {

inline float dot(const float* a, const float* b, std::size_t n) noexcept {
  using Batch = xsimd::batch<float>;
  Batch acc(0.0f);
  const std::size_t full = n / Batch::size * Batch::size;
  for (std::size_t i = 0; i < full; i += Batch::size)
    acc = xsimd::fma(Batch::load_unaligned(a + i), Batch::load_unaligned(b + i), acc);
  float s = xsimd::hadd(acc);
  for (std::size_t i = full; i < n; ++i) s += a[i] * b[i];
  return s;
}

}  // namespace detail

template <std::size_t Batch, std::size_t Tokens, std::size_t Width, std::size_t Heads, AttentionMask Mask = AttentionMask::none>
class SelfAttention {
 public:
  static_assert(Width % Heads == 0, "the width must split evenly into heads");
  static constexpr std::size_t kRows = Batch * Tokens;
  static constexpr std::size_t kHeadDim = Width / Heads;
  using Scratch = SelfAttentionScratch<kRows, Width>;

  SelfAttention() = default;
  explicit SelfAttention(const SelfAttentionWeights& w, const std::string& what = "self-attention", ThreadPool* pool = nullptr)
      : in_proj_(w.in_proj, what + ".in_proj", pool), out_proj_(w.out_proj, what + ".out_proj", pool) {}

  /// y = attention(x); y may be x.
  void forward(const FixedMatrix<kRows, Width>& x, FixedMatrix<kRows, Width>& y, Scratch& s) const noexcept {
    in_proj_(x, s.qkv);
    const float scale = 1.0f / std::sqrt(float(kHeadDim));
    for (std::size_t b = 0; b < Batch; ++b)
      for (std::size_t h = 0; h < Heads; ++h)
        for (std::size_t i = 0; i < Tokens; ++i) attend(b * Tokens, h, i, scale, s);
    out_proj_(s.context, y);
  }

 private:
  // One query row of one head: softmax over the keys it may see, then the weighted sum of values.
  void attend(std::size_t first_row, std::size_t h, std::size_t i, float scale, Scratch& s) const noexcept {
    const std::size_t keys = Mask == AttentionMask::causal ? i + 1 : Tokens;
    const float* q = s.qkv.row(first_row + i) + h * kHeadDim;
    float weights[Tokens];
    float max_score = -INFINITY;
    for (std::size_t j = 0; j < keys; ++j) {
      weights[j] = detail::dot(q, s.qkv.row(first_row + j) + Width + h * kHeadDim, kHeadDim) * scale;
      max_score = weights[j] > max_score ? weights[j] : max_score;
    }
    float total = 0.0f;
    for (std::size_t j = 0; j < keys; ++j) total += (weights[j] = std::exp(weights[j] - max_score));
    float* c = s.context.row(first_row + i) + h * kHeadDim;
    for (std::size_t d = 0; d < kHeadDim; ++d) c[d] = 0.0f;
    for (std::size_t j = 0; j < keys; ++j) {
      const float a = weights[j] / total;
      const float* v = s.qkv.row(first_row + j) + 2 * Width + h * kHeadDim;
      for (std::size_t d = 0; d < kHeadDim; ++d) c[d] += a * v[d];
    }
  }

  Linear<Width, 3 * Width> in_proj_;
  Linear<Width, Width> out_proj_;
};

}  // namespace pamor::nn
PAMOR_SIMD_END
