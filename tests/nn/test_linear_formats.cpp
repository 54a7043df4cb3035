// The Linear kernel in its three weight formats against a plain double-precision loop over the
// same (rounded) weights: the bf16 and int8 files written by make_golden.py, and random matrices at
// the paper's sizes (every row count the model uses, inputs with and without a scalar tail).
//
// Both kernels are checked on every build: the portable one (linear_forward_portable) against the
// weights exactly, and what linear_forward runs, which on AVX-512 quantises int8's inputs (and with
// AVX512-BF16 rounds bf16's; linear_kernel_avx512.hpp): against the same loop
// over inputs rounded / quantised by the rule that header documents, re-implemented here in
// scalar code, and, loosely, against the unrounded inputs.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "golden.hpp"
#include "pamor/nn/linear.hpp"
#include "pamor/io/safetensors_writer.hpp"
#include "pamor/nn/load_weights.hpp"
#include "pamor/nn/thread_pool.hpp"

namespace {

namespace nn = pamor::nn;
using pamor::test::relative_error;
using pamor::test::relatively_close;

double bf16_value(std::uint16_t bits) {
  const std::uint32_t wide = std::uint32_t(bits) << 16;
  float f;
  std::memcpy(&f, &wide, 4);
  return double(f);
}

/// The weight the kernel is meant to use, decoded independently of the kernel: from torch's rows,
/// or from panels (a loader may have rearranged a file's matrix) by the documented index formula.
double weight_value(const nn::LinearWeights& w, std::size_t in, std::size_t o, std::size_t i) {
  std::size_t at = o * in + i;
  const std::size_t width = w.layout == nn::WeightLayout::panels32 ? 32 : w.layout == nn::WeightLayout::panels16 ? 16
                            : w.layout == nn::WeightLayout::panels8 ? 8 : 0;
  if (width) {
    const std::size_t g = w.format == nn::WeightFormat::f32 ? 1 : w.format == nn::WeightFormat::bf16 ? 2 : 4;
    at = ((o / width * (in / g) + i / g) * width + o % width) * g + i % g;
  }
  switch (w.format) {
    case nn::WeightFormat::f32: return double(static_cast<const float*>(w.weight)[at]);
    case nn::WeightFormat::bf16: return bf16_value(static_cast<const std::uint16_t*>(w.weight)[at]);
    case nn::WeightFormat::i8: {
      const int q = w.layout == nn::WeightLayout::panels32 ? int(static_cast<const std::uint8_t*>(w.weight)[at]) - 128  // stored w + 128
                                                           : int(static_cast<const std::int8_t*>(w.weight)[at]);
      return double(w.row_scale[o]) * double(q);
    }
  }
  return 0.0;
}

std::vector<double> reference(const nn::LinearWeights& w, const float* x, std::size_t rows, std::size_t in, std::size_t out) {
  std::vector<double> y(rows * out);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t o = 0; o < out; ++o) {
      double s = w.bias ? double(w.bias[o]) : 0.0;
      for (std::size_t i = 0; i < in; ++i) s += weight_value(w, in, o, i) * double(x[r * in + i]);
      y[r * out + o] = s;
    }
  return y;
}

/// fp32 -> bf16, round to nearest even (what vcvtneps2bf16 does for normal numbers).
std::uint16_t round_to_bf16(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  bits += 0x7FFFu + ((bits >> 16) & 1u);
  return std::uint16_t(bits >> 16);
}

/// The inputs as the ISA kernel for format f multiplies them (linear_kernel_avx512.hpp's rule),
/// as values: bf16-rounded, or q[r][i] * s[r] for int8 (symmetric per-row quantisation).
std::vector<double> isa_inputs(nn::WeightFormat f, const float* x, std::size_t rows, std::size_t in) {
  std::vector<double> v(rows * in);
  for (std::size_t r = 0; r < rows; ++r) {
    const float* row = x + r * in;
    if (f == nn::WeightFormat::bf16) {
      for (std::size_t i = 0; i < in; ++i) v[r * in + i] = bf16_value(round_to_bf16(row[i]));
    } else if (f == nn::WeightFormat::i8) {
      float amax = 0.0f;
      bool finite = true;
      for (std::size_t i = 0; i < in; ++i) {
        finite = finite && std::isfinite(row[i]);
        amax = std::max(amax, std::abs(row[i]));
      }
      const float inv = amax > 0.0f ? 127.0f / amax : 0.0f;
      const double scale = !finite ? std::numeric_limits<double>::quiet_NaN() : double(amax / 127.0f);
      for (std::size_t i = 0; i < in; ++i) {
        const float t = row[i] * inv;  // fp32, then round half to even
        v[r * in + i] = double(std::clamp(std::nearbyint(t), -127.0f, 127.0f)) * scale;
      }
    } else {
      for (std::size_t i = 0; i < in; ++i) v[r * in + i] = double(row[i]);
    }
  }
  return v;
}

/// What linear_forward must give: the reference over the inputs its kernel really multiplies.
std::vector<double> kernel_reference(const nn::LinearWeights& w, const float* x, std::size_t rows, std::size_t in, std::size_t out) {
  if (!nn::linear_quantises_inputs(w)) return reference(w, x, rows, in, out);
  const std::vector<double> xv = isa_inputs(w.format, x, rows, in);
  std::vector<double> y(rows * out);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t o = 0; o < out; ++o) {
      double s = 0.0;
      for (std::size_t i = 0; i < in; ++i) s += weight_value(w, in, o, i) * xv[r * in + i];
      y[r * out + o] = s + (w.bias ? double(w.bias[o]) : 0.0);
    }
  return y;
}

