// The AVX-512 kernels for Linear weights rearranged at load time into panels of 32 outputs
// (panel_layout.hpp; linear_panels.hpp says which panel kernel a build has). Where these exist the
// loader (load_weights.hpp) rearranges every Linear it can, in place in the file's buffer, so the
// weights still take their file size in memory.
//
//   avx512::linear_panels<Rows, In, Out>(weights, x, y, pool)   the product, like linear_forward
//
// Why: in torch's [out, in] rows every output is a dot product along a row, so each block of
// 2 outputs x 10 input rows ends in 20 horizontal sums and 20 scalar stores, and the DRAM stream is
// two interleaved rows. In panels one weight vector holds 16 outputs, each input element is
// broadcast to a register, and a 32-output panel accumulates in 2 x 10 registers that are stored
// as they are: no horizontal sums, one purely sequential weight stream, so a prefetch far ahead of
// it keeps the memory busy while the multiplies run (bench/bench_linear: fp32 18 -> 26 GB/s,
// int8 12 -> 25 GB/s against a 27 GB/s read bandwidth, 10 rows).
//
// Layout (panel_layout.hpp, width 32): panel p holds outputs [32p, 32p + 32); inside it, groups
// of G consecutive inputs (G = 1 fp32, 2 bf16, 4 int8), each group 32 outputs x G elements,
// output-major:
//
//   packed[((p * (In / G) + g) * 32 + j) * G + k] = W[32 p + j][G g + k]
//
// so a 64-byte vector is 16 outputs' G inputs, exactly the operand of vfmadd (G = 1), vdpbf16ps
// (G = 2, pairs) and vpdpbusd (G = 4, quads), against one input group broadcast to every lane.
// int8 is stored as w + 128 (an unsigned byte: vpdpbusd's unsigned operand), and the inputs,
// quantised per row as in linear_kernel_avx512.hpp, are the signed one; the 128 * sum(q) this adds
// is subtracted as there. The arithmetic of every output is the same as the row kernels' (fp32:
// a sequential sum; int8: exact integer dot products), only the order of the fp32 additions differs.
// Shapes with Out % 32 != 0 or In % G != 0 stay in rows.
//
// Every AVX-512F/BW build multiplies all three formats in these panels, from the same bytes, so
// translation units built with and without VNNI or BF16 share them:
//   bf16  vdpbf16ps with AVX512-BF16 (inputs rounded to bf16); otherwise widened to fp32 by a shift
//         and a mask and multiplied by the inputs as they are (Skylake to Ice Lake);
//   int8  vpdpbusd with AVX512-VNNI; otherwise vpmaddubsw + vpmaddwd on the weights' magnitudes and
//         sign-adjusted inputs (Skylake-SP / X), the same exact integer sums, so the same floats.
//
// The accumulating instructions are written as one-line inline asm: GCC 12 spills half of the
// 20 vpdpbusd / vdpbf16ps accumulators of a block to the stack when given the intrinsics, and folds
// the broadcast into every FMA (two loads per FMA); either costs a third of the streaming rate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "pamor/nn/detail/linear_kernel_avx512.hpp"
#include "pamor/nn/detail/linear_split.hpp"
#include "pamor/nn/detail/panel_layout.hpp"
#include "pamor/nn/linear_weights.hpp"

#if defined(PAMOR_NN_KERNELS512) && (defined(__GNUC__) || defined(__clang__))
#define PAMOR_NN_PANELS512 1
#endif

namespace pamor::nn::avx512 {
/// Outputs per panel: two 16-lane vectors.
inline constexpr std::size_t kPanelOutputs = 32;
}  // namespace pamor::nn::avx512

