// The jobs file of `pamor generate --batch`: one JSON object per line, each a rollout from the
// standing pose. The whole file is read and checked before anything runs, so a typo on line 900
// costs nothing but the message.
#pragma once

#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "pamor/diffusion/composer.hpp"
#include "pamor/io/json.hpp"
#include "pamor/util/error.hpp"

namespace pamor::cli {

/// One rollout of a batch; the defaults are those of a single `pamor generate`.
struct GenerateJob {
  std::string prompt;
  double valence = 0.0, arousal = 0.0;
  std::uint64_t seed = 1;
  double seconds = 10.0;
  std::optional<diffusion::Guidance> guidance;  ///< the weights only; empty: the model's default
  std::optional<int> guidance_steps;            ///< affect_steps; empty: the model's default
  std::optional<float> guidance_rescale;        ///< rescale; empty: the model's default
  std::string out;                              ///< empty: no motion CSV
};

/// The guidance a job runs with: the model's, with what the job sets replaced.
inline diffusion::Guidance job_guidance(const GenerateJob& job, const diffusion::Guidance& model) {
  diffusion::Guidance g = model;
  if (job.guidance) g.text = job.guidance->text, g.valence = job.guidance->valence, g.arousal = job.guidance->arousal;
  if (job.guidance_steps) g.affect_steps = *job.guidance_steps;
  if (job.guidance_rescale) g.rescale = *job.guidance_rescale;
  return g;
}

namespace jobs_detail {

inline double number_in(const json::Value& v, const std::string& where, const char* key, double lo, double hi, const char* range) {
  if (!v.is_number() || !std::isfinite(v.as_number()) || v.as_number() < lo || v.as_number() > hi)
    throw Error(where + ": \"" + key + "\" must be a number in " + range);
  return v.as_number();
}

/// A JSON error on a line reads "<path>:<line>: column C: ..." (the parser counts lines within the line).
inline json::Value parse_line(const std::string& text, const std::string& where) {
  try {
    return json::parse(text, "@");
  } catch (const Error& e) {
    const std::string m = e.what(), prefix = "@: line 1, ";
    throw Error(where + ": " + (m.compare(0, prefix.size(), prefix) == 0 ? m.substr(prefix.size()) : m));
  }
}

}  // namespace jobs_detail

/// Reads and checks a jobs file; throws pamor::Error "<path>:<line>: ..." at the first bad line.
/// Blank lines are skipped; jobs are numbered from 0 in file order.
inline std::vector<GenerateJob> read_jobs(const std::string& path) {
  using namespace jobs_detail;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::vector<GenerateJob> jobs;
  std::set<std::string> outs;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(n);
    const json::Value doc = parse_line(line, where);
    if (!doc.is_object()) throw Error(where + ": a job is a JSON object, e.g. {\"prompt\": \"walk\", \"valence\": 0.5}");
    GenerateJob job;
    bool has_prompt = false;
    for (const auto& [key, v] : doc.as_object()) {
      if (key == "prompt") {
        if (!v.is_string() || v.as_string().empty()) throw Error(where + ": \"prompt\" must be a non-empty string");
        job.prompt = v.as_string();
        has_prompt = true;
      } else if (key == "valence" || key == "arousal") {
        (key == "valence" ? job.valence : job.arousal) = number_in(v, where, key.c_str(), -1.0, 1.0, "[-1, 1]");
      } else if (key == "seed") {
        if (!v.is_number() || v.as_number() != std::floor(v.as_number()) || v.as_number() < 0 || v.as_number() > double(1LL << 53))
          throw Error(where + ": \"seed\" must be a whole number in [0, 2^53]");
        job.seed = std::uint64_t(v.as_number());
      } else if (key == "seconds") {
        job.seconds = number_in(v, where, "seconds", 0.0, 24 * 3600.0, "(0, 86400]");
        if (!(job.seconds > 0.0)) throw Error(where + ": \"seconds\" must be a number in (0, 86400]");
      } else if (key == "guidance") {
        if (!v.is_array() || v.as_array().size() != 3) throw Error(where + ": \"guidance\" must be [text, valence, arousal]");
        const json::Value::Array& g = v.as_array();
        job.guidance = diffusion::Guidance{float(number_in(g[0], where, "guidance", 0.0, 20.0, "[0, 20] (each weight)")),
                                           float(number_in(g[1], where, "guidance", 0.0, 20.0, "[0, 20] (each weight)")),
                                           float(number_in(g[2], where, "guidance", 0.0, 20.0, "[0, 20] (each weight)"))};
      } else if (key == "guidance_steps") {
        if (!v.is_number() || v.as_number() != std::floor(v.as_number()) || v.as_number() < 1 || v.as_number() > double(model::kSampleSteps))
          throw Error(where + ": \"guidance_steps\" must be a whole number in [1, " + std::to_string(model::kSampleSteps) + "]");
        job.guidance_steps = int(v.as_number());
      } else if (key == "guidance_rescale") {
        job.guidance_rescale = float(number_in(v, where, "guidance_rescale", 0.0, 1.0, "[0, 1]"));
      } else if (key == "out") {
        if (!v.is_string() || v.as_string().empty()) throw Error(where + ": \"out\" must be a non-empty path");
        if (!outs.insert(v.as_string()).second) throw Error(where + ": \"out\" " + v.as_string() + " is written by an earlier job too");
        job.out = v.as_string();
      } else {
        throw Error(where + ": unknown key \"" + key + "\" (prompt, valence, arousal, seed, seconds, guidance, guidance_steps, guidance_rescale, out)");
      }
    }
    if (!has_prompt) throw Error(where + ": no \"prompt\"");
    jobs.push_back(job);
  }
  if (in.bad()) throw Error(path + ": read failed");
  if (jobs.empty()) throw Error(path + ": no jobs (one JSON object per line)");
  return jobs;
}

}  // namespace pamor::cli
