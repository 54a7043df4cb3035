// Randomly initialised networks for the benchmark, built in memory in the project's weights format:
// every layer draws its own values (a copied layer would let caches hide the real weight traffic),
// and Linear weights are stored in the precision under test.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "pamor/diffusion/cosine_schedule.hpp"
#include "pamor/io/safetensors.hpp"
#include "pamor/io/safetensors_writer.hpp"
#include "pamor/model/architecture.hpp"
#include "pamor/util/random.hpp"
#include "weight_precision.hpp"

namespace pamor::cli {

template <class Motion> class RandomModelBuilder {
 public:
  RandomModelBuilder(std::uint64_t seed, Precision p) : rng_(seed), precision_(p) {}

  io::SafeTensors prior(const char* condition) {
    io::SafeTensorsWriter w;
    const std::size_t d = Motion::kWidth, cond_dim = std::string(condition) == "text" ? model::kTextEmbedDim : 1;
    header(w, "prior",
           "{\"cond_dim\":" + std::to_string(cond_dim) + ",\"condition\":\"" + condition + "\",\"d_model\":" + std::to_string(d) +
               ",\"dropout\":0.0,\"features\":69,\"ff\":" + std::to_string(Motion::kFF) + ",\"heads\":" +
               std::to_string(Motion::kHeads) + ",\"history\":2,\"latent\":128,\"layers\":" + std::to_string(Motion::kPriorLayers) +
               ",\"steps\":100}");
    linear(w, "cond_in", d, cond_dim);
    vector(w, "null_token", {d}, 0.02);
    linear(w, "time_in", d, d);
    linear(w, "time_out", d, d);
    linear(w, "history_in", d, model::kFeatures);
    linear(w, "latent_in", d, model::kLatentDim);
    vector(w, "pos", {5, d}, 0.02);
    for (std::size_t i = 0; i < Motion::kPriorLayers; ++i) encoder_layer(w, "layers." + std::to_string(i));
    layer_norm(w, "final_norm", d);
    linear(w, "latent_out", model::kLatentDim, d);
    const auto abar = diffusion::cosine_alphas_cumprod();
    w.add("diffusion.alphas_cumprod", io::Dtype::F64, {abar.size()}, abar.data());
    return finish(w, std::string("random prior_") + condition);
  }

  /// The MVAE decoder with the normalisation and latent scale (the encoder is not needed to generate).
  io::SafeTensors decoder() {
    io::SafeTensorsWriter w;
    const std::size_t d = Motion::kWidth;
    header(w, "mvae",
           "{\"d_model\":" + std::to_string(d) + ",\"dropout\":0.0,\"features\":69,\"ff\":" + std::to_string(Motion::kFF) +
               ",\"future\":8,\"heads\":" + std::to_string(Motion::kHeads) + ",\"history\":2,\"latent\":128,\"layers\":" +
               std::to_string(Motion::kMvaeLayers) + "}");
    linear(w, "decoder.latent_in", d, model::kLatentDim);
    linear(w, "decoder.history_in", d, model::kFeatures);
    vector(w, "decoder.queries", {model::kFutureFrames, d}, 0.02);
    vector(w, "decoder.pos", {11, d}, 0.02);
    for (std::size_t i = 0; i < Motion::kMvaeLayers; ++i) encoder_layer(w, "decoder.layers." + std::to_string(i));
    linear(w, "decoder.frame_out", model::kFeatures, d);
    vector(w, "norm.mean", {model::kFeatures}, 0.1);
    std::vector<float> std(model::kFeatures);
    for (float& s : std) s = float(0.5 + rng_.uniform());
    w.add_f32("norm.std", {model::kFeatures}, std);
    w.add_f32("latent_scale", {1}, {1.0f});
    return finish(w, "random mvae");
  }

 private:
  void header(io::SafeTensorsWriter& w, const char* component, const std::string& config) {
    w.metadata("format", "pamor");
    w.metadata("format_version", "1");
    w.metadata("component", component);
    w.metadata("config", config);
    w.metadata("fps", "20");
  }
  io::SafeTensors finish(const io::SafeTensorsWriter& w, const std::string& name) {
    const auto image = w.bytes();
    return io::SafeTensors::from_bytes(image.data(), image.size(), name);
  }
  std::vector<float> normal(std::size_t n, double stddev, double mean = 0.0) {
    std::vector<float> v(n);
    for (float& x : v) x = float(mean + stddev * rng_.normal());
    return v;
  }
  void vector(io::SafeTensorsWriter& w, const std::string& name, std::vector<std::size_t> shape, double stddev) {
    std::size_t n = 1;
    for (std::size_t s : shape) n *= s;
    w.add_f32(name, shape, normal(n, stddev));
  }
  void linear(io::SafeTensorsWriter& w, const std::string& prefix, std::size_t out, std::size_t in) {
    const std::vector<float> weight = normal(out * in, 1.0 / std::sqrt(double(in)));
    add_weight_matrix(w, prefix + ".weight", out, in, weight.data(), precision_);
    w.add_f32(prefix + ".bias", {out}, normal(out, 0.02));
  }
  void layer_norm(io::SafeTensorsWriter& w, const std::string& prefix, std::size_t width) {
    w.add_f32(prefix + ".weight", {width}, normal(width, 0.1, 1.0));
    w.add_f32(prefix + ".bias", {width}, normal(width, 0.1));
  }
  void encoder_layer(io::SafeTensorsWriter& w, const std::string& p) {
    const std::size_t d = Motion::kWidth, ff = Motion::kFF;
    const std::vector<float> in_proj = normal(3 * d * d, 1.0 / std::sqrt(double(d)));
    add_weight_matrix(w, p + ".self_attn.in_proj_weight", 3 * d, d, in_proj.data(), precision_);
    w.add_f32(p + ".self_attn.in_proj_bias", {3 * d}, normal(3 * d, 0.02));
    linear(w, p + ".self_attn.out_proj", d, d);
    linear(w, p + ".linear1", ff, d);
    linear(w, p + ".linear2", d, ff);
    layer_norm(w, p + ".norm1", d);
    layer_norm(w, p + ".norm2", d);
  }

  NormalRng rng_;
  Precision precision_;
};

/// Bytes of all tensors in a file: what one evaluation of that network streams.
inline std::size_t tensor_bytes(const io::SafeTensors& f, bool skip_schedule = true) {
  std::size_t total = 0;
  for (const std::string& name : f.names()) {
    if (skip_schedule && name == "diffusion.alphas_cumprod") continue;
    const io::TensorInfo& t = f.info(name);
    total += t.end - t.begin;
  }
  return total;
}

}  // namespace pamor::cli
