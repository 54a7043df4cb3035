// The run-time path allocates nothing (docs/design.md §9): every forward pass of every block, at the
// `small` preset's sizes and in every weight format, runs while a global operator new / malloc
// counter and Eigen's malloc guard watch.
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>
#include <vector>

#include "pamor/nn/embedding.hpp"
#include "pamor/nn/transformer_layer.hpp"

#include "../support/counting_allocator.hpp"

namespace {

namespace nn = pamor::nn;

using pamor::test::g_allocations;
using pamor::test::NoAllocationScope;

/// Random parameter storage made before the counting starts (as a loaded file would be).
struct Parameters {
  std::mt19937 gen{7};
  std::vector<std::unique_ptr<std::vector<float>>> floats;
  std::vector<std::unique_ptr<std::vector<std::uint16_t>>> halves;
  std::vector<std::unique_ptr<std::vector<std::int8_t>>> bytes;

  const float* random(std::size_t n, float mean, float sd) {
    std::normal_distribution<float> d(mean, sd);
    floats.push_back(std::make_unique<std::vector<float>>(n));
    for (float& v : *floats.back()) v = d(gen);
    return floats.back()->data();
  }
  nn::LinearWeights linear(std::size_t in, std::size_t out, nn::WeightFormat f) {
    nn::LinearWeights w;
    w.format = f;
    w.bias = random(out, 0.0f, 0.1f);
    const float* w32 = random(in * out, 0.0f, 1.0f / std::sqrt(float(in)));
    if (f == nn::WeightFormat::f32) w.weight = w32;
    if (f == nn::WeightFormat::bf16) {
      halves.push_back(std::make_unique<std::vector<std::uint16_t>>(in * out));
      for (std::size_t i = 0; i < in * out; ++i) {
        std::uint32_t bits;
        std::memcpy(&bits, w32 + i, 4);
        (*halves.back())[i] = std::uint16_t(bits >> 16);
      }
      w.weight = halves.back()->data();
    }
    if (f == nn::WeightFormat::i8) {
      bytes.push_back(std::make_unique<std::vector<std::int8_t>>(in * out));
      for (std::size_t i = 0; i < in * out; ++i) (*bytes.back())[i] = std::int8_t(int(i % 251) - 125);
      w.weight = bytes.back()->data();
      w.row_scale = random(out, 0.01f, 0.001f);
    }
    return w;
  }
  nn::TransformerLayerWeights layer(std::size_t width, std::size_t ff, nn::WeightFormat f) {
    nn::TransformerLayerWeights w;
    w.attention = {linear(width, 3 * width, f), linear(width, width, f)};
    w.norm1 = {random(width, 1.0f, 0.2f), random(width, 0.0f, 0.2f)};
    w.norm2 = {random(width, 1.0f, 0.2f), random(width, 0.0f, 0.2f)};
    w.ff_in = linear(width, ff, f);
    w.ff_out = linear(ff, width, f);
    return w;
  }
};

TEST(NnNoAlloc, TheCounterSeesAllocations) {
  NoAllocationScope scope;
  Eigen::internal::set_is_malloc_allowed(true);  // this one is meant to allocate
  auto v = std::make_unique<std::vector<int>>(100);
  EXPECT_GE(scope.count(), 2);
#ifdef PAMOR_COUNTS_MALLOC
  const long before = g_allocations.load();
  static void* volatile escaped;  // keeps the compiler from eliding the malloc/free pair
  escaped = std::malloc(64);
  EXPECT_EQ(g_allocations.load() - before, 1);
  std::free(escaped);
#endif
}

TEST(NnNoAlloc, ForwardPassesAtSmallPresetSizes) {
  constexpr std::size_t W = 256, FF = 512, Heads = 4;
  using PriorShape = nn::LayerShape<2, 5, W, Heads, FF>;     // cond + uncond, 5 tokens
  using DecoderShape = nn::LayerShape<1, 11, W, Heads, FF>;  // latent + 2 history + 8 queries
  using ClipShape = nn::LayerShape<1, 77, W, Heads, 4 * W>;

  Parameters params;
  struct Model {
    nn::PreNormEncoderLayer<PriorShape> prior;
    nn::PostNormEncoderLayer<DecoderShape> decoder;
    nn::ClipResidualBlock<ClipShape> clip;
    nn::LayerNorm<W> final_norm;
    nn::Linear<W, 128> head;
    nn::TimestepMlp<W> timestep;
  };
  std::vector<Model> models;
  for (auto f : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8})
    models.push_back(Model{nn::PreNormEncoderLayer<PriorShape>(params.layer(W, FF, f)),
                           nn::PostNormEncoderLayer<DecoderShape>(params.layer(W, FF, f)),
                           nn::ClipResidualBlock<ClipShape>(params.layer(W, 4 * W, f)),
                           nn::LayerNorm<W>({params.random(W, 1.0f, 0.1f), params.random(W, 0.0f, 0.1f)}),
                           nn::Linear<W, 128>(params.linear(W, 128, f)),
                           nn::TimestepMlp<W>({params.linear(W, W, f), params.linear(W, W, f)})});

  // Activations and scratch, allocated once up front (a generator owns these).
  auto prior_x = std::make_unique<nn::FixedMatrix<PriorShape::kRows, W>>();
  auto prior_s = std::make_unique<nn::TransformerScratch<PriorShape>>();
  auto decoder_x = std::make_unique<nn::FixedMatrix<DecoderShape::kRows, W>>();
  auto decoder_s = std::make_unique<nn::TransformerScratch<DecoderShape>>();
  auto clip_x = std::make_unique<nn::FixedMatrix<ClipShape::kRows, W>>();
  auto clip_s = std::make_unique<nn::TransformerScratch<ClipShape>>();
  auto latent = std::make_unique<nn::FixedMatrix<PriorShape::kRows, 128>>();
  const float* positions = params.random(5 * W, 0.0f, 0.1f);
  for (float& v : prior_x->values) v = 0.5f;
  for (float& v : decoder_x->values) v = -0.25f;
  for (float& v : clip_x->values) v = 0.125f;

  NoAllocationScope scope;
  for (const Model& m : models) {
    for (int step = 99; step >= 0; step -= 11) {
      m.timestep.forward(step, prior_x->row(1));
      nn::add_positions<2, 5, W>(*prior_x, positions);
      m.prior.forward(*prior_x, *prior_s);
      m.final_norm.forward<PriorShape::kRows>(prior_x->data(), prior_x->data());
      m.head(*prior_x, *latent);
    }
    m.decoder.forward(*decoder_x, *decoder_s);
    m.clip.forward(*clip_x, *clip_s);
    nn::gelu(decoder_x->data(), decoder_x->kSize);
    nn::quick_gelu(decoder_x->data(), decoder_x->kSize);
    nn::silu(decoder_x->data(), decoder_x->kSize);
    (void)prior_x->eigen().sum();
  }
  EXPECT_EQ(scope.count(), 0) << "heap allocations during forward passes";
  // The passes did run: the outputs are finite and not all equal to the inputs.
  for (float v : latent->values) ASSERT_TRUE(std::isfinite(v));
  EXPECT_NE(decoder_x->values[0], -0.25f);
}

}  // namespace
