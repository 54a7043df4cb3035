// pamor generate, per preset: rolls a model out for --seconds, applying a script of edits at
// primitive boundaries, and reports per primitive the commanded and the measured valence/arousal;
// --batch runs the jobs of a file (generate_jobs.hpp) on one loaded model through the same rollout.
// Included only by preset_<name>.cpp (model_commands.hpp says why).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "args.hpp"
#include "command_table.hpp"
#include "generate_jobs.hpp"
#include "generate_script.hpp"
#include "model_commands.hpp"
#include "pamor/affect/va_labeller.hpp"
#include "pamor/generator_presets.hpp"  // Generator<the shipped presets>: compiled once, in src/
#include "pamor/io/json.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"

namespace pamor::cli {
namespace generate_detail {

inline constexpr double kPrimitiveSeconds = double(model::kFutureFrames) / kFeatureFps;  // 0.4 s

// The defaults and limits `pamor generate --help` states (command_table.hpp) are the model's.
static_assert(generate_defaults::kFps == kFeatureFps);
static_assert(generate_defaults::kBoundaryBlend == model::kFutureFrames && generate_defaults::kMaxBoundaryBlend == model::kFutureFrames);
static_assert(generate_defaults::kSmoothingHz == Generator<model::SmallPreset>::kDefaultSmoothingHz &&
              generate_defaults::kSmoothingSpeedGain == Generator<model::SmallPreset>::kDefaultSmoothingSpeedGain);
static_assert(generate_defaults::kMaxGuidanceSteps == model::kSampleSteps);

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

/// Prompts with words outside the model's vocabulary (Generator::check_prompt) are warned about
/// on stderr, with the actions the model knows, and the rollout goes on; `strict` makes them an
/// error. Each prompt is checked once.
template <class Preset> void check_prompts(const Generator<Preset>& gen, const std::vector<std::string>& prompts, bool strict) {
  std::set<std::string> seen;
  bool warned = false;
  for (const std::string& prompt : prompts) {
    if (!seen.insert(prompt).second) continue;
    const std::vector<std::string> unknown = gen.check_prompt(prompt);
    if (unknown.empty()) continue;
    const std::string what = "prompt '" + prompt + "': not in the model's vocabulary: " + model::join_words(unknown);
    if (strict) throw Error(what + " (--strict-prompt; 'pamor info --model DIR' lists the actions and prompts it was trained on)");
    std::fprintf(stderr, "pamor generate: warning: %s (the model reads such words all alike; generating anyway)\n", what.c_str());
    warned = true;
  }
  if (!warned || gen.model_folder().actions.empty()) return;
  std::string names;
  for (const model::ModelAction& a : gen.model_folder().actions) names += (names.empty() ? "" : ", ") + a.name;
  std::fprintf(stderr, "pamor generate: the model knows these actions: %s ('pamor info --model DIR' lists their prompts)\n",
               names.c_str());
}

/// What one rollout is asked for: the conditions at its start, how long, the edits during it.
struct RolloutSpec {
  std::string prompt;
  double valence = 0.0, arousal = 0.0;
  std::uint64_t seed = 1;
  std::size_t primitives = 1;
  std::vector<Edit> edits;
};

/// One primitive of a rollout: the commanded affect and the labeller's measure of the motion.
struct MeasuredPrimitive {
  double t = 0.0;                   ///< start time (s)
  double valence = 0.0, arousal = 0.0;  ///< commanded
  double v = 0.0, a = 0.0;           ///< measured
  bool prompt_changed = false;
  std::string prompt;
};

struct Rollout {
  Motion motion;                    ///< 20 Hz
  std::vector<MeasuredPrimitive> primitives;
  std::vector<double> ms;           ///< per primitive, next() alone
  std::size_t clamped = 0;
  double ground_lift = 0.0;         ///< the largest lift of a frame onto the floor (m)
  double foot_pinning = 0.0;        ///< the largest horizontal shift of a frame by the stance-foot pinning (m)
  std::size_t edits_applied = 0;
};

inline std::size_t primitives_for(double seconds) {
  return std::max<std::size_t>(1, std::size_t(std::ceil(seconds / kPrimitiveSeconds - 1e-9)));
}

/// Sorted copy: min, median (upper), max.
inline std::array<double, 3> min_median_max(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  return {ms.front(), ms[ms.size() / 2], ms.back()};
}

/// Rolls `gen` out from the standing pose with `spec.seed`, applying the edits at primitive
/// boundaries, and measures each primitive with the labeller and the model's statistics (over its 8
/// frames with the 2 before as history). The guidance is whatever `gen` holds. `on_primitive` sees
/// each primitive as it is measured. The single and the batch mode both run this, so a batch job
/// gives exactly the motion of the single run with the same arguments.
template <class Preset, class OnPrimitive>
Rollout rollout(Generator<Preset>& gen, const RolloutSpec& spec, const G1Kinematics<double>& fk, OnPrimitive&& on_primitive) {
  std::string prompt = spec.prompt;
  double valence = spec.valence, arousal = spec.arousal;
  gen.set_prompt(prompt);
  gen.set_valence(float(valence));
  gen.set_arousal(float(arousal));
  gen.set_seed(spec.seed);
  const RobotPose<float> start = standing_pose();
  gen.reset(start);

  Rollout r;
  r.motion.fps = kFeatureFps;
  r.motion.frames.reserve(spec.primitives * model::kFutureFrames);
  r.primitives.reserve(spec.primitives);
  r.ms.reserve(spec.primitives);
  std::vector<Pose> window(affect::kHistoryFrames, to_double(start));
  const std::vector<Edit>& edits = spec.edits;
  std::size_t next_edit = 0;
  for (std::size_t k = 0; k < spec.primitives; ++k) {
    const double t0 = double(k) * kPrimitiveSeconds;
    bool prompt_changed = k == 0;
    for (; next_edit < edits.size() && edits[next_edit].t <= t0 + 1e-9; ++next_edit) {
      const Edit& e = edits[next_edit];
      if (!e.prompt.empty() && e.prompt != prompt) {
        prompt = e.prompt;
        gen.set_prompt(prompt);  // encodes once per new prompt (cached)
        prompt_changed = true;
      }
      // Live commands are clamped, not refused: the robot keeps moving.
      if (std::isfinite(e.valence)) valence = std::clamp(e.valence, -1.0, 1.0), gen.set_valence(float(valence));
      if (std::isfinite(e.arousal)) arousal = std::clamp(e.arousal, -1.0, 1.0), gen.set_arousal(float(arousal));
    }
    const auto t_begin = std::chrono::steady_clock::now();
    const Primitive& p = gen.next();
    r.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_begin).count());
    r.clamped += p.clamped_joints;
    r.ground_lift = std::max(r.ground_lift, double(p.ground_lift));
    r.foot_pinning = std::max(r.foot_pinning, double(p.foot_pinning));
    window.resize(affect::kHistoryFrames);
    for (const auto& f : p.frames) window.push_back(to_double(f));
    const std::vector<affect::Cues> cues = affect::compute_cues(window, kFeatureFps, fk, "generated primitive");
    double v = 0.0, a = 0.0;
    for (const affect::Cues& c : cues) {
      const affect::VaLabel l = affect::label_frame(c, gen.va_stats());
      v += l.v, a += l.a;
    }
    v /= double(cues.size()), a /= double(cues.size());
    r.primitives.push_back({t0, valence, arousal, v, a, prompt_changed, prompt_changed ? prompt : std::string()});
    on_primitive(k, r.primitives.back());
    r.motion.frames.insert(r.motion.frames.end(), window.begin() + affect::kHistoryFrames, window.end());
    window.erase(window.begin(), window.end() - affect::kHistoryFrames);
  }
  r.edits_applied = next_edit;
  return r;
}

