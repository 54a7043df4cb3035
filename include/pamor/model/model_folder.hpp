// A model folder (docs/weights-format.md): manifest.json plus one safetensors file per component.
// Opening it checks everything a generator relies on before any network is built: the manifest's
// format and conventions, each file's SHA-256 against the manifest, each file's own validation
// (pamor::io::SafeTensors) and the priors' shared schedule. Errors name the file.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pamor/affect/va_stats.hpp"
#include "pamor/io/json.hpp"
#include "pamor/io/safetensors.hpp"
#include "pamor/model/architecture.hpp"
#include "pamor/model/guidance.hpp"
#include "pamor/model/schedule.hpp"
#include "pamor/robot/g1_model.hpp"
#include "pamor/util/sha256.hpp"

namespace pamor::model {

/// An action class the model was trained on, with the prompts it saw for it (the first canonical).
struct ModelAction {
  std::string name;
  std::vector<std::string> prompts;
};

struct ModelFolder {
  std::string dir;
  std::string preset;                       ///< manifest "preset"
  std::string source;                       ///< manifest "source" (how it was made)
  Guidance default_guidance;                ///< manifest diffusion.guidance
  std::size_t context = 77;                 ///< tokenizer context length
  io::SafeTensors mvae, text_encoder, prior_text;
  std::optional<io::SafeTensors> prior_valence, prior_arousal;
  affect::VaStats va_stats;                 ///< the labeller statistics the model was trained with
  std::vector<ModelAction> actions;         ///< manifest "actions" (optional; empty when absent)

  /// Opens `dir`; `verify_digests` re-hashes every file against the manifest (a corrupted or
  /// swapped file then fails here rather than producing motion).
  static ModelFolder open(const std::string& dir, bool verify_digests = true) {
    const std::string manifest_path = dir + "/manifest.json";
    const json::Value m = json::parse(read_text(manifest_path), manifest_path);
    auto fail = [&](const std::string& what) { return Error(manifest_path + ": " + what); };
    if (!m.is_object()) throw fail("not a JSON object");
    if (!m.find("format") || !m.at("format").is_string() || m.at("format").as_string() != "pamor")
      throw fail("not a PAMoR model manifest (format is not \"pamor\")");
    if (!m.find("format_version") || !m.at("format_version").is_number() || m.at("format_version").as_number() != 1)
      throw fail("unsupported format_version (this build reads 1)");
    auto expect_number = [&](const json::Value& obj, const char* key, double want, const std::string& where) {
      const json::Value* v = obj.find(key);
      if (!v || !v->is_number() || v->as_number() != want)
        throw fail(where + key + " must be " + json::number(want));
    };
    expect_number(m, "fps", 20, "");
    expect_number(m, "history", double(kHistoryFrames), "");
    expect_number(m, "future", double(kFutureFrames), "");
    expect_number(m, "features", double(kFeatures), "");
    expect_number(m, "latent", double(kLatentDim), "");
    const auto& joints = m.at("joint_order");
    if (!joints.is_array() || joints.as_array().size() != g1::kNumJoints) throw fail("joint_order must list the 29 G1 joints");
    for (std::size_t i = 0; i < g1::kNumJoints; ++i)
      if (!joints.as_array()[i].is_string() || joints.as_array()[i].as_string() != g1::kJoints[i].name)
        throw fail("joint_order[" + std::to_string(i) + "] is not " + g1::kJoints[i].name + " (Unitree's order)");
    const auto& tok = m.at("tokenizer");
    if (!tok.find("type") || !tok.at("type").is_string() || tok.at("type").as_string() != "clip-bpe")
      throw fail("tokenizer.type must be \"clip-bpe\"");
    expect_number(tok, "vocab_size", double(kVocabSize), "tokenizer.");
    const auto& diff = m.at("diffusion");
    for (const auto& [key, want] : {std::pair<const char*, const char*>{"schedule", "cosine"}, {"prediction", "x0"},
                                    {"variance", "fixed_small"}})
      if (!diff.find(key) || !diff.at(key).is_string() || diff.at(key).as_string() != want)
        throw fail(std::string("diffusion.") + key + " must be \"" + want + "\"");
    expect_number(diff, "steps", kTrainSteps, "diffusion.");
    expect_number(diff, "sample_steps", double(kSampleSteps), "diffusion.");

    ModelFolder f;
    f.dir = dir;
    f.preset = m.find("preset") && m.at("preset").is_string() ? m.at("preset").as_string() : "";
    f.source = m.find("source") && m.at("source").is_string() ? m.at("source").as_string() : "";
    f.context = std::size_t(number_in(tok, "context", 1, 1024, manifest_path));
    const auto& g = diff.at("guidance");
    f.default_guidance.text = float(number_in(g, "text", 0, 100, manifest_path));
    f.default_guidance.valence = float(number_in(g, "valence", 0, 100, manifest_path));
    f.default_guidance.arousal = float(number_in(g, "arousal", 0, 100, manifest_path));
    // The composer's variants (model/guidance.hpp) are optional: absent, the defaults.
    if (const json::Value* v = g.find("affect_steps")) {
      if (!v->is_number() || v->as_number() != std::floor(v->as_number()) || !(v->as_number() >= 1 && v->as_number() <= double(kSampleSteps)))
        throw fail("diffusion.guidance.affect_steps must be a whole number in [1, " + std::to_string(kSampleSteps) + "]");
      f.default_guidance.affect_steps = int(v->as_number());
    }
    if (const json::Value* v = g.find("rescale")) {
      if (!v->is_number() || !(v->as_number() >= 0 && v->as_number() <= 1)) throw fail("diffusion.guidance.rescale must be a number in [0, 1]");
      f.default_guidance.rescale = float(v->as_number());
    }

    const json::Value* digests = m.find("sha256");
    auto load = [&](const json::Value& name_value, const std::string& what) {
      if (!name_value.is_string()) throw fail(what + " must be a file name");
      const std::string& name = name_value.as_string();
      // Plain names inside the folder only: no separator, no "." or "..", and no control
      // character (a NUL would end the name the system opens before the one the digest names).
      const bool control = std::any_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
      if (name.empty() || name == "." || name.find('/') != std::string::npos || name.find("..") != std::string::npos ||
          name.find('\\') != std::string::npos || control)
        throw fail(what + " '" + printable(name) + "' is not a plain file name");
      const std::string path = dir + "/" + name;
      if (verify_digests) {
        const json::Value* d = digests ? digests->find(name) : nullptr;
        if (!d || !d->is_string()) throw fail("no sha256 for " + name);
        if (Sha256::of_file(path) != d->as_string())
          throw Error(path + ": SHA-256 does not match the manifest (corrupted or replaced file)");
      }
      return io::SafeTensors::load(path);
    };
    const auto& comps = m.at("components");
    f.mvae = load(comps.at("mvae"), "components.mvae");
    f.text_encoder = load(comps.at("text_encoder"), "components.text_encoder");
    const auto& priors = comps.at("priors");
    if (!priors.find("text")) throw fail("components.priors.text is required (the composer's base)");
    f.prior_text = load(priors.at("text"), "components.priors.text");
    if (priors.find("valence")) f.prior_valence = load(priors.at("valence"), "components.priors.valence");
    if (priors.find("arousal")) f.prior_arousal = load(priors.at("arousal"), "components.priors.arousal");
    f.va_stats = va_stats_of(f.mvae);
    if (const json::Value* a = m.find("actions")) f.actions = actions_of(*a, manifest_path);
    return f;
  }

