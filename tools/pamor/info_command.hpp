// pamor info, per preset: what a model folder holds, its V-A statistics, and its self-test.
// Included only by preset_<name>.cpp (model_commands.hpp says why).
#pragma once

#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "args.hpp"
#include "kernel_description.hpp"
#include "model_commands.hpp"
#include "pamor/affect/va_stats.hpp"
#include "pamor/generator_presets.hpp"  // Generator<the shipped presets>: compiled once, in src/
#include "pamor/selftest.hpp"

namespace pamor::cli {
namespace info_detail {

inline std::size_t file_size(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 ? std::size_t(st.st_size) : 0;
}

inline json::Value read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str(), path);
}

inline void describe(const char* role, const io::SafeTensors& f, const std::string& path) {
  std::size_t params = 0, f32 = 0, bf16 = 0, i8 = 0;
  for (const std::string& n : f.names()) {
    const io::TensorInfo& t = f.info(n);
    params += t.numel;
    f32 += t.dtype == io::Dtype::F32, bf16 += t.dtype == io::Dtype::BF16, i8 += t.dtype == io::Dtype::I8;
  }
  std::printf("  %-14s %-28s %8.2f MB  %5zu tensors  %10zu values  (f32 %zu, bf16 %zu, int8 %zu)\n", role,
              path.substr(path.rfind('/') + 1).c_str(), double(file_size(path)) / 1e6, f.size(), params, f32, bf16, i8);
}

}  // namespace info_detail

template <class Preset> int run_info(const Args& args) {
  using namespace info_detail;
  const std::string dir = args.str("--model");
  const json::Value manifest = read_json(dir + "/manifest.json");
  typename Generator<Preset>::Options opt;
  if (args.has("--tokenizer")) opt.tokenizer_merges = args.str("--tokenizer");
  auto gen = Generator<Preset>::load(dir, opt);  // checks every file and its digest
  const model::ModelFolder& m = gen->model_folder();
  if (args.flag("--va-stats")) {
    std::printf("%s\n", affect::va_stats_to_json(m.va_stats).c_str());
    return 0;
  }
  auto text_of = [&](const char* key) {
    const json::Value* v = manifest.find(key);
    return v && v->is_string() ? v->as_string() : std::string("(not stated)");
  };
  std::printf("model      %s\npreset     %s\nsource     %s\nlicence    %s\n", dir.c_str(), m.preset.c_str(), m.source.c_str(),
              text_of("licence").c_str());
  if (manifest.find("attribution")) std::printf("attribution %s\n", text_of("attribution").c_str());
  std::printf("guidance   text %.3g, valence %.3g, arousal %.3g, affect steps %d of %zu, rescale %.3g (defaults; settable at run time)\n",
              double(m.default_guidance.text), double(m.default_guidance.valence), double(m.default_guidance.arousal),
              m.default_guidance.affect_steps, model::kSampleSteps, double(m.default_guidance.rescale));
  std::printf("kernel     %s; xsimd %s (this binary's build)\n", nn::linear_kernel_name(), xsimd::default_arch::name());
  if (!cpu_variant_note().empty()) std::printf("cpu        %s\n", cpu_variant_note().c_str());
  if (const char* hint = kernel_hint()) std::fprintf(stderr, "%s\n", hint);
  if (m.actions.empty()) std::printf("actions    (not stated)\n");
  else std::printf("actions    %zu, with the prompts trained on (the first is the canonical one)\n", m.actions.size());
  for (const model::ModelAction& a : m.actions) {
    std::string prompts;
    for (const std::string& p : a.prompts) prompts += (prompts.empty() ? "" : " | ") + p;
    std::printf("  %-18s %s\n", a.name.c_str(), prompts.c_str());
  }
  std::printf("files\n");
  const json::Value& comps = manifest.at("components");
  describe("mvae", m.mvae, dir + "/" + comps.at("mvae").as_string());
  describe("text encoder", m.text_encoder, dir + "/" + comps.at("text_encoder").as_string());
  describe("prior text", m.prior_text, dir + "/" + comps.at("priors").at("text").as_string());
  if (m.prior_valence) describe("prior valence", *m.prior_valence, dir + "/" + comps.at("priors").at("valence").as_string());
  if (m.prior_arousal) describe("prior arousal", *m.prior_arousal, dir + "/" + comps.at("priors").at("arousal").as_string());
  const std::string selftest = model::selftest_path(m);
  std::printf("selftest   %s\n", selftest.empty() ? "(none stored)" : selftest.c_str());
  if (!args.flag("--selftest")) return 0;
  if (selftest.empty()) throw Error(dir + ": the model carries no self-test vectors (pamor_train.golden --model DIR --selftest)");
  const model::SelftestResult r = model::run_selftest(*gen, selftest);
  std::printf("self-test  %s: %zu prompt embeddings worst relative error %.2e, %zu-primitive rollout %.2e (tolerance %.0e)\n",
              r.passed ? "PASSED" : "FAILED", r.prompts, r.worst_embedding, r.primitives, r.worst_frame, r.tolerance);
  return r.passed ? 0 : 3;
}

}  // namespace pamor::cli
