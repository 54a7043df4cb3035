// The hot loop of the whole generator: y = x * W^T (+ bias) for a few rows of x against a big W.
//
//   linear_forward<Rows, In, Out>(weights, x, y)   x: Rows x In, y: Rows x Out, both row-major.
//
// At batch 1 a prior multiplies 10 rows (cond + uncond, 5 tokens each) by each weight matrix, so the
// product is memory-bound: the kernel streams every row of W exactly once (with a software
// prefetch ahead of it) and accumulates all input rows against it in registers: one xsimd
// accumulator per input row and weight row, for up to 10 input rows and, where 32 vector registers
// allow, 2 weight rows at a time. W stays in torch's layout [out, in] and in the precision it was
// stored in:
//
//   f32    used as is;
//   bf16   the upper 16 bits of an fp32, widened by a 16-bit shift;
//   i8     symmetric per-row quantisation: W[o][i] = row_scale[o] * q[o][i].
//
// Accumulation is always fp32 (int32, exact, for the VNNI kernel). This file's kernel is the
// portable one: narrow formats are widened without ISA-specific code: one 32-bit lane holds 2
// (bf16) or 4 (int8) consecutive weights, and shifting picks one of them for every lane at once.
// The matching inputs are de-interleaved once per call into a stack buffer (at most 64 KiB), so a
// lane's k-th weight meets the right input. The ISA is xsimd's compile-time default (AVX-512 /
// AVX2 here, NEON on the Jetson); see cmake/PamorSimd.cmake. On AVX-512 the per-output horizontal
// sums share one transpose-and-add tree (lane_sums_avx512.hpp).
//
// Where the target has AVX512-BF16 / AVX512-VNNI, linear_forward multiplies bf16 / int8 weights
// with those dot-product instructions instead (linear_kernel_avx512.hpp: about twice the portable
// kernel's rate in cache, at the price of rounding the inputs to bf16 / quantising them to int8).
// linear_forward_portable always runs this file's kernel (tests cover both on every machine).
//
// Where the target has panel kernels (AVX-512, AVX2 + FMA, NEON: linear_panels.hpp), the loader
// rearranges the weights into panels of 32 / 16 / 8 outputs (no horizontal sums, one sequential
// stream) and linear_forward runs the panel kernel on them; the row kernels here then serve the
// shapes panels do not fit.
//
// Threads: given a ThreadPool of more than one thread, a big enough W is cut into chunks of
// consecutive output rows claimed by the pool's threads, the caller included (linear_split.hpp);
// results are bit-identical to one thread.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "pamor/nn/detail/lane_sums_avx512.hpp"
#include "pamor/nn/detail/linear_kernel_avx512.hpp"
#include "pamor/nn/detail/linear_panels.hpp"
#include "pamor/nn/detail/linear_split.hpp"
#include "pamor/nn/linear_weights.hpp"
#include "pamor/nn/simd.hpp"
#include "pamor/nn/thread_pool.hpp"

// The bf16 / int8 lane tricks (and safetensors itself) are little-endian; so are x86 and aarch64.
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "pamor's neural core assumes a little-endian target"
#endif