/// The shortest text that reads back as the same float (guidance weights as they were given).
inline std::string float_text(float x) {
  char buf[32];
  for (int precision = 1; precision <= 9; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, double(x));
    if (std::strtof(buf, nullptr) == x) break;
  }
  return buf;
}

/// One results line: the job's conditions and what was measured, per primitive.
inline std::string result_line(std::size_t i, const GenerateJob& job, const diffusion::Guidance& g, const Rollout& r) {
  const std::array<double, 3> ms = min_median_max(r.ms);
  auto rounded = [](double x) { return json::number(std::round(x * 1000.0) / 1000.0); };
  std::string s = "{\"job\":" + std::to_string(i) + ",\"prompt\":" + json::quote(job.prompt) + ",\"valence\":" + json::number(job.valence) +
                  ",\"arousal\":" + json::number(job.arousal) + ",\"seed\":" + std::to_string(job.seed) + ",\"guidance\":[" +
                  float_text(g.text) + "," + float_text(g.valence) + "," + float_text(g.arousal) + "],\"guidance_steps\":" +
                  std::to_string(g.affect_steps) + ",\"guidance_rescale\":" + float_text(g.rescale) + ",\"clamped\":" +
                  std::to_string(r.clamped) + ",\"ground_lift\":" + json::number(double(r.ground_lift)) +
                  ",\"foot_pinning\":" + json::number(r.foot_pinning) + ",\"ms\":[" + rounded(ms[0]) + "," + rounded(ms[1]) + "," + rounded(ms[2]) +
                  "],\"primitives\":[";
  for (std::size_t k = 0; k < r.primitives.size(); ++k)
    s += (k ? ",{\"v\":" : "{\"v\":") + json::number(r.primitives[k].v) + ",\"a\":" + json::number(r.primitives[k].a) + "}";
  return s + "]}";
}

