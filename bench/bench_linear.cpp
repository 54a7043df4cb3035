// Micro-benchmark of the Linear kernel (include/pamor/nn/detail/linear_kernel.hpp) at the paper's sizes,
// 10 input rows (a prior's cond + uncond batch), fp32 / bf16 / int8 weights, against the machine's
// read bandwidth measured in the same run. Not a test: it prints min / median / max.
//
//   bench_linear [MiB of weights per format, default 256]
//
// Each shape runs twice: with the weights in torch's rows, and rearranged into the panels the
// loader makes where the target has the panel kernels (linear_panels_avx512.hpp).
//
// "stream" cycles through distinct matrices totalling more than the last-level cache, as a
// primitive does (2 GB of distinct weights per primitive at paper size): that is the number that
// matters, and it is compared with the plain read bandwidth. "hot" re-runs one matrix that stays
// in cache: the kernel's compute ceiling.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "pamor/nn/linear.hpp"

namespace {

namespace nn = pamor::nn;
using Clock = std::chrono::steady_clock;

struct Stats {
  double min, median, max;
};

Stats summarize(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v.front(), v[v.size() / 2], v.back()};
}

/// 64-byte-aligned storage that is really written (so pages are mapped before timing).
template <class T> struct Buffer {
  struct Free {
    void operator()(T* p) const noexcept { ::operator delete(p, std::align_val_t(64)); }
  };
  std::unique_ptr<T, Free> data;
  std::size_t size;
  explicit Buffer(std::size_t n) : data(static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)))), size(n) {
    std::uint32_t state = 12345u;
    for (std::size_t i = 0; i < n; ++i) {
      state = state * 1664525u + 1013904223u;
      if constexpr (std::is_same_v<T, float>) data.get()[i] = float(int(state >> 9) - (1 << 22)) * 1e-7f;
      else if constexpr (std::is_same_v<T, std::uint16_t>) data.get()[i] = std::uint16_t(0x3C00u | ((state >> 16) & 0x83FFu));
      else data.get()[i] = T(std::int8_t(state >> 24));
    }
  }
};

/// Read bandwidth in GB/s: an xsimd sum over `floats` floats (several independent accumulators).
double read_bandwidth(const float* p, std::size_t floats, int repeats, Stats& out) {
  using Batch = xsimd::batch<float>;
  std::vector<double> gbs;
  float sink = 0.0f;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    Batch a(0.0f), b(0.0f), c(0.0f), d(0.0f);
    for (std::size_t i = 0; i + 4 * Batch::size <= floats; i += 4 * Batch::size) {
      a += Batch::load_aligned(p + i);
      b += Batch::load_aligned(p + i + Batch::size);
      c += Batch::load_aligned(p + i + 2 * Batch::size);
      d += Batch::load_aligned(p + i + 3 * Batch::size);
    }
    sink += xsimd::hadd(a + b + c + d);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    gbs.push_back(double(floats) * 4.0 / s / 1e9);
  }
  out = summarize(gbs);
  return double(sink);
}

