// The motion VAE (docs/design.md §6): one 128-d latent per 10-frame window (2 history + 8 future frames of
// normalised 69-d features). Only the decoder runs while generating; the encoder is here for
// tools and for the parity tests.
//
//   encoder: [mu_tok, logvar_tok, frame_in(x_0..x_9)] + pos -> post-norm layers -> mu_out(tok 0), logvar_out(tok 1)
//   decoder: [latent_in(z), history_in(h1), history_in(h2), queries_0..7] + pos -> post-norm layers
//            -> frame_out(tokens 3..10) = 8 normalised future frames
//
// Both evaluate without allocating; an optional observer sees the tokens after embedding and after
// every layer (the parity tests compare those with the PyTorch trace).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>

#include "pamor/io/safetensors.hpp"
#include "pamor/model/architecture.hpp"
#include "pamor/nn/embedding.hpp"
#include "pamor/nn/linear.hpp"
#include "pamor/nn/load_weights.hpp"
#include "pamor/nn/transformer_layer.hpp"

namespace pamor::model {

/// Observers get (stage, tokens): stage 0 = embedded tokens, stage i = after layer i.
struct NoTrace {
  template <class Tokens> void operator()(std::size_t, const Tokens&) const noexcept {}
};

/// Per-dimension feature normalisation and the latent scale, stored with the MVAE.
class FeatureNormalizer {
 public:
  FeatureNormalizer() = default;
  explicit FeatureNormalizer(const io::SafeTensors& f)
      : mean_(f.tensor<float>("norm.mean", {kFeatures})),
        std_(f.tensor<float>("norm.std", {kFeatures})),
        latent_scale_(*f.tensor<float>("latent_scale", {1})) {
    for (std::size_t i = 0; i < kFeatures; ++i)
      if (!(std_[i] > 0.0f)) throw Error(f.source() + ": tensor 'norm.std': entry " + std::to_string(i) + " is not positive");
    if (!(latent_scale_ > 0.0f)) throw Error(f.source() + ": tensor 'latent_scale' is not positive");
  }
  void normalize(const float* x, float* out) const noexcept {
    for (std::size_t i = 0; i < kFeatures; ++i) out[i] = (x[i] - mean_[i]) / std_[i];
  }
  void denormalize(const float* x, float* out) const noexcept {
    for (std::size_t i = 0; i < kFeatures; ++i) out[i] = x[i] * std_[i] + mean_[i];
  }
  float latent_scale() const noexcept { return latent_scale_; }

