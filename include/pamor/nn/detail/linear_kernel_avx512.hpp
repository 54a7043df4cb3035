// The Linear kernels for bf16 and int8 weights on AVX-512's dot-product instructions.
//
//   avx512::linear_i8<Rows, In, Out>(weights, x, y, pool)     AVX-512F/BW (vpdpbusd with AVX512-VNNI)
//   avx512::linear_bf16<Rows, In, Out>(weights, x, y, pool)   needs AVX512-BF16 (PAMOR_NN_BF16DOT512)
//
// linear_kernel.hpp's portable kernel widens every narrow weight to fp32 and spends one FMA per
// weight and input row, which keeps bf16 and int8 as compute-bound as fp32 (~7.5 G weights/s).
// These multiply the stored format directly, 2 (bf16) or 4 (int8) products per 32-bit lane:
//
//   int8  `vpdpbusd`: the inputs are quantised too, per row, symmetric, once per call:
//           s[r] = max_i |x[r][i]| / 127,  q[r][i] = round_to_nearest_even(x[r][i] * (127 / max_i |x[r][i]|))
//         (fp32 arithmetic; a row of zeros gets s = 0, q = 0; a row holding an inf or NaN gets
//         s = NaN, so its outputs are NaN). vpdpbusd multiplies unsigned by signed bytes, so the
//         weights go in as w + 128 (one xor per weight vector) and the dot product is corrected by
//         128 * sum_i q[r][i], computed with the quantisation. The integer sums are exact, so the
//         only roundings are   y = float(sum_i w[o][i] q[r][i]) * (s[r] * row_scale[o]) + bias[o].
//         Without VNNI (Skylake-SP / X) the same sums come from `vpmaddubsw` + `vpmaddwd`
//         (maddubs_into, below), so every AVX-512 CPU gives the same int8 results.
//   bf16  `vdpbf16ps`: the inputs are rounded to bf16 (round to nearest even) once per call and
//         every instruction adds two products per lane to an fp32 accumulator.
//
// Both change the numbers the portable kernel gives: the inputs lose precision (8 bits of
// mantissa for bf16, 8-bit per-row quantisation for int8); tests/model/test_precision.cpp
// measures what that does to a rollout and docs/performance.md reports it.
//
// Layout: one 32-bit lane of a weight vector holds 2 or 4 consecutive weights of a row, and so does
// the matching lane of the prepared input vector, so neither needs rearranging. Input rows are
// padded with zeros to a whole vector, the weights' last partial vector is a masked load (masked
// lanes read as zero and never fault), so there is no scalar tail. The prepared inputs live in a
// stack buffer of at most kPrepBytes (64 KiB); more rows than fit are done in groups.
//
// Blocking, prefetch and threads are the portable kernel's: up to 10 input rows x 2 weight rows
// of accumulators in registers, a software prefetch ahead of the weight stream, and the output
// rows split over a pool (linear_split.hpp). The inputs are prepared by the caller before the
// split, so every thread reads the same prepared rows: results are bit-identical to one thread.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "pamor/nn/detail/lane_sums_avx512.hpp"
#include "pamor/nn/detail/linear_split.hpp"
#include "pamor/nn/linear_weights.hpp"

// PAMOR_NN_PORTABLE_ONLY (defined before the include) keeps every format on the portable kernel,
// e.g. to measure what these kernels' input rounding costs (tests/model: test_precision_portable).
#if !defined(PAMOR_NN_PORTABLE_ONLY) && defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VNNI__)
#define PAMOR_NN_VNNI512 1
#endif
#if !defined(PAMOR_NN_PORTABLE_ONLY) && defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512BF16__)
#define PAMOR_NN_BF16DOT512 1
#endif

// The shared helpers below, and the fp32 panel kernel (linear_panels_avx512.hpp), need AVX-512F/BW.
#if !defined(PAMOR_NN_PORTABLE_ONLY) && defined(__AVX512F__) && defined(__AVX512BW__)
#define PAMOR_NN_KERNELS512 1
#endif

