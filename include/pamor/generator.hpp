// The generator a robot loop drives: load a model folder once, set the conditions at any time,
// and ask for the next 400 ms primitive.
//
//   auto gen = pamor::Generator<pamor::model::SmallPreset>::load("weights/pamor-small");
//   gen->set_prompt("wave right hand");      // not real-time: tokenises and encodes (cached per prompt)
//   gen->set_valence(0.7f); gen->set_arousal(0.5f);
//   gen->reset(start_pose);                  // history = standing still at the start pose
//   for (;;) { const auto& p = gen->next(); /* p.frames: 8 poses at 20 Hz */ }
//
// next() allocates nothing, locks nothing and throws nothing: every activation lives in the
// generator (build it on the heap: it holds a few MiB of buffers), the weights are views into the
// loaded files, noise comes from a seeded generator. Conditions are plain values read at the next
// primitive boundary; set them from the same thread that calls next(), or hand a precomputed
// PromptEmbedding over (encode_prompt() off the control thread, set_prompt_embedding() on it).
// Options::threads > 1 gives the generator a fixed pool of workers, started when it is built; the
// generator's methods must still be called from one thread at a time.
// Ground correction (on by default, Options::ground_correction / set_ground_correction()): each
// emitted pose is raised so that no sole point is below z = 0 (kinematics/ground_contact.hpp); the
// decoder's feature frames and the history fed back to the model are not touched, so the model
// rolls out exactly as without it, and only Primitive::frames differ.
// Boundary blend (on by default over the whole primitive, 8 frames, Options::boundary_blend_frames /
// set_boundary_blend_frames(); 0 turns it off): the first frames of each primitive are blended into
// the velocity of the frames before it (motion/boundary_blend.hpp), so that boundaries carry no
// jerk spike; like the ground correction it changes the emitted poses only. Order per frame:
// decode, blend, clamp to the joint limits, lift onto the floor.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pamor/diffusion/composer.hpp"
#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/kinematics/ground_contact.hpp"
#include "pamor/motion/boundary_blend.hpp"
#include "pamor/model/model_folder.hpp"
#include "pamor/model/mvae.hpp"
#include "pamor/model/prompt_vocabulary.hpp"
#include "pamor/model/prior.hpp"
#include "pamor/model/text_encoder.hpp"
#include "pamor/motion/features.hpp"
#include "pamor/text/bpe_tokenizer.hpp"
#include "pamor/util/random.hpp"