 private:
  const float* mean_ = nullptr;
  const float* std_ = nullptr;
  float latent_scale_ = 1.0f;
};

template <class Motion> class MvaeDecoder {
 public:
  static constexpr std::size_t kWidth = Motion::kWidth;
  static constexpr std::size_t kTokens = 1 + kHistoryFrames + kFutureFrames;
  using Shape = nn::LayerShape<1, kTokens, kWidth, Motion::kHeads, Motion::kFF>;
  using Layer = nn::PostNormEncoderLayer<Shape>;
  using Tokens = typename Layer::Tokens;
  struct Scratch {
    Tokens tokens;
    typename Layer::Scratch layer;
  };

  MvaeDecoder() = default;
  /// `pool` (optional, must outlive the decoder) lends its threads to the big Linears.
  explicit MvaeDecoder(io::SafeTensors& f, nn::ThreadPool* pool = nullptr)
      : latent_in_(nn::linear_weights<kLatentDim, kWidth>(f, "decoder.latent_in"), "decoder.latent_in", pool),
        history_in_(nn::linear_weights<kFeatures, kWidth>(f, "decoder.history_in"), "decoder.history_in", pool),
        frame_out_(nn::linear_weights<kWidth, kFeatures>(f, "decoder.frame_out"), "decoder.frame_out", pool),
        queries_(f.tensor<float>("decoder.queries", {kFutureFrames, kWidth})),
        pos_(f.tensor<float>("decoder.pos", {kTokens, kWidth})) {
    for (std::size_t i = 0; i < Motion::kMvaeLayers; ++i) {
      const std::string p = "decoder.layers." + std::to_string(i);
      layers_[i] = Layer(nn::torch_encoder_layer_weights<kWidth, Motion::kFF>(f, p), p, pool);
    }
  }

  /// z: the latent (unscaled, 128); history: 2 x 69 normalised frames; out: 8 x 69 normalised frames.
  template <class Observer = NoTrace>
  void decode(const float* z, const float* history, float* out, Scratch& s, Observer&& observe = {}) const noexcept {
    latent_in_.template forward<1>(z, s.tokens.row(0));
    history_in_.template forward<kHistoryFrames>(history, s.tokens.row(1));
    std::copy(queries_, queries_ + kFutureFrames * kWidth, s.tokens.row(1 + kHistoryFrames));
    nn::add_positions<1, kTokens, kWidth>(s.tokens, pos_);
    observe(0, s.tokens);
    for (std::size_t i = 0; i < Motion::kMvaeLayers; ++i) {
      layers_[i].forward(s.tokens, s.layer);
      observe(i + 1, s.tokens);
    }
    frame_out_.template forward<kFutureFrames>(s.tokens.row(1 + kHistoryFrames), out);
  }

 private:
  nn::Linear<kLatentDim, kWidth> latent_in_;
  nn::Linear<kFeatures, kWidth> history_in_;
  nn::Linear<kWidth, kFeatures> frame_out_;
  const float* queries_ = nullptr;
  const float* pos_ = nullptr;
  std::array<Layer, Motion::kMvaeLayers> layers_{};
};

template <class Motion> class MvaeEncoder {
 public:
  static constexpr std::size_t kWidth = Motion::kWidth;
  static constexpr std::size_t kFrames = kHistoryFrames + kFutureFrames;
  static constexpr std::size_t kTokens = 2 + kFrames;
  using Shape = nn::LayerShape<1, kTokens, kWidth, Motion::kHeads, Motion::kFF>;
  using Layer = nn::PostNormEncoderLayer<Shape>;
  using Tokens = typename Layer::Tokens;
  struct Scratch {
    Tokens tokens;
    typename Layer::Scratch layer;
  };

  MvaeEncoder() = default;
  explicit MvaeEncoder(io::SafeTensors& f)
      : frame_in_(nn::linear_weights<kFeatures, kWidth>(f, "encoder.frame_in"), "encoder.frame_in"),
        mu_out_(nn::linear_weights<kWidth, kLatentDim>(f, "encoder.mu_out"), "encoder.mu_out"),
        logvar_out_(nn::linear_weights<kWidth, kLatentDim>(f, "encoder.logvar_out"), "encoder.logvar_out"),
        mu_token_(f.tensor<float>("encoder.mu_token", {kWidth})),
        logvar_token_(f.tensor<float>("encoder.logvar_token", {kWidth})),
        pos_(f.tensor<float>("encoder.pos", {kTokens, kWidth})) {
    for (std::size_t i = 0; i < Motion::kMvaeLayers; ++i) {
      const std::string p = "encoder.layers." + std::to_string(i);
      layers_[i] = Layer(nn::torch_encoder_layer_weights<kWidth, Motion::kFF>(f, p), p);
    }
  }

  /// frames: 10 x 69 normalised (2 history + 8 future); mu, logvar: 128 each.
  template <class Observer = NoTrace>
  void encode(const float* frames, float* mu, float* logvar, Scratch& s, Observer&& observe = {}) const noexcept {
    std::copy(mu_token_, mu_token_ + kWidth, s.tokens.row(0));
    std::copy(logvar_token_, logvar_token_ + kWidth, s.tokens.row(1));
    frame_in_.template forward<kFrames>(frames, s.tokens.row(2));
    nn::add_positions<1, kTokens, kWidth>(s.tokens, pos_);
    observe(0, s.tokens);
    for (std::size_t i = 0; i < Motion::kMvaeLayers; ++i) {
      layers_[i].forward(s.tokens, s.layer);
      observe(i + 1, s.tokens);
    }
    mu_out_.template forward<1>(s.tokens.row(0), mu);
    logvar_out_.template forward<1>(s.tokens.row(1), logvar);
  }

 private:
  nn::Linear<kFeatures, kWidth> frame_in_;
  nn::Linear<kWidth, kLatentDim> mu_out_, logvar_out_;
  const float* mu_token_ = nullptr;
  const float* logvar_token_ = nullptr;
  const float* pos_ = nullptr;
  std::array<Layer, Motion::kMvaeLayers> layers_{};
};

/// Checks an MVAE file's config against the compiled architecture.
template <class Motion> void check_mvae_config(const io::SafeTensors& f) {
  ConfigCheck(f, "mvae")
      .expect("d_model", Motion::kWidth)
      .expect("ff", Motion::kFF)
      .expect("heads", Motion::kHeads)
      .expect("layers", Motion::kMvaeLayers)
      .expect("latent", kLatentDim)
      .expect("features", kFeatures)
      .expect("history", kHistoryFrames)
      .expect("future", kFutureFrames);
}

}  // namespace pamor::model