  /// The respaced schedule, checked to be the same in every prior.
  RespacedSchedule schedule() const {
    const auto base = prior_text.tensor<double>("diffusion.alphas_cumprod");
    for (const auto* p : {prior_valence ? &*prior_valence : nullptr, prior_arousal ? &*prior_arousal : nullptr}) {
      if (!p) continue;
      const auto other = p->tensor<double>("diffusion.alphas_cumprod");
      if (other.numel != base.numel || !std::equal(base.data, base.data + base.numel, other.data))
        throw Error(p->source() + ": diffusion.alphas_cumprod differs from " + prior_text.source() + "'s");
    }
    return RespacedSchedule::from_alphas_cumprod(base.data, base.numel, prior_text.source());
  }

 private:
  /// `s` with control characters as '?', for messages.
  static std::string printable(std::string s) {
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 0x20) c = '?';
    return s;
  }
  static std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open for reading");
    std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw Error(path + ": read error");
    return s;
  }
  static double number_in(const json::Value& obj, const char* key, double lo, double hi, const std::string& where) {
    const json::Value* v = obj.find(key);
    if (!v || !v->is_number() || !(v->as_number() >= lo && v->as_number() <= hi))
      throw Error(where + ": " + key + " must be a number in [" + json::number(lo) + ", " + json::number(hi) + "]");
    return v->as_number();
  }
  /// [{"name": "wave right hand", "prompts": ["wave right hand", ...]}, ...]; other keys of an
  /// action are ignored (room for more per-action facts).
  static std::vector<ModelAction> actions_of(const json::Value& v, const std::string& where) {
    if (!v.is_array()) throw Error(where + ": \"actions\" must be an array of {\"name\", \"prompts\"}");
    std::vector<ModelAction> out;
    for (std::size_t i = 0; i < v.as_array().size(); ++i) {
      const json::Value& a = v.as_array()[i];
      const std::string at = where + ": actions[" + std::to_string(i) + "]";
      const json::Value* name = a.is_object() ? a.find("name") : nullptr;
      const json::Value* prompts = a.is_object() ? a.find("prompts") : nullptr;
      if (!name || !name->is_string() || name->as_string().empty()) throw Error(at + ": needs a non-empty \"name\"");
      if (!prompts || !prompts->is_array() || prompts->as_array().empty())
        throw Error(at + " (" + name->as_string() + "): needs \"prompts\", a non-empty array of strings");
      ModelAction action{name->as_string(), {}};
      for (const json::Value& p : prompts->as_array()) {
        if (!p.is_string() || p.as_string().empty()) throw Error(at + " (" + action.name + "): every prompt must be a non-empty string");
        action.prompts.push_back(p.as_string());
      }
      out.push_back(std::move(action));
    }
    return out;
  }
  static affect::VaStats va_stats_of(const io::SafeTensors& f) {
    auto read = [&](const char* name, std::size_t n, double* out) {
      const io::TensorInfo& info = f.info(name);
      if (info.numel != n) throw Error(f.source() + ": tensor '" + name + "' must have " + std::to_string(n) + " values");
      if (info.dtype == io::Dtype::F64) {
        const double* p = f.tensor<double>(name).data;
        std::copy(p, p + n, out);
      } else {
        const float* p = f.tensor<float>(name).data;
        for (std::size_t i = 0; i < n; ++i) out[i] = p[i];
      }
    };
    double mean[5], std[5];
    affect::VaStats st;
    read("va.mean", 5, mean);
    read("va.std", 5, std);
    read("va.q_v", 2, st.q_v.data());
    read("va.q_a", 2, st.q_a.data());
    for (std::size_t i = 0; i < affect::kNumCues; ++i) {
      if (!(std[i] > 0)) throw Error(f.source() + ": tensor 'va.std' has a non-positive entry");
      affect::cue(st.mean, i) = mean[i];
      affect::cue(st.std, i) = std[i];
    }
    return st;
  }
};

}  // namespace pamor::model