bool all_finite(const std::vector<float>& v) {
  for (float f : v)
    if (!std::isfinite(f)) return false;
  return true;
}

template <std::size_t Rows, std::size_t In, std::size_t Out>
void check_golden_formats(pamor::io::SafeTensors& f, const std::string& tag) {
  nn::FixedMatrix<Rows, In> x;
  nn::FixedMatrix<Rows, Out> y;
  golden::copy_tensor(f, tag + ".input", x.data(), x.kSize);
  const float* torch_fp32 = golden::expect_floats(f, tag + ".output", y.kSize);
  for (const char* format : {"bf16", "i8"}) {
    const auto w = nn::linear_weights<In, Out>(f, tag + "." + format + ".weight", tag + ".bias");
    ASSERT_EQ(w.format, std::string(format) == "bf16" ? nn::WeightFormat::bf16 : nn::WeightFormat::i8);
    const nn::Linear<In, Out> linear(w);
    linear(x, y);
    EXPECT_TRUE(relatively_close(y.data(), kernel_reference(w, x.data(), Rows, In, Out).data(), y.kSize, 1e-5)) << tag << " " << format;
    // The portable kernel multiplies the inputs as they are; weights the loader put in panels go
    // to the panel kernel whichever is called.
    nn::FixedMatrix<Rows, Out> portable;
    nn::linear_forward_portable<Rows, In, Out>(w, x.data(), portable.data());
    const auto want = w.layout == nn::WeightLayout::rows ? reference(w, x.data(), Rows, In, Out) : kernel_reference(w, x.data(), Rows, In, Out);
    EXPECT_TRUE(relatively_close(portable.data(), want.data(), y.kSize, 1e-5)) << tag << " " << format;
    // The rounded weights really are what was used: torch's fp32 result is measurably different.
    if (In > 1) {
      EXPECT_GT(relative_error(y.data(), torch_fp32, y.kSize), 1e-4) << tag << " " << format;
    }
  }
}

TEST(LinearFormats, GoldenBf16AndInt8) {
  auto f = golden::open("linear.safetensors");
  check_golden_formats<10, 69, 40>(f, "a");
  check_golden_formats<11, 160, 24>(f, "b");
  check_golden_formats<2, 1, 16>(f, "c");
}

/// Random weights in all three formats, all built from one fp32 draw.
struct RandomLinear {
  std::vector<float> w32, bias, scale;
  std::vector<std::uint16_t> w16;
  std::vector<std::int8_t> w8;

  RandomLinear(std::size_t in, std::size_t out, std::uint32_t seed) {
    std::mt19937 gen(seed);
    std::normal_distribution<float> normal(0.0f, 1.0f / std::sqrt(float(in)));
    w32.resize(in * out);
    for (float& v : w32) v = normal(gen);
    bias.resize(out);
    for (float& v : bias) v = normal(gen);
    w16.resize(w32.size());
    for (std::size_t i = 0; i < w32.size(); ++i) {  // truncation: any bf16 pattern is a valid test
      std::uint32_t bits;
      std::memcpy(&bits, &w32[i], 4);
      w16[i] = std::uint16_t(bits >> 16);
    }
    scale.resize(out);
    w8.resize(w32.size());
    for (std::size_t o = 0; o < out; ++o) {
      float max_abs = 0.0f;
      for (std::size_t i = 0; i < in; ++i) max_abs = std::max(max_abs, std::abs(w32[o * in + i]));
      scale[o] = max_abs / 127.0f;
      for (std::size_t i = 0; i < in; ++i) w8[o * in + i] = std::int8_t(std::lround(w32[o * in + i] / scale[o]));
    }
  }

  nn::LinearWeights view(nn::WeightFormat f) const {
    nn::LinearWeights w;
    w.format = f;
    w.bias = bias.data();
    if (f == nn::WeightFormat::f32) w.weight = w32.data();
    if (f == nn::WeightFormat::bf16) w.weight = w16.data();
    if (f == nn::WeightFormat::i8) { w.weight = w8.data(); w.row_scale = scale.data(); }
    return w;
  }
};

