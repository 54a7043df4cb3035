// A model folder's self-test (docs/design.md §8): the vectors the training side stored with the weights
// (`python3 -m pamor_train.golden --model DIR --selftest`) — the embeddings of a few prompts and a
// 3-primitive rollout with injected noise, in float64 — re-run through this build's tokenizer,
// text encoder, sampler and decoder. It says whether this machine, compiler and precision reproduce
// what PyTorch computed from the same weights.
//
// It drives the generator (prompts, conditions, reset): run it before a rollout, not during one.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "pamor/generator.hpp"
#include "pamor/io/json.hpp"
#include "pamor/io/safetensors.hpp"
#include "pamor/util/sha256.hpp"

namespace pamor::model {

struct SelftestResult {
  bool passed = false;
  double tolerance = 0.0;
  double worst_embedding = 0.0;   ///< max |C++ - reference| / max |reference|, over the prompts
  double worst_frame = 0.0;       ///< the same over every decoded feature frame of the rollout
  std::size_t prompts = 0, primitives = 0;
};

namespace detail {
inline double relative_error(const float* got, const double* want, std::size_t n) noexcept {
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::abs(double(got[i]) - want[i]);
    diff = std::isnan(d) ? INFINITY : std::max(diff, d);
    scale = std::max(scale, std::abs(want[i]));
  }
  return diff / std::max(scale, 1e-12);
}
}  // namespace detail

/// The folder's self-test file, or "" when it has none; its digest is checked against the manifest.
inline std::string selftest_path(const ModelFolder& folder) {
  const std::string manifest_path = folder.dir + "/manifest.json";
  std::ifstream in(manifest_path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const json::Value m = json::parse(text.str(), manifest_path);
  const json::Value* name = m.find("selftest");
  if (!name) return "";
  if (!name->is_string() || name->as_string().empty() || name->as_string().find('/') != std::string::npos ||
      name->as_string().find("..") != std::string::npos)
    throw Error(manifest_path + ": selftest must be a plain file name");
  const std::string path = folder.dir + "/" + name->as_string();
  const json::Value* digests = m.find("sha256");
  const json::Value* d = digests ? digests->find(name->as_string()) : nullptr;
  if (!d || !d->is_string()) throw Error(manifest_path + ": no sha256 for " + name->as_string());
  if (Sha256::of_file(path) != d->as_string()) throw Error(path + ": SHA-256 does not match the manifest");
  return path;
}

template <class Preset>
SelftestResult run_selftest(Generator<Preset>& gen, const std::string& path, double tolerance = 1e-4) {
  const io::SafeTensors g = io::SafeTensors::load(path);
  const std::string* format = g.find_metadata("format");
  if (!format || (*format != "pamor-selftest" && *format != "pamor-golden")) throw Error(path + ": not a PAMoR self-test file");
  SelftestResult r;
  r.tolerance = tolerance;
  const json::Value prompts = json::parse(g.metadata("prompts"), path + " (metadata 'prompts')");
  if (!prompts.is_array() || prompts.as_array().empty()) throw Error(path + ": metadata 'prompts' must be a non-empty array");
  r.prompts = prompts.as_array().size();
  const double* emb = g.tensor<double>("text.embedding", {r.prompts, kTextEmbedDim});
  for (std::size_t p = 0; p < r.prompts; ++p) {
    if (!prompts.as_array()[p].is_string()) throw Error(path + ": prompts must be strings");
    const PromptEmbedding& e = gen.encode_prompt(prompts.as_array()[p].as_string());
    r.worst_embedding = std::max(r.worst_embedding, detail::relative_error(e.values.data(), emb + p * kTextEmbedDim, kTextEmbedDim));
  }

  const auto frames_ref = g.tensor<double>("rollout.frames");
  if (frames_ref.shape.size() != 3 || frames_ref.shape[1] != kFutureFrames || frames_ref.shape[2] != kFeatures)
    throw Error(path + ": rollout.frames must be [P, 8, 69]");
  r.primitives = frames_ref.shape[0];
  const std::size_t P = r.primitives, K = kSampleSteps;
  const double* guidance = g.tensor<double>("rollout.guidance", {3});
  const double* history = g.tensor<double>("rollout.history", {kHistoryFrames, kFeatures});
  const double* text = g.tensor<double>("rollout.text_embedding", {P, kTextEmbedDim});
  const double* valence = g.tensor<double>("rollout.valence", {P});
  const double* arousal = g.tensor<double>("rollout.arousal", {P});
  const double* z_T = g.tensor<double>("rollout.z_T", {P, kLatentDim});
  const double* eps = g.tensor<double>("rollout.eps", {P, K, kLatentDim});

  const diffusion::Guidance saved = gen.guidance();
  // The weights only: the stored rollout is the plain formula (affect_steps 10, rescale 0).
  if (!gen.set_guidance({float(guidance[0]), float(guidance[1]), float(guidance[2])})) throw Error(path + ": bad rollout.guidance");
  const FeatureNormalizer norm(gen.model_folder().mvae);
  FeatureFrame<float> h[kHistoryFrames];
  for (std::size_t f = 0; f < kHistoryFrames; ++f) {
    float x[kFeatures];
    for (std::size_t i = 0; i < kFeatures; ++i) x[i] = float(history[f * kFeatures + i]);
    norm.denormalize(x, h[f].data());
  }
  gen.reset_from_features(h[0], h[1], HeadingState<float>{});
  for (std::size_t p = 0; p < P; ++p) {
    PromptEmbedding e;
    for (std::size_t i = 0; i < kTextEmbedDim; ++i) e.values[i] = float(text[p * kTextEmbedDim + i]);
    gen.set_prompt_embedding(e);
    gen.set_valence(float(valence[p]));
    gen.set_arousal(float(arousal[p]));
    const double* ep = eps + p * K * kLatentDim;
    const Primitive& out = pamor::detail::GeneratorAccess::next_with_noise(
        gen,
        [&](std::size_t k, float* o) {
          for (std::size_t i = 0; i < kLatentDim; ++i) o[i] = float(ep[k * kLatentDim + i]);
        },
        [&](float* z) {
          for (std::size_t i = 0; i < kLatentDim; ++i) z[i] = float(z_T[p * kLatentDim + i]);
        });
    for (std::size_t f = 0; f < kFutureFrames; ++f)
      r.worst_frame = std::max(r.worst_frame, detail::relative_error(out.features[f].data(),
                                                                     frames_ref.data + (p * kFutureFrames + f) * kFeatures, kFeatures));
  }
  gen.set_guidance(saved);
  r.passed = r.worst_embedding <= tolerance && r.worst_frame <= tolerance;
  return r;
}

}  // namespace pamor::model