#if defined(PAMOR_NN_PANELS512)
PAMOR_SIMD_BEGIN
namespace pamor::nn::avx512 {

/// Prefetch distance in the panel stream. Measured on this kernel's first version (10 rows,
/// 512 inputs, 28 GB/s read bandwidth): int8 streamed at 12 / 20 / 24 / 26 GB/s with 0.5 / 2 / 4 /
/// 8 KiB, fp32 at 22-27 with 8 KiB; 16 KiB tied with 8, 32 KiB was slower for the bigger matrices.
/// Override with -DPAMOR_NN_PANEL_PREFETCH_BYTES=N to tune for another machine.
#if defined(PAMOR_NN_PANEL_PREFETCH_BYTES)
inline constexpr std::size_t kPanelPrefetchBytes = PAMOR_NN_PANEL_PREFETCH_BYTES;
#else
inline constexpr std::size_t kPanelPrefetchBytes = 8192;
#endif

inline void fma_into(__m512& acc, __m512 a, __m512 b) noexcept {
  __asm__("vfmadd231ps %2, %1, %0" : "+v"(acc) : "v"(a), "v"(b));
}
inline void dpbusd_into(__m512i& acc, __m512i unsigned_bytes, __m512i signed_bytes) noexcept {
  __asm__("vpdpbusd %2, %1, %0" : "+v"(acc) : "v"(unsigned_bytes), "v"(signed_bytes));
}
inline void dpbf16_into(__m512& acc, __m512i a, __m512i b) noexcept {
  __asm__("vdpbf16ps %2, %1, %0" : "+v"(acc) : "v"(a), "v"(b));
}

inline std::int32_t load_i32(const void* p) noexcept {
  std::int32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// The format-specific half of the panel kernel: how 64 bytes of weights are loaded, and how an
/// input group (of the prepared row) is broadcast and multiplied into an accumulator.
struct PanelF32 {
  using Acc = __m512;
  static constexpr std::size_t kGroup = 1;
  static Acc zero() noexcept { return _mm512_setzero_ps(); }
  /// x: the rows as given (stride In); no preparation.
  static __m512 broadcast(const float* row, std::size_t g) noexcept { return _mm512_set1_ps(row[g]); }
  static void accumulate(Acc& acc, __m512 w, __m512 x) noexcept { fma_into(acc, w, x); }
  static __m512 load(const unsigned char* p) noexcept { return _mm512_loadu_ps(reinterpret_cast<const float*>(p)); }
};

#if defined(PAMOR_NN_BF16DOT512)
struct PanelBf16 {
  using Acc = __m512;
  static constexpr std::size_t kGroup = 2;
  static Acc zero() noexcept { return _mm512_setzero_ps(); }
  static __m512i broadcast(const std::uint16_t* row, std::size_t g) noexcept { return _mm512_set1_epi32(load_i32(row + 2 * g)); }
  static void accumulate(Acc& acc, __m512i w, __m512i x) noexcept { dpbf16_into(acc, w, x); }
  static __m512i load(const unsigned char* p) noexcept { return _mm512_loadu_si512(p); }
};
#endif

#if !defined(PAMOR_NN_BF16DOT512)
/// bf16 without AVX512-BF16 (Skylake to Ice Lake): each 64-byte vector, 16 outputs' pairs, is
/// widened to two fp32 vectors by a shift and a mask (bf16 is the top half of an fp32), each
/// multiplied by its own input of the pair, as they are. So these give the fp32 arithmetic of the
/// row kernels on the bf16 weights, not vdpbf16ps' rounded inputs, from the same panels.
struct PanelBf16Widened {
  using Acc = __m512;
  static constexpr std::size_t kGroup = 2;
  struct Weights {
    __m512 first, second;  // element 0 (low half of each lane) and element 1 of every output's pair
  };
  struct Inputs {
    __m512 first, second;
  };
  static Acc zero() noexcept { return _mm512_setzero_ps(); }
  /// x: the rows as given (stride In); no preparation.
  static Inputs broadcast(const float* row, std::size_t g) noexcept {
    return {_mm512_set1_ps(row[2 * g]), _mm512_set1_ps(row[2 * g + 1])};
  }
  static void accumulate(Acc& acc, const Weights& w, const Inputs& x) noexcept {
    fma_into(acc, w.first, x.first);
    fma_into(acc, w.second, x.second);
  }
  static Weights load(const unsigned char* p) noexcept {
    const __m512i v = _mm512_loadu_si512(p);
    return {_mm512_castsi512_ps(_mm512_slli_epi32(v, 16)), _mm512_castsi512_ps(_mm512_and_si512(v, _mm512_set1_epi32(-65536)))};
  }
};
#endif

#if defined(PAMOR_NN_VNNI512)
struct PanelI8 {
  using Acc = __m512i;
  static constexpr std::size_t kGroup = 4;
  static Acc zero() noexcept { return _mm512_setzero_si512(); }
  static __m512i broadcast(const std::int8_t* row, std::size_t g) noexcept { return _mm512_set1_epi32(load_i32(row + 4 * g)); }
  static void accumulate(Acc& acc, __m512i w, __m512i x) noexcept { dpbusd_into(acc, w, x); }
  static __m512i load(const unsigned char* p) noexcept { return _mm512_loadu_si512(p); }
};
#else
/// int8 without AVX512-VNNI (Skylake-SP / X): the same panels (w + 128, for vpdpbusd) and the same
/// quantised inputs, on AVX-512BW's byte multiply-add (maddubs_into, linear_kernel_avx512.hpp:
/// exact, never saturating). The dots are the exact sum w q (no offset to take off), the integers
/// vpdpbusd gives after its correction, so the same floats.
struct PanelI8Maddubs {
  using Acc = __m512i;
  static constexpr std::size_t kGroup = 4;
  using Weights = MaddubsWeights;
  struct Inputs {
    __m512i x, negated;  // 4 quantised inputs in every lane, and -x
  };
  static Acc zero() noexcept { return _mm512_setzero_si512(); }
  static Inputs broadcast(const std::int8_t* row, std::size_t g) noexcept {
    const __m512i x = _mm512_set1_epi32(load_i32(row + 4 * g));
    return {x, _mm512_sub_epi8(_mm512_setzero_si512(), x)};
  }
  static void accumulate(Acc& acc, const Weights& w, const Inputs& x) noexcept {
    maddubs_into(acc, w, x.x, x.negated, _mm512_set1_epi16(1));
  }
  static Weights load(const unsigned char* p) noexcept {
    return maddubs_weights(_mm512_xor_si512(_mm512_loadu_si512(p), _mm512_set1_epi8(-128)));  // w + 128 -> w
  }
};
#endif

/// acc[h][r] for one panel (2 halves of 16 outputs) and R input rows of prepared inputs x
/// (Stride elements per row): one sequential pass over the panel's In / G groups. Out of line on
/// purpose: inlined into its caller, which reads `acc` back, GCC 12 kept every accumulator on the
/// stack (a load and a store around each multiply-add; 12 instead of 38 GB/s in cache).
template <class Fmt, std::size_t R, std::size_t In, std::size_t Stride, class X>
PAMOR_NN_NOINLINE void panel_dots(const unsigned char* panel, const X* x, typename Fmt::Acc (&acc)[2][R]) noexcept {
  constexpr std::size_t kGroups = In / Fmt::kGroup;
  typename Fmt::Acc a0[R], a1[R];
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) a0[r] = a1[r] = Fmt::zero();
  for (std::size_t g = 0; g < kGroups; ++g) {
    const unsigned char* w = panel + g * 128;
    _mm_prefetch(reinterpret_cast<const char*>(w) + kPanelPrefetchBytes, _MM_HINT_T0);
    _mm_prefetch(reinterpret_cast<const char*>(w) + 64 + kPanelPrefetchBytes, _MM_HINT_T0);
    const auto w0 = Fmt::load(w), w1 = Fmt::load(w + 64);
    PAMOR_NN_UNROLL
    for (std::size_t r = 0; r < R; ++r) {
      const auto xb = Fmt::broadcast(x + r * Stride, g);
      Fmt::accumulate(a0[r], w0, xb);
      Fmt::accumulate(a1[r], w1, xb);
    }
  }
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) {
    acc[0][r] = a0[r];
    acc[1][r] = a1[r];
  }
}