template <std::size_t Rows, std::size_t In, std::size_t Out> void check_random(std::uint32_t seed) {
  const RandomLinear lin(In, Out, seed);
  std::vector<float> x(Rows * In), y(Rows * Out);
  std::mt19937 gen(seed + 1);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (float& v : x) v = normal(gen);
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) {
    const auto w = lin.view(format);
    const auto exact = reference(w, x.data(), Rows, In, Out);
    // The portable kernel: the stored weights times the inputs as they are.
    std::fill(y.begin(), y.end(), 0.0f);
    nn::linear_forward_portable<Rows, In, Out>(w, x.data(), y.data());
    EXPECT_TRUE(all_finite(y));
    EXPECT_TRUE(relatively_close(y.data(), exact.data(), y.size(), 1e-5))
        << "portable " << Rows << " x " << In << " -> " << Out << " " << nn::weight_format_name(format);
    // What a Linear runs (the ISA kernel where there is one).
    std::fill(y.begin(), y.end(), 0.0f);
    nn::Linear<In, Out>(w).template forward<Rows>(x.data(), y.data());
    EXPECT_TRUE(all_finite(y));
    EXPECT_TRUE(relatively_close(y.data(), kernel_reference(w, x.data(), Rows, In, Out).data(), y.size(), 1e-5))
        << Rows << " x " << In << " -> " << Out << " " << nn::weight_format_name(format);
    if (nn::linear_quantises_inputs(w) && In > 1) {
      // Rounding the inputs costs a little and only a little: 8-bit mantissas (bf16) or 127 levels
      // per row (int8), over In products of unit-scale random numbers. A kernel that skipped the
      // rounding would pass the check above only by luck, so require it to be visible, too.
      const double e = relative_error(y.data(), exact.data(), y.size());
      EXPECT_LE(e, format == nn::WeightFormat::bf16 ? 1e-2 : 4e-2) << Rows << " x " << In << " -> " << Out << " " << nn::weight_format_name(format);
      EXPECT_GT(e, 1e-6) << Rows << " x " << In << " -> " << Out << " " << nn::weight_format_name(format);
    }
  }
}

template <std::size_t In, std::size_t Out, std::size_t... Rows> void check_row_counts(std::index_sequence<Rows...>) {
  (check_random<Rows + 1, In, Out>(std::uint32_t(100 + Rows)), ...);
}

TEST(LinearFormats, PaperSizesAllRowCounts) {
  check_random<10, 512, 1536>(1);  // a prior's in_proj at batch 2 x 5 tokens
  check_random<10, 1024, 512>(2);  // linear2
  check_random<11, 512, 1024>(3);  // the decoder's 11 tokens: a full block of 10 and one row
  check_random<1, 512, 512>(4);    // the timestep MLP
  check_random<2, 69, 512>(5);     // history frames: scalar tail in every format
  check_random<1, 1, 512>(6);      // the scalar condition
  check_random<4, 128, 512>(7);
  check_random<77, 96, 40>(8);     // a CLIP-length sequence: several row groups
  check_random<8, 512, 69>(9);     // the decoder's head: an odd output count (a lone last weight row)
  check_random<3, 7, 1>(10);       // a single output, an input shorter than one vector
}

// Every row count a block can have (1..10, and 11 = two blocks), with inputs that end in a partial
// vector in every format (131 = 2 x 64 + 3 bytes, 4 x 32 + 3 bf16, 8 x 16 + 3 floats) and an odd
// number of outputs (a lone last weight row), and at whole vectors.
TEST(LinearFormats, RowCountsOneToElevenWithTails) {
  check_row_counts<131, 37>(std::make_index_sequence<11>{});
  check_row_counts<64, 18>(std::make_index_sequence<11>{});
  check_random<5, 33, 3>(20);   // one full bf16 / fp32 vector and a 1-element tail
  check_random<12, 63, 5>(21);  // 12 rows: blocks of 6 + 6; an input one byte short of a vector
  check_random<77, 1024, 24>(22);  // more rows than the 64 KiB input buffer holds: groups, every kernel
}

// The int8 kernel's input quantisation at its edges: a row of zeros gives the bias, a row with an
// inf or NaN gives NaN (not a silently wrong number), the other rows are unaffected.
/// 4 rows of `in` random inputs with the quantisation's edge cases: row 0 zeros, row 1 an inf in
/// its last input (the tail, or the last group), row 2 a NaN, row 3 plain.
std::vector<float> edge_inputs(std::size_t in, std::uint32_t seed) {
  std::vector<float> x(4 * in);
  std::mt19937 gen(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (float& v : x) v = normal(gen);
  std::fill(x.begin(), x.begin() + std::ptrdiff_t(in), 0.0f);
  x[1 * in + in - 1] = std::numeric_limits<float>::infinity();
  x[2 * in + 5] = std::numeric_limits<float>::quiet_NaN();
  return x;
}

TEST(LinearFormats, Int8InputQuantisationEdges) {
  constexpr std::size_t kIn = 70, kOut = 9, kRows = 4;
  const RandomLinear lin(kIn, kOut, 30);
  const std::vector<float> x = edge_inputs(kIn, 31);
  std::vector<float> y(kRows * kOut);
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) {
    const auto w = lin.view(format);
    nn::Linear<kIn, kOut>(w).forward<kRows>(x.data(), y.data());
    for (std::size_t o = 0; o < kOut; ++o) {
      EXPECT_FLOAT_EQ(y[o], lin.bias[o]) << nn::weight_format_name(format);
      EXPECT_TRUE(std::isnan(y[2 * kOut + o])) << nn::weight_format_name(format);
      EXPECT_TRUE(std::isfinite(y[3 * kOut + o])) << nn::weight_format_name(format);
    }
    if (format == nn::WeightFormat::i8) {
      for (std::size_t o = 0; o < kOut; ++o) EXPECT_FALSE(std::isfinite(y[kOut + o]));
    }
  }
  // The last row is unaffected by its neighbours.
  const auto w = lin.view(nn::WeightFormat::i8);
  const auto want = kernel_reference(w, x.data() + 3 * kIn, 1, kIn, kOut);
  EXPECT_TRUE(relatively_close(y.data() + 3 * kOut, want.data(), kOut, 1e-5));
}