/// The generator's options from the command line, the same in single and batch mode.
template <class Preset> typename Generator<Preset>::Options generator_options(const Args& args) {
  typename Generator<Preset>::Options opt;
  namespace gd = generate_defaults;
  opt.threads = args.get_size("--threads", gd::kThreads, 1, kMaxThreads);
  if (args.has("--tokenizer")) opt.tokenizer_merges = args.str("--tokenizer");
  opt.ground_correction = !args.flag("--no-ground-correction");
  opt.foot_pinning = !args.flag("--no-foot-pinning");
  opt.boundary_blend_frames = args.get_size("--boundary-blend", gd::kBoundaryBlend, 0, gd::kMaxBoundaryBlend);
  opt.smoothing_hz = args.get_double("--smooth", gd::kSmoothingHz, Range::closed(0.0, gd::kMaxSmoothingHz));
  opt.smoothing_speed_gain = args.get_double("--smooth-speed-gain", gd::kSmoothingSpeedGain, Range::closed(0.0, gd::kMaxSmoothingSpeedGain));
  opt.strict_prompts = args.flag("--strict-prompt");
  return opt;
}

/// pamor generate --batch: every job is a rollout from the standing pose with its own seed, as a
/// single run with the same arguments would do it, on one loaded model.
template <class Preset> int run_generate_batch(const Args& args) {
  const std::string jobs_path = args.str("--batch");
  const std::vector<GenerateJob> jobs = read_jobs(jobs_path);  // all of it checked before the model loads
  const typename Generator<Preset>::Options opt = generator_options<Preset>(args);
  const double fps_out = args.get_double("--fps", generate_defaults::kFps, Range::positive(kMaxFps));
  auto gen = Generator<Preset>::load(args.str("--model"), opt);
  const diffusion::Guidance model_guidance = gen->guidance();
  std::vector<std::string> prompts;
  for (const GenerateJob& job : jobs) prompts.push_back(job.prompt);
  check_prompts(*gen, prompts, opt.strict_prompts);
  for (const std::string& prompt : prompts) gen->encode_prompt(prompt);  // a prompt it cannot take fails before any rollout
  AtomicFileWriter results(args.str("--results"));                  // and so does a results path it cannot write

  const G1Kinematics<double> fk;
  const auto t_begin = std::chrono::steady_clock::now();
  std::size_t primitives = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const GenerateJob& job = jobs[i];
    gen->set_guidance(job_guidance(job, model_guidance));
    RolloutSpec spec;
    spec.prompt = job.prompt;
    spec.valence = job.valence, spec.arousal = job.arousal;
    spec.seed = job.seed;
    spec.primitives = primitives_for(job.seconds);
    const Rollout r = rollout(*gen, spec, fk, [](std::size_t, const MeasuredPrimitive&) {});
    primitives += spec.primitives;
    if (!job.out.empty()) write_motion_csv(job.out, fps_out == kFeatureFps ? r.motion : resample(r.motion, fps_out));
    results.stream() << result_line(i, job, gen->guidance(), r) << '\n';
    if ((i + 1) % 100 == 0 || i + 1 == jobs.size())
      std::fprintf(stderr, "pamor generate: %zu/%zu rollouts, %.1f s\n", i + 1, jobs.size(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count());
  }
  results.commit();
  std::printf("%zu rollouts (%zu primitives) -> %s\n", jobs.size(), primitives, args.str("--results").c_str());
  return 0;
}

}  // namespace generate_detail

