// Which compiled sizes a model folder needs: its manifest's preset, read before any weights.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "pamor/io/json.hpp"
#include "pamor/model/architecture.hpp"
#include "pamor/util/error.hpp"

namespace pamor::cli {

inline std::string read_model_preset(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  const json::Value m = json::parse(text.str(), path);
  const json::Value* p = m.is_object() ? m.find("preset") : nullptr;
  if (!p || !p->is_string()) throw Error(path + ": no \"preset\"");
  return p->as_string();
}

/// Calls f.template operator()<Preset>() for the folder's preset (small, paper or tiny), if this
/// build of the tool compiled it in (CMake's PAMOR_TOOL_PRESETS).
template <class F> int with_model_preset(const std::string& dir, F&& f) {
  const std::string preset = read_model_preset(dir);
#if PAMOR_TOOL_PRESET_SMALL
  if (preset == "small") return f(model::SmallPreset{});
#endif
#if PAMOR_TOOL_PRESET_PAPER
  if (preset == "paper") return f(model::PaperPreset{});
#endif
#if PAMOR_TOOL_PRESET_TINY
  if (preset == "tiny") return f(model::TinyPreset{});
#endif
  if (preset == "small" || preset == "paper" || preset == "tiny")
    throw Error(dir + "/manifest.json: preset '" + preset + "' is not compiled into this pamor (it has " +
                PAMOR_TOOL_PRESETS_TEXT + "; rebuild with CMake's PAMOR_TOOL_PRESETS listing it)");
  throw Error(dir + "/manifest.json: unknown preset '" + preset + "' (small, paper or tiny)");
}

}  // namespace pamor::cli
