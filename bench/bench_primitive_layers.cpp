// The Transformer work of one PAMoR primitive at the paper's size, built from the nn blocks:
// 10 denoising steps x 3 priors (8 pre-norm layers each, width 512, FF 1024, 4 heads, batch 2 x 5
// tokens), then the MVAE decoder (9 post-norm layers over 11 tokens). Every layer has its own
// randomly drawn weights (so nothing is shared in cache that a real model would not share), in
// fp32, bf16 or int8, rearranged into panels as the loader does where the target has the panel
// kernels. Embeddings, heads and the sampler are left out: they are < 2% of the weights.
// Not a test: prints min / median / max ms per primitive and the weight stream in GB/s, next to
// the read bandwidth measured in the same run.
//
//   bench_primitive_layers [repeats, default 7]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "pamor/nn/detail/linear_panels_avx512.hpp"
#include "pamor/nn/transformer_layer.hpp"

namespace {

namespace nn = pamor::nn;
using Clock = std::chrono::steady_clock;
constexpr std::size_t W = 512, FF = 1024, Heads = 4;
using PriorShape = nn::LayerShape<2, 5, W, Heads, FF>;
using DecoderShape = nn::LayerShape<1, 11, W, Heads, FF>;
using PriorLayer = nn::PreNormEncoderLayer<PriorShape>;
using DecoderLayer = nn::PostNormEncoderLayer<DecoderShape>;

/// 64-byte-aligned arrays, as the safetensors loader's buffer gives (rows of 512 or 1024 weights
/// then start on cache lines; misaligned rows make every vector load a split load).
struct AlignedFree {
  void operator()(void* p) const noexcept { ::operator delete(p, std::align_val_t(64)); }
};
template <class T> std::unique_ptr<T[], AlignedFree> aligned_array(std::size_t n) {
  return std::unique_ptr<T[], AlignedFree>(static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))));
}

/// Weight storage for one format; hands out views. Filled with a cheap generator, really written.
class Arena {
 public:
  explicit Arena(nn::WeightFormat f) : format_(f) {}

  nn::LinearWeights linear(std::size_t in, std::size_t out) {
    nn::LinearWeights w;
    w.format = format_;
    w.bias = floats(out, 0.0f, 0.01f);
    if (format_ == nn::WeightFormat::f32) w.weight = floats(in * out, 0.0f, 1.0f / float(in));
    if (format_ == nn::WeightFormat::bf16) {
      auto& v = halves_.emplace_back(aligned_array<std::uint16_t>(in * out));
      for (std::size_t i = 0; i < in * out; ++i) v[i] = std::uint16_t(0x3A00u | (next() & 0x81FFu));
      w.weight = v.get();
      bytes_ += in * out * 2;
    }
    if (format_ == nn::WeightFormat::i8) {
      auto& v = int8s_.emplace_back(aligned_array<std::int8_t>(in * out));
      for (std::size_t i = 0; i < in * out; ++i) v[i] = std::int8_t(next() >> 24);
      w.weight = v.get();
      w.row_scale = floats(out, 1e-3f, 0.0f);
      bytes_ += in * out;
    }
    if (nn::panels_available(format_, in, out)) {  // as the loader does to a file's matrices
      nn::pack_panels(format_, in, out, static_cast<unsigned char*>(const_cast<void*>(w.weight)));
      w.layout = nn::kPanelLayout;
    }
    return w;
  }
  nn::TransformerLayerWeights layer() {
    nn::TransformerLayerWeights w;
    w.attention = {linear(W, 3 * W), linear(W, W)};
    w.norm1 = {floats(W, 1.0f, 0.0f), floats(W, 0.0f, 0.0f)};
    w.norm2 = {floats(W, 1.0f, 0.0f), floats(W, 0.0f, 0.0f)};
    w.ff_in = linear(W, FF);
    w.ff_out = linear(FF, W);
    return w;
  }
  std::size_t bytes() const { return bytes_; }

 private:
  std::uint32_t next() { return state_ = state_ * 1664525u + 1013904223u; }
  const float* floats(std::size_t n, float base, float spread) {
    auto& v = floats_.emplace_back(aligned_array<float>(n));
    for (std::size_t i = 0; i < n; ++i) v[i] = base + spread * (float(next() >> 8) / 16777216.0f - 0.5f);
    bytes_ += n * 4;
    return v.get();
  }
  nn::WeightFormat format_;
  std::uint32_t state_ = 1;
  std::size_t bytes_ = 0;
  std::vector<std::unique_ptr<float[], AlignedFree>> floats_;
  std::vector<std::unique_ptr<std::uint16_t[], AlignedFree>> halves_;
  std::vector<std::unique_ptr<std::int8_t[], AlignedFree>> int8s_;
};