PAMOR_SIMD_BEGIN
namespace pamor::nn {

namespace simd {

using Batch = xsimd::batch<float>;
inline constexpr std::size_t kLanes = Batch::size;
/// Most input rows accumulated together against one weight row: 10 = a prior's batch of 2 x 5 tokens.
inline constexpr std::size_t kRowBlock = 10;
/// Weight rows streamed together: each input load then feeds two FMAs. Needs 2 x 10 accumulators,
/// so only where there are 32 vector registers (AVX-512, aarch64 NEON); AVX2 and SSE have 16.
#if XSIMD_WITH_AVX512F || XSIMD_WITH_NEON64
inline constexpr std::size_t kOutBlock = 2;
#else
inline constexpr std::size_t kOutBlock = 1;
#endif
/// Software prefetch this far ahead in the weight stream: the hardware prefetcher alone left the
/// kernel well short of the read bandwidth once the weights come from DRAM (bench/bench_linear);
/// 8 KiB beat 2 and 4 KiB for 1024-input fp32 rows and tied elsewhere (thread CPU time, a busy machine).
inline constexpr std::size_t kPrefetchBytes = 8192;
/// Upper bound of the stack buffer for de-interleaved inputs (narrow formats only).
inline constexpr std::size_t kPrepBytes = 64 * 1024;

inline void prefetch(const void* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/// Keeps a loaded input vector in a register. Without it GCC folds the same load into each FMA
/// that uses it, which doubles the loads of the inner loop; its load ports, not the FMAs or the
/// memory, then set the pace (1.5x slower for bf16 and int8 weights in bench/bench_linear).
inline Batch in_register(Batch x) noexcept {
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__aarch64__))
  auto reg = static_cast<typename Batch::register_type>(x);
#if defined(__x86_64__)
  __asm__("" : "+v"(reg));
#else
  __asm__("" : "+w"(reg));
#endif
  return Batch(reg);
#else
  return x;
#endif
}

inline float bf16_to_float(std::uint16_t bits) noexcept {
  const std::uint32_t wide = std::uint32_t(bits) << 16;
  float f;
  std::memcpy(&f, &wide, sizeof f);
  return f;
}

/// How each storage format turns one chunk of kLanes * kPerLane weights (one vector load) into
/// kPerLane float batches; phase p holds the weights at chunk positions j * kPerLane + p (j = lane).
struct F32Format {
  using Element = float;
  using Raw = Batch;
  static constexpr std::size_t kPerLane = 1;
  static Raw load(const float* w) noexcept { return Batch::load_unaligned(w); }
  template <std::size_t P> static Batch phase(const Raw& raw) noexcept { return raw; }
  static float scalar(float w) noexcept { return w; }
};

struct Bf16Format {
  using Element = std::uint16_t;
  using Raw = xsimd::batch<std::uint32_t>;
  static constexpr std::size_t kPerLane = 2;
  // The weights are read as 32-bit words; vector loads are allowed to alias (intrinsics).
  static Raw load(const std::uint16_t* w) noexcept { return Raw::load_unaligned(reinterpret_cast<const std::uint32_t*>(w)); }
  template <std::size_t P> static Batch phase(const Raw& pair) noexcept {
    if constexpr (P == 0) return xsimd::bitwise_cast<Batch>(pair << 16);          // little end: element 2j
    else return xsimd::bitwise_cast<Batch>(pair & Raw(0xFFFF0000u));              // big end: element 2j+1
  }
  static float scalar(std::uint16_t w) noexcept { return bf16_to_float(w); }
};

struct I8Format {
  using Element = std::int8_t;
  using Raw = xsimd::batch<std::int32_t>;
  static constexpr std::size_t kPerLane = 4;
  static Raw load(const std::int8_t* w) noexcept { return Raw::load_unaligned(reinterpret_cast<const std::int32_t*>(w)); }
  // Byte P moved to the top, then an arithmetic shift brings it back sign-extended.
  template <std::size_t P> static Batch phase(const Raw& quad) noexcept {
    if constexpr (P == 3) return xsimd::batch_cast<float>(quad >> 24);
    else return xsimd::batch_cast<float>((quad << int(24 - 8 * P)) >> 24);
  }
  static float scalar(std::int8_t w) noexcept { return float(w); }
};

/// Rows x In inputs rearranged so that, inside every full chunk, phase p of lane j sits at
/// chunk + p * kLanes + j (the order phase<p>() gives the weights). Tails stay as they are.
template <class Format, std::size_t Rows, std::size_t In>
inline void deinterleave_inputs(const float* x, float* out) noexcept {
  constexpr std::size_t P = Format::kPerLane;
  constexpr std::size_t kChunk = kLanes * P;
  constexpr std::size_t kFull = In / kChunk * kChunk;
  for (std::size_t r = 0; r < Rows; ++r) {
    const float* src = x + r * In;
    float* dst = out + r * In;
    for (std::size_t c = 0; c < kFull; c += kChunk)
      for (std::size_t j = 0; j < kLanes; ++j)
        for (std::size_t p = 0; p < P; ++p) dst[c + p * kLanes + j] = src[c + j * P + p];
    for (std::size_t i = kFull; i < In; ++i) dst[i] = src[i];
  }
}

/// Phase P of one chunk: every input row's matching inputs against the O weight rows' phase P.
template <class Format, std::size_t P, std::size_t O, std::size_t R, std::size_t In>
inline void accumulate_phase(const typename Format::Raw* raw, const float* xs, std::size_t c, Batch (&acc)[O][R]) noexcept {
  Batch w[O];
  for (std::size_t o = 0; o < O; ++o) w[o] = Format::template phase<P>(raw[o]);
  for (std::size_t r = 0; r < R; ++r) {
    const Batch x = in_register(Batch::load_unaligned(xs + r * In + c + P * kLanes));
    for (std::size_t o = 0; o < O; ++o) acc[o][r] = xsimd::fma(w[o], x, acc[o][r]);
  }
  if constexpr (P + 1 < Format::kPerLane) accumulate_phase<Format, P + 1, O, R, In>(raw, xs, c, acc);
}

/// out[o][r] = the sum of acc[o][r]'s lanes. On AVX-512 all accumulators share one transpose-and-add
/// tree (lane_sums_avx512.hpp); elsewhere one hadd each (xsimd 8.1's haddp, all at once, mixes up
/// lanes on AVX-512, so it is not used).
template <std::size_t O, std::size_t R>
inline void sum_accumulators(const Batch (&acc)[O][R], float (&out)[kOutBlock][kRowBlock]) noexcept {
#if defined(PAMOR_NN_AVX512)
  if constexpr (sizeof(typename Batch::register_type) == sizeof(__m512) && std::is_same_v<typename Batch::value_type, float>) {
    __m512 v[O * R];
    float sums[O * R];
    for (std::size_t o = 0; o < O; ++o)
      for (std::size_t r = 0; r < R; ++r) v[o * R + r] = static_cast<__m512>(acc[o][r]);
    avx512::lane_sums<avx512::F32Lanes>(v, sums);
    for (std::size_t o = 0; o < O; ++o)
      for (std::size_t r = 0; r < R; ++r) out[o][r] = sums[o * R + r];
    return;
  }
#endif
  for (std::size_t o = 0; o < O; ++o)
    for (std::size_t r = 0; r < R; ++r) out[o][r] = xsimd::hadd(acc[o][r]);
}

/// out[o][r] = <weight row o, input row r> for O consecutive weight rows and R rows of prepared
/// inputs (stride In): one pass over the weights, every vector of them used R times from registers.
template <class Format, std::size_t O, std::size_t R, std::size_t In>
inline void dot_rows(const typename Format::Element* w, const float* xs, float (&out)[kOutBlock][kRowBlock]) noexcept {
  constexpr std::size_t kChunk = kLanes * Format::kPerLane;
  constexpr std::size_t kFull = In / kChunk * kChunk;
  Batch acc[O][R];
  for (std::size_t o = 0; o < O; ++o)
    for (std::size_t r = 0; r < R; ++r) acc[o][r] = Batch(0.0f);
  for (std::size_t c = 0; c < kFull; c += kChunk) {
    typename Format::Raw raw[O];
    for (std::size_t o = 0; o < O; ++o) {
      // The block's O rows are contiguous: one line per row and chunk, kPrefetchBytes ahead of
      // where reading the block front to back would be (the former row-relative offset landed
      // in the next row of the same block, on lines already being read).
      prefetch(reinterpret_cast<const char*>(w + O * c + o * kChunk) + kPrefetchBytes);
      raw[o] = Format::load(w + o * In + c);
    }
    accumulate_phase<Format, 0, O, R, In>(raw, xs, c, acc);
  }
  sum_accumulators(acc, out);
  for (std::size_t i = kFull; i < In; ++i)
    for (std::size_t o = 0; o < O; ++o) {
      const float wi = Format::scalar(w[o * In + i]);
      for (std::size_t r = 0; r < R; ++r) out[o][r] += wi * xs[r * In + i];
    }
}

/// Group rows of prepared inputs: every weight row in [o_begin, o_end) is read once per group and
/// serves all of them. o_begin is a multiple of kOutBlock.
template <class Format, std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_group(const LinearWeights& lw, const float* xs, float* y, std::size_t o_begin = 0,
                         std::size_t o_end = Out) noexcept {
  using Element = typename Format::Element;
  const Element* w = static_cast<const Element*>(lw.weight);
  // Rows split into blocks of at most kRowBlock that differ by at most one row (11 = 6 + 5, not
  // 10 + 1: a lone row would be one FMA chain, latency-bound).
  constexpr std::size_t kBlocks = (Rows + kRowBlock - 1) / kRowBlock;
  constexpr std::size_t kSmall = Rows / kBlocks;          // rows in the smaller blocks
  constexpr std::size_t kLarge = Rows % kBlocks;          // how many blocks have one row more
  float dots[kOutBlock][kRowBlock];
  auto finish = [&](std::size_t o0, std::size_t count_o, std::size_t first, std::size_t count_r) {
    for (std::size_t k = 0; k < count_o; ++k) {
      const std::size_t o = o0 + k;
      const float scale = lw.row_scale ? lw.row_scale[o] : 1.0f;
      const float b = lw.bias ? lw.bias[o] : 0.0f;
      for (std::size_t r = 0; r < count_r; ++r) y[(first + r) * Out + o] = dots[k][r] * scale + b;
    }
  };
  // All row blocks against O weight rows starting at o0.
  auto rows_against = [&](auto out_rows, std::size_t o0) {
    constexpr std::size_t O = decltype(out_rows)::value;
    const Element* w_rows = w + o0 * In;
    std::size_t first = 0;
    if constexpr (kLarge > 0) {
      for (std::size_t blk = 0; blk < kLarge; ++blk, first += kSmall + 1) {
        dot_rows<Format, O, kSmall + 1, In>(w_rows, xs + first * In, dots);
        finish(o0, O, first, kSmall + 1);
      }
    }
    for (std::size_t blk = kLarge; blk < kBlocks; ++blk, first += kSmall) {
      dot_rows<Format, O, kSmall, In>(w_rows, xs + first * In, dots);
      finish(o0, O, first, kSmall);
    }
  };
  const std::size_t full_end = o_begin + (o_end - o_begin) / kOutBlock * kOutBlock;
  for (std::size_t o = o_begin; o < full_end; o += kOutBlock) rows_against(std::integral_constant<std::size_t, kOutBlock>{}, o);
  if constexpr (kOutBlock > 1)
    for (std::size_t o = full_end; o < o_end; ++o) rows_against(std::integral_constant<std::size_t, 1>{}, o);
}

template <class Format, std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_group_on(const LinearWeights& lw, const float* xs, float* y, ThreadPool* pool) noexcept {
  auto rows = [&](std::size_t begin, std::size_t end) noexcept { linear_group<Format, Rows, In, Out>(lw, xs, y, begin, end); };
  run_output_rows<In * Out * sizeof(typename Format::Element), Out, kOutBlock>(rows, pool);
}

template <class Format, std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_format(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  if constexpr (Format::kPerLane == 1) {
    linear_group_on<Format, Rows, In, Out>(lw, x, y, pool);
  } else {
    // As many rows per group as the 64 KiB buffer holds: W streams once while Rows x In fits.
    constexpr std::size_t kGroup = std::max<std::size_t>(1, std::min(Rows, kPrepBytes / (In * sizeof(float))));
    constexpr std::size_t kFullGroups = Rows / kGroup;
    constexpr std::size_t kRest = Rows % kGroup;
    alignas(64) float xs[kGroup * In];
    for (std::size_t g = 0; g < kFullGroups; ++g) {
      deinterleave_inputs<Format, kGroup, In>(x + g * kGroup * In, xs);
      linear_group_on<Format, kGroup, In, Out>(lw, xs, y + g * kGroup * Out, pool);
    }
    if constexpr (kRest > 0) {
      deinterleave_inputs<Format, kRest, In>(x + kFullGroups * kGroup * In, xs);
      linear_group_on<Format, kRest, In, Out>(lw, xs, y + kFullGroups * kGroup * Out, pool);
    }
  }
}

}  // namespace simd

