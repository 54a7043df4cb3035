// The C++ networks and the composed sampler against the PyTorch reference, block by block and over a
// 3-primitive rollout (3 primitives x 10 steps x 3 priors) with the reference's injected noise.
// The golden file holds the reference's float64 evaluation of the model's float32 weights.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "../support/compare.hpp"
#include "pamor/diffusion/composer.hpp"
#include "pamor/io/safetensors.hpp"
#include "pamor/model/mvae.hpp"
#include "pamor/model/prior.hpp"
#include "pamor/model/text_encoder.hpp"
#include "pamor/text/bpe_tokenizer.hpp"

namespace {

using namespace pamor;
using model::kFeatures;
using model::kLatentDim;
using test::relative_error;
using test::relatively_close;

constexpr double kTolerance = 1e-4;  // relative, fp32 against the float64 reference

std::vector<float> to_float(const double* x, std::size_t n) { return std::vector<float>(x, x + n); }

struct Golden {
  explicit Golden(const std::string& preset)
      : dir(std::string(PAMOR_GOLDEN_DIR) + "/" + preset), file(io::SafeTensors::load(std::string(PAMOR_GOLDEN_DIR) + "/" + preset + "-golden.safetensors")) {}
  const double* operator()(const std::string& name) const { return file.tensor<double>(name).data; }
  std::size_t size(const std::string& name) const { return file.tensor<double>(name).numel; }
  std::string dir;
  io::SafeTensors file;
};

// An observer that compares every stage with the reference trace `<prefix>.layerN` / `.tokens`,
// only on the rows [row0, row0 + rows) of batch entry `b` (a trace is [batch, tokens, width]).
template <std::size_t Width> struct TraceCheck {
  const Golden& g;
  std::string prefix;
  std::size_t batch_entries, tokens;
  double worst = 0;
  template <class Tokens> void operator()(std::size_t stage, const Tokens& x) {
    const std::string name = prefix + (stage == 0 ? ".tokens" : ".layer" + std::to_string(stage - 1));
    const double* want = g(name);
    const std::size_t n = batch_entries * tokens * Width;
    ASSERT_EQ(g.size(name), n) << name;
    const test::Comparison c = test::compare(x.data(), n, want, n);
    EXPECT_LE(c.error, kTolerance) << name << ": " << test::describe(c);
    worst = std::max(worst, c.error);  // +inf for a non-finite value, which std::max keeps
  }
};

template <class Preset> class ModelParity : public ::testing::Test {
 protected:
  using Motion = typename Preset::Motion;
  using Text = typename Preset::Text;
  static std::string preset_name() { return Motion::kWidth == 64 ? "tiny" : "small"; }
};

using Presets = ::testing::Types<model::TinyPreset, model::SmallPreset>;
TYPED_TEST_SUITE(ModelParity, Presets);

TYPED_TEST(ModelParity, MvaeEncoderAndDecoder) {
  using M = typename TestFixture::Motion;
  const Golden g(TestFixture::preset_name());
  io::SafeTensors f = io::SafeTensors::load(g.dir + "/mvae.safetensors");
  model::check_mvae_config<M>(f);

  auto enc = std::make_unique<model::MvaeEncoder<M>>(f);
  auto enc_scratch = std::make_unique<typename model::MvaeEncoder<M>::Scratch>();
  const auto frames = to_float(g("mvae.encoder.input"), 10 * kFeatures);
  float mu[kLatentDim], logvar[kLatentDim];
  TraceCheck<M::kWidth> enc_trace{g, "mvae.encoder.trace", 1, 12};
  enc->encode(frames.data(), mu, logvar, *enc_scratch, enc_trace);
  EXPECT_TRUE(relatively_close(mu, g("mvae.encoder.mu"), kLatentDim, kTolerance));
  EXPECT_TRUE(relatively_close(logvar, g("mvae.encoder.logvar"), kLatentDim, kTolerance));

  auto dec = std::make_unique<model::MvaeDecoder<M>>(f);
  auto dec_scratch = std::make_unique<typename model::MvaeDecoder<M>::Scratch>();
  const auto z = to_float(g("mvae.decoder.z"), kLatentDim);
  const auto history = to_float(g("mvae.decoder.history"), 2 * kFeatures);
  float out[8 * kFeatures];
  TraceCheck<M::kWidth> dec_trace{g, "mvae.decoder.trace", 1, 11};
  dec->decode(z.data(), history.data(), out, *dec_scratch, dec_trace);
  EXPECT_TRUE(relatively_close(out, g("mvae.decoder.output"), 8 * kFeatures, kTolerance));
}

TYPED_TEST(ModelParity, EachPriorConditionalAndUnconditional) {
  using M = typename TestFixture::Motion;
  const Golden g(TestFixture::preset_name());
  auto scratch = std::make_unique<model::PriorScratch<M, 2>>();
  auto check = [&](auto& prior, const std::string& name) {
    const std::string in = "prior." + name + ".input.", tr = "prior." + name + ".trace.";
    const std::int64_t* step = g.file.tensor<std::int64_t>(in + "step").data;
    const std::uint8_t* uncond = g.file.tensor<std::uint8_t>(in + "uncond").data;
    ASSERT_EQ(step[0], step[1]);
    ASSERT_EQ(uncond[0], 0);
    ASSERT_EQ(uncond[1], 1);
    const std::size_t cond_dim = g.size(tr + "cond") / 2;
    const auto cond = to_float(g(tr + "cond"), cond_dim);
    // Both rows share history and z_t in the reference's first call.
    const auto history = to_float(g(in + "history"), 2 * kFeatures);
    const auto z_t = to_float(g(in + "z_t"), kLatentDim);
    float out[2 * kLatentDim];
    TraceCheck<M::kWidth> trace{g, tr.substr(0, tr.size() - 1), 2, 5};
    prior.predict_pair(cond.data(), int(step[0]), history.data(), z_t.data(), out, *scratch, trace);
    EXPECT_TRUE(relatively_close(out, g(tr + "output"), 2 * kLatentDim, kTolerance)) << name;
  };
  {
    io::SafeTensors f = io::SafeTensors::load(g.dir + "/prior_text.safetensors");
    model::check_prior_config<M>(f, model::Condition::text);
    auto p = std::make_unique<model::TextPrior<M>>(f);
    check(*p, "text");
  }
  for (auto c : {model::Condition::valence, model::Condition::arousal}) {
    const std::string name = model::condition_name(c);
    io::SafeTensors f = io::SafeTensors::load(g.dir + "/prior_" + name + ".safetensors");
    model::check_prior_config<M>(f, c);
    auto p = std::make_unique<model::ScalarPrior<M>>(f);
    check(*p, name);
  }
}

TYPED_TEST(ModelParity, TextEncoder) {
  using T = typename TestFixture::Text;
  const Golden g(TestFixture::preset_name());
  io::SafeTensors f = io::SafeTensors::load(g.dir + "/text_encoder.safetensors");
  model::check_text_encoder_config<T>(f);
  auto enc = std::make_unique<model::TextEncoder<T>>(f);
  auto scratch = std::make_unique<typename model::TextEncoder<T>::Scratch>();
  const std::int64_t* ids = g.file.tensor<std::int64_t>("text.ids").data;
  const std::size_t prompts = g.size("text.embedding") / model::kTextEmbedDim;
  ASSERT_EQ(prompts, 3u);
  for (std::size_t p = 0; p < prompts; ++p) {
    std::int32_t row[T::kContext];
    std::size_t eot = 0;
    for (std::size_t t = 0; t < T::kContext; ++t) {
      row[t] = std::int32_t(ids[p * T::kContext + t]);
      if (row[t] == 49407 && eot == 0) eot = t;
    }
    float out[model::kTextEmbedDim];
    ASSERT_TRUE(enc->encode(row, eot, out, *scratch));
    EXPECT_TRUE(relatively_close(out, g("text.embedding") + p * model::kTextEmbedDim, model::kTextEmbedDim, kTolerance)) << p;
  }
  // Per-layer trace of the first prompt.
  std::int32_t row[T::kContext];
  std::size_t eot = 0;
  for (std::size_t t = 0; t < T::kContext; ++t) {
    row[t] = std::int32_t(ids[t]);
    if (row[t] == 49407 && eot == 0) eot = t;
  }
  auto first_prompt_trace = [&g](std::size_t stage, const auto& x) {
    const std::string name = stage == 0 ? "text.trace.tokens" : "text.trace.layer" + std::to_string(stage - 1);
    EXPECT_TRUE(relatively_close(x.data(), g(name), x.kSize, kTolerance)) << name;
  };
  float out[model::kTextEmbedDim];
  EXPECT_TRUE(enc->encode(row, eot, out, *scratch, first_prompt_trace));
  std::int32_t bad[T::kContext] = {};
  bad[3] = 49408;
  EXPECT_FALSE(enc->encode(bad, 4, out, *scratch));
  EXPECT_FALSE(enc->encode(row, T::kContext, out, *scratch));
}

// A compact vocabulary (token_map into a few-row table): the reference's embeddings, unknown
// words included (the third prompt's), and a map pointing past the table is refused at load.
TEST(TextEncoderCompact, MatchesTheReferenceAndChecksTheMap) {
  using T = model::TinyPreset::Text;
  const Golden g("tiny-compact");
  const std::string path = g.dir + "/text_encoder.safetensors";
  io::SafeTensors f = io::SafeTensors::load(path);
  const std::size_t rows = f.tensor<float>("token_embedding.weight").shape[0];
  EXPECT_LT(rows, 64u);  // the two prompts' tokens, start/end/padding and the unknown row
  auto enc = std::make_unique<model::TextEncoder<T>>(f);
  auto scratch = std::make_unique<model::TextEncoder<T>::Scratch>();
  const std::int64_t* ids = g.file.tensor<std::int64_t>("text.ids").data;
  for (std::size_t p = 0; p < 3; ++p) {
    std::int32_t row[T::kContext];
    std::size_t eot = 0;
    for (std::size_t t = 0; t < T::kContext; ++t) {
      row[t] = std::int32_t(ids[p * T::kContext + t]);
      if (row[t] == 49407 && eot == 0) eot = t;
    }
    float out[model::kTextEmbedDim];
    ASSERT_TRUE(enc->encode(row, eot, out, *scratch));
    EXPECT_TRUE(relatively_close(out, g("text.embedding") + p * model::kTextEmbedDim, model::kTextEmbedDim, kTolerance)) << p;
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::uint64_t header = 0;
  for (int i = 7; i >= 0; --i) header = (header << 8) | std::uint8_t(bytes[std::size_t(i)]);
  const std::size_t at = 8 + std::size_t(header) + f.info("token_map").begin + 4 * 320;  // token_map[320]
  const std::int32_t past = std::int32_t(rows);
  std::memcpy(&bytes[at], &past, 4);
  io::SafeTensors bad = io::SafeTensors::from_bytes(bytes.data(), bytes.size(), "bad.safetensors");
  try {
    model::TextEncoder<T> e(bad);
    ADD_FAILURE() << "a token_map value past the table was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("token_map[320] = " + std::to_string(rows)), std::string::npos) << e.what();
  }
}

TYPED_TEST(ModelParity, ScheduleFromAlphasCumprod) {
  const Golden g(TestFixture::preset_name());
  io::SafeTensors f = io::SafeTensors::load(g.dir + "/prior_text.safetensors");
  const auto abar = f.tensor<double>("diffusion.alphas_cumprod");
  const auto s = diffusion::RespacedSchedule::from_alphas_cumprod(abar.data, abar.numel, f.source());
  const std::int64_t* ts = g.file.tensor<std::int64_t>("schedule.timesteps").data;
  for (std::size_t k = 0; k < model::kSampleSteps; ++k) {
    EXPECT_EQ(s.timesteps[k], ts[k]);
    EXPECT_NEAR(s.coef_x0[k], g("schedule.coef_x0")[k], 1e-14);
    EXPECT_NEAR(s.coef_xt[k], g("schedule.coef_xt")[k], 1e-14);
    EXPECT_NEAR(s.sigma[k], g("schedule.sigma")[k], 1e-14);
  }
  EXPECT_EQ(s.sigma[0], 0.0);
}

// 3 primitives x 10 steps x 3 priors with the reference's z_T and every step's noise; the composed
// ẑ0 and the latent after every step, and the decoded frames, match; the last 2 decoded frames
// become the next history.
template <class Motion>
void check_rollout(const Golden& g, const std::string& prefix, const diffusion::Guidance& guidance, std::size_t primitives,
                   std::vector<diffusion::SampleCalls>* calls = nullptr) {
  io::SafeTensors mvae_file = io::SafeTensors::load(g.dir + "/mvae.safetensors");
  io::SafeTensors text_file = io::SafeTensors::load(g.dir + "/prior_text.safetensors");
  io::SafeTensors valence_file = io::SafeTensors::load(g.dir + "/prior_valence.safetensors");
  io::SafeTensors arousal_file = io::SafeTensors::load(g.dir + "/prior_arousal.safetensors");
  auto decoder = std::make_unique<model::MvaeDecoder<Motion>>(mvae_file);
  const model::FeatureNormalizer norm(mvae_file);
  auto text = std::make_unique<model::TextPrior<Motion>>(text_file);
  auto valence = std::make_unique<model::ScalarPrior<Motion>>(valence_file);
  auto arousal = std::make_unique<model::ScalarPrior<Motion>>(arousal_file);
  const auto abar = text_file.tensor<double>("diffusion.alphas_cumprod");
  const auto schedule = diffusion::RespacedSchedule::from_alphas_cumprod(abar.data, abar.numel, text_file.source());
  const diffusion::Composer<Motion> composer(text.get(), valence.get(), arousal.get());
  auto scratch = std::make_unique<typename diffusion::Composer<Motion>::Scratch>();
  auto dec_scratch = std::make_unique<typename model::MvaeDecoder<Motion>::Scratch>();

  auto history = to_float(g("rollout.history"), 2 * kFeatures);
  double worst_z0 = 0, worst_z = 0, worst_frames = 0;
  for (std::size_t p = 0; p < primitives; ++p) {
    const auto embedding = to_float(g("rollout.text_embedding") + p * model::kTextEmbedDim, model::kTextEmbedDim);
    diffusion::Conditions c;
    c.text_embedding = embedding.data();
    c.valence = float(g("rollout.valence")[p]);
    c.arousal = float(g("rollout.arousal")[p]);
    auto z = to_float(g("rollout.z_T") + p * kLatentDim, kLatentDim);
    const double* eps = g("rollout.eps") + p * 10 * kLatentDim;
    auto noise = [&](std::size_t k, float* out) {
      for (std::size_t i = 0; i < kLatentDim; ++i) out[i] = float(eps[k * kLatentDim + i]);
    };
    const double* want_z0 = g(prefix + ".z0_hat") + p * 10 * kLatentDim;
    const double* want_z = prefix == "rollout" ? g("rollout.z") + p * 10 * kLatentDim : nullptr;
    auto on_step = [&](std::size_t k, const float* z0, const float* zk) {
      worst_z0 = std::max(worst_z0, relative_error(z0, want_z0 + k * kLatentDim, kLatentDim));
      if (want_z) worst_z = std::max(worst_z, relative_error(zk, want_z + k * kLatentDim, kLatentDim));
    };
    const diffusion::SampleCalls step_calls = diffusion::sample(composer, schedule, c, guidance, history.data(), z.data(), noise, *scratch, on_step);
    if (calls) calls->push_back(step_calls);
    EXPECT_TRUE(relatively_close(z.data(), g(prefix + ".latent") + p * kLatentDim, kLatentDim, kTolerance)) << prefix << " " << p;
    // The decoder takes the unscaled latent.
    for (float& v : z) v *= norm.latent_scale();
    float frames[8 * kFeatures];
    decoder->decode(z.data(), history.data(), frames, *dec_scratch);
    worst_frames = std::max(worst_frames, relative_error(frames, g(prefix + ".frames_norm") + p * 8 * kFeatures, 8 * kFeatures));
    if (prefix == "rollout") {
      float denorm[kFeatures];
      double worst_denorm = 0;
      for (std::size_t r = 0; r < 8; ++r) {
        norm.denormalize(frames + r * kFeatures, denorm);
        worst_denorm = std::max(worst_denorm, relative_error(denorm, g("rollout.frames") + (p * 8 + r) * kFeatures, kFeatures));
      }
      EXPECT_LT(worst_denorm, kTolerance) << p;
    }
    history.assign(frames + 6 * kFeatures, frames + 8 * kFeatures);
  }
  EXPECT_LT(worst_z0, kTolerance) << prefix;
  EXPECT_LT(worst_z, kTolerance) << prefix;
  EXPECT_LT(worst_frames, kTolerance) << prefix;
  std::printf("%s: worst relative error z0_hat %.2e, z %.2e, frames %.2e\n", prefix.c_str(), worst_z0, worst_z, worst_frames);
}

diffusion::Guidance guidance_of(const Golden& g, const std::string& name) {
  const double* l = g(name);
  return {float(l[0]), float(l[1]), float(l[2])};
}

TYPED_TEST(ModelParity, ComposedRolloutThreePrimitives) {
  const Golden g(TestFixture::preset_name());
  check_rollout<typename TestFixture::Motion>(g, "rollout", guidance_of(g, "rollout.guidance"), 3);
}

// Guidance (5, 0, 0) skips the affect priors; (0, 0, 2) runs the text prior at batch 1 as the base.
TYPED_TEST(ModelParity, GuidanceThatSkipsPriors) {
  const Golden g(TestFixture::preset_name());
  check_rollout<typename TestFixture::Motion>(g, "alt0", guidance_of(g, "alt0.guidance"), 1);
  check_rollout<typename TestFixture::Motion>(g, "alt1", guidance_of(g, "alt1.guidance"), 1);
}

diffusion::Guidance variant_of(const Golden& g, const std::string& name) {
  diffusion::Guidance v = guidance_of(g, name + ".guidance");
  v.affect_steps = int(g.file.tensor<std::int64_t>(name + ".affect_steps").data[0]);
  v.rescale = float(g(name + ".rescale")[0]);
  return v;
}

// The guidance variants (affect terms on the first K steps, guidance rescaling; golden.py's
// VARIANT_GUIDANCE) over a 2-primitive rollout; the valence prior runs on exactly the steps the
// reference ran it on.
TYPED_TEST(ModelParity, GuidanceVariants) {
  const Golden g(TestFixture::preset_name());
  for (int j = 0; j < 4; ++j) {
    const std::string name = "variant" + std::to_string(j);
    const diffusion::Guidance v = variant_of(g, name);
    std::vector<diffusion::SampleCalls> calls;
    check_rollout<typename TestFixture::Motion>(g, name, v, 2, &calls);
    const std::int64_t* want = g.file.tensor<std::int64_t>(name + ".valence_calls").data;
    ASSERT_EQ(calls.size(), 2u);
    for (std::size_t p = 0; p < 2; ++p) {
      std::size_t evaluated = 0;
      for (std::size_t k = 0; k < model::kSampleSteps; ++k) {
        EXPECT_EQ(calls[p][k].valence_batch, want[p * 10 + k] ? 2 : 0) << name << " p " << p << " k " << k;
        EXPECT_EQ(calls[p][k].arousal_batch, calls[p][k].valence_batch) << name << " k " << k;
        EXPECT_EQ(calls[p][k].text_batch, v.text != 0.0f ? 2 : 1);
        evaluated += calls[p][k].valence_batch != 0;
        // The noisiest affect_steps steps, k = 9 .. 10 - affect_steps.
        EXPECT_EQ(calls[p][k].valence_batch != 0, k + std::size_t(v.affect_steps) >= model::kSampleSteps) << name << " k " << k;
      }
      EXPECT_EQ(evaluated, std::size_t(v.affect_steps)) << name;
    }
  }
  EXPECT_EQ(variant_of(g, "variant0").affect_steps, 3);
}

// The variants at their defaults (affect_steps 10, rescale 0) are the plain formula bit for bit, at
// every step; affect_steps K is the plain formula with the affect weights on the noisiest K steps
// and with them 0 on the later ones, bit for bit.
template <class Motion> struct PlainFormula {
  const model::TextPrior<Motion>& text;
  const model::ScalarPrior<Motion>& valence;
  const model::ScalarPrior<Motion>& arousal;
  // The composer as it was before the variants: ẑ_text^u + Σ λ_i (ẑ_i^c − ẑ_i^u).
  void operator()(const diffusion::Conditions& c, float lt, float lv, float la, int step, const float* history, const float* z_t,
                  float* z0, typename diffusion::Composer<Motion>::Scratch& s) const {
    text.predict_pair(c.text_embedding, step, history, z_t, s.out, s.pair);
    for (std::size_t i = 0; i < kLatentDim; ++i) z0[i] = s.out[kLatentDim + i] + lt * (s.out[i] - s.out[kLatentDim + i]);
    for (const auto& [prior, value, lambda] : {std::tuple{&valence, c.valence, lv}, std::tuple{&arousal, c.arousal, la}}) {
      if (lambda == 0.0f) continue;
      prior->predict_pair(&value, step, history, z_t, s.out, s.pair);
      for (std::size_t i = 0; i < kLatentDim; ++i) z0[i] += lambda * (s.out[i] - s.out[kLatentDim + i]);
    }
  }
};

TYPED_TEST(ModelParity, DefaultVariantsAreThePlainFormulaBitForBit) {
  using M = typename TestFixture::Motion;
  const Golden g(TestFixture::preset_name());
  io::SafeTensors text_file = io::SafeTensors::load(g.dir + "/prior_text.safetensors");
  io::SafeTensors valence_file = io::SafeTensors::load(g.dir + "/prior_valence.safetensors");
  io::SafeTensors arousal_file = io::SafeTensors::load(g.dir + "/prior_arousal.safetensors");
  auto text = std::make_unique<model::TextPrior<M>>(text_file);
  auto valence = std::make_unique<model::ScalarPrior<M>>(valence_file);
  auto arousal = std::make_unique<model::ScalarPrior<M>>(arousal_file);
  const auto abar = text_file.tensor<double>("diffusion.alphas_cumprod");
  const auto schedule = diffusion::RespacedSchedule::from_alphas_cumprod(abar.data, abar.numel, text_file.source());
  const diffusion::Composer<M> composer(text.get(), valence.get(), arousal.get());
  const PlainFormula<M> plain{*text, *valence, *arousal};
  auto scratch = std::make_unique<typename diffusion::Composer<M>::Scratch>();
  const auto embedding = to_float(g("rollout.text_embedding"), model::kTextEmbedDim);
  const diffusion::Conditions c{embedding.data(), 0.5f, -0.3f};
  const auto history = to_float(g("rollout.history"), 2 * kFeatures);
  diffusion::Guidance defaults;
  defaults.affect_steps = 10;
  defaults.rescale = 0.0f;
  diffusion::Guidance three = defaults;
  three.affect_steps = 3;
  for (std::size_t k = 0; k < model::kSampleSteps; ++k) {
    const int step = schedule.timesteps[k];
    const auto z_t = to_float(g("rollout.z") + k * kLatentDim, kLatentDim);  // some latent on the way
    float got[kLatentDim], want[kLatentDim];
    const diffusion::StepCalls calls = composer.compose(c, defaults, step, history.data(), z_t.data(), got, *scratch, k);
    EXPECT_EQ(calls.valence_batch, 2);
    plain(c, 5.0f, 2.0f, 2.0f, step, history.data(), z_t.data(), want, *scratch);
    EXPECT_EQ(std::memcmp(got, want, sizeof got), 0) << "defaults, k " << k;
    composer.compose(c, three, step, history.data(), z_t.data(), got, *scratch, k);
    const bool affect = k >= 7;
    plain(c, 5.0f, affect ? 2.0f : 0.0f, affect ? 2.0f : 0.0f, step, history.data(), z_t.data(), want, *scratch);
    EXPECT_EQ(std::memcmp(got, want, sizeof got), 0) << "affect_steps 3, k " << k;
  }
}

}  // namespace

namespace {

// The paper preset (d 512, 8 layers): one full composed denoising step, all three priors at batch 2.
TEST(PaperPresetParity, OneComposedDenoisingStep) {
  using Motion = model::PaperPreset::Motion;
  const std::string dir = std::string(PAMOR_GOLDEN_DIR) + "/paper-step";
  const io::SafeTensors g = io::SafeTensors::load(dir + "/step-golden.safetensors");
  auto G = [&](const char* name) { return g.tensor<double>(name).data; };
  io::SafeTensors text_file = io::SafeTensors::load(dir + "/prior_text.safetensors");
  io::SafeTensors valence_file = io::SafeTensors::load(dir + "/prior_valence.safetensors");
  io::SafeTensors arousal_file = io::SafeTensors::load(dir + "/prior_arousal.safetensors");
  model::check_prior_config<Motion>(text_file, model::Condition::text);
  auto text = std::make_unique<model::TextPrior<Motion>>(text_file);
  auto valence = std::make_unique<model::ScalarPrior<Motion>>(valence_file);
  auto arousal = std::make_unique<model::ScalarPrior<Motion>>(arousal_file);
  const auto abar = text_file.tensor<double>("diffusion.alphas_cumprod");
  const auto schedule = diffusion::RespacedSchedule::from_alphas_cumprod(abar.data, abar.numel, text_file.source());

  const auto embedding = to_float(G("input.text_embedding"), model::kTextEmbedDim);
  const auto history = to_float(G("input.history"), 2 * kFeatures);
  const auto z_t = to_float(G("input.z_t"), kLatentDim);
  const float v = float(G("input.valence")[0]), a = float(G("input.arousal")[0]);
  const int step = int(g.tensor<std::int64_t>("input.step").data[0]);
  const std::size_t k = std::size_t(g.tensor<std::int64_t>("input.k").data[0]);
  ASSERT_EQ(schedule.timesteps[k], step);

  auto scratch = std::make_unique<model::PriorScratch<Motion, 2>>();
  float out[2 * kLatentDim];
  text->predict_pair(embedding.data(), step, history.data(), z_t.data(), out, *scratch);
  EXPECT_TRUE(relatively_close(out, G("prior.text.output"), 2 * kLatentDim, kTolerance));
  valence->predict_pair(&v, step, history.data(), z_t.data(), out, *scratch);
  EXPECT_TRUE(relatively_close(out, G("prior.valence.output"), 2 * kLatentDim, kTolerance));
  arousal->predict_pair(&a, step, history.data(), z_t.data(), out, *scratch);
  EXPECT_TRUE(relatively_close(out, G("prior.arousal.output"), 2 * kLatentDim, kTolerance));

  const diffusion::Composer<Motion> composer(text.get(), valence.get(), arousal.get());
  auto cs = std::make_unique<diffusion::Composer<Motion>::Scratch>();
  const double* l = G("guidance");
  const diffusion::Guidance guidance{float(l[0]), float(l[1]), float(l[2])};
  float z0[kLatentDim];
  const diffusion::StepCalls calls = composer.compose({embedding.data(), v, a}, guidance, step, history.data(), z_t.data(), z0, *cs);
  EXPECT_EQ(calls.text_batch, 2);
  EXPECT_EQ(calls.valence_batch, 2);
  EXPECT_EQ(calls.arousal_batch, 2);
  EXPECT_TRUE(relatively_close(z0, G("z0_hat"), kLatentDim, kTolerance));
  const auto eps = to_float(G("input.eps"), kLatentDim);
  float z_next[kLatentDim];
  for (std::size_t i = 0; i < kLatentDim; ++i)
    z_next[i] = float(schedule.coef_x0[k]) * z0[i] + float(schedule.coef_xt[k]) * z_t[i] + float(schedule.sigma[k]) * eps[i];
  EXPECT_TRUE(relatively_close(z_next, G("z_next"), kLatentDim, kTolerance));
}

}  // namespace

namespace {

// A full-size CLIP ViT-B/32 text tower, converted from an OpenAI-style checkpoint by convert_clip.py
// as a user would convert the public weights: the C++ tokenizer and text encoder reproduce the
// reference's token ids and embeddings.
TEST(ClipViTB32, ConvertedCheckpointThroughTokenizerAndEncoder) {
  using Text = model::PaperPreset::Text;
  const std::string dir = std::string(PAMOR_GOLDEN_DIR) + "/clip";
  const io::SafeTensors g = io::SafeTensors::load(dir + "/clip-golden.safetensors");
  io::SafeTensors f = io::SafeTensors::load(dir + "/text_encoder.safetensors");
  model::check_text_encoder_config<Text>(f);
  auto enc = std::make_unique<model::TextEncoder<Text>>(f);
  auto scratch = std::make_unique<model::TextEncoder<Text>::Scratch>();
  const auto tok = text::BpeTokenizer::from_file(std::string(PAMOR_ASSETS_DIR) + "/text/clip_bpe_merges.txt");
  const std::string prompts = g.metadata("prompts");
  const std::int64_t* want_ids = g.tensor<std::int64_t>("ids").data;
  const double* want = g.tensor<double>("embedding").data;
  std::size_t p = 0, start = 0;
  while (start <= prompts.size()) {
    std::size_t end = prompts.find('\n', start);
    if (end == std::string::npos) end = prompts.size();
    const text::TokenizedText ids = tok.encode(prompts.substr(start, end - start), Text::kContext);
    for (std::size_t t = 0; t < Text::kContext; ++t) ASSERT_EQ(ids.ids[t], want_ids[p * Text::kContext + t]) << p << " " << t;
    float out[model::kTextEmbedDim];
    ASSERT_TRUE(enc->encode(ids.ids.data(), ids.eot_position, out, *scratch));
    EXPECT_TRUE(relatively_close(out, want + p * model::kTextEmbedDim, model::kTextEmbedDim, kTolerance)) << p;
    ++p;
    start = end + 1;
  }
  EXPECT_EQ(p, 4u);
}

}  // namespace