double read_bandwidth_gbs() {
  using Batch = xsimd::batch<float>;
  const std::size_t n = std::size_t(256) << 18;  // 256 MiB of floats
  struct Free {
    void operator()(float* p) const noexcept { ::operator delete(p, std::align_val_t(64)); }
  };
  std::unique_ptr<float, Free> storage(static_cast<float*>(::operator new(n * sizeof(float), std::align_val_t(64))));
  float* data = storage.get();
  for (std::size_t i = 0; i < n; ++i) data[i] = 1.0f;
  std::vector<double> gbs;
  float sink = 0.0f;
  for (int r = 0; r < 7; ++r) {
    const auto t0 = Clock::now();
    Batch a(0.0f), b(0.0f), c(0.0f), d(0.0f);  // as bench_linear measures it
    for (std::size_t i = 0; i + 4 * Batch::size <= n; i += 4 * Batch::size) {
      a += Batch::load_aligned(data + i);
      b += Batch::load_aligned(data + i + Batch::size);
      c += Batch::load_aligned(data + i + 2 * Batch::size);
      d += Batch::load_aligned(data + i + 3 * Batch::size);
    }
    sink += xsimd::hadd(a + b + c + d);
    gbs.push_back(double(n) * 4.0 / std::chrono::duration<double>(Clock::now() - t0).count() / 1e9);
  }
  std::sort(gbs.begin(), gbs.end());
  std::printf("read bandwidth (256 MiB): %.1f / %.1f / %.1f GB/s (sink %g)\n", gbs.front(), gbs[gbs.size() / 2],
              gbs.back(), double(sink));
  return gbs[gbs.size() / 2];
}

void run(nn::WeightFormat format, int repeats, double read_gbs) {
  Arena arena(format);
  std::vector<std::vector<PriorLayer>> priors(3);
  for (auto& prior : priors)
    for (int l = 0; l < 8; ++l) prior.emplace_back(arena.layer());
  const std::size_t prior_bytes = arena.bytes();
  std::vector<DecoderLayer> decoder;
  for (int l = 0; l < 9; ++l) decoder.emplace_back(arena.layer());
  const double streamed_gb = (double(prior_bytes) * 10.0 + double(arena.bytes() - prior_bytes)) / 1e9;

  auto x = std::make_unique<nn::FixedMatrix<PriorShape::kRows, W>>();
  auto s = std::make_unique<nn::TransformerScratch<PriorShape>>();
  auto dx = std::make_unique<nn::FixedMatrix<DecoderShape::kRows, W>>();
  auto ds = std::make_unique<nn::TransformerScratch<DecoderShape>>();
  std::vector<double> ms;
  for (int r = 0; r < repeats + 1; ++r) {
    for (std::size_t i = 0; i < x->kSize; ++i) x->values[i] = float(i % 7) * 0.1f;
    for (std::size_t i = 0; i < dx->kSize; ++i) dx->values[i] = float(i % 5) * 0.1f;
    const auto t0 = Clock::now();
    for (int step = 0; step < 10; ++step)
      for (const auto& prior : priors)
        for (const auto& layer : prior) layer.forward(*x, *s);
    for (const auto& layer : decoder) layer.forward(*dx, *ds);
    const double t = std::chrono::duration<double>(Clock::now() - t0).count() * 1e3;
    if (r > 0) ms.push_back(t);  // the first one warms up
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2];
  std::printf("%-5s %6.1f MB of layer weights, %5.2f GB streamed per primitive: %7.1f / %7.1f / %7.1f ms"
              "  = %5.1f GB/s at the median (%3.0f%% of read), floor at that read rate %6.1f ms  [%g]\n",
              nn::weight_format_name(format), double(arena.bytes()) / 1e6, streamed_gb, ms.front(), median, ms.back(),
              streamed_gb / median * 1e3, 100.0 * streamed_gb / median * 1e3 / read_gbs, streamed_gb / read_gbs * 1e3,
              double(x->values[3] + dx->values[3]));
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  std::printf("pamor primitive-sized layer stack: xsimd %s, 3 priors x 8 layers x 10 steps + 9 decoder layers, "
              "%d repeats (min / median / max)\n", xsimd::default_arch::name(), repeats);
  const double read = read_bandwidth_gbs();
  for (auto f : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) run(f, repeats, read);
  return 0;
}