#if defined(PAMOR_NN_KERNELS512)
PAMOR_SIMD_BEGIN
namespace pamor::nn::avx512 {

/// Input rows accumulated together (a prior's batch of 2 x 5 tokens) and weight rows per block:
/// 20 accumulators + 2 weight vectors + 1 input vector of the 32 registers.
inline constexpr std::size_t kRowBlock = 10;
inline constexpr std::size_t kOutBlock = 2;
/// Prefetch distance, in bytes ahead in the weight block (its rows are contiguous in memory).
inline constexpr std::size_t kPrefetchBytes = 4096;
/// Upper bound of the stack buffer for prepared inputs.
inline constexpr std::size_t kPrepBytes = 64 * 1024;

/// Keeps a loaded input vector in a register: otherwise GCC folds the load into every dot-product
/// instruction that uses it, which doubles the loads of the inner loop.
template <class V> inline V in_register(V v) noexcept {
  __asm__("" : "+v"(v));
  return v;
}

/// A weight row block of O rows is contiguous: chunk c of row o is prefetched kPrefetchBytes ahead
/// of the position that reading the block row by row would have reached.
template <std::size_t O>
inline void prefetch_block(const void* block, std::size_t chunk, std::size_t o) noexcept {
  _mm_prefetch(static_cast<const char*>(block) + (O * chunk + o) * 64 + kPrefetchBytes, _MM_HINT_T0);
}

/// Rows in blocks of at most kRowBlock that differ by at most one row (linear_split.hpp).
template <std::size_t Rows, class F> inline void for_row_blocks(F&& f) noexcept {
  simd::for_row_blocks_of<Rows, kRowBlock>(static_cast<F&&>(f));
}

/// Weight rows [begin, end) in blocks of kOutBlock, then a lone last row: f(rows_in_block, first_row).
template <class F> inline void for_out_blocks(std::size_t begin, std::size_t end, F&& f) noexcept {
  std::size_t o = begin;
  for (; o + kOutBlock <= end; o += kOutBlock) f(std::integral_constant<std::size_t, kOutBlock>{}, o);
  if (o < end) f(std::integral_constant<std::size_t, 1>{}, o);
}

/// The most rows of In prepared elements of `bytes` each that fit the buffer (at least 1).
template <std::size_t Rows, std::size_t RowBytes> inline constexpr std::size_t kGroupRows =
    RowBytes * Rows <= kPrepBytes ? Rows : (kPrepBytes / RowBytes > 0 ? kPrepBytes / RowBytes : 1);

/// Calls group(rows_in_group, first_row) for consecutive groups of at most G rows.
template <std::size_t Rows, std::size_t G, class F> inline void for_groups(F&& f) noexcept {
  for (std::size_t g = 0; g < Rows / G; ++g) f(std::integral_constant<std::size_t, G>{}, g * G);
  if constexpr (Rows % G > 0) f(std::integral_constant<std::size_t, Rows % G>{}, Rows / G * G);
}

/// The rows of x (Rows x In) in groups whose prepared inputs fit the stack buffer (RowBytes per
/// prepared row): f(prepared, y of the group's first row, rows_in_group), Prep<GR, In> built from
/// the group's rows (QuantisedRows, Bf16Rows).
template <template <std::size_t, std::size_t> class Prep, std::size_t Rows, std::size_t In, std::size_t Out,
          std::size_t RowBytes, class F>
inline void for_prepared_groups(const float* x, float* y, F&& f) noexcept {
  for_groups<Rows, kGroupRows<Rows, RowBytes>>([&](auto group_rows, std::size_t g0) {
    const Prep<decltype(group_rows)::value, In> prepared(x + g0 * In);
    f(prepared, y + g0 * Out, group_rows);
  });
}

// The int8 input quantisation is shared with the int8 panels, which exist without VNNI too
// (vpmaddubsw, linear_panels_avx512.hpp): it needs AVX-512F/BW only.

/// Bytes per quantised input row: In rounded up to whole 64-byte vectors, the padding zero.
template <std::size_t In> inline constexpr std::size_t kI8Stride = (In + 63) / 64 * 64;

/// Quantises one row (see the top of this file); returns its scale, sets 128 * sum of q (what
/// vpdpbusd's w + 128 adds; the vpmaddubsw panels multiply the signed weights and ignore it).
template <std::size_t In> inline float quantise_row(const float* x, std::int8_t* q, std::int32_t& offset) noexcept {
  constexpr std::size_t kFull = In / 16 * 16;
  constexpr __mmask16 kTail = __mmask16((1u << (In % 16)) - 1u);
  const __m512 inf = _mm512_set1_ps(std::numeric_limits<float>::infinity());
  __m512 amax = _mm512_setzero_ps();
  __mmask16 bad = 0;  // lanes that saw an inf or NaN
  for (std::size_t i = 0; i < kFull; i += 16) {
    const __m512 a = _mm512_abs_ps(_mm512_loadu_ps(x + i));
    bad |= _mm512_cmp_ps_mask(a, inf, _CMP_NLT_UQ);
    amax = _mm512_max_ps(amax, a);
  }
  if constexpr (In % 16 != 0) {
    const __m512 a = _mm512_abs_ps(_mm512_maskz_loadu_ps(kTail, x + kFull));
    bad |= _mm512_cmp_ps_mask(a, inf, _CMP_NLT_UQ);
    amax = _mm512_max_ps(amax, a);
  }
  const float m = _mm512_reduce_max_ps(amax);
  std::memset(q, 0, kI8Stride<In>);
  offset = 0;
  if (bad) return std::numeric_limits<float>::quiet_NaN();
  if (m == 0.0f) return 0.0f;
  const __m512 inv = _mm512_set1_ps(127.0f / m);
  __m512i sum = _mm512_setzero_si512();
  auto quantise = [&](__m512 v) {
    // Rounding fixed to nearest-even whatever MXCSR says; |v * inv| <= 127 (+ rounding) fits.
    const __m512i i = _mm512_cvt_roundps_epi32(_mm512_mul_ps(v, inv), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    sum = _mm512_add_epi32(sum, i);
    return i;
  };
  for (std::size_t i = 0; i < kFull; i += 16) _mm512_mask_cvtsepi32_storeu_epi8(q + i, __mmask16(0xFFFF), quantise(_mm512_loadu_ps(x + i)));
  if constexpr (In % 16 != 0) _mm512_mask_cvtsepi32_storeu_epi8(q + kFull, kTail, quantise(_mm512_maskz_loadu_ps(kTail, x + kFull)));
  offset = 128 * _mm512_reduce_add_epi32(sum);
  return m / 127.0f;
}

/// Rows of inputs quantised for vpdpbusd or vpmaddubsw (on the caller's stack: Rows x kI8Stride bytes + 8 per row).
template <std::size_t Rows, std::size_t In> struct QuantisedRows {
  alignas(64) std::int8_t q[Rows * kI8Stride<In>];
  float scale[Rows];
  std::int32_t offset[Rows];
  explicit QuantisedRows(const float* x) noexcept {
    for (std::size_t r = 0; r < Rows; ++r) scale[r] = quantise_row<In>(x + r * In, q + r * kI8Stride<In>, offset[r]);
  }
};

/// A vector of int8 weights as vpmaddubsw takes them (AVX-512 without VNNI): the magnitudes
/// |w| <= 128 as unsigned bytes (-128 -> 128) and the mask of the negative ones.
struct MaddubsWeights {
  __m512i magnitude;
  __mmask64 negative;
};
inline MaddubsWeights maddubs_weights(__m512i w) noexcept { return {_mm512_abs_epi8(w), _mm512_movepi8_mask(w)}; }

/// acc += vpmaddwd(vpmaddubsw(|w|, q with w's signs), 1): the 4 products of every int32 lane,
/// added in pairs into int16, then the pairs into acc. vpmaddubsw multiplies unsigned by signed
/// bytes with int16 saturation; with |w| <= 128 and |q| <= 127 a pair is at most
/// 2 * 128 * 127 = 32512 and never saturates, so the sums are exactly vpdpbusd's after its
/// correction. AVX-512 has no vpsignb: the signs come from blending q and -q under the mask of
/// negative weights. One asm block, as for the other accumulating instructions of these kernels
/// (linear_panels_avx512.hpp), so that the compiler keeps every accumulator in a register.
inline void maddubs_into(__m512i& acc, const MaddubsWeights& w, __m512i x, __m512i negated_x, __m512i ones) noexcept {
  __m512i t;
  __asm__("vpblendmb %[nx], %[x], %[t]%{%[neg]%}\n\t"
          "vpmaddubsw %[t], %[mag], %[t]\n\t"
          "vpmaddwd %[ones], %[t], %[t]\n\t"
          "vpaddd %[t], %[acc], %[acc]"
          : [acc] "+v"(acc), [t] "=&v"(t)
          : [mag] "v"(w.magnitude), [neg] "Yk"(w.negative), [x] "v"(x), [nx] "v"(negated_x), [ones] "v"(ones));
}

/// vpdpbusd's dots are sum (w + 128) q, so QuantisedRows::offset (128 sum q) is taken off after;
/// vpmaddubsw's are sum w q.
#if defined(PAMOR_NN_VNNI512)
inline constexpr bool kI8DotsOffset = true;
#else
inline constexpr bool kI8DotsOffset = false;
#endif

/// dots[o * R + r] = sum_i w[o][i] * q[r][i] (+ 128 sum_i q[r][i] with VNNI: kI8DotsOffset) for O
/// weight rows from w and R quantised rows.
template <std::size_t O, std::size_t R, std::size_t In>
inline void dot_i8(const std::int8_t* w, const std::int8_t* xq, std::int32_t* dots) noexcept {
  constexpr std::size_t kS = kI8Stride<In>, kFull = In / 64, kTail = In % 64;
  __m512i acc[O * R];
  for (auto& a : acc) a = _mm512_setzero_si512();
#if defined(PAMOR_NN_VNNI512)
  const __m512i flip = _mm512_set1_epi8(-128);  // w ^ 0x80 = w + 128 as an unsigned byte
  auto step = [&](const __m512i (&wv)[O], std::size_t c) {
    __m512i u[O];
    for (std::size_t o = 0; o < O; ++o) u[o] = _mm512_xor_si512(wv[o], flip);
    for (std::size_t r = 0; r < R; ++r) {
      const __m512i xv = in_register(_mm512_load_si512(xq + r * kS + c * 64));
      for (std::size_t o = 0; o < O; ++o) acc[o * R + r] = _mm512_dpbusd_epi32(acc[o * R + r], u[o], xv);
    }
  };
#else
  const __m512i ones = _mm512_set1_epi16(1);
  auto step = [&](const __m512i (&wv)[O], std::size_t c) {
    MaddubsWeights mw[O];
    for (std::size_t o = 0; o < O; ++o) mw[o] = maddubs_weights(wv[o]);
    for (std::size_t r = 0; r < R; ++r) {
      const __m512i xv = in_register(_mm512_load_si512(xq + r * kS + c * 64));
      const __m512i nx = _mm512_sub_epi8(_mm512_setzero_si512(), xv);
      for (std::size_t o = 0; o < O; ++o) maddubs_into(acc[o * R + r], mw[o], xv, nx, ones);
    }
  };
#endif
  for (std::size_t c = 0; c < kFull; ++c) {
    __m512i wv[O];
    for (std::size_t o = 0; o < O; ++o) {
      prefetch_block<O>(w, c, o);
      wv[o] = _mm512_loadu_si512(w + o * In + c * 64);
    }
    step(wv, c);
  }
  if constexpr (kTail > 0) {
    // Masked-off weights read as 0 (128 after vpdpbusd's flip) and meet zero padding: they add nothing.
    constexpr __mmask64 kMask = (__mmask64(1) << kTail) - 1;
    __m512i wv[O];
    for (std::size_t o = 0; o < O; ++o) wv[o] = _mm512_maskz_loadu_epi8(kMask, w + o * In + kFull * 64);
    step(wv, kFull);
  }
  lane_sums<I32Lanes>(acc, dots);
}

/// y (Rows x Out) from int8 weights (row_scale required) with the inputs quantised per row.
template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_i8(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  const auto* w = static_cast<const std::int8_t*>(lw.weight);
  for_prepared_groups<QuantisedRows, Rows, In, Out, kI8Stride<In>>(x, y, [&](const auto& xq, float* yg, auto group_rows) {
    constexpr std::size_t GR = decltype(group_rows)::value;
    auto rows = [&](std::size_t begin, std::size_t end) noexcept {
      for_out_blocks(begin, end, [&](auto out_rows, std::size_t o0) {
        constexpr std::size_t O = decltype(out_rows)::value;
        for_row_blocks<GR>([&](auto block_rows, std::size_t r0) {
          constexpr std::size_t R = decltype(block_rows)::value;
          std::int32_t dots[O * R];
          dot_i8<O, R, In>(w + o0 * In, xq.q + r0 * kI8Stride<In>, dots);
          for (std::size_t k = 0; k < O; ++k) {
            const std::size_t o = o0 + k;
            const float b = lw.bias ? lw.bias[o] : 0.0f;
            for (std::size_t r = 0; r < R; ++r)
              yg[(r0 + r) * Out + o] = float(dots[k * R + r] - (kI8DotsOffset ? xq.offset[r0 + r] : 0)) * (xq.scale[r0 + r] * lw.row_scale[o]) + b;
          }
        });
      });
    };
    simd::run_output_rows<In * Out, Out, kOutBlock>(rows, pool);
  });
}

#if defined(PAMOR_NN_BF16DOT512)

/// bf16 elements per prepared input row: In rounded up to whole 32-element vectors, padding zero.
template <std::size_t In> inline constexpr std::size_t kBf16Stride = (In + 31) / 32 * 32;

/// Rows of inputs rounded to bf16 (on the caller's stack: Rows x kBf16Stride x 2 bytes).
template <std::size_t Rows, std::size_t In> struct Bf16Rows {
  alignas(64) std::uint16_t x[Rows * kBf16Stride<In>];
  explicit Bf16Rows(const float* in) noexcept {
    constexpr std::size_t kFull = In / 16 * 16;
    constexpr __mmask16 kTail = __mmask16((1u << (In % 16)) - 1u);
    for (std::size_t r = 0; r < Rows; ++r) {
      std::uint16_t* dst = x + r * kBf16Stride<In>;
      const float* src = in + r * In;
      std::memset(dst, 0, kBf16Stride<In> * sizeof(std::uint16_t));
      for (std::size_t i = 0; i < kFull; i += 16)
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + i), reinterpret_cast<__m256i>(_mm512_cvtneps_pbh(_mm512_loadu_ps(src + i))));
      if constexpr (In % 16 != 0)  // the masked-off inputs become bf16 zeros, inside the padding
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + kFull),
                            reinterpret_cast<__m256i>(_mm512_cvtneps_pbh(_mm512_maskz_loadu_ps(kTail, src + kFull))));
    }
  }
};

