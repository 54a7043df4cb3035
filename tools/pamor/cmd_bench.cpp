// pamor bench: time whole primitives (10 steps x 3 priors at batch 2, then the decoder) on random
// weights, and put the result next to the physical floor measured in the same run (weight bytes
// streamed per primitive / read bandwidth).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "kernel_description.hpp"
#include "pamor/diffusion/composer.hpp"
#include "pamor/io/json.hpp"
#include "pamor/model/mvae.hpp"
#include "pamor/model/prior.hpp"
#include "pamor/nn/simd.hpp"
#include "pamor/nn/thread_pool.hpp"
#include "random_model.hpp"

namespace pamor::cli {
namespace {

struct Stats {
  double min = 0, median = 0, max = 0;
};

Stats summarize(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return {v.front(), n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.back()};
}

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Read bandwidth: sums a buffer far larger than the last-level cache, split over `threads`, in two
// ways: plain aligned vector loads, and the same with a software prefetch 8 KiB ahead (as the
// Linear kernels stream). The floor must be one the kernels cannot beat, so the faster of the two
// (by median) counts. The buffer is page-aligned: an unaligned one splits every load over two
// cache lines and under-reported the bandwidth by ~25 % on this machine (23 instead of 31 GB/s).
Stats read_bandwidth_gbs(std::size_t threads, std::size_t passes) {
  struct PageFree {
    void operator()(float* p) const noexcept { ::operator delete(p, std::align_val_t(4096)); }
  };
  const std::size_t n = (std::size_t(512) << 20) / sizeof(float);
  const std::unique_ptr<float, PageFree> buf(static_cast<float*>(::operator new(n * sizeof(float), std::align_val_t(4096))));
  for (std::size_t i = 0; i < n; ++i) buf.get()[i] = float(i & 1023) * 1e-3f;
  volatile float sink = 0.0f;
  const float* data = buf.get();
  auto sum_range = [data](std::size_t begin, std::size_t end, bool prefetch) {
    using B = xsimd::batch<float>;
    B a0(0.0f), a1(0.0f), a2(0.0f), a3(0.0f);
    constexpr std::size_t step = 64;  // one 256-byte block: 4 lines, whatever the vector width
    const std::size_t blocks = (end - begin) / step;
    const float* p = data + begin;
    for (std::size_t b = 0; b < blocks; ++b, p += step) {
      if (prefetch)
        for (std::size_t line = 0; line < 4; ++line) __builtin_prefetch(reinterpret_cast<const char*>(p) + 8192 + 64 * line);
      for (std::size_t k = 0; k < step; k += 4 * B::size) {
        a0 += B::load_aligned(p + k);
        a1 += B::load_aligned(p + k + B::size);
        a2 += B::load_aligned(p + k + 2 * B::size);
        a3 += B::load_aligned(p + k + 3 * B::size);
      }
    }
    float s = xsimd::hadd((a0 + a1) + (a2 + a3));
    const std::size_t tail = (end - begin) % step;
    for (std::size_t k = 0; k < tail; ++k) s += p[k];
    return s;
  };
  std::vector<double> gbs[2];
  for (std::size_t p = 0; p < passes + 1; ++p)
    for (int prefetch = 0; prefetch < 2; ++prefetch) {
      const double t0 = now_ms();
      if (threads == 1) {
        sink = sink + sum_range(0, n, prefetch != 0);
      } else {
        std::vector<std::thread> pool;
        std::vector<float> partial(threads);
        for (std::size_t t = 0; t < threads; ++t)
          pool.emplace_back([&, t] { partial[t] = sum_range(n / 64 * t / threads * 64, t + 1 == threads ? n : n / 64 * (t + 1) / threads * 64, prefetch != 0); });
        for (auto& th : pool) th.join();
        for (float s : partial) sink = sink + s;
      }
      const double ms = now_ms() - t0;
      if (p > 0) gbs[prefetch].push_back(double(n * sizeof(float)) / (ms * 1e6));  // first pass warms the pages
    }
  const Stats plain = summarize(gbs[0]), prefetched = summarize(gbs[1]);
  return plain.median >= prefetched.median ? plain : prefetched;
}

// The PyTorch and ONNX Runtime baselines (bench/baselines/run.sh), run after our own timing so
// nothing competes for the cores; each prints one JSON object per line.
std::vector<json::Value> run_baselines(const std::string& script, const std::string& preset, std::size_t threads) {
  const std::string cmd = "'" + script + "' --preset " + preset + " --threads " + std::to_string(threads) + " --reps 10";
  std::fprintf(stderr, "pamor bench: running the baselines: %s\n", cmd.c_str());
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw Error("cannot run " + script);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  std::vector<json::Value> rows;
  std::size_t start = 0;
  while (start < out.size()) {
    std::size_t end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    const std::string line = out.substr(start, end - start);
    if (!line.empty() && line[0] == '{') rows.push_back(json::parse(line, script));
    start = end + 1;
  }
  if (status != 0) std::fprintf(stderr, "pamor bench: the baselines script exited with status %d\n", status);
  return rows;
}

template <class Motion> int run_bench(const std::string& preset, Precision precision, std::size_t threads, std::size_t primitives,
                                      bool json_out, const std::string& baselines_script) {
  // The pool is started before the models that point at it; 1 thread means no pool at all.
  std::unique_ptr<nn::ThreadPool> pool = threads > 1 ? std::make_unique<nn::ThreadPool>(threads) : nullptr;
  RandomModelBuilder<Motion> build(20261214, precision);
  io::SafeTensors text_file = build.prior("text"), valence_file = build.prior("valence"),
                  arousal_file = build.prior("arousal"), mvae_file = build.decoder();
  auto text = std::make_unique<model::TextPrior<Motion>>(text_file, pool.get());
  auto valence = std::make_unique<model::ScalarPrior<Motion>>(valence_file, pool.get());
  auto arousal = std::make_unique<model::ScalarPrior<Motion>>(arousal_file, pool.get());
  auto decoder = std::make_unique<model::MvaeDecoder<Motion>>(mvae_file, pool.get());
  const auto abar = text_file.tensor<double>("diffusion.alphas_cumprod");
  const auto schedule = diffusion::RespacedSchedule::from_alphas_cumprod(abar.data, abar.numel, "benchmark");
  const diffusion::Composer<Motion> composer(text.get(), valence.get(), arousal.get());
  auto scratch = std::make_unique<typename diffusion::Composer<Motion>::Scratch>();
  auto dec_scratch = std::make_unique<typename model::MvaeDecoder<Motion>::Scratch>();

  NormalRng rng(7);
  std::vector<float> embedding(model::kTextEmbedDim), history(2 * model::kFeatures), z(model::kLatentDim),
      frames(model::kFutureFrames * model::kFeatures);
  rng.fill_normal(embedding.data(), embedding.size());
  rng.fill_normal(history.data(), history.size());
  const diffusion::Conditions c{embedding.data(), 0.5f, -0.3f};
  const diffusion::Guidance g{5.0f, 2.0f, 2.0f};
  auto noise = [&](std::size_t, float* eps) { rng.fill_normal(eps, model::kLatentDim); };
  auto primitive = [&] {
    rng.fill_normal(z.data(), z.size());
    diffusion::sample(composer, schedule, c, g, history.data(), z.data(), noise, *scratch);
    decoder->decode(z.data(), history.data(), frames.data(), *dec_scratch);
    std::copy(frames.data() + 6 * model::kFeatures, frames.data() + 8 * model::kFeatures, history.data());
  };

  for (std::size_t w = 0; w < bench_defaults::kWarmup; ++w) primitive();
  std::vector<double> ms;
  for (std::size_t k = 0; k < primitives; ++k) {
    const double t0 = now_ms();
    primitive();
    ms.push_back(now_ms() - t0);
  }
  const Stats t = summarize(ms);
  const Stats bw = read_bandwidth_gbs(threads, 5);
  // A prior's timestep MLP runs once per training step when it is built (prior.hpp), so its
  // weights are not streamed per primitive and do not count towards the floor.
  auto prior_bytes = [](const io::SafeTensors& f) {
    std::size_t total = tensor_bytes(f);
    for (const std::string& name : f.names())
      if (name.rfind("time_in.", 0) == 0 || name.rfind("time_out.", 0) == 0) total -= f.info(name).end - f.info(name).begin;
    return total;
  };
  const double bytes = double(model::kSampleSteps) * double(prior_bytes(text_file) + prior_bytes(valence_file) + prior_bytes(arousal_file)) +
                       double(tensor_bytes(mvae_file));
  const double floor_ms = bytes / (bw.median * 1e6);
  const std::vector<json::Value> baselines =
      baselines_script.empty() ? std::vector<json::Value>{} : run_baselines(baselines_script, preset, threads);
  auto median_of = [](const json::Value& b) {
    const json::Value* m = b.find("ms_per_primitive");
    return m && m->find("median") && m->at("median").is_number() ? m->at("median").as_number() : 0.0;
  };
  if (json_out) {
    std::string list;
    for (const json::Value& b : baselines) list += (list.empty() ? "" : ",") + json::dump(b);
    std::printf("{\"preset\":%s,\"threads\":%zu,\"precision\":%s,\"primitives\":%zu,"
                "\"ms_per_primitive\":{\"min\":%.3f,\"median\":%.3f,\"max\":%.3f},"
                "\"weight_bytes_per_primitive\":%.0f,\"read_bandwidth_gbs\":%.3f,"
                "\"read_bandwidth_gbs_range\":{\"min\":%.3f,\"median\":%.3f,\"max\":%.3f},"
                "\"floor_ms\":%.3f,\"ratio_to_floor\":%.3f,\"realtime_factor\":%.3f,\"simd\":%s,\"kernel\":%s,\"cpu_variant\":%s,\"baselines\":[%s]}\n",
                json::quote(preset).c_str(), threads, json::quote(precision_name(precision)).c_str(), primitives, t.min, t.median,
                t.max, bytes, bw.median, bw.min, bw.median, bw.max, floor_ms, t.median / floor_ms, 400.0 / t.median,
                json::quote(xsimd::default_arch::name()).c_str(), json::quote(nn::linear_kernel_name()).c_str(),
                cpu_variant_note().empty() ? "null" : json::quote(cpu_variant_note()).c_str(), list.c_str());
  } else {
    std::printf("pamor bench: preset %s, %s weights, %zu thread%s, %zu primitives (random weights, every layer its own; SIMD %s)\n",
                preset.c_str(), precision_name(precision), threads, threads == 1 ? "" : "s", primitives,
                xsimd::default_arch::name());
    std::printf("  Linear kernel      %s\n", nn::linear_kernel_name());
    if (!cpu_variant_note().empty()) std::printf("  CPU variant        %s\n", cpu_variant_note().c_str());
    if (const char* hint = kernel_hint()) std::printf("  note               %s\n", hint);
    std::printf("  ms per primitive   min %.1f  median %.1f  max %.1f   real-time factor %.2f (400 ms of motion each)\n", t.min,
                t.median, t.max, 400.0 / t.median);
    std::printf("  weights streamed   %.3f GB per primitive, %.1f GB/s achieved at the median\n", bytes / 1e9,
                bytes / (t.median * 1e6));
    std::printf("  read bandwidth     min %.1f  median %.1f  max %.1f GB/s, measured in this run (the faster of plain and prefetched reads)\n", bw.min, bw.median, bw.max);
    std::printf("  floor              %.1f ms per primitive (bytes / median bandwidth): median = %.2f x floor\n", floor_ms,
                t.median / floor_ms);
    for (const json::Value& b : baselines) {
      const double m = median_of(b);
      auto field = [&](const char* key) { return b.find(key) && b.at(key).is_string() ? b.at(key).as_string() : std::string("?"); };
      std::printf("  baseline           %-12s %-10s median %.1f ms (min %.1f, max %.1f): PAMoR is %.2f x faster\n",
                  field("impl").c_str(), field("variant").c_str(), m, b.at("ms_per_primitive").at("min").as_number(),
                  b.at("ms_per_primitive").at("max").as_number(), m > 0 ? m / t.median : 0.0);
    }
  }
  return 0;
}

}  // namespace

int cmd_bench(int argc, char** argv) {
  static_assert(kMaxThreads == nn::ThreadPool::kMaxThreads);
  namespace bd = bench_defaults;
  const Args args(argc, argv, command_spec("bench"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  std::string script;
  if (args.flag("--baselines") || args.has("--baselines-script"))
    script = args.str("--baselines-script", std::string(PAMOR_SOURCE_DIR) + "/" + bd::kBaselinesScript);
  const std::string preset = args.str("--preset", bd::kPreset);
  const std::size_t threads = args.get_size("--threads", bd::kThreads, 1, kMaxThreads);
  const std::size_t primitives = args.get_size("--primitives", bd::kPrimitives, 1, bd::kMaxPrimitives);
  Precision precision;
  try {
    precision = parse_precision(args.str("--precision", bd::kPrecision));
  } catch (const Error& e) {
    throw UsageError(std::string("--precision: ") + e.what());
  }
  if (preset == "small") return run_bench<model::SmallPreset::Motion>(preset, precision, threads, primitives, args.flag("--json"), script);
  if (preset == "paper") return run_bench<model::PaperPreset::Motion>(preset, precision, threads, primitives, args.flag("--json"), script);
  throw UsageError("--preset must be small or paper");
}

}  // namespace pamor::cli