/// Whether linear_forward multiplies weights of format f with an ISA-specific kernel
/// (linear_kernel_avx512.hpp) rather than the portable one.
inline constexpr bool linear_uses_isa_kernel(WeightFormat f) noexcept {
#if defined(PAMOR_NN_KERNELS512)
  if (f == WeightFormat::i8) return true;  // vpdpbusd with VNNI, vpmaddubsw without
#endif
#if defined(PAMOR_NN_BF16DOT512)
  if (f == WeightFormat::bf16) return true;
#endif
  (void)f;
  return false;
}

/// Whether linear_forward on these weights rounds or quantises the inputs (the ISA kernels of
/// linear_kernel_avx512.hpp and the panel kernels that do: linear_panels.hpp), so that its results
/// are those of the stored weights times the rounded inputs, not the inputs as they are.
inline constexpr bool linear_quantises_inputs(const LinearWeights& w) noexcept {
  if (w.layout != WeightLayout::rows && w.layout == kPanelLayout) return panel_quantises_inputs(w.format);
  return linear_uses_isa_kernel(w.format);
}

/// The portable kernel (xsimd, fp32 arithmetic on widened weights) whatever the target: what
/// linear_forward falls back to, callable on its own so tests cover it on every machine.
/// Weights in panels (kPanelLayout, only ever made where a panel kernel exists) always go to the
/// panel kernel.
template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_forward_portable(const LinearWeights& w, const float* x, float* y, ThreadPool* pool = nullptr) noexcept {
  static_assert(Rows > 0 && In > 0 && Out > 0, "a Linear needs at least one row, input and output");
  if constexpr (kPanelOutputs > 0 && Out % (kPanelOutputs > 0 ? kPanelOutputs : 1) == 0)
    if (w.layout == kPanelLayout) return linear_panels<Rows, In, Out>(w, x, y, pool);
  switch (w.format) {
    case WeightFormat::f32: simd::linear_format<simd::F32Format, Rows, In, Out>(w, x, y, pool); break;
    case WeightFormat::bf16: simd::linear_format<simd::Bf16Format, Rows, In, Out>(w, x, y, pool); break;
    case WeightFormat::i8: simd::linear_format<simd::I8Format, Rows, In, Out>(w, x, y, pool); break;
  }
}