template <class Preset> int run_generate(const Args& args) {
  using namespace generate_detail;
  if (args.has("--batch")) return run_generate_batch<Preset>(args);
  namespace gd = generate_defaults;
  const typename Generator<Preset>::Options opt = generator_options<Preset>(args);
  std::vector<double> guidance;
  if (args.has("--guidance")) guidance = args.get_doubles("--guidance", ',', 3, Range::closed(0.0, gd::kMaxGuidance));
  const long long guidance_steps = args.get_int("--guidance-steps", 0, 1, (long long)gd::kMaxGuidanceSteps);  // 0: absent
  const double guidance_rescale = args.get_double("--guidance-rescale", -1.0, Range::closed(0.0, 1.0));    // < 0: absent
  // Every option is checked before the model loads.
  const double seconds = args.get_double("--seconds", gd::kSeconds, Range::positive(gd::kMaxSeconds));
  const double fps_out = args.get_double("--fps", gd::kFps, Range::positive(kMaxFps));
  const double valence = args.get_double("--valence", 0.0, Range::closed(-1.0, 1.0));
  const double arousal = args.get_double("--arousal", 0.0, Range::closed(-1.0, 1.0));
  const std::uint64_t seed = std::uint64_t(args.get_int("--seed", gd::kSeed, 0, gd::kMaxSeed));
  const std::string out = args.str("--out");
  const std::vector<Edit> edits = args.has("--script") ? read_script(args.str("--script")) : std::vector<Edit>{};
  const std::string model_dir = args.str("--model");
  auto gen = Generator<Preset>::load(model_dir, opt);
  // What is not given stays the model's default (the manifest's diffusion.guidance).
  diffusion::Guidance g = gen->guidance();
  if (!guidance.empty()) g.text = float(guidance[0]), g.valence = float(guidance[1]), g.arousal = float(guidance[2]);
  if (guidance_steps > 0) g.affect_steps = int(guidance_steps);
  if (guidance_rescale >= 0.0) g.rescale = float(guidance_rescale);
  gen->set_guidance(g);

  RolloutSpec spec;
  spec.primitives = primitives_for(seconds);
  spec.edits = edits;
  spec.prompt = args.str("--prompt");
  spec.valence = valence, spec.arousal = arousal;
  spec.seed = seed;
  std::vector<std::string> prompts{spec.prompt};
  for (const Edit& e : spec.edits)
    if (!e.prompt.empty()) prompts.push_back(e.prompt);
  check_prompts(*gen, prompts, opt.strict_prompts);

  const G1Kinematics<double> fk;
  std::printf("guidance: text %.3g, valence %.3g, arousal %.3g, affect steps %d of %zu, rescale %.3g\n", double(gen->guidance().text),
              double(gen->guidance().valence), double(gen->guidance().arousal), gen->guidance().affect_steps, model::kSampleSteps,
              double(gen->guidance().rescale));
  std::printf("primitive   t(s)  valence cmd/meas  arousal cmd/meas  prompt\n");
  const Rollout r = rollout(*gen, spec, fk, [](std::size_t k, const MeasuredPrimitive& m) {
    std::printf("%9zu %6.1f  %+5.2f / %+5.2f    %+5.2f / %+5.2f    %s\n", k, m.t, m.valence, m.v, m.arousal, m.a, m.prompt.c_str());
  });
  if (r.edits_applied < spec.edits.size())
    std::fprintf(stderr, "pamor generate: %zu script edit(s) after the end (%.1f s) not applied\n", spec.edits.size() - r.edits_applied,
                 double(spec.primitives) * kPrimitiveSeconds);
  const std::array<double, 3> ms = min_median_max(r.ms);
  char lift[64] = "ground correction off";
  if (opt.ground_correction) std::snprintf(lift, sizeof lift, "frames lifted onto the floor by up to %.4f m", r.ground_lift);
  char pin[64] = "foot pinning off";
  if (opt.foot_pinning) std::snprintf(pin, sizeof pin, "planted feet pinned by up to %.4f m a frame", r.foot_pinning);
  std::printf("%zu primitives (%.1f s of motion), %zu joint values clamped to their limits, %s, %s; ms per primitive "
              "min %.1f / median %.1f / max %.1f (%zu thread%s)\n",
              spec.primitives, double(spec.primitives) * kPrimitiveSeconds, r.clamped, lift, pin, ms[0], ms[1], ms[2], opt.threads,
              opt.threads == 1 ? "" : "s");
  write_motion_csv(out, fps_out == kFeatureFps ? r.motion : resample(r.motion, fps_out));
  return 0;
}

}  // namespace pamor::cli