namespace pamor {

/// A unit-norm text embedding: the text prior's condition.
struct PromptEmbedding {
  std::array<float, model::kTextEmbedDim> values{};
};

/// One generated primitive: the next 8 frames at 20 Hz.
struct Primitive {
  std::uint64_t index = 0;                                            ///< 0 for the first after reset()
  std::array<RobotPose<float>, model::kFutureFrames> frames{};         ///< joint angles clamped to the URDF limits, lifted onto the floor
  std::array<FeatureFrame<float>, model::kFutureFrames> features{};    ///< as decoded, before clamping
  std::uint32_t clamped_joints = 0;   ///< how many joint values were outside their limits and clamped
  float ground_lift = 0.0f;           ///< the largest lift of a frame onto the floor (m; 0 with the correction off)
  float boundary_offset = 0.0f;       ///< the largest joint offset the boundary blend added to frame 0 (rad)
  float valence = 0.0f, arousal = 0.0f;  ///< the commanded values it was generated with
};

template <class Preset> class Generator {
 public:
  using Motion = typename Preset::Motion;
  using Text = typename Preset::Text;

  struct Options {
    bool verify_digests = true;     ///< re-hash every file against the manifest
    std::string tokenizer_merges;   ///< default: <model>/clip_bpe_merges.txt
    /// Threads that evaluate the networks, the calling one included: 1 runs everything on the
    /// thread that calls next(); N > 1 starts N - 1 workers once, here, which split the big
    /// Linears' output rows with it (results are bit-identical to 1 thread).
    std::size_t threads = 1;
    /// Raise each emitted pose so that no sole point is below the floor (z = 0).
    bool ground_correction = true;
    /// Frames at the start of each primitive blended into the previous motion's velocity (0: off;
    /// at most 8).
    std::size_t boundary_blend_frames = 8;
    /// Refuse prompts with words outside the model's vocabulary (check_prompt()): encode_prompt()
    /// and set_prompt() throw pamor::Error naming them. Off: they are encoded all the same (through
    /// the shared row), and the caller may warn with check_prompt().
    bool strict_prompts = false;
  };

  /// Loads and checks a model folder; throws pamor::Error with the file at fault.
  static std::unique_ptr<Generator> load(const std::string& dir) { return load(dir, Options()); }
  static std::unique_ptr<Generator> load(const std::string& dir, const Options& options) {
    return std::unique_ptr<Generator>(new Generator(model::ModelFolder::open(dir, options.verify_digests), options));
  }

  // --- conditions (read at the next primitive boundary) ------------------------------------------

  /// Tokenises and encodes a prompt (cached), then makes it the condition. Not real-time.
  void set_prompt(const std::string& prompt) { set_prompt_embedding(encode_prompt(prompt)); }

  /// The embedding of a prompt, from the cache or computed now. Not real-time. With
  /// Options::strict_prompts, throws pamor::Error for a prompt check_prompt() finds words in.
  const PromptEmbedding& encode_prompt(const std::string& prompt) {
    auto it = cache_.find(prompt);
    if (it != cache_.end()) return it->second;
    if (strict_prompts_) {
      const std::vector<std::string> unknown = check_prompt(prompt);
      if (!unknown.empty())
        throw Error("prompt '" + prompt + "': not in the model's vocabulary: " + model::join_words(unknown) + " (strict prompts)");
    }
    if (cache_.size() >= kCacheSize) cache_.clear();
    const text::TokenizedText ids = tokenizer_.encode(prompt, Text::kContext);
    PromptEmbedding e;
    if (!text_encoder_->encode(ids.ids.data(), ids.eot_position, e.values.data(), *text_scratch_))
      throw Error("prompt '" + prompt + "': the tokenizer produced ids the text encoder cannot take");
    return cache_.emplace(prompt, e).first->second;
  }

  void set_prompt_embedding(const PromptEmbedding& e) noexcept { prompt_ = e; }

  /// The words of `prompt` outside the model's vocabulary (model/prompt_vocabulary.hpp): a compact
  /// text encoder reads them all through one shared row, so they carry no meaning to it. Empty for
  /// a full CLIP vocabulary. Throws pamor::Error for invalid UTF-8. Not real-time.
  std::vector<std::string> check_prompt(const std::string& prompt) const {
    return model::unknown_words(tokenizer_, prompt, [this](std::int32_t id) { return text_encoder_->knows_token(id); });
  }

  /// Valence and arousal are clamped to [-1, 1]; a non-finite value is ignored (returns false).
  bool set_valence(float v) noexcept { return set_unit(valence_, v); }
  bool set_arousal(float a) noexcept { return set_unit(arousal_, a); }

  /// Guidance weights, each clamped to [0, 20], and the variants (diffusion/composer.hpp):
  /// affect_steps clamped to [1, 10], rescale to [0, 1]. A non-finite weight or rescale rejects
  /// the whole set (returns false; the guidance is unchanged).
  bool set_guidance(const diffusion::Guidance& g) noexcept {
    if (!std::isfinite(g.text) || !std::isfinite(g.valence) || !std::isfinite(g.arousal) || !std::isfinite(g.rescale)) return false;
    auto clamp = [](float x) { return std::min(std::max(x, 0.0f), 20.0f); };
    guidance_.text = clamp(g.text);
    guidance_.valence = clamp(g.valence);
    guidance_.arousal = clamp(g.arousal);
    guidance_.affect_steps = std::min(std::max(g.affect_steps, 1), int(model::kSampleSteps));
    guidance_.rescale = std::min(std::max(g.rescale, 0.0f), 1.0f);
    return true;
  }
  const diffusion::Guidance& guidance() const noexcept { return guidance_; }

  void set_seed(std::uint64_t seed) noexcept { rng_.reseed(seed); }

  /// Turns the lift of emitted poses onto the floor on or off (from the next primitive).
  void set_ground_correction(bool on) noexcept { ground_correction_ = on; }
  bool ground_correction() const noexcept { return ground_correction_; }

  /// Frames blended at the start of each primitive (0: off), clamped to [0, 8].
  void set_boundary_blend_frames(std::size_t n) noexcept { blend_frames_ = std::min<std::size_t>(n, model::kFutureFrames); }
  std::size_t boundary_blend_frames() const noexcept { return blend_frames_; }

  /// Starts a rollout: the history is the robot standing still at `start`, and the heading
  /// integration continues from its position and yaw.
  void reset(const RobotPose<float>& start) noexcept {
    RobotPose<float> pose = start;
    pose.root_rot.normalize();
    const Keypoints<float> k = fk_.keypoints(pose);
    FeatureFrame<float> f;
    encode_feature_frame(pose, pose, k, k, float(kFeatureFps), f);
    for (std::size_t h = 0; h < model::kHistoryFrames; ++h) normalizer_.normalize(f.data(), history_.data() + h * model::kFeatures);
    const YawPitchRoll<float> e = yaw_pitch_roll<float>(pose.root_rot.toRotationMatrix());
    heading_ = {pose.root_pos.x(), pose.root_pos.y(), e.yaw};
    next_index_ = 0;
    // Standing still: the first primitive blends out of rest at the start pose.
    emitted_[0] = emitted_[1] = pose;
    have_emitted_ = true;
  }

  /// Continues from two known feature frames (denormalised, e.g. the last two of a recorded clip),
  /// integrating the heading from `heading` (the pose of the second frame).
  void reset_from_features(const FeatureFrame<float>& h1, const FeatureFrame<float>& h2, const HeadingState<float>& heading) noexcept {
    normalizer_.normalize(h1.data(), history_.data());
    normalizer_.normalize(h2.data(), history_.data() + model::kFeatures);
    heading_ = heading;
    next_index_ = 0;
    have_emitted_ = false;  // no emitted poses to blend from: the first primitive is as decoded
  }

  /// Generates the next primitive. Real-time: no allocation, no locks, no exceptions.
  const Primitive& next() noexcept;  // defined below the class

  /// As next(), with the initial latent and each step's noise supplied (golden tests).
  template <class StepNoise, class InitialNoise>
  const Primitive& next_with_noise(StepNoise&& step_noise, InitialNoise&& initial) noexcept {
    alignas(64) float z[model::kLatentDim];
    initial(z);
    diffusion::Conditions c;
    c.text_embedding = prompt_.values.data();
    c.valence = valence_;
    c.arousal = arousal_;
    diffusion::sample(composer_, schedule_, c, guidance_, history_.data(), z, step_noise, *composer_scratch_);
    for (float& v : z) v *= normalizer_.latent_scale();
    alignas(64) float frames[model::kFutureFrames * model::kFeatures];
    decoder_->decode(z, history_.data(), frames, *decoder_scratch_);
    std::copy(frames + (model::kFutureFrames - model::kHistoryFrames) * model::kFeatures, frames + model::kFutureFrames * model::kFeatures,
              history_.begin());

    Primitive& out = primitive_;
    out.index = next_index_++;
    out.valence = valence_;
    out.arousal = arousal_;
    out.clamped_joints = 0;
    out.ground_lift = 0.0f;
    out.boundary_offset = 0.0f;
    for (std::size_t r = 0; r < model::kFutureFrames; ++r) {
      normalizer_.denormalize(frames + r * model::kFeatures, out.features[r].data());
      decode_feature_frame(out.features[r], heading_, out.frames[r]);
    }
    if (have_emitted_ && blend_frames_ > 0)
      out.boundary_offset = blend_primitive_start(emitted_[0], emitted_[1], out.frames.data(), model::kFutureFrames, blend_frames_);
    for (std::size_t r = 0; r < model::kFutureFrames; ++r) {
      for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
        const float lo = float(g1::kJoints[j].lower), hi = float(g1::kJoints[j].upper);
        float& q = out.frames[r].q[j];
        if (!(q >= lo && q <= hi)) {
          ++out.clamped_joints;
          q = std::isnan(q) ? 0.0f : std::min(std::max(q, lo), hi);
        }
      }
      // The blend's reference is the motion before the lift, so the two stay independent.
      if (r + 2 >= model::kFutureFrames) emitted_[r + 2 - model::kFutureFrames] = out.frames[r];
      if (ground_correction_) out.ground_lift = std::max(out.ground_lift, lift_onto_ground(out.frames[r], fk_));
    }
    have_emitted_ = true;
    return out;
  }

