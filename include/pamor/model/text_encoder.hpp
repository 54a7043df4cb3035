// CLIP's text transformer (docs/design.md §6): token ids -> unit 512-d embedding.
//   x = token_embedding[ids] + positional_embedding   (or token_embedding[token_map[ids]])
//   x = CLIP residual blocks (pre-norm, causal mask, QuickGELU)
//   e = ln_final(x[eot]) @ text_projection, then L2-normalised
// Runs when a prompt changes, not per denoising step; it still allocates nothing after loading.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "pamor/io/safetensors.hpp"
#include "pamor/model/architecture.hpp"
#include "pamor/model/mvae.hpp"
#include "pamor/nn/layer_norm.hpp"
#include "pamor/nn/linear.hpp"
#include "pamor/nn/load_weights.hpp"
#include "pamor/nn/transformer_layer.hpp"

namespace pamor::model {

template <class Text> class TextEncoder {
 public:
  static constexpr std::size_t kWidth = Text::kWidth;
  static constexpr std::size_t kContext = Text::kContext;
  using Shape = nn::LayerShape<1, kContext, kWidth, Text::kHeads, Text::kFF>;
  using Block = nn::ClipResidualBlock<Shape>;
  using Tokens = typename Block::Tokens;
  struct Scratch {
    Tokens tokens;
    typename Block::Scratch block;
  };

  TextEncoder() = default;
  /// `pool` (optional, must outlive the encoder) lends its threads to the big Linears.
  explicit TextEncoder(io::SafeTensors& f, nn::ThreadPool* pool = nullptr)
      : positions_(f.tensor<float>("positional_embedding", {kContext, kWidth})),
        ln_final_(nn::layer_norm_weights<kWidth>(f, "ln_final"), "ln_final"),
        projection_t_(kTextEmbedDim * kWidth) {
    load_token_table(f);
    for (std::size_t i = 0; i < Text::kLayers; ++i) {
      const std::string p = "transformer.resblocks." + std::to_string(i);
      blocks_[i] = Block(nn::clip_block_weights<kWidth, Text::kFF>(f, p), p, pool);
    }
    // text_projection is [width, 512] and used as x @ P; keep it transposed so it is an ordinary
    // torch-layout Linear without bias.
    const float* p = f.tensor<float>("text_projection", {kWidth, kTextEmbedDim});
    for (std::size_t i = 0; i < kWidth; ++i)
      for (std::size_t j = 0; j < kTextEmbedDim; ++j) projection_t_[j * kWidth + i] = p[i * kTextEmbedDim + j];
    nn::LinearWeights w;
    w.weight = projection_t_.data();
    projection_ = nn::Linear<kWidth, kTextEmbedDim>(w, "text_projection", pool);
  }
  TextEncoder(const TextEncoder&) = delete;  // projection_ points into projection_t_
  TextEncoder& operator=(const TextEncoder&) = delete;

  /// Whether the encoder has its own row for token `id`: always with the full table; with a
  /// compact one, unless `id` is sent to the shared row 0.
  bool knows_token(std::int32_t id) const noexcept {
    return id >= 0 && std::size_t(id) < kVocabSize && (!token_map_ || token_map_[id] != 0);
  }
  bool compact_vocabulary() const noexcept { return token_map_ != nullptr; }

  /// ids: kContext token ids (SOT, BPE, EOT, zero padding); eot: the EOT position. Returns false
  /// (and leaves `out` alone) if an id or the EOT position is out of range.
  template <class Observer = NoTrace>
  bool encode(const std::int32_t* ids, std::size_t eot, float* out, Scratch& s, Observer&& observe = {}) const noexcept {
    if (eot >= kContext) return false;
    for (std::size_t t = 0; t < kContext; ++t)
      if (ids[t] < 0 || std::size_t(ids[t]) >= kVocabSize) return false;
    for (std::size_t t = 0; t < kContext; ++t) {
      const std::size_t row = token_map_ ? std::size_t(token_map_[ids[t]]) : std::size_t(ids[t]);
      const float* e = token_embedding_ + row * kWidth;
      const float* p = positions_ + t * kWidth;
      float* x = s.tokens.row(t);
      for (std::size_t c = 0; c < kWidth; ++c) x[c] = e[c] + p[c];
    }
    observe(0, s.tokens);
    for (std::size_t i = 0; i < Text::kLayers; ++i) {
      blocks_[i].forward(s.tokens, s.block);
      observe(i + 1, s.tokens);
    }
    alignas(64) float normed[kWidth];
    ln_final_.template forward<1>(s.tokens.row(eot), normed);
    projection_.template forward<1>(normed, out);
    double norm = 0.0;
    for (std::size_t j = 0; j < kTextEmbedDim; ++j) norm += double(out[j]) * double(out[j]);
    const float inv = norm > 0.0 ? float(1.0 / std::sqrt(norm)) : 0.0f;
    for (std::size_t j = 0; j < kTextEmbedDim; ++j) out[j] *= inv;
    return true;
  }

 private:
  /// One row per vocabulary id (CLIP), or a compact table with a `token_map` [vocab] (int32)
  /// sending each id to its row (the shipped small encoder: ids it never learned share row 0).
  void load_token_table(const io::SafeTensors& f) {
    if (!f.contains("token_map")) {
      token_embedding_ = f.tensor<float>("token_embedding.weight", {kVocabSize, kWidth});
      return;
    }
    token_map_ = f.tensor<std::int32_t>("token_map", {kVocabSize});
    const auto table = f.tensor<float>("token_embedding.weight");
    if (table.shape.size() != 2 || table.shape[1] != kWidth || table.shape[0] == 0 || table.shape[0] > kVocabSize)
      throw Error(f.source() + ": token_embedding.weight must be [rows <= " + std::to_string(kVocabSize) + ", " +
                  std::to_string(kWidth) + "] with a token_map, got " + io::shape_string(table.shape));
    for (std::size_t i = 0; i < kVocabSize; ++i)
      if (token_map_[i] < 0 || std::size_t(token_map_[i]) >= table.shape[0])
        throw Error(f.source() + ": token_map[" + std::to_string(i) + "] = " + std::to_string(token_map_[i]) +
                    " is outside the " + std::to_string(table.shape[0]) + "-row embedding table");
    token_embedding_ = table.data;
  }

  const std::int32_t* token_map_ = nullptr;
  const float* token_embedding_ = nullptr;
  const float* positions_ = nullptr;
  nn::LayerNorm<kWidth> ln_final_;
  std::vector<float> projection_t_;
  nn::Linear<kWidth, kTextEmbedDim> projection_;
  std::array<Block, Text::kLayers> blocks_{};
};

template <class Text> void check_text_encoder_config(const io::SafeTensors& f) {
  ConfigCheck(f, "text_encoder")
      .expect("width", Text::kWidth)
      .expect("heads", Text::kHeads)
      .expect("layers", Text::kLayers)
      .expect("context", Text::kContext)
      .expect("vocab", kVocabSize)
      .expect("embed_dim", kTextEmbedDim);
}

}  // namespace pamor::model