// Output rows split over a pool give exactly the single-thread bits (each output element is still
// one thread's dot product in the same order), in every format, for every kind of shape.
template <std::size_t Rows, std::size_t In, std::size_t Out> void check_threads_bit_identical(nn::ThreadPool& pool, std::uint32_t seed) {
  const RandomLinear lin(In, Out, seed);
  std::vector<float> x(Rows * In), serial(Rows * Out), parallel(Rows * Out);
  std::mt19937 gen(seed + 1);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (float& v : x) v = normal(gen);
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) {
    const auto w = lin.view(format);
    nn::Linear<In, Out>(w).template forward<Rows>(x.data(), serial.data());
    for (int repeat = 0; repeat < 3; ++repeat) {
      std::fill(parallel.begin(), parallel.end(), -1.0f);
      nn::Linear<In, Out>(w, "pooled", &pool).template forward<Rows>(x.data(), parallel.data());
      EXPECT_EQ(std::memcmp(serial.data(), parallel.data(), serial.size() * sizeof(float)), 0)
          << Rows << " x " << In << " -> " << Out << " " << nn::weight_format_name(format) << " on " << pool.threads() << " threads";
    }
    // The portable kernel splits the same way.
    nn::linear_forward_portable<Rows, In, Out>(w, x.data(), serial.data());
    std::fill(parallel.begin(), parallel.end(), -1.0f);
    nn::linear_forward_portable<Rows, In, Out>(w, x.data(), parallel.data(), &pool);
    EXPECT_EQ(std::memcmp(serial.data(), parallel.data(), serial.size() * sizeof(float)), 0)
        << "portable " << Rows << " x " << In << " -> " << Out << " " << nn::weight_format_name(format) << " on " << pool.threads() << " threads";
  }
}

TEST(LinearFormats, ThreadsGiveTheSameBits) {
  for (std::size_t threads : {1, 2, 3}) {
    nn::ThreadPool pool(threads);
    check_threads_bit_identical<10, 512, 1536>(pool, 11);  // in_proj
    check_threads_bit_identical<10, 1024, 512>(pool, 12);  // linear2
    check_threads_bit_identical<11, 512, 1024>(pool, 13);  // the decoder's 11 rows
    check_threads_bit_identical<1, 512, 512>(pool, 14);    // the timestep MLP
    check_threads_bit_identical<8, 512, 69>(pool, 15);     // an odd output count
    check_threads_bit_identical<77, 256, 1024>(pool, 16);  // several row groups (text encoder)
    check_threads_bit_identical<2, 69, 512>(pool, 17);     // too small to split: the serial path
  }
}

// --- weights rearranged into panels (detail/linear_panels.hpp) ------------------------------------

std::size_t element_bytes(nn::WeightFormat f) { return f == nn::WeightFormat::f32 ? 4 : f == nn::WeightFormat::bf16 ? 2 : 1; }

/// A row-major matrix copied and rearranged into panels: the view a loader would hand out.
struct PanelCopy {
  std::vector<unsigned char> bytes;
  nn::LinearWeights view;
  PanelCopy(const nn::LinearWeights& rows, std::size_t in, std::size_t out) : view(rows) {
    const auto* b = static_cast<const unsigned char*>(rows.weight);
    bytes.assign(b, b + in * out * element_bytes(rows.format));
    nn::pack_panels(rows.format, in, out, bytes.data());
    view.weight = bytes.data();
    view.layout = nn::kPanelLayout;
  }
};

// The layout is the one the header documents, element by element (independent index arithmetic),
// at every width a kernel uses, with and without the AVX-512 int8 offset.
TEST(LinearPanels, LayoutIsTheDocumentedOne) {
  constexpr std::size_t kIn = 12, kOut = 64;
  const RandomLinear lin(kIn, kOut, 40);
  for (std::size_t width : {8u, 16u, 32u})
    for (bool offset : {false, true})
      for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) {
        const std::size_t g = nn::panel_group(format), e = element_bytes(format);
        const auto* rows = static_cast<const unsigned char*>(lin.view(format).weight);
        std::vector<unsigned char> packed(rows, rows + kIn * kOut * e);
        nn::pack_panels_of(format, kIn, kOut, width, offset, packed.data());
        std::size_t wrong = 0;
        for (std::size_t o = 0; o < kOut; ++o)
          for (std::size_t i = 0; i < kIn; ++i) {
            const std::size_t p = o / width, j = o % width, grp = i / g, k = i % g;
            const unsigned char* got = packed.data() + (((p * (kIn / g) + grp) * width + j) * g + k) * e;
            const unsigned char* want = rows + (o * kIn + i) * e;
            if (format == nn::WeightFormat::i8 && offset)
              wrong += got[0] != static_cast<unsigned char>(static_cast<std::int8_t>(want[0]) + 128);
            else
              wrong += std::memcmp(got, want, e) != 0;
          }
        EXPECT_EQ(wrong, 0u) << nn::weight_format_name(format) << " width " << width << (offset ? " +128" : "");
      }
}

