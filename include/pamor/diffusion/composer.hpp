// Composition of the three priors at every denoising step (docs/design.md §7, paper eq. 5):
//   ẑ0 = ẑ_text^u + Σ_i λ_i (ẑ_i^c − ẑ_i^u),   i ∈ {text, valence, arousal}
// Each prior runs its conditional and unconditional halves as one batch of 2. A prior whose λ is 0
// (or that the model does not have) is not evaluated; the text prior's unconditional half is the
// base and always runs (at batch 1 when λ_text = 0).
// Two variants, selectable at run time (docs/weights-format.md, manifest.json); their defaults leave
// the result bit-identical to the plain formula:
// - affect_steps K: the valence and arousal terms apply only on the first K denoising steps, counted
//   from the noisiest (respaced k = 9 down to k = 10 − K); on the later steps their λ is 0 and those
//   priors are not evaluated.
// - rescale φ (Lin et al. 2024, "Common Diffusion Noise Schedules and Sample Steps are Flawed",
//   eq. 15-16, on the x0 prediction): ẑ_rs = ẑ · std(ẑ_ref) / std(ẑ) over the 128 latent values
//   (population std; ẑ_ref = ẑ_text^c, or ẑ_text^u when λ_text = 0; ẑ unchanged when std(ẑ) = 0),
//   ẑ0 = φ ẑ_rs + (1 − φ) ẑ. φ = 0 skips it. Computed in float32 in a fixed order.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "pamor/diffusion/schedule.hpp"
#include "pamor/model/guidance.hpp"
#include "pamor/model/prior.hpp"

