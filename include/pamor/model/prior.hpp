// A diffusion prior (docs/design.md §6): predicts the clean latent from the token sequence
//   [c, t, h1, h2, z_t] + pos -> pre-norm layers -> final_norm -> latent_out(token 4)
// c is cond_in(condition) (512-d text embedding or a scalar) or the learned null token; t is the
// timestep MLP of the ORIGINAL step index; h1, h2 the normalised history frames; z_t the noisy
// latent in the scaled space.
//
// The conditional and unconditional predictions run as one batch of 2, so the weights stream once
// per denoising step; `predict_uncond` runs batch 1 (the text prior's base when its guidance is 0).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pamor/io/safetensors.hpp"
#include "pamor/model/architecture.hpp"
#include "pamor/model/mvae.hpp"
#include "pamor/nn/embedding.hpp"
#include "pamor/nn/layer_norm.hpp"
#include "pamor/nn/linear.hpp"
#include "pamor/nn/load_weights.hpp"
#include "pamor/nn/transformer_layer.hpp"

namespace pamor::model {

enum class Condition : unsigned char { text, valence, arousal };

inline const char* condition_name(Condition c) noexcept {
  return c == Condition::text ? "text" : c == Condition::valence ? "valence" : "arousal";
}

/// Activations of one prior evaluation at a batch of 1 or 2; the same for every condition, so one
/// scratch serves all three priors.
template <class Motion, std::size_t Batch> struct PriorScratch {
  using Layer = nn::PreNormEncoderLayer<nn::LayerShape<Batch, 5, Motion::kWidth, Motion::kHeads, Motion::kFF>>;
  typename Layer::Tokens tokens;
  typename Layer::Scratch layer;
};

template <class Motion, std::size_t CondDim> class Prior {
 public:
  static constexpr std::size_t kWidth = Motion::kWidth;
  static constexpr std::size_t kTokens = 5;
  static constexpr std::size_t kCondDim = CondDim;
  template <std::size_t Batch> using Shape = nn::LayerShape<Batch, kTokens, kWidth, Motion::kHeads, Motion::kFF>;
  template <std::size_t Batch> using Layer = nn::PreNormEncoderLayer<Shape<Batch>>;
  template <std::size_t Batch> using Scratch = PriorScratch<Motion, Batch>;

  Prior() = default;
  /// `pool` (optional, must outlive the prior) lends its threads to the big Linears.
  explicit Prior(io::SafeTensors& f, nn::ThreadPool* pool = nullptr)
      : cond_in_(nn::linear_weights<CondDim, kWidth>(f, "cond_in"), "cond_in", pool),
        time_(nn::TimestepMlpWeights{nn::linear_weights<kWidth, kWidth>(f, "time_in"),
                                     nn::linear_weights<kWidth, kWidth>(f, "time_out")},
              "time", pool),
        history_in_(nn::linear_weights<kFeatures, kWidth>(f, "history_in"), "history_in", pool),
        latent_in_(nn::linear_weights<kLatentDim, kWidth>(f, "latent_in"), "latent_in", pool),
        final_norm_(nn::layer_norm_weights<kWidth>(f, "final_norm"), "final_norm"),
        latent_out_(nn::linear_weights<kWidth, kLatentDim>(f, "latent_out"), "latent_out", pool),
        null_token_(f.tensor<float>("null_token", {kWidth})),
        pos_(f.tensor<float>("pos", {kTokens, kWidth})) {
    // The t token depends on the step alone: evaluated once per training step here (the same
    // code as live, so the same bits), a row copy per step afterwards instead of 2 Linears and
    // Width/2 double-precision sin/cos.
    time_tokens_.resize(std::size_t(kTrainSteps) * kWidth);
    for (int step = 0; step < kTrainSteps; ++step) time_.forward(step, time_tokens_.data() + std::size_t(step) * kWidth);
    for (std::size_t i = 0; i < Motion::kPriorLayers; ++i) {
      const std::string p = "layers." + std::to_string(i);
      const auto w = nn::torch_encoder_layer_weights<kWidth, Motion::kFF>(f, p);
      pair_layers_[i] = Layer<2>(w, p, pool);
      single_layers_[i] = Layer<1>(w, p, pool);
    }
  }

  /// Row 0 conditional on `cond` (CondDim floats), row 1 unconditional; both at `step` with the same
  /// history (2 x 69 normalised) and noisy latent (128, scaled). out: 2 x 128.
  template <class Observer = NoTrace>
  void predict_pair(const float* cond, int step, const float* history, const float* z_t, float* out, Scratch<2>& s,
                    Observer&& observe = {}) const noexcept {
    embed_shared(step, history, z_t, s.tokens.row(0));
    std::copy(s.tokens.row(1), s.tokens.row(kTokens), s.tokens.row(kTokens + 1));
    cond_in_.template forward<1>(cond, s.tokens.row(0));
    std::copy(null_token_, null_token_ + kWidth, s.tokens.row(kTokens));
    run<2>(s, out, observe);
  }

  /// The unconditional prediction alone (batch 1). out: 128.
  template <class Observer = NoTrace>
  void predict_uncond(int step, const float* history, const float* z_t, float* out, Scratch<1>& s,
                      Observer&& observe = {}) const noexcept {
    embed_shared(step, history, z_t, s.tokens.row(0));
    std::copy(null_token_, null_token_ + kWidth, s.tokens.row(0));
    run<1>(s, out, observe);
  }

 private:
  // Tokens 1..4 of a sequence starting at `seq` (token 0 is filled by the caller).
  void embed_shared(int step, const float* history, const float* z_t, float* seq) const noexcept {
    if (step >= 0 && step < kTrainSteps && !time_tokens_.empty()) {
      const float* t = time_tokens_.data() + std::size_t(step) * kWidth;
      std::copy(t, t + kWidth, seq + 1 * kWidth);
    } else {
      time_.forward(step, seq + 1 * kWidth);
    }
    history_in_.template forward<kHistoryFrames>(history, seq + 2 * kWidth);
    latent_in_.template forward<1>(z_t, seq + 4 * kWidth);
  }

  template <std::size_t Batch, class Observer> void run(Scratch<Batch>& s, float* out, Observer& observe) const noexcept {
    nn::add_positions<Batch, kTokens, kWidth>(s.tokens, pos_);
    observe(0, s.tokens);
    for (std::size_t i = 0; i < Motion::kPriorLayers; ++i) {
      if constexpr (Batch == 2) pair_layers_[i].forward(s.tokens, s.layer);
      else single_layers_[i].forward(s.tokens, s.layer);
      observe(i + 1, s.tokens);
    }
    // Only the latent token of each sequence is read out; layer norm is per token.
    alignas(64) float normed[Batch * kWidth];
    for (std::size_t b = 0; b < Batch; ++b) final_norm_.template forward<1>(s.tokens.row(b * kTokens + 4), normed + b * kWidth);
    latent_out_.template forward<Batch>(normed, out);
  }

  nn::Linear<CondDim, kWidth> cond_in_;
  nn::TimestepMlp<kWidth> time_;
  nn::Linear<kFeatures, kWidth> history_in_;
  nn::Linear<kLatentDim, kWidth> latent_in_;
  nn::LayerNorm<kWidth> final_norm_;
  nn::Linear<kWidth, kLatentDim> latent_out_;
  const float* null_token_ = nullptr;
  const float* pos_ = nullptr;
  std::vector<float> time_tokens_;  ///< kTrainSteps x kWidth: time_(step) for every step
  std::array<Layer<2>, Motion::kPriorLayers> pair_layers_{};
  std::array<Layer<1>, Motion::kPriorLayers> single_layers_{};
};

template <class Motion> using TextPrior = Prior<Motion, kTextEmbedDim>;
template <class Motion> using ScalarPrior = Prior<Motion, 1>;

/// Checks a prior file's config (architecture and condition) against the compiled one.
template <class Motion> void check_prior_config(const io::SafeTensors& f, Condition c) {
  ConfigCheck check(f, "prior");
  check.expect("d_model", Motion::kWidth)
      .expect("ff", Motion::kFF)
      .expect("heads", Motion::kHeads)
      .expect("layers", Motion::kPriorLayers)
      .expect("latent", kLatentDim)
      .expect("features", kFeatures)
      .expect("history", kHistoryFrames)
      .expect("steps", std::size_t(kTrainSteps));
  if (check.text("condition") != condition_name(c))
    throw Error(f.source() + ": a '" + check.text("condition") + "' prior where a '" + condition_name(c) + "' prior belongs");
}

}  // namespace pamor::model