template <std::size_t Rows, std::size_t In, std::size_t Out> void check_panels(std::uint32_t seed) {
  static_assert(Out % 32 == 0);
  const RandomLinear lin(In, Out, seed);
  std::vector<float> x(Rows * In), y(Rows * Out), serial(Rows * Out);
  std::mt19937 gen(seed + 1);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (float& v : x) v = normal(gen);
  nn::ThreadPool pool(3);
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) {
    if (!nn::panels_available(format, In, Out)) continue;  // stays in rows on this build (checked below)
    const auto rows = lin.view(format);
    const PanelCopy packed(rows, In, Out);
    std::fill(y.begin(), y.end(), 0.0f);
    nn::Linear<In, Out>(packed.view).template forward<Rows>(x.data(), y.data());
    EXPECT_TRUE(all_finite(y));
    // The same numbers as the documented rule (inputs rounded / quantised where the kernel does).
    EXPECT_TRUE(relatively_close(y.data(), kernel_reference(packed.view, x.data(), Rows, In, Out).data(), y.size(), 1e-5))
        << "panels " << Rows << " x " << In << " -> " << Out << " " << nn::weight_format_name(format);
    // Split over a pool: the same bits.
    serial = y;
    std::fill(y.begin(), y.end(), -1.0f);
    nn::Linear<In, Out>(packed.view, "pooled", &pool).template forward<Rows>(x.data(), y.data());
    EXPECT_EQ(std::memcmp(serial.data(), y.data(), y.size() * sizeof(float)), 0)
        << "panels " << Rows << " x " << In << " -> " << Out << " " << nn::weight_format_name(format) << " on 3 threads";
  }
}

TEST(LinearPanels, MatchTheReferenceAtTheModelsShapes) {
  check_panels<10, 512, 1536>(50);  // in_proj
  check_panels<10, 1024, 512>(51);  // linear2
  check_panels<11, 512, 1024>(52);  // the decoder's 11 rows: blocks of 6 + 5
  check_panels<1, 512, 512>(53);    // the timestep MLP
  check_panels<2, 68, 512>(54);     // history frames (69 inputs stay in rows: checked below)
  check_panels<77, 256, 1024>(55);  // a CLIP sequence: several row groups
  check_panels<3, 130, 64>(56);     // 130 inputs: fp32 and bf16 groups fit, int8's quads do not
  check_panels<7, 1, 32>(57);       // one input: fp32 only
}

// int8 at the extremes of the integer arithmetic: weights of -128 (a stored file may hold them,
// though `pamor quantize` writes |q| <= 127) and of 127 against inputs quantised to +-127, so that
// every pair of products is +-32512 or +-32385, next to int16's limit where vpmaddubsw adds pairs.
// Exact integer sums give the documented rule to fp32 rounding; a pair that saturated would be off
// by 1 % or more. Through the row kernel, and in panels where this build has int8 panels.
TEST(LinearFormats, Int8ExtremesAreExact) {
  constexpr std::size_t kIn = 64, kOut = 32, kRows = 3;
  RandomLinear lin(kIn, kOut, 62);
  std::mt19937 gen(63);
  std::uniform_int_distribution<int> any_byte(-128, 127);
  for (std::size_t o = 0; o < kOut; ++o)
    for (std::size_t i = 0; i < kIn; ++i) {
      std::int8_t& w = lin.w8[o * kIn + i];
      w = o == 0 ? std::int8_t(-128) : o == 1 ? std::int8_t(127) : o == 2 ? std::int8_t(i % 2 ? -128 : 127) : std::int8_t(any_byte(gen));
    }
  std::vector<float> x(kRows * kIn);
  for (std::size_t i = 0; i < kIn; ++i) {
    x[i] = -1.5f;                          // q = -127 everywhere
    x[kIn + i] = i % 3 ? 2.0f : -2.0f;     // q = +-127
    x[2 * kIn + i] = float(any_byte(gen)); // q = every level
  }
  const nn::LinearWeights rows = lin.view(nn::WeightFormat::i8);
  std::optional<PanelCopy> packed;
  if (nn::panels_available(nn::WeightFormat::i8, kIn, kOut)) packed.emplace(rows, kIn, kOut);
  std::printf("int8 extremes through rows (%s kernel)%s\n", nn::linear_uses_isa_kernel(nn::WeightFormat::i8) ? "ISA" : "portable",
              packed ? " and panels" : "");
  for (const nn::LinearWeights* w : {&rows, packed ? &packed->view : static_cast<const nn::LinearWeights*>(nullptr)}) {
    if (!w) continue;
    const char* where = w->layout == nn::WeightLayout::rows ? "rows" : "panels";
    std::vector<float> y(kRows * kOut);
    nn::Linear<kIn, kOut>(*w).forward<kRows>(x.data(), y.data());
    const std::vector<double> want = kernel_reference(*w, x.data(), kRows, kIn, kOut);
    for (std::size_t k = 0; k < y.size(); ++k)
      EXPECT_NEAR(y[k], want[k], 1e-5 * (1.0 + std::abs(want[k]))) << where << ": row " << k / kOut << " output " << k % kOut;
    // Row 0, output 0: 64 products of (-128) (-127), times the two scales.
    EXPECT_NEAR(y[0], 64.0 * 128 * 127 * (1.5 / 127) * lin.scale[0] + lin.bias[0], 1e-5 * std::abs(y[0])) << where;
  }
}