  const model::ModelFolder& model_folder() const noexcept { return folder_; }
  const affect::VaStats& va_stats() const noexcept { return folder_.va_stats; }
  std::size_t threads() const noexcept { return pool_ ? pool_->threads() : 1; }
  bool has_prior(model::Condition c) const noexcept {
    return c == model::Condition::text || (c == model::Condition::valence ? bool(valence_prior_) : bool(arousal_prior_));
  }
  float valence() const noexcept { return valence_; }
  float arousal() const noexcept { return arousal_; }

 private:
  static constexpr std::size_t kCacheSize = 256;

  Generator(model::ModelFolder folder, const Options& options)
      : folder_(std::move(folder)),
        tokenizer_(text::BpeTokenizer::from_file(options.tokenizer_merges.empty() ? folder_.dir + "/clip_bpe_merges.txt"
                                                                             : options.tokenizer_merges)) {
    model::check_mvae_config<Motion>(folder_.mvae);
    model::check_text_encoder_config<Text>(folder_.text_encoder);
    model::check_prior_config<Motion>(folder_.prior_text, model::Condition::text);
    if (options.threads != 1) pool_ = std::make_unique<nn::ThreadPool>(options.threads);
    nn::ThreadPool* pool = pool_.get();
    normalizer_ = model::FeatureNormalizer(folder_.mvae);
    decoder_ = std::make_unique<model::MvaeDecoder<Motion>>(folder_.mvae, pool);
    text_encoder_ = std::make_unique<model::TextEncoder<Text>>(folder_.text_encoder, pool);
    text_prior_ = std::make_unique<model::TextPrior<Motion>>(folder_.prior_text, pool);
    if (folder_.prior_valence) {
      model::check_prior_config<Motion>(*folder_.prior_valence, model::Condition::valence);
      valence_prior_ = std::make_unique<model::ScalarPrior<Motion>>(*folder_.prior_valence, pool);
    }
    if (folder_.prior_arousal) {
      model::check_prior_config<Motion>(*folder_.prior_arousal, model::Condition::arousal);
      arousal_prior_ = std::make_unique<model::ScalarPrior<Motion>>(*folder_.prior_arousal, pool);
    }
    schedule_ = folder_.schedule();
    ground_correction_ = options.ground_correction;
    set_boundary_blend_frames(options.boundary_blend_frames);
    strict_prompts_ = options.strict_prompts;
    composer_ = diffusion::Composer<Motion>(text_prior_.get(), valence_prior_.get(), arousal_prior_.get());
    guidance_ = folder_.default_guidance;
    composer_scratch_ = std::make_unique<typename diffusion::Composer<Motion>::Scratch>();
    decoder_scratch_ = std::make_unique<typename model::MvaeDecoder<Motion>::Scratch>();
    text_scratch_ = std::make_unique<typename model::TextEncoder<Text>::Scratch>();
    set_prompt("");
    reset(RobotPose<float>{Vec3<float>(0.0f, 0.0f, 0.793f), Quat<float>::Identity(), {}});
  }

