// The edit script of `pamor generate --script`: a JSON array of changes of the prompt and the
// affect at given times, read and checked whole before the rollout starts.
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pamor/io/json.hpp"
#include "pamor/util/error.hpp"

namespace pamor::cli {
namespace generate_detail {

/// One change of the conditions, applied at the first primitive that starts at or after `t`.
struct Edit {
  double t = 0.0;
  std::string prompt;                      // empty: unchanged
  double valence = NAN, arousal = NAN;     // NaN: unchanged
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// [{"t": 4.0, "prompt": "bow"}, {"t": 6.0, "valence": -0.6, "arousal": 0.2}, ...]
inline std::vector<Edit> read_script(const std::string& path) {
  const json::Value doc = json::parse(read_text(path), path);
  if (!doc.is_array()) throw Error(path + ": a script is a JSON array of edits");
  std::vector<Edit> edits;
  for (std::size_t i = 0; i < doc.as_array().size(); ++i) {
    const json::Value& e = doc.as_array()[i];
    const std::string where = path + ": edit " + std::to_string(i);
    if (!e.is_object()) throw Error(where + " is not an object");
    Edit ed;
    bool has_t = false, changes = false;
    for (const auto& [key, v] : e.as_object()) {
      if (key == "t") {
        if (!v.is_number() || !std::isfinite(v.as_number()) || v.as_number() < 0.0) throw Error(where + ": \"t\" must be a number >= 0 (seconds)");
        ed.t = v.as_number();
        has_t = true;
      } else if (key == "prompt") {
        if (!v.is_string() || v.as_string().empty()) throw Error(where + ": \"prompt\" must be a non-empty string");
        ed.prompt = v.as_string();
        changes = true;
      } else if (key == "valence" || key == "arousal") {
        if (!v.is_number() || !std::isfinite(v.as_number())) throw Error(where + ": \"" + key + "\" must be a finite number");
        (key == "valence" ? ed.valence : ed.arousal) = v.as_number();
        changes = true;
      } else {
        throw Error(where + ": unknown key \"" + key + "\" (t, prompt, valence, arousal)");
      }
    }
    if (!has_t) throw Error(where + " has no \"t\"");
    if (!changes) throw Error(where + " changes nothing");
    edits.push_back(ed);
  }
  std::stable_sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.t < b.t; });
  return edits;
}

}  // namespace generate_detail
}  // namespace pamor::cli
