// Rewrites a model folder with its Linear weight matrices stored in bf16 or int8 (per-row scales),
// everything else unchanged, and a new manifest with the new files' digests. The core reads the
// narrow weights directly and accumulates in fp32.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "pamor/io/json.hpp"
#include "pamor/io/safetensors.hpp"
#include "pamor/io/safetensors_writer.hpp"
#include "pamor/model/model_folder.hpp"
#include "pamor/util/sha256.hpp"
#include "partial_folder.hpp"
#include "weight_precision.hpp"

namespace pamor::cli {

/// A tensor the core binds as a Linear weight (not embeddings, positions or norms).
inline bool is_linear_weight(const std::string& name, const io::TensorInfo& t) {
  auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  return t.dtype == io::Dtype::F32 && t.shape.size() == 2 && (ends(".weight") || ends("in_proj_weight")) &&
         name != "token_embedding.weight";
}

inline std::size_t quantize_file(const io::SafeTensors& in, const std::string& out_path, Precision p) {
  io::SafeTensorsWriter w;
  for (const auto& [key, value] : in.metadata()) w.metadata(key, value);
  w.metadata("weights_precision", precision_name(p));
  std::size_t converted = 0;
  for (const std::string& name : in.names()) {
    const io::TensorInfo& t = in.info(name);
    if (p != Precision::fp32 && is_linear_weight(name, t)) {
      add_weight_matrix(w, name, t.shape[0], t.shape[1], in.tensor<float>(name).data, p);
      ++converted;
    } else {
      w.add(name, t.dtype, t.shape, in.bytes(name));
    }
  }
  w.write(out_path);
  return converted;
}

/// Writes the new folder `final_dir` (which must not exist) from the model folder `in_dir`, whole or
/// not at all: into `final_dir`.partial, renamed at the end, removed on any failure (a full disk
/// included). Returns the number of weight matrices converted.
inline std::size_t quantize_model_folder(const std::string& in_dir, const std::string& final_dir, Precision p) {
  PartialFolder partial(final_dir, "quantize");
  const std::string& out_dir = partial.path();
  const model::ModelFolder folder = model::ModelFolder::open(in_dir, true);  // refuses damaged input
  std::ifstream mf(in_dir + "/manifest.json", std::ios::binary);
  std::stringstream text;
  text << mf.rdbuf();
  json::Value manifest = json::parse(text.str(), in_dir + "/manifest.json");

  std::size_t converted = 0;
  json::Value::Object digests;
  auto emit = [&](const io::SafeTensors& f, const std::string& name) {
    converted += quantize_file(f, out_dir + "/" + name, p);
    digests.emplace_back(name, json::Value::from_string(Sha256::of_file(out_dir + "/" + name)));
  };
  const json::Value& comps = manifest.at("components");
  emit(folder.mvae, comps.at("mvae").as_string());
  emit(folder.text_encoder, comps.at("text_encoder").as_string());
  const json::Value& priors = comps.at("priors");
  emit(folder.prior_text, priors.at("text").as_string());
  if (folder.prior_valence) emit(*folder.prior_valence, priors.at("valence").as_string());
  if (folder.prior_arousal) emit(*folder.prior_arousal, priors.at("arousal").as_string());

  json::Value::Object updated;
  for (const auto& [key, value] : manifest.as_object()) {
    if (key == "sha256") updated.emplace_back(key, json::Value::from_object(digests));
    else if (key != "weights_precision") updated.emplace_back(key, value);
  }
  updated.emplace_back("weights_precision", json::Value::from_string(precision_name(p)));
  {
    AtomicFileWriter w(out_dir + "/manifest.json");
    w.stream() << json::dump(json::Value::from_object(updated), 2) << '\n';
    w.commit();
  }
  // The tokenizer's merges travel with the model when it has them.
  std::ifstream merges(in_dir + "/clip_bpe_merges.txt", std::ios::binary);
  if (merges) {
    AtomicFileWriter w(out_dir + "/clip_bpe_merges.txt");
    w.stream() << merges.rdbuf();
    w.commit();
  }
  partial.commit();
  return converted;
}

}  // namespace pamor::cli