  static bool set_unit(float& target, float v) noexcept {
    if (!std::isfinite(v)) return false;
    target = std::min(std::max(v, -1.0f), 1.0f);
    return true;
  }

  model::ModelFolder folder_;
  text::BpeTokenizer tokenizer_;
  std::unique_ptr<nn::ThreadPool> pool_;  // before the models that point at it (destroyed after them)
  model::FeatureNormalizer normalizer_;
  std::unique_ptr<model::MvaeDecoder<Motion>> decoder_;
  std::unique_ptr<model::TextEncoder<Text>> text_encoder_;
  std::unique_ptr<model::TextPrior<Motion>> text_prior_;
  std::unique_ptr<model::ScalarPrior<Motion>> valence_prior_, arousal_prior_;
  diffusion::RespacedSchedule schedule_;
  diffusion::Composer<Motion> composer_;
  std::unique_ptr<typename diffusion::Composer<Motion>::Scratch> composer_scratch_;
  std::unique_ptr<typename model::MvaeDecoder<Motion>::Scratch> decoder_scratch_;
  std::unique_ptr<typename model::TextEncoder<Text>::Scratch> text_scratch_;
  G1Kinematics<float> fk_;
  NormalRng rng_{0};
  std::map<std::string, PromptEmbedding> cache_;

  PromptEmbedding prompt_;
  float valence_ = 0.0f, arousal_ = 0.0f;
  diffusion::Guidance guidance_;
  std::array<float, model::kHistoryFrames * model::kFeatures> history_{};
  HeadingState<float> heading_;
  std::uint64_t next_index_ = 0;
  bool ground_correction_ = true;
  std::size_t blend_frames_ = 8;
  std::array<RobotPose<float>, 2> emitted_{};  // the last two poses emitted (before the lift): the blend's reference
  bool have_emitted_ = false;
  bool strict_prompts_ = false;
  Primitive primitive_;
};

// Defined outside the class, so not implicitly inline: where pamor/generator_presets.hpp declares
// a preset's Generator an explicit instantiation (extern template), a translation unit that calls
// next() does not instantiate the networks behind it; pamor::generator_presets holds them, compiled
// once.
template <class Preset> const Primitive& Generator<Preset>::next() noexcept {
  return next_with_noise([this](std::size_t, float* eps) { rng_.fill_normal(eps, model::kLatentDim); },
                         [this](float* z) { rng_.fill_normal(z, model::kLatentDim); });
}

}  // namespace pamor