/// y (Rows x Out) = x (Rows x In) * W^T + bias. x and y must not overlap. With a pool of more than
/// one thread, a big enough W is split by output rows over it (bit-identical to one thread).
/// bf16 and int8 weights use the AVX-512 dot-product kernels where the target has them
/// (linear_uses_isa_kernel), which round or quantise the inputs too.
template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_forward(const LinearWeights& w, const float* x, float* y, ThreadPool* pool = nullptr) noexcept {
  static_assert(Rows > 0 && In > 0 && Out > 0, "a Linear needs at least one row, input and output");
  if constexpr (kPanelOutputs > 0 && Out % (kPanelOutputs > 0 ? kPanelOutputs : 1) == 0)
    if (w.layout == kPanelLayout) return linear_panels<Rows, In, Out>(w, x, y, pool);
#if defined(PAMOR_NN_KERNELS512)
  if (w.format == WeightFormat::i8) return avx512::linear_i8<Rows, In, Out>(w, x, y, pool);
#endif
#if defined(PAMOR_NN_BF16DOT512)
  if (w.format == WeightFormat::bf16) return avx512::linear_bf16<Rows, In, Out>(w, x, y, pool);
#endif
  linear_forward_portable<Rows, In, Out>(w, x, y, pool);
}

}  // namespace pamor::nn
PAMOR_SIMD_END