// The quantisation edges of Int8InputQuantisationEdges, for weights in panels: a row of zeros gives
// the bias, a NaN gives NaN, an inf gives a non-finite output, the other rows are unaffected (the
// int8 panels quantise the inputs on AVX-512, AVX2 and NEON sdot; on NEON without sdot they
// multiply in fp32).
TEST(LinearPanels, InputEdgesInPanels) {
  constexpr std::size_t kIn = 64, kOut = 32, kRows = 4;
  const RandomLinear lin(kIn, kOut, 60);
  const std::vector<float> x = edge_inputs(kIn, 61);
  std::vector<float> y(kRows * kOut);
  std::size_t tested = 0;
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) {
    if (!nn::panels_available(format, kIn, kOut)) continue;
    const PanelCopy packed(lin.view(format), kIn, kOut);
    nn::Linear<kIn, kOut>(packed.view).forward<kRows>(x.data(), y.data());
    for (std::size_t o = 0; o < kOut; ++o) {
      EXPECT_FLOAT_EQ(y[o], lin.bias[o]) << nn::weight_format_name(format);
      EXPECT_FALSE(std::isfinite(y[kOut + o])) << nn::weight_format_name(format);
      EXPECT_TRUE(std::isnan(y[2 * kOut + o])) << nn::weight_format_name(format);
    }
    const auto want = kernel_reference(packed.view, x.data() + 3 * kIn, 1, kIn, kOut);
    EXPECT_TRUE(relatively_close(y.data() + 3 * kOut, want.data(), kOut, 1e-5)) << nn::weight_format_name(format);
    ++tested;
  }
  std::printf("panel formats tested: %zu\n", tested);
}

// Which matrices are rearranged: only whole panels and whole input groups, and only where the
// kernels exist (printed, so the log shows which panels were tested on this machine).
TEST(LinearPanels, AvailableExactlyWhereTheKernelsAre) {
  std::printf("panels of %zu outputs (%s): fp32 %s, bf16 %s, int8 %s\n", nn::kPanelOutputs, nn::weight_layout_name(nn::kPanelLayout),
              nn::panel_kernel_for(nn::WeightFormat::f32) ? "yes" : "no", nn::panel_kernel_for(nn::WeightFormat::bf16) ? "yes" : "no",
              nn::panel_kernel_for(nn::WeightFormat::i8) ? "yes" : "no");
#if defined(__AVX512F__) && defined(__AVX512BW__) && (defined(__GNUC__) || defined(__clang__))
  EXPECT_EQ(nn::kPanelOutputs, 32u);  // every format, with or without VNNI and BF16
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) EXPECT_TRUE(nn::panel_kernel_for(format));
#elif (defined(__AVX2__) && defined(__FMA__) || defined(__aarch64__)) && (defined(__GNUC__) || defined(__clang__))
  EXPECT_EQ(nn::kPanelOutputs, 2 * xsimd::batch<float>::size);
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) EXPECT_TRUE(nn::panel_kernel_for(format));
#else
  EXPECT_EQ(nn::kPanelOutputs, 0u);
  EXPECT_EQ(nn::kPanelLayout, nn::WeightLayout::rows);
  EXPECT_FALSE(nn::panel_kernel_for(nn::WeightFormat::f32));
#endif
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) {
    EXPECT_FALSE(nn::panels_available(format, 512, 69));  // the decoder head: not whole panels
    EXPECT_FALSE(nn::panels_available(format, 512, 4));   // narrower than any panel
    EXPECT_EQ(nn::panels_available(format, 512, 512), nn::panel_kernel_for(format));
  }
  EXPECT_FALSE(nn::panels_available(nn::WeightFormat::i8, 69, 512));
  EXPECT_FALSE(nn::panels_available(nn::WeightFormat::bf16, 69, 512));
  EXPECT_EQ(nn::panels_available(nn::WeightFormat::f32, 69, 512), nn::panel_kernel_for(nn::WeightFormat::f32));
}

// Weights in a layout this build's kernels do not read (panels packed by a part of the program
// compiled with other flags) are refused when a layer is bound, never read as rows.
TEST(LinearPanels, ALayerRefusesPanelsOfAnotherKernel) {
  const RandomLinear lin(64, 64, 62);
  for (auto layout : {nn::WeightLayout::panels8, nn::WeightLayout::panels16, nn::WeightLayout::panels32}) {
    nn::LinearWeights w = lin.view(nn::WeightFormat::f32);
    w.layout = layout;
    if (layout == nn::kPanelLayout) {
      EXPECT_NO_THROW((nn::Linear<64, 64>(w)));
    } else {
      EXPECT_THROW((nn::Linear<64, 64>(w, "probe")), pamor::Error) << nn::weight_layout_name(layout);
    }
  }
}