/// dots[o * R + r] = sum_i w[o][i] * x[r][i] for O bf16 weight rows and R prepared rows, in fp32.
template <std::size_t O, std::size_t R, std::size_t In>
inline void dot_bf16(const std::uint16_t* w, const std::uint16_t* xb, float* dots) noexcept {
  constexpr std::size_t kS = kBf16Stride<In>, kFull = In / 32, kTail = In % 32;
  __m512 acc[O * R];
  for (auto& a : acc) a = _mm512_setzero_ps();
  auto step = [&](const __m512i (&wv)[O], std::size_t c) {
    for (std::size_t r = 0; r < R; ++r) {
      const __m512i xv = in_register(_mm512_load_si512(xb + r * kS + c * 32));
      for (std::size_t o = 0; o < O; ++o)
        acc[o * R + r] = _mm512_dpbf16_ps(acc[o * R + r], reinterpret_cast<__m512bh>(wv[o]), reinterpret_cast<__m512bh>(xv));
    }
  };
  for (std::size_t c = 0; c < kFull; ++c) {
    __m512i wv[O];
    for (std::size_t o = 0; o < O; ++o) {
      prefetch_block<O>(w, c, o);
      wv[o] = _mm512_loadu_si512(w + o * In + c * 32);
    }
    step(wv, c);
  }
  if constexpr (kTail > 0) {
    constexpr __mmask32 kMask = __mmask32((std::uint64_t(1) << kTail) - 1);
    __m512i wv[O];
    for (std::size_t o = 0; o < O; ++o) wv[o] = _mm512_maskz_loadu_epi16(kMask, w + o * In + kFull * 32);
    step(wv, kFull);
  }
  lane_sums<F32Lanes>(acc, dots);
}

