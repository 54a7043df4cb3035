// What storing the weights in bf16 or int8 costs: the same 10-primitive rollout (same seed, same
// conditions, edits between primitives) through an fp32, a bf16 and an int8 copy of the small
// model; the decoded joint angles are compared with fp32's. Prints the deviation table that
// docs/performance.md reports.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../support/compare.hpp"
#include "pamor/generator.hpp"
#include "quantize_model.hpp"

namespace {

using namespace pamor;
using Preset = model::SmallPreset;

struct Deviation {
  double max_rad = 0, mean_rad = 0;
};

std::vector<std::array<float, g1::kNumJoints>> rollout(const std::string& dir) {
  Generator<Preset>::Options o;
  o.tokenizer_merges = std::string(PAMOR_ASSETS_DIR) + "/text/clip_bpe_merges.txt";
  auto gen = Generator<Preset>::load(dir, o);
  gen->set_seed(99);
  gen->reset(RobotPose<float>{});
  std::vector<std::array<float, g1::kNumJoints>> q;
  for (int p = 0; p < 10; ++p) {
    gen->set_prompt(p < 5 ? "wave right hand" : "bow");
    gen->set_valence(-0.8f + 0.16f * float(p));
    gen->set_arousal(0.5f - 0.1f * float(p));
    const Primitive& out = gen->next();
    for (const auto& f : out.frames) q.push_back(f.q);
  }
  return q;
}

Deviation compare(const std::vector<std::array<float, g1::kNumJoints>>& a, const std::vector<std::array<float, g1::kNumJoints>>& b) {
  Deviation d;
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t t = 0; t < a.size(); ++t)
    for (std::size_t j = 0; j < g1::kNumJoints; ++j, ++n) {
      const double e = std::abs(double(a[t][j]) - double(b[t][j]));
      d.max_rad = test::worse(d.max_rad, e);  // keeps a NaN
      sum += e;
    }
  d.mean_rad = sum / double(n);
  return d;
}

TEST(WeightPrecision, TenPrimitiveRolloutDeviation) {
  const std::string fp32_dir = std::string(PAMOR_GOLDEN_DIR) + "/small";
  char tmpl[] = "/tmp/pamor_precision_XXXXXX";
  const std::string tmp = mkdtemp(tmpl);
  const auto reference = rollout(fp32_dir);
  EXPECT_EQ(compare(reference, rollout(fp32_dir)).max_rad, 0.0);  // the baseline itself is repeatable
  for (auto p : {cli::Precision::bf16, cli::Precision::int8}) {
    const std::string dir = tmp + "/" + cli::precision_name(p);
    const std::size_t converted = cli::quantize_model_folder(fp32_dir, dir, p);
    // MVAE: 10 layers x 4 matrices + 6 in/out; each prior: 4 x 4 + 6; text encoder (2 layers): 2 x 4
    EXPECT_EQ(converted, (10u * 4u + 6u) + 3u * (4u * 4u + 6u) + 2u * 4u);
    const Deviation d = compare(reference, rollout(dir));
    const nn::WeightFormat f = p == cli::Precision::bf16 ? nn::WeightFormat::bf16 : nn::WeightFormat::i8;
    const bool isa = nn::linear_uses_isa_kernel(f) || nn::panel_quantises_inputs(f);
    std::printf("%s vs fp32 over 10 primitives (80 frames x 29 joints), %s: max %.4f rad, mean %.5f rad\n",
                cli::precision_name(p), isa ? "ISA kernel (inputs rounded too)" : "portable kernel (weights rounded only)", d.max_rad, d.mean_rad);
    EXPECT_GT(d.max_rad, 0.0);                    // the weights really changed
    EXPECT_LT(d.mean_rad, p == cli::Precision::bf16 ? 0.05 : 0.1);
  }
  std::system(("rm -rf " + tmp).c_str());
}

}  // namespace
