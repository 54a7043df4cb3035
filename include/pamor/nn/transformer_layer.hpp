// Transformer encoder layers, matching torch.nn.TransformerEncoderLayer in eval mode and CLIP's
// ResidualAttentionBlock:
//
//   post-norm (norm_first=False):  x = norm1(x + attn(x));        x = norm2(x + ff(x))
//   pre-norm  (norm_first=True):   x = x + attn(norm1(x));        x = x + ff(norm2(x))
//   ff(x) = ff_out(act(ff_in(x)))   ff_in/ff_out = linear1/linear2 (torch), mlp.c_fc/mlp.c_proj (CLIP)
//
//   using Shape = LayerShape<Batch, Tokens, Width, Heads, FF>;
//   PostNormEncoderLayer<Shape>   the MVAE's layers (GELU)
//   PreNormEncoderLayer<Shape>    the priors' layers (GELU)
//   ClipResidualBlock<Shape>      CLIP's text transformer (pre-norm, QuickGELU, causal mask)
//   LayerStack<Layer, N>          N layers, each with its own weights, run in order
//
//   layer.forward(x, scratch);    // x: (Batch*Tokens) x Width, updated in place
//
// The scratch (activations between the sub-blocks) is owned by the caller and shared by all layers
// of a shape; the layers themselves hold only views of their weights.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "pamor/nn/activation.hpp"
#include "pamor/nn/attention.hpp"
#include "pamor/nn/layer_norm.hpp"
#include "pamor/nn/linear.hpp"
#include "pamor/nn/matrix.hpp"

namespace pamor::nn {

template <std::size_t Batch_, std::size_t Tokens_, std::size_t Width_, std::size_t Heads_, std::size_t FF_>
struct LayerShape {
  static constexpr std::size_t kBatch = Batch_;    ///< independent sequences (cond and uncond: 2)
  static constexpr std::size_t kTokens = Tokens_;  ///< tokens per sequence
  static constexpr std::size_t kWidth = Width_;    ///< d_model
  static constexpr std::size_t kHeads = Heads_;
  static constexpr std::size_t kFF = FF_;          ///< dim_feedforward
  static constexpr std::size_t kRows = Batch_ * Tokens_;
};

enum class NormPlacement : unsigned char { post, pre };

struct TransformerLayerWeights {
  SelfAttentionWeights attention;
  LayerNormWeights norm1;  ///< torch norm1 / CLIP ln_1
  LayerNormWeights norm2;  ///< torch norm2 / CLIP ln_2
  LinearWeights ff_in;     ///< [FF, W]
  LinearWeights ff_out;    ///< [W, FF]
};

template <class Shape> struct TransformerScratch {
  SelfAttentionScratch<Shape::kRows, Shape::kWidth> attention;
  FixedMatrix<Shape::kRows, Shape::kWidth> normed;
  FixedMatrix<Shape::kRows, Shape::kWidth> branch;
  FixedMatrix<Shape::kRows, Shape::kFF> hidden;
};

template <class Shape, NormPlacement Norm, Activation Act, AttentionMask Mask> class TransformerLayer {
 public:
  static constexpr std::size_t kRows = Shape::kRows;
  static constexpr std::size_t kWidth = Shape::kWidth;
  using Tokens = FixedMatrix<kRows, kWidth>;
  using Scratch = TransformerScratch<Shape>;

  TransformerLayer() = default;
  /// `pool` (optional) lends its threads to the layer's Linears.
  explicit TransformerLayer(const TransformerLayerWeights& w, const std::string& what = "transformer layer",
                            ThreadPool* pool = nullptr)
      : attention_(w.attention, what + ".attention", pool),
        norm1_(w.norm1, what + ".norm1"),
        norm2_(w.norm2, what + ".norm2"),
        ff_in_(w.ff_in, what + ".ff_in", pool),
        ff_out_(w.ff_out, what + ".ff_out", pool) {}

  void forward(Tokens& x, Scratch& s) const noexcept {
    if constexpr (Norm == NormPlacement::post) {
      attention_.forward(x, s.branch, s.attention);
      add_to(x, s.branch);
      norm1_.template forward<kRows>(x.data(), x.data());
      feed_forward(x, s);
      add_to(x, s.branch);
      norm2_.template forward<kRows>(x.data(), x.data());
    } else {
      norm1_.template forward<kRows>(x.data(), s.normed.data());
      attention_.forward(s.normed, s.branch, s.attention);
      add_to(x, s.branch);
      norm2_.template forward<kRows>(x.data(), s.normed.data());
      feed_forward(s.normed, s);
      add_to(x, s.branch);
    }
  }

 private:
  void feed_forward(const Tokens& in, Scratch& s) const noexcept {
    ff_in_(in, s.hidden);
    apply(Act, s.hidden.data(), s.hidden.kSize);
    ff_out_(s.hidden, s.branch);
  }
  static void add_to(Tokens& x, const Tokens& y) noexcept {
    for (std::size_t i = 0; i < Tokens::kSize; ++i) x.values[i] += y.values[i];
  }

  SelfAttention<Shape::kBatch, Shape::kTokens, Shape::kWidth, Shape::kHeads, Mask> attention_;
  LayerNorm<kWidth> norm1_, norm2_;
  Linear<kWidth, Shape::kFF> ff_in_;
  Linear<Shape::kFF, kWidth> ff_out_;
};

template <class Shape> using PostNormEncoderLayer = TransformerLayer<Shape, NormPlacement::post, Activation::gelu, AttentionMask::none>;
template <class Shape> using PreNormEncoderLayer = TransformerLayer<Shape, NormPlacement::pre, Activation::gelu, AttentionMask::none>;
template <class Shape> using ClipResidualBlock = TransformerLayer<Shape, NormPlacement::pre, Activation::quick_gelu, AttentionMask::causal>;

/// N layers of one kind, each bound to its own weights (torch's nn.TransformerEncoder deep-copies
/// one layer at construction; trained or re-drawn weights differ per layer).
template <class Layer, std::size_t N> class LayerStack {
 public:
  using Tokens = typename Layer::Tokens;
  using Scratch = typename Layer::Scratch;
  static constexpr std::size_t kLayers = N;

  LayerStack() = default;
  explicit LayerStack(const std::array<Layer, N>& layers) : layers_(layers) {}

  Layer& operator[](std::size_t i) noexcept { return layers_[i]; }
  const Layer& operator[](std::size_t i) const noexcept { return layers_[i]; }

  void forward(Tokens& x, Scratch& s) const noexcept {
    for (const Layer& layer : layers_) layer.forward(x, s);
  }

 private:
  std::array<Layer, N> layers_{};
};

}  // namespace pamor::nn
