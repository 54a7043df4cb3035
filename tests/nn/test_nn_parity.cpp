// Every building block against PyTorch's own modules (tests/nn/make_golden.py wrote their inputs,
// parameters and outputs): relative error <= 1e-5 in fp32.
#include <gtest/gtest.h>

#include <memory>

#include "golden.hpp"
#include "pamor/nn/activation.hpp"
#include "pamor/nn/embedding.hpp"
#include "pamor/nn/load_weights.hpp"
#include "pamor/nn/transformer_layer.hpp"

namespace {

namespace nn = pamor::nn;
using golden::kTolerance;
using pamor::test::relative_error;
using pamor::test::relatively_close;

template <std::size_t Rows, std::size_t In, std::size_t Out>
void check_linear(pamor::io::SafeTensors& f, const std::string& tag) {
  nn::Linear<In, Out> linear(nn::linear_weights<In, Out>(f, tag));
  nn::FixedMatrix<Rows, In> x;
  nn::FixedMatrix<Rows, Out> y;
  golden::copy_tensor(f, tag + ".input", x.data(), x.kSize);
  linear(x, y);
  EXPECT_TRUE(relatively_close(y.data(), golden::expect_floats(f, tag + ".output", y.kSize), y.kSize, kTolerance)) << tag;
}

TEST(NnParity, Linear) {
  auto f = golden::open("linear.safetensors");
  check_linear<10, 69, 40>(f, "a");
  check_linear<11, 160, 24>(f, "b");
  check_linear<2, 1, 16>(f, "c");
}

TEST(NnParity, Activations) {
  auto f = golden::open("activations.safetensors");
  const auto input = f.tensor<float>("input");
  const std::size_t n = input.numel;
  struct Case { const char* name; void (*fn)(float*, std::size_t); };
  for (Case c : {Case{"gelu", nn::gelu}, Case{"quick_gelu", nn::quick_gelu}, Case{"silu", nn::silu}}) {
    std::vector<float> x(input.data, input.data + n);
    c.fn(x.data(), n);
    const float* want = golden::expect_floats(f, c.name, n);
    // Element-wise too: each activation is a scalar function, so compare each value on its own
    // scale (absolute near zero).
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_NEAR(x[i], want[i], 2e-6 * std::max(1.0f, std::abs(want[i]))) << c.name << " at x = " << input.data[i];
  }
}

TEST(NnParity, LayerNorm) {
  auto f = golden::open("layer_norm.safetensors");
  nn::LayerNorm<48> norm(nn::layer_norm_weights<48>(f, "norm"));
  nn::FixedMatrix<6, 48> x, y;
  golden::copy_tensor(f, "input", x.data(), x.kSize);
  norm.forward<6>(x.data(), y.data());
  EXPECT_TRUE(relatively_close(y.data(), golden::expect_floats(f, "output", y.kSize), y.kSize, kTolerance));
  norm.forward<6>(x.data(), x.data());  // in place gives the same
  EXPECT_EQ(x.values, y.values);
}

TEST(NnParity, MultiheadAttention) {
  auto f = golden::open("attention.safetensors");
  const auto w = nn::attention_weights<32>(f, "attn");
  nn::SelfAttention<2, 5, 32, 4> plain(w);
  nn::SelfAttention<2, 5, 32, 4, nn::AttentionMask::causal> causal(w);
  nn::SelfAttentionScratch<10, 32> scratch;
  nn::FixedMatrix<10, 32> x, y;
  golden::copy_tensor(f, "input", x.data(), x.kSize);
  plain.forward(x, y, scratch);
  EXPECT_TRUE(relatively_close(y.data(), golden::expect_floats(f, "output", y.kSize), y.kSize, kTolerance));
  causal.forward(x, y, scratch);
  EXPECT_TRUE(relatively_close(y.data(), golden::expect_floats(f, "output_causal", y.kSize), y.kSize, kTolerance));
  // The two differ (except at each sequence's last query), so the mask is really applied.
  EXPECT_GT(relative_error(y.data(), golden::expect_floats(f, "output", y.kSize), y.kSize), 1e-3);
}

TEST(NnParity, PostNormEncoderLayer) {
  using Shape = nn::LayerShape<2, 11, 32, 4, 64>;
  auto f = golden::open("encoder_post.safetensors");
  nn::PostNormEncoderLayer<Shape> layer(nn::torch_encoder_layer_weights<32, 64>(f, "layer"));
  auto scratch = std::make_unique<nn::TransformerScratch<Shape>>();
  nn::FixedMatrix<Shape::kRows, 32> x;
  golden::copy_tensor(f, "input", x.data(), x.kSize);
  layer.forward(x, *scratch);
  EXPECT_TRUE(relatively_close(x.data(), golden::expect_floats(f, "output", x.kSize), x.kSize, kTolerance));
}

TEST(NnParity, PreNormEncoderLayer) {
  using Shape = nn::LayerShape<2, 5, 32, 4, 64>;
  auto f = golden::open("encoder_pre.safetensors");
  nn::PreNormEncoderLayer<Shape> layer(nn::torch_encoder_layer_weights<32, 64>(f, "layer"));
  nn::TransformerScratch<Shape> scratch;
  nn::FixedMatrix<Shape::kRows, 32> x;
  golden::copy_tensor(f, "input", x.data(), x.kSize);
  layer.forward(x, scratch);
  EXPECT_TRUE(relatively_close(x.data(), golden::expect_floats(f, "output", x.kSize), x.kSize, kTolerance));
}

TEST(NnParity, ClipResidualBlock) {
  using Shape = nn::LayerShape<1, 8, 32, 4, 128>;
  auto f = golden::open("clip_block.safetensors");
  nn::ClipResidualBlock<Shape> block(nn::clip_block_weights<32, 128>(f, "block"));
  nn::TransformerScratch<Shape> scratch;
  nn::FixedMatrix<Shape::kRows, 32> x;
  golden::copy_tensor(f, "input", x.data(), x.kSize);
  block.forward(x, scratch);
  EXPECT_TRUE(relatively_close(x.data(), golden::expect_floats(f, "output", x.kSize), x.kSize, kTolerance));
}

TEST(NnParity, StackOfLayersWithTheirOwnWeights) {
  using Shape = nn::LayerShape<2, 5, 32, 4, 64>;
  using Layer = nn::PreNormEncoderLayer<Shape>;
  auto f = golden::open("encoder_stack.safetensors");
  std::array<Layer, 3> layers;
  for (std::size_t i = 0; i < 3; ++i)
    layers[i] = Layer(nn::torch_encoder_layer_weights<32, 64>(f, "layers." + std::to_string(i)));
  nn::TransformerScratch<Shape> scratch;
  nn::FixedMatrix<Shape::kRows, 32> x;
  golden::copy_tensor(f, "input", x.data(), x.kSize);
  // Layer by layer: each intermediate result matches.
  for (std::size_t i = 0; i < 3; ++i) {
    layers[i].forward(x, scratch);
    EXPECT_TRUE(relatively_close(x.data(), golden::expect_floats(f, "output." + std::to_string(i), x.kSize), x.kSize, kTolerance))
        << "after layer " << i;
  }
  // And the stack as one.
  nn::LayerStack<Layer, 3> stack(layers);
  golden::copy_tensor(f, "input", x.data(), x.kSize);
  stack.forward(x, scratch);
  EXPECT_TRUE(relatively_close(x.data(), golden::expect_floats(f, "output.2", x.kSize), x.kSize, kTolerance));
}

TEST(NnParity, TimestepEmbeddingAndMlp) {
  auto f = golden::open("timestep.safetensors");
  const auto steps = f.tensor<std::int64_t>("steps");
  const float* embeddings = golden::expect_floats(f, "embedding", steps.numel * 32);
  const float* outputs = golden::expect_floats(f, "output", steps.numel * 32);
  nn::TimestepMlp<32> mlp({nn::linear_weights<32, 32>(f, "mlp.first"), nn::linear_weights<32, 32>(f, "mlp.second")});
  for (std::size_t s = 0; s < steps.numel; ++s) {
    const int step = int(steps.data[s]);
    float emb[32], out[32];
    nn::timestep_embedding<32>(step, emb);
    // Same formula in double on both sides, rounded once: equal to the last bit or one ulp off.
    for (std::size_t i = 0; i < 32; ++i) EXPECT_NEAR(emb[i], embeddings[s * 32 + i], 1.2e-7f) << "step " << step;
    mlp.forward(step, out);
    EXPECT_TRUE(relatively_close(out, outputs + s * 32, 32, kTolerance)) << "step " << step;
  }
  // Hand-worked: step 0 is cos 0 = 1 then sin 0 = 0; the first frequency is 1, so step 11 gives cos 11.
  float e[32];
  nn::timestep_embedding<32>(0, e);
  EXPECT_EQ(e[0], 1.0f);
  EXPECT_EQ(e[16], 0.0f);
  nn::timestep_embedding<32>(11, e);
  EXPECT_FLOAT_EQ(e[0], 0.0044256979880507f);   // cos(11)
  EXPECT_FLOAT_EQ(e[16], -0.99999020655070f);   // sin(11)
}

TEST(NnParity, LearnedPositionsAddPerSequence) {
  nn::FixedMatrix<6, 2> x;  // 2 sequences of 3 tokens
  const float positions[6] = {1, 2, 3, 4, 5, 6};
  nn::add_positions<2, 3, 2>(x, positions);
  const float want[12] = {1, 2, 3, 4, 5, 6, 1, 2, 3, 4, 5, 6};
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(x.values[i], want[i]);
}

}  // namespace