/// y (Rows x Out) from bf16 weights with the inputs rounded to bf16.
template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_bf16(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  const auto* w = static_cast<const std::uint16_t*>(lw.weight);
  for_prepared_groups<Bf16Rows, Rows, In, Out, 2 * kBf16Stride<In>>(x, y, [&](const auto& xb, float* yg, auto group_rows) {
    constexpr std::size_t GR = decltype(group_rows)::value;
    auto rows = [&](std::size_t begin, std::size_t end) noexcept {
      for_out_blocks(begin, end, [&](auto out_rows, std::size_t o0) {
        constexpr std::size_t O = decltype(out_rows)::value;
        for_row_blocks<GR>([&](auto block_rows, std::size_t r0) {
          constexpr std::size_t R = decltype(block_rows)::value;
          float dots[O * R];
          dot_bf16<O, R, In>(w + o0 * In, xb.x + r0 * kBf16Stride<In>, dots);
          for (std::size_t k = 0; k < O; ++k) {
            const float b = lw.bias ? lw.bias[o0 + k] : 0.0f;
            for (std::size_t r = 0; r < R; ++r) yg[(r0 + r) * Out + o0 + k] = dots[k * R + r] + b;
          }
        });
      });
    };
    simd::run_output_rows<2 * In * Out, Out, kOutBlock>(rows, pool);
  });
}

#endif  // PAMOR_NN_BF16DOT512

}  // namespace pamor::nn::avx512
PAMOR_SIMD_END
#endif