/// Output panels [p_begin, p_end) for rows [r0, r0 + GR) of a group: every row block (at most
/// kRowBlock rows) against each panel, then `store(acc, panel, first_row)`.
template <class Fmt, std::size_t GR, std::size_t In, std::size_t Stride, class X, class Store>
inline void panels_against_rows(const unsigned char* w, const X* x, std::size_t p_begin, std::size_t p_end, Store&& store) noexcept {
  constexpr std::size_t kPanelBytes = In / Fmt::kGroup * 128;
  for (std::size_t p = p_begin; p < p_end; ++p)
    for_row_blocks<GR>([&](auto block_rows, std::size_t r0) {
      constexpr std::size_t R = decltype(block_rows)::value;
      typename Fmt::Acc acc[2][R];
      panel_dots<Fmt, R, In, Stride>(w + p * kPanelBytes, x + r0 * Stride, acc);
      store(acc, p, r0);
    });
}

inline __m512 bias_of(const float* bias, std::size_t o) noexcept {
  return bias ? _mm512_loadu_ps(bias + o) : _mm512_setzero_ps();
}

/// y[r0 + r][o .. o + 32) = acc[.][r] + bias (fp32 accumulators: the fp32 and bf16 panels).
template <std::size_t Out, std::size_t R>
inline void store_panel(const __m512 (&acc)[2][R], const float* bias, float* y, std::size_t p, std::size_t r0) noexcept {
  const std::size_t o = p * kPanelOutputs;
  const __m512 b0 = bias_of(bias, o), b1 = bias_of(bias, o + 16);
  for (std::size_t r = 0; r < R; ++r) {
    _mm512_storeu_ps(y + (r0 + r) * Out + o, _mm512_add_ps(acc[0][r], b0));
    _mm512_storeu_ps(y + (r0 + r) * Out + o + 16, _mm512_add_ps(acc[1][r], b1));
  }
}