template <std::size_t In, std::size_t Out>
void bench_shape(nn::WeightFormat format, bool panels, std::size_t budget_bytes, int repeats, double read_gbs) {
  if (panels && !nn::panels_available(format, In, Out)) return;  // this build keeps these in rows
  constexpr std::size_t kRows = 10;
  const std::size_t elem = format == nn::WeightFormat::f32 ? 4 : format == nn::WeightFormat::bf16 ? 2 : 1;
  const std::size_t matrix_bytes = In * Out * elem;
  const std::size_t count = std::max<std::size_t>(1, budget_bytes / matrix_bytes);
  Buffer<float> w32(format == nn::WeightFormat::f32 ? count * In * Out : 1);
  Buffer<std::uint16_t> w16(format == nn::WeightFormat::bf16 ? count * In * Out : 1);
  Buffer<std::int8_t> w8(format == nn::WeightFormat::i8 ? count * In * Out : 1);
  Buffer<float> scale(Out), bias(Out), x(kRows * In), y(kRows * Out);

  std::vector<nn::Linear<In, Out>> layers;
  for (std::size_t m = 0; m < count; ++m) {
    nn::LinearWeights w;
    w.format = format;
    w.bias = bias.data.get();
    if (format == nn::WeightFormat::f32) w.weight = w32.data.get() + m * In * Out;
    if (format == nn::WeightFormat::bf16) w.weight = w16.data.get() + m * In * Out;
    if (format == nn::WeightFormat::i8) {
      w.weight = w8.data.get() + m * In * Out;
      w.row_scale = scale.data.get();
    }
    if (panels) {  // what the loader does to a file's matrices
      nn::pack_panels(format, In, Out, static_cast<unsigned char*>(const_cast<void*>(w.weight)));
      w.layout = nn::kPanelLayout;
    }
    layers.emplace_back(w);
  }

  // Streaming: one pass over all matrices per repeat, time per matrix.
  std::vector<double> stream_us, hot_us;
  for (int r = 0; r < repeats + 1; ++r) {
    const auto t0 = Clock::now();
    for (const auto& layer : layers) layer.template forward<kRows>(x.data.get(), y.data.get());
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (r > 0) stream_us.push_back(s / double(count) * 1e6);  // the first pass warms up
  }
  for (int r = 0; r < repeats; ++r) {
    const int inner = 20;
    layers[0].template forward<kRows>(x.data.get(), y.data.get());
    const auto t0 = Clock::now();
    for (int k = 0; k < inner; ++k) layers[0].template forward<kRows>(x.data.get(), y.data.get());
    hot_us.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / inner * 1e6);
  }
  const Stats st = summarize(stream_us), hot = summarize(hot_us);
  const double mb = double(matrix_bytes) / 1e6;
  std::printf("%-4s %-6s %4zu x %4zu (%5.2f MB, %3zu matrices)  stream us %7.1f / %7.1f / %7.1f  = %5.1f GB/s (%3.0f%% of read)"
              "   hot us %6.1f / %6.1f / %6.1f = %5.1f GB/s\n",
              nn::weight_format_name(format), panels ? "panels" : "rows", Out, In, mb, count, st.min, st.median, st.max, mb / st.median * 1e3,
              100.0 * mb / st.median * 1e3 / read_gbs, hot.min, hot.median, hot.max, mb / hot.median * 1e3);
  volatile float sink = y.data.get()[0];
  (void)sink;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t mib = argc > 1 ? std::size_t(std::strtoul(argv[1], nullptr, 10)) : 256;
  const std::size_t budget = mib << 20;
  const int repeats = 15;
  std::printf("pamor Linear kernel benchmark: xsimd arch %s (%zu float lanes), 10 rows, %zu MiB of weights per case\n",
              xsimd::default_arch::name(), xsimd::batch<float>::size, mib);
  std::printf("times are min / median / max over %d repeats; GB/s counts weight bytes at the median\n", repeats);

  Stats read{};
  {
    Buffer<float> big(budget / 4);
    const double sink = read_bandwidth(big.data.get(), big.size, repeats, read);
    std::printf("read bandwidth (%zu MiB, xsimd sum): %.1f / %.1f / %.1f GB/s  [sink %g]\n", mib, read.min, read.median,
                read.max, sink);
  }
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8})
    for (bool panels : {false, true}) {  // torch's rows, then the panels the loader makes (where available)
      bench_shape<512, 512>(format, panels, budget, repeats, read.median);     // out_proj, time MLP
      bench_shape<512, 1024>(format, panels, budget, repeats, read.median);    // linear1: 512 -> 1024
      bench_shape<1024, 512>(format, panels, budget, repeats, read.median);    // linear2: 1024 -> 512
      bench_shape<512, 1536>(format, panels, budget, repeats, read.median);    // in_proj: 512 -> 3 x 512
    }
  return 0;
}
