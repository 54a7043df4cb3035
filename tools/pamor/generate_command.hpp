// pamor generate, per preset: rolls a model out for --seconds, applying a script of edits at
// primitive boundaries, and reports per primitive the commanded and the measured valence/arousal.
// Included only by preset_<name>.cpp (model_commands.hpp says why).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "args.hpp"
#include "model_commands.hpp"
#include "pamor/affect/va_labeller.hpp"
#include "pamor/generator.hpp"
#include "pamor/io/json.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"

namespace pamor::cli {
namespace generate_detail {

inline constexpr double kPrimitiveSeconds = double(model::kFutureFrames) / kFeatureFps;  // 0.4 s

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

inline double unit_value(const Args& args, const char* name, double fallback) {
  if (!args.has(name)) return fallback;
  const double v = args.number(name, false);
  if (!(v >= -1.0 && v <= 1.0)) throw UsageError(std::string(name) + " must be in [-1, 1]");
  return v;
}

inline Pose to_double(const RobotPose<float>& p) {
  Pose d;
  d.root_pos = p.root_pos.cast<double>();
  d.root_rot = p.root_rot.cast<double>();
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) d.q[j] = double(p.q[j]);
  return d;
}

/// The robot standing: the zero pose (straight legs) with the pelvis at 0.793 m, soles on z = 0.
inline RobotPose<float> standing_pose() {
  RobotPose<float> p;
  p.root_pos = Vec3<float>(0.0f, 0.0f, 0.793f);
  return p;
}

}  // namespace generate_detail

template <class Preset> int run_generate(const Args& args) {
  using namespace generate_detail;
  typename Generator<Preset>::Options opt;
  opt.threads = std::size_t(args.integer("--threads", 1, 1, 64));
  if (args.has("--tokenizer")) opt.tokenizer_merges = args.str("--tokenizer");
  std::vector<double> guidance;
  if (args.has("--guidance")) {
    guidance = args.numbers("--guidance", ',', 3);
    for (double w : guidance)
      if (!(w >= 0.0 && w <= 20.0)) throw UsageError("--guidance weights must be in [0, 20], got '" + args.str("--guidance") + "'");
  }
  const std::string model_dir = args.str("--model");
  auto gen = Generator<Preset>::load(model_dir, opt);
  if (!guidance.empty()) gen->set_guidance({float(guidance[0]), float(guidance[1]), float(guidance[2])});

  const double seconds = args.has("--seconds") ? args.number("--seconds", true) : 10.0;
  if (seconds > 24 * 3600.0) throw UsageError("--seconds must be at most 86400");
  const std::size_t primitives = std::max<std::size_t>(1, std::size_t(std::ceil(seconds / kPrimitiveSeconds - 1e-9)));
  const double fps_out = args.has("--fps") ? args.number("--fps", true) : kFeatureFps;
  std::vector<Edit> edits = args.has("--script") ? read_script(args.str("--script")) : std::vector<Edit>{};

  std::string prompt = args.str("--prompt");
  double valence = unit_value(args, "--valence", 0.0), arousal = unit_value(args, "--arousal", 0.0);
  gen->set_prompt(prompt);
  gen->set_valence(float(valence));
  gen->set_arousal(float(arousal));
  gen->set_seed(std::uint64_t(args.integer("--seed", 1, 0, (1LL << 53))));
  const RobotPose<float> start = standing_pose();
  gen->reset(start);

  Motion out;
  out.fps = kFeatureFps;
  out.frames.reserve(primitives * model::kFutureFrames);
  // The labeller measures each primitive over its 8 frames with the 2 before as history.
  std::vector<Pose> window(affect::kHistoryFrames, to_double(start));
  const G1Kinematics<double> fk;
  std::vector<double> ms;
  std::size_t next_edit = 0, clamped = 0;
  std::printf("guidance: text %.3g, valence %.3g, arousal %.3g\n", double(gen->guidance().text), double(gen->guidance().valence),
              double(gen->guidance().arousal));
  std::printf("primitive   t(s)  valence cmd/meas  arousal cmd/meas  prompt\n");
  for (std::size_t k = 0; k < primitives; ++k) {
    const double t0 = double(k) * kPrimitiveSeconds;
    bool prompt_changed = k == 0;
    for (; next_edit < edits.size() && edits[next_edit].t <= t0 + 1e-9; ++next_edit) {
      const Edit& e = edits[next_edit];
      if (!e.prompt.empty() && e.prompt != prompt) {
        prompt = e.prompt;
        gen->set_prompt(prompt);  // encodes once per new prompt (cached)
        prompt_changed = true;
      }
      // Live commands are clamped, not refused: the robot keeps moving.
      if (std::isfinite(e.valence)) valence = std::clamp(e.valence, -1.0, 1.0), gen->set_valence(float(valence));
      if (std::isfinite(e.arousal)) arousal = std::clamp(e.arousal, -1.0, 1.0), gen->set_arousal(float(arousal));
    }
    const auto t_begin = std::chrono::steady_clock::now();
    const Primitive& p = gen->next();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_begin).count());
    clamped += p.clamped_joints;
    window.resize(affect::kHistoryFrames);
    for (const auto& f : p.frames) window.push_back(to_double(f));
    const std::vector<affect::Cues> cues = affect::compute_cues(window, kFeatureFps, fk, "generated primitive");
    double v = 0.0, a = 0.0;
    for (const affect::Cues& c : cues) {
      const affect::VaLabel l = affect::label_frame(c, gen->va_stats());
      v += l.v, a += l.a;
    }
    v /= double(cues.size()), a /= double(cues.size());
    std::printf("%9zu %6.1f  %+5.2f / %+5.2f    %+5.2f / %+5.2f    %s\n", k, t0, valence, v, arousal, a,
                prompt_changed ? prompt.c_str() : "");
    out.frames.insert(out.frames.end(), window.begin() + affect::kHistoryFrames, window.end());
    window.erase(window.begin(), window.end() - affect::kHistoryFrames);
  }
  if (next_edit < edits.size())
    std::fprintf(stderr, "pamor generate: %zu script edit(s) after the end (%.1f s) not applied\n", edits.size() - next_edit,
                 double(primitives) * kPrimitiveSeconds);
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  std::printf("%zu primitives (%.1f s of motion), %zu joint values clamped to their limits; ms per primitive "
              "min %.1f / median %.1f / max %.1f (%zu thread%s)\n",
              primitives, double(primitives) * kPrimitiveSeconds, clamped, sorted.front(), sorted[sorted.size() / 2], sorted.back(),
              opt.threads, opt.threads == 1 ? "" : "s");
  write_motion_csv(args.str("--out"), fps_out == kFeatureFps ? out : resample(out, fps_out));
  return 0;
}

}  // namespace pamor::cli
