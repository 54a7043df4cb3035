// Token embeddings that are not a plain Linear:
//
//   add_positions<Batch, Tokens, Width>(x, positions)   x[b*Tokens + t] += positions[t] (learned, Tokens x Width)
//   timestep_embedding<Width>(step, out)                the sinusoidal embedding of a diffusion step
//   TimestepMlp<Width>                                  Linear -> SiLU -> Linear applied to it
//
// The timestep embedding follows the project's convention (docs/design.md §7: the network sees the ORIGINAL
// step index 0..99): half = Width/2, freq_i = exp(-ln(10000) i / half), emb = [cos(t freq), sin(t freq)].
// It is evaluated in double and rounded to float at the end, as the PyTorch reference does
// (training/pamor_train/prior.py), so both sides agree to the last bit in all but rare ties.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "pamor/nn/activation.hpp"
#include "pamor/nn/linear.hpp"
#include "pamor/nn/matrix.hpp"

namespace pamor::nn {

template <std::size_t Batch, std::size_t Tokens, std::size_t Width>
inline void add_positions(FixedMatrix<Batch * Tokens, Width>& x, const float* positions) noexcept {
  for (std::size_t b = 0; b < Batch; ++b)
    for (std::size_t t = 0; t < Tokens; ++t) {
      float* row = x.row(b * Tokens + t);
      const float* pos = positions + t * Width;
      for (std::size_t c = 0; c < Width; ++c) row[c] += pos[c];
    }
}

template <std::size_t Width> inline void timestep_embedding(int step, float* out) noexcept {
  static_assert(Width % 2 == 0, "the timestep embedding needs an even width");
  constexpr std::size_t kHalf = Width / 2;
  const double log_base = std::log(10000.0);
  for (std::size_t i = 0; i < kHalf; ++i) {
    const double arg = double(step) * std::exp(-log_base * double(i) / double(kHalf));
    out[i] = float(std::cos(arg));
    out[kHalf + i] = float(std::sin(arg));
  }
}

struct TimestepMlpWeights {
  LinearWeights first;   ///< [W, W]
  LinearWeights second;  ///< [W, W]
};

/// t-token = second(SiLU(first(timestep_embedding(step)))).
template <std::size_t Width> class TimestepMlp {
 public:
  TimestepMlp() = default;
  explicit TimestepMlp(const TimestepMlpWeights& w, const std::string& what = "timestep mlp", ThreadPool* pool = nullptr)
      : first_(w.first, what + ".first", pool), second_(w.second, what + ".second", pool) {}

  /// Writes the Width-float token for `step` to out.
  void forward(int step, float* out) const noexcept {
    alignas(64) float embedding[Width];
    alignas(64) float hidden[Width];
    timestep_embedding<Width>(step, embedding);
    first_.template forward<1>(embedding, hidden);
    silu(hidden, Width);
    second_.template forward<1>(hidden, out);
  }

 private:
  Linear<Width, Width> first_;
  Linear<Width, Width> second_;
};

}  // namespace pamor::nn