// The loader rearranges a file's Linear in place, once: a second layer bound to the same file
// gets the same panels, the tensor's typed access is refused, and the results are the rows'.
TEST(LinearPanels, LoaderRearrangesInPlaceOnce) {
  constexpr std::size_t kIn = 64, kOut = 96, kRows = 5;
  for (auto format : {nn::WeightFormat::f32, nn::WeightFormat::bf16, nn::WeightFormat::i8}) {
    const RandomLinear lin(kIn, kOut, 60);
    const auto rows = lin.view(format);
    pamor::io::SafeTensorsWriter writer;
    const pamor::io::Dtype dtype = format == nn::WeightFormat::f32    ? pamor::io::Dtype::F32
                                   : format == nn::WeightFormat::bf16 ? pamor::io::Dtype::BF16
                                                                      : pamor::io::Dtype::I8;
    writer.add("l.weight", dtype, {kOut, kIn}, rows.weight);
    writer.add_f32("l.bias", {kOut}, lin.bias);
    if (format == nn::WeightFormat::i8) writer.add_f32("l.weight_scale", {kOut}, lin.scale);
    const auto image = writer.bytes();
    auto f = pamor::io::SafeTensors::from_bytes(image.data(), image.size(), "panels.safetensors");
    const auto a = nn::linear_weights<kIn, kOut>(f, "l");
    const auto b = nn::linear_weights<kIn, kOut>(f, "l");
    EXPECT_EQ(a.weight, b.weight);
    std::vector<float> x(kRows * kIn), y(kRows * kOut);
    std::mt19937 gen(61);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (float& v : x) v = normal(gen);
    nn::Linear<kIn, kOut>(b).forward<kRows>(x.data(), y.data());
    EXPECT_TRUE(relatively_close(y.data(), kernel_reference(b, x.data(), kRows, kIn, kOut).data(), y.size(), 1e-5))
        << nn::weight_format_name(format);
    if (nn::panels_available(format, kIn, kOut)) {
      EXPECT_EQ(a.layout, nn::kPanelLayout);
      EXPECT_THROW((void)f.tensor<float>("l.weight"), pamor::Error);
      EXPECT_THROW((nn::linear_weights<kIn / 2, kOut * 2>(f, "l")), pamor::Error);  // wrong shape, still named
    } else {
      EXPECT_EQ(a.layout, nn::WeightLayout::rows);
    }
  }
}

// Every item of every job runs exactly once, over many back-to-back jobs and after idle sleeps.
TEST(ThreadPool, RunsEveryItemOnce) {
  nn::ThreadPool pool(2);
  EXPECT_EQ(pool.threads(), 2u);
  struct Job {
    std::atomic<int> hits[64];
  } job;
  auto task = [](void* ctx, std::size_t i) noexcept { static_cast<Job*>(ctx)->hits[i].fetch_add(1, std::memory_order_relaxed); };
  for (int round = 0; round < 2000; ++round) {
    const std::size_t n = std::size_t(round % 64) + 1;
    for (auto& h : job.hits) h.store(0);
    pool.run(n, task, &job);
    for (std::size_t i = 0; i < 64; ++i) ASSERT_EQ(job.hits[i].load(), i < n ? 1 : 0) << "round " << round << " item " << i;
    if (round % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));  // let the worker fall asleep
  }
  EXPECT_THROW(nn::ThreadPool(0), pamor::Error);
}

// A job handed over right after construction, before the worker has even started, still completes
// (a worker that read its starting epoch late used to miss that job and hang the caller).
TEST(ThreadPool, FirstJobRightAfterConstruction) {
  std::atomic<int> hits{0};
  auto task = [](void* ctx, std::size_t) noexcept { static_cast<std::atomic<int>*>(ctx)->fetch_add(1); };
  for (int round = 0; round < 200; ++round) {
    nn::ThreadPool pool(2);
    pool.run(8, task, &hits);
  }
  EXPECT_EQ(hits.load(), 200 * 8);
}

// A worker that loses its core in the middle of an item (simulated: it sleeps 20 ms in its first
// item) holds that job up once; the next kSerialJobsMin jobs run on the caller alone, and then the
// workers are used again.
TEST(ThreadPool, AWorkerDescheduledMidItemHoldsUpOneJobThenTheCallerGoesOnAlone) {
  nn::ThreadPool pool(2);
  struct Job {
    std::thread::id caller;
    std::atomic<bool> worker_claimed{false};
    std::atomic<int> hits[16];
    std::atomic<int> on_worker{0};
    bool slow_worker = true;
    std::chrono::milliseconds wait{2000};
  } job;
  job.caller = std::this_thread::get_id();
  // Items on the caller wait until a worker has claimed one (at most `wait`), so a worker that can
  // claim surely does.
  auto task = [](void* ctx, std::size_t i) noexcept {
    auto& j = *static_cast<Job*>(ctx);
    j.hits[i].fetch_add(1);
    if (std::this_thread::get_id() != j.caller) {
      j.on_worker.fetch_add(1);
      const bool first = !j.worker_claimed.exchange(true);
      if (first && j.slow_worker) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      return;
    }
    const auto until = std::chrono::steady_clock::now() + j.wait;
    while (!j.worker_claimed.load() && std::chrono::steady_clock::now() < until) std::this_thread::yield();
  };
  auto run = [&](bool slow, std::chrono::milliseconds wait) {
    job.wait = wait;
    for (auto& h : job.hits) h.store(0);
    job.worker_claimed.store(false);
    job.on_worker.store(0);
    job.slow_worker = slow;
    const auto t0 = std::chrono::steady_clock::now();
    pool.run(16, task, &job);
    for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(job.hits[i].load(), 1) << i;
    return std::chrono::steady_clock::now() - t0;
  };
  const auto held = run(true, std::chrono::milliseconds(2000));
  EXPECT_GE(held, std::chrono::milliseconds(19));  // it had to wait for the claimed item
  EXPECT_EQ(pool.stalls(), 1u);
  // The next jobs: the caller alone, at once (no worker item, no wait for one).
  for (std::uint32_t k = 0; k + 1 < nn::ThreadPool::kSerialJobsMin; ++k) {
    auto quick = [](void* ctx, std::size_t) noexcept { static_cast<std::atomic<int>*>(ctx)->fetch_add(1); };
    std::atomic<int> n{0};
    pool.run(4, quick, &n);
    ASSERT_EQ(n.load(), 4);
    if (k == 0) {
      // No worker claims anything, though the caller's items give it 20 ms each to do so.
      run(false, std::chrono::milliseconds(20));
      EXPECT_EQ(job.on_worker.load(), 0);
    }
  }
  // Then the workers take part again. (On a loaded machine a worker may really lose its core in
  // one of the jobs above, which starts another serial stretch: run those out and try again.)
  bool again = false;
  for (int attempt = 0; attempt < 5 && !again; ++attempt) {
    run(false, std::chrono::milliseconds(200));
    again = job.on_worker.load() > 0;
    auto quick = [](void* ctx, std::size_t) noexcept { static_cast<std::atomic<int>*>(ctx)->fetch_add(1); };
    std::atomic<int> n{0};
    for (std::uint32_t k = 0; !again && k < nn::ThreadPool::kSerialJobsMax; ++k) pool.run(4, quick, &n);
  }
  EXPECT_TRUE(again);
}