namespace pamor::diffusion {

using model::kLatentDim;

/// Guidance weights λ and the variants (model/guidance.hpp: a model folder carries the defaults).
using model::Guidance;

/// Whether the valence and arousal terms apply at respaced step k (9 = the noisiest).
inline bool affect_applies(const Guidance& g, std::size_t k) noexcept {
  return k < kSampleSteps && k + std::size_t(g.affect_steps > 0 ? g.affect_steps : 0) >= kSampleSteps;
}

/// Population standard deviation of the 128 latent values, in float32, summed in index order.
inline float latent_std(const float* x) noexcept {
  float sum = 0.0f;
  for (std::size_t i = 0; i < kLatentDim; ++i) sum += x[i];
  const float mean = sum / float(kLatentDim);
  float sq = 0.0f;
  for (std::size_t i = 0; i < kLatentDim; ++i) sq += (x[i] - mean) * (x[i] - mean);
  return std::sqrt(sq / float(kLatentDim));
}

/// What the priors are conditioned on for one primitive.
struct Conditions {
  const float* text_embedding = nullptr;  ///< 512 floats (unit norm)
  float valence = 0.0f;
  float arousal = 0.0f;
};

/// Calls made at one step, for tests and the benchmark's byte count.
struct StepCalls {
  std::uint8_t text_batch = 0, valence_batch = 0, arousal_batch = 0;
};

template <class Motion> class Composer {
 public:
  using TextPrior = model::TextPrior<Motion>;
  using ScalarPrior = model::ScalarPrior<Motion>;
  struct Scratch {
    model::PriorScratch<Motion, 2> pair;
    model::PriorScratch<Motion, 1> single;
    alignas(64) float out[2 * kLatentDim];
  };

  Composer() = default;
  /// `valence` and `arousal` may be null (a model without that prior).
  Composer(const TextPrior* text, const ScalarPrior* valence, const ScalarPrior* arousal) noexcept
      : text_(text), valence_(valence), arousal_(arousal) {}

  /// ẑ0 for one step: history 2 x 69 (normalised), z_t 128 (scaled); z0 128. `step` is the original
  /// step the networks see, `k` its respaced index (9 = the noisiest), which decides whether the
  /// affect terms apply (affect_applies); the default k = 9 applies them whatever g.affect_steps.
  StepCalls compose(const Conditions& c, const Guidance& g, int step, const float* history, const float* z_t, float* z0,
                    Scratch& s, std::size_t k = kSampleSteps - 1) const noexcept {
    StepCalls calls;
    const bool rescale = g.rescale != 0.0f;
    float ref_std = 0.0f;
    if (g.text != 0.0f) {
      text_->predict_pair(c.text_embedding, step, history, z_t, s.out, s.pair);
      for (std::size_t i = 0; i < kLatentDim; ++i) z0[i] = s.out[kLatentDim + i] + g.text * (s.out[i] - s.out[kLatentDim + i]);
      if (rescale) ref_std = latent_std(s.out);  // ẑ_text^c
      calls.text_batch = 2;
    } else {
      text_->predict_uncond(step, history, z_t, z0, s.single);
      if (rescale) ref_std = latent_std(z0);  // ẑ_text^u
      calls.text_batch = 1;
    }
    const bool affect = affect_applies(g, k);
    if (valence_ && g.valence != 0.0f && affect) {
      add_guidance(*valence_, c.valence, g.valence, step, history, z_t, z0, s);
      calls.valence_batch = 2;
    }
    if (arousal_ && g.arousal != 0.0f && affect) {
      add_guidance(*arousal_, c.arousal, g.arousal, step, history, z_t, z0, s);
      calls.arousal_batch = 2;
    }
    if (rescale) {
      const float z_std = latent_std(z0);
      if (z_std != 0.0f) {
        const float ratio = ref_std / z_std, phi = g.rescale, keep = 1.0f - g.rescale;
        for (std::size_t i = 0; i < kLatentDim; ++i) z0[i] = phi * (z0[i] * ratio) + keep * z0[i];
      }
    }
    return calls;
  }

 private:
  void add_guidance(const ScalarPrior& prior, float value, float lambda, int step, const float* history, const float* z_t,
                    float* z0, Scratch& s) const noexcept {
    prior.predict_pair(&value, step, history, z_t, s.out, s.pair);
    for (std::size_t i = 0; i < kLatentDim; ++i) z0[i] += lambda * (s.out[i] - s.out[kLatentDim + i]);
  }

  const TextPrior* text_ = nullptr;
  const ScalarPrior* valence_ = nullptr;
  const ScalarPrior* arousal_ = nullptr;
};

/// Ancestral sampling over the 10 respaced steps, k = 9 .. 0, from z (holding z_T) to z (holding
/// ẑ0's final value, the clean latent in the scaled space). noise(k, eps) fills 128 floats for
/// steps k > 0; on_step(k, z0_hat, z) sees every step (tests record the trajectory). Returns the
/// calls made at each step, indexed by k.
struct NoSteps {
  void operator()(std::size_t, const float*, const float*) const noexcept {}
};

using SampleCalls = std::array<StepCalls, kSampleSteps>;

template <class Motion, class Noise, class OnStep = NoSteps>
SampleCalls sample(const Composer<Motion>& composer, const RespacedSchedule& schedule, const Conditions& c, const Guidance& g,
                   const float* history, float* z, Noise&& noise, typename Composer<Motion>::Scratch& s,
                   OnStep&& on_step = {}) noexcept {
  alignas(64) float z0[kLatentDim];
  alignas(64) float eps[kLatentDim];
  SampleCalls calls{};
  for (std::size_t k = kSampleSteps; k-- > 0;) {
    calls[k] = composer.compose(c, g, schedule.timesteps[k], history, z, z0, s, k);
    const float a = float(schedule.coef_x0[k]), b = float(schedule.coef_xt[k]);
    if (k > 0) {
      noise(k, eps);
      const float sigma = float(schedule.sigma[k]);
      for (std::size_t i = 0; i < kLatentDim; ++i) z[i] = a * z0[i] + b * z[i] + sigma * eps[i];
    } else {
      for (std::size_t i = 0; i < kLatentDim; ++i) z[i] = a * z0[i] + b * z[i];
    }
    on_step(k, z0, z);
  }
  return calls;
}

}  // namespace pamor::diffusion