/// y (Rows x Out) for a format whose panels multiply the inputs as they are, in fp32 (no
/// preparation: fp32, and bf16 widened).
template <class Fmt, std::size_t Rows, std::size_t In, std::size_t Out>
inline void panels_on_inputs(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  const auto* w = static_cast<const unsigned char*>(lw.weight);
  auto rows = [&](std::size_t begin, std::size_t end) noexcept {
    panels_against_rows<Fmt, Rows, In, In>(w, x, begin / kPanelOutputs, end / kPanelOutputs,
                                           [&](const auto& acc, std::size_t p, std::size_t r0) {
      store_panel<Out>(acc, lw.bias, y, p, r0);
    });
  };
  simd::run_output_rows<4 / Fmt::kGroup * In * Out, Out, kPanelOutputs>(rows, pool);  // 4 or 2 bytes a weight
}

/// y (Rows x Out) = x * W^T + bias for weights in panels (lw.layout == panels32).
template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_panels(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  static_assert(Out % kPanelOutputs == 0, "panels need Out % 32 == 0");
  const auto* w = static_cast<const unsigned char*>(lw.weight);
  switch (lw.format) {
    case WeightFormat::f32: return panels_on_inputs<PanelF32, Rows, In, Out>(lw, x, y, pool);
#if !defined(PAMOR_NN_BF16DOT512)
    case WeightFormat::bf16: return panels_on_inputs<PanelBf16Widened, Rows, In, Out>(lw, x, y, pool);
#else
    case WeightFormat::bf16: {
      for_prepared_groups<Bf16Rows, Rows, In, Out, 2 * kBf16Stride<In>>(x, y, [&](const auto& xb, float* yg, auto group_rows) {
        constexpr std::size_t GR = decltype(group_rows)::value;
        auto rows = [&](std::size_t begin, std::size_t end) noexcept {
          panels_against_rows<PanelBf16, GR, In, kBf16Stride<In>>(w, xb.x, begin / kPanelOutputs, end / kPanelOutputs,
                                                 [&](const auto& acc, std::size_t p, std::size_t r0) {
            store_panel<Out>(acc, lw.bias, yg, p, r0);
          });
        };
        simd::run_output_rows<2 * In * Out, Out, kPanelOutputs>(rows, pool);
      });
      break;
    }
#endif
    case WeightFormat::i8: {
#if defined(PAMOR_NN_VNNI512)
      using PanelInt8 = PanelI8;
#else
      using PanelInt8 = PanelI8Maddubs;
#endif
      for_prepared_groups<QuantisedRows, Rows, In, Out, kI8Stride<In>>(x, y, [&](const auto& xq, float* yg, auto group_rows) {
        constexpr std::size_t GR = decltype(group_rows)::value;
        auto rows = [&](std::size_t begin, std::size_t end) noexcept {
          panels_against_rows<PanelInt8, GR, In, kI8Stride<In>>(w, xq.q, begin / kPanelOutputs, end / kPanelOutputs,
                                               [&](const auto& acc, std::size_t p, std::size_t r0) {
            constexpr std::size_t R = std::extent_v<std::remove_reference_t<decltype(acc[0])>>;
            const std::size_t o = p * kPanelOutputs;
            const __m512 b0 = bias_of(lw.bias, o), b1 = bias_of(lw.bias, o + 16);
            const __m512 s0 = _mm512_loadu_ps(lw.row_scale + o), s1 = _mm512_loadu_ps(lw.row_scale + o + 16);
            for (std::size_t r = 0; r < R; ++r) {
              // float(sum w q) * (s[r] * row_scale[o]) + bias[o], as the row kernel; vpdpbusd's
              // dots are sum (w + 128) q, from which 128 sum q is taken off.
              const __m512i off = _mm512_set1_epi32(kI8DotsOffset ? xq.offset[r0 + r] : 0);
              const __m512 s = _mm512_set1_ps(xq.scale[r0 + r]);
              const __m512 d0 = _mm512_cvtepi32_ps(_mm512_sub_epi32(acc[0][r], off));
              const __m512 d1 = _mm512_cvtepi32_ps(_mm512_sub_epi32(acc[1][r], off));
              _mm512_storeu_ps(yg + (r0 + r) * Out + o, _mm512_fmadd_ps(d0, _mm512_mul_ps(s, s0), b0));
              _mm512_storeu_ps(yg + (r0 + r) * Out + o + 16, _mm512_fmadd_ps(d1, _mm512_mul_ps(s, s1), b1));
            }
          });
        };
        simd::run_output_rows<In * Out, Out, kPanelOutputs>(rows, pool);
      });
      break;
    }
  }
}

}  // namespace pamor::nn::avx512
PAMOR_SIMD_END
#endif  // PAMOR_NN_PANELS512