// Which kernels this build runs (printed, so a log shows whether the ISA paths were tested). The
// native build on an AVX512-BF16 / VNNI machine must use them: -march=native there defines the macros.
TEST(LinearFormats, IsaKernelsInUse) {
  std::printf("bf16: %s kernel, int8: %s kernel; panels quantise: bf16 %s, int8 %s\n",
              nn::linear_uses_isa_kernel(nn::WeightFormat::bf16) ? "AVX512-BF16" : "portable",
              nn::linear_uses_isa_kernel(nn::WeightFormat::i8) ? "AVX-512 integer" : "portable",
              nn::panel_quantises_inputs(nn::WeightFormat::bf16) ? "yes" : "no", nn::panel_quantises_inputs(nn::WeightFormat::i8) ? "yes" : "no");
  EXPECT_FALSE(nn::linear_uses_isa_kernel(nn::WeightFormat::f32));
  EXPECT_FALSE(nn::panel_quantises_inputs(nn::WeightFormat::f32));
#if defined(__aarch64__) && defined(__ARM_FEATURE_DOTPROD) && !defined(PAMOR_NN_PORTABLE_ONLY)
  EXPECT_TRUE(nn::panel_quantises_inputs(nn::WeightFormat::i8));  // sdot
  EXPECT_FALSE(nn::panel_quantises_inputs(nn::WeightFormat::bf16));
#endif
#if defined(__AVXVNNI__) && defined(__AVX2__) && defined(__FMA__) && !defined(__AVX512F__) && !defined(PAMOR_NN_PORTABLE_ONLY)
  EXPECT_TRUE(nn::panel_quantises_inputs(nn::WeightFormat::i8));  // vpdpbusd on 256 bits
  EXPECT_FALSE(nn::panel_quantises_inputs(nn::WeightFormat::bf16));
  EXPECT_STREQ(nn::linear_kernel_name(), "panels16 avx2+fma (fp32 fma, bf16 widened to fp32, int8 avx-vnni vpdpbusd)");
#endif
#if !defined(__AVXVNNI__) && defined(__AVX2__) && defined(__FMA__) && !defined(__AVX512F__) && !defined(PAMOR_NN_PORTABLE_ONLY)
  EXPECT_TRUE(nn::panel_quantises_inputs(nn::WeightFormat::i8));  // vpmaddubsw
  EXPECT_FALSE(nn::panel_quantises_inputs(nn::WeightFormat::bf16));
  EXPECT_STREQ(nn::linear_kernel_name(), "panels16 avx2+fma (fp32 fma, bf16 widened to fp32, int8 vpmaddubsw)");
#endif
#if defined(__AVX512F__) && defined(__AVX512BW__) && !defined(PAMOR_NN_PORTABLE_ONLY)
  EXPECT_TRUE(nn::panel_quantises_inputs(nn::WeightFormat::i8));  // vpdpbusd or vpmaddubsw
#if defined(__AVX512BF16__)
  EXPECT_TRUE(nn::panel_quantises_inputs(nn::WeightFormat::bf16));  // vdpbf16ps
#else
  EXPECT_FALSE(nn::panel_quantises_inputs(nn::WeightFormat::bf16));  // widened to fp32
#endif
#if !defined(__AVX512VNNI__) && !defined(__AVX512BF16__)
  EXPECT_STREQ(nn::linear_kernel_name(), "panels32 avx512 (fp32 fma, bf16 widened to fp32, int8 vpmaddubsw)");
#elif defined(__AVX512VNNI__) && !defined(__AVX512BF16__)
  EXPECT_STREQ(nn::linear_kernel_name(), "panels32 avx512 (fp32 fma, bf16 widened to fp32, int8 vpdpbusd)");
#endif
  EXPECT_TRUE(nn::linear_uses_isa_kernel(nn::WeightFormat::i8));  // vpdpbusd, or vpmaddubsw without VNNI
#endif
#if defined(__AVX512BF16__) && defined(__AVX512BW__)
  EXPECT_TRUE(nn::linear_uses_isa_kernel(nn::WeightFormat::bf16));
#endif
}

TEST(LinearFormats, ConstructionChecksThePointersItNeeds) {
  nn::LinearWeights w;
  EXPECT_THROW((nn::Linear<4, 4>(w, "x")), pamor::Error);
  const float data[16] = {};
  w.weight = data;
  w.format = nn::WeightFormat::i8;
  EXPECT_THROW((nn::Linear<4, 4>(w, "x")), pamor::Error);
}

}  // namespace
