// The panel kernels for CPUs without AVX-512: AVX2 + FMA (8 lanes, 16 registers) and aarch64
// NEON (4 lanes, 32 registers), written once with xsimd.
//
//   vpanel::linear_panels<Rows, In, Out>(weights, x, y, pool)   the product, like linear_forward
//
// The weights are in panels of two vectors of outputs (panel_layout.hpp: 16 outputs on AVX2, 8 on
// NEON), so that, as in the AVX-512 kernels, each input element is broadcast to a register and
// multiplied into two accumulators of consecutive outputs: no horizontal sums, one sequential
// weight stream with a software prefetch far ahead of it. The row kernels (linear_kernel.hpp)
// instead end every 1-2 outputs x 10 rows in horizontal sums and read two or more rows of W at
// once.
//
// Every format is multiplied in fp32, as the portable row kernel does (the same numbers up to the
// order of the additions; bf16 and int8 inputs are not rounded), except int8 on an aarch64 target
// with the dot-product instructions (sdot, at the end of this file): a 32-bit lane of a weight vector
// holds one output's G consecutive inputs (G = 1 fp32, 2 bf16, 4 int8), and phase k of the vector,
// the lanes' k-th weights widened to fp32 by shifts, meets input G g + k broadcast:
//
//   bf16  phase 0 = lane << 16, phase 1 = lane & 0xFFFF0000 (a bf16 is the top half of an fp32)
//   int8  phase k = float((lane << (24 - 8k)) >> 24)        (arithmetic shift: sign-extended)
//   y[r][o] = sum * row_scale[o] + bias[o]                  (int8: the per-row scale at the end)
//
// Registers: R rows of a block need 2R accumulators, 2 weight vectors (4 while a narrow format's
// raw and widened vectors are both live) and 1 broadcast input. With 16 registers (AVX2) a block is
// at most 6 rows (fp32) or 5 (bf16, int8), so a prior's 10 rows are two blocks that each read the
// panel (the second from cache: a panel is at most In x 64 bytes); with 32 (NEON) it is 10 rows.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "pamor/nn/detail/linear_split.hpp"
#include "pamor/nn/detail/panel_layout.hpp"
#include "pamor/nn/linear_weights.hpp"
#include "pamor/nn/simd.hpp"
#include "pamor/nn/thread_pool.hpp"

// Not where the AVX-512 panels exist (linear_panels_avx512.hpp), nor with PAMOR_NN_PORTABLE_ONLY.
// SSE2 (the x86-64 baseline, 4 lanes and no FMA) stays on the row kernels.
#if !defined(PAMOR_NN_PORTABLE_ONLY) && (defined(__GNUC__) || defined(__clang__)) && \
    ((XSIMD_WITH_AVX2 && XSIMD_WITH_FMA3_AVX2 && !XSIMD_WITH_AVX512F) || XSIMD_WITH_NEON64)
#define PAMOR_NN_PANELS_VECTOR 1
#endif
// int8 panels on sdot (below) where the aarch64 target has the dot-product instructions.
#if defined(PAMOR_NN_PANELS_VECTOR) && XSIMD_WITH_NEON64 && defined(__ARM_FEATURE_DOTPROD)
#define PAMOR_NN_SDOT_NEON 1
#include <arm_neon.h>
#endif

#if defined(PAMOR_NN_PANELS_VECTOR)
PAMOR_SIMD_BEGIN
namespace pamor::nn::vpanel {

using Batch = xsimd::batch<float>;
using Words = xsimd::batch<std::int32_t>;
inline constexpr std::size_t kLanes = Batch::size;
/// Outputs per panel: two vectors.
inline constexpr std::size_t kPanelOutputs = 2 * kLanes;
/// Bytes of one input group of a panel: two vectors, whatever the format.
inline constexpr std::size_t kGroupBytes = 2 * sizeof(Batch);
inline constexpr std::size_t kRegisters = XSIMD_WITH_NEON64 ? 32 : 16;
/// Prefetch distance in the panel stream (as the AVX-512 panels'; -DPAMOR_NN_PANEL_PREFETCH_BYTES=N).
#if defined(PAMOR_NN_PANEL_PREFETCH_BYTES)
inline constexpr std::size_t kPrefetchBytes = PAMOR_NN_PANEL_PREFETCH_BYTES;
#else
inline constexpr std::size_t kPrefetchBytes = 8192;
#endif

inline void prefetch(const unsigned char* p) noexcept { __builtin_prefetch(p); }

/// How a format's vector of weights is loaded and widened; phase<K> is the lanes' K-th weight.
struct PanelF32 {
  using Raw = Batch;
  static constexpr std::size_t kGroup = 1;
  static constexpr std::size_t kRowBlock = (kRegisters - 3) / 2 < 10 ? (kRegisters - 3) / 2 : 10;
  static Raw load(const unsigned char* p) noexcept { return Batch::load_unaligned(reinterpret_cast<const float*>(p)); }
  template <std::size_t K> static Batch phase(const Raw& w) noexcept { return w; }
};

struct PanelBf16 {
  using Raw = Words;
  static constexpr std::size_t kGroup = 2;
  static constexpr std::size_t kRowBlock = (kRegisters - 5) / 2 < 10 ? (kRegisters - 5) / 2 : 10;
  static Raw load(const unsigned char* p) noexcept { return Words::load_unaligned(reinterpret_cast<const std::int32_t*>(p)); }
  template <std::size_t K> static Batch phase(const Raw& w) noexcept {
    if constexpr (K == 0) return xsimd::bitwise_cast<Batch>(w << 16);
    else return xsimd::bitwise_cast<Batch>(w & Words(-65536)  /* 0xFFFF0000 */);
  }
};

struct PanelI8 {
  using Raw = Words;
  static constexpr std::size_t kGroup = 4;
  static constexpr std::size_t kRowBlock = PanelBf16::kRowBlock;
  static Raw load(const unsigned char* p) noexcept { return Words::load_unaligned(reinterpret_cast<const std::int32_t*>(p)); }
  template <std::size_t K> static Batch phase(const Raw& w) noexcept {
    if constexpr (K == 3) return xsimd::batch_cast<float>(w >> 24);
    else return xsimd::batch_cast<float>((w << int(24 - 8 * K)) >> 24);
  }
};

/// Phase K of one group: both weight vectors' K-th weights against input G g + K of every row.
template <class Fmt, std::size_t K, std::size_t R, std::size_t Stride>
inline void accumulate(const typename Fmt::Raw& raw0, const typename Fmt::Raw& raw1, const float* x, Batch (&a0)[R],
                       Batch (&a1)[R]) noexcept {
  const Batch w0 = Fmt::template phase<K>(raw0), w1 = Fmt::template phase<K>(raw1);
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) {
    const Batch xb(x[r * Stride + K]);
    a0[r] = xsimd::fma(w0, xb, a0[r]);
    a1[r] = xsimd::fma(w1, xb, a1[r]);
  }
  if constexpr (K + 1 < Fmt::kGroup) accumulate<Fmt, K + 1, R, Stride>(raw0, raw1, x, a0, a1);
}

/// acc[h][r] for one panel and R input rows (stride Stride): one sequential pass over the panel.
/// Out of line, as the AVX-512 panel_dots, so the accumulators stay in registers.
template <class Fmt, std::size_t R, std::size_t In, std::size_t Stride>
PAMOR_NN_NOINLINE void panel_dots(const unsigned char* panel, const float* x, Batch (&acc)[2][R]) noexcept {
  constexpr std::size_t kGroups = In / Fmt::kGroup;
  constexpr std::size_t kGroupsPerLine = kGroupBytes >= 64 ? 1 : 64 / kGroupBytes;
  Batch a0[R], a1[R];
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) a0[r] = a1[r] = Batch(0.0f);
  for (std::size_t g = 0; g < kGroups; ++g) {
    const unsigned char* w = panel + g * kGroupBytes;
    if constexpr (kGroupsPerLine == 1) {
      for (std::size_t b = 0; b < kGroupBytes; b += 64) prefetch(w + b + kPrefetchBytes);
    } else if (g % kGroupsPerLine == 0) {
      prefetch(w + kPrefetchBytes);
    }
    const typename Fmt::Raw raw0 = Fmt::load(w), raw1 = Fmt::load(w + sizeof(Batch));
    accumulate<Fmt, 0, R, Stride>(raw0, raw1, x + g * Fmt::kGroup, a0, a1);
  }
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) {
    acc[0][r] = a0[r];
    acc[1][r] = a1[r];
  }
}

/// y (Rows x Out) = x * W^T + bias for weights in panels of kPanelOutputs (lw.layout ==
/// panel_layout_of(kPanelOutputs)); Out % kPanelOutputs == 0, In % G == 0.
template <class Fmt, std::size_t Rows, std::size_t In, std::size_t Out>
inline void panels_of(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  constexpr std::size_t kPanelBytes = In / Fmt::kGroup * kGroupBytes;
  const auto* w = static_cast<const unsigned char*>(lw.weight);
  auto rows = [&](std::size_t begin, std::size_t end) noexcept {
    for (std::size_t p = begin / kPanelOutputs; p < end / kPanelOutputs; ++p)
      simd::for_row_blocks_of<Rows, Fmt::kRowBlock>([&](auto block_rows, std::size_t r0) {
        constexpr std::size_t R = decltype(block_rows)::value;
        Batch acc[2][R];
        panel_dots<Fmt, R, In, In>(w + p * kPanelBytes, x + r0 * In, acc);
        const std::size_t o = p * kPanelOutputs;
        for (std::size_t h = 0; h < 2; ++h) {
          const std::size_t oh = o + h * kLanes;
          const Batch b = lw.bias ? Batch::load_unaligned(lw.bias + oh) : Batch(0.0f);
          if constexpr (std::is_same_v<Fmt, PanelI8>) {
            const Batch s = Batch::load_unaligned(lw.row_scale + oh);
            for (std::size_t r = 0; r < R; ++r) (acc[h][r] * s + b).store_unaligned(y + (r0 + r) * Out + oh);
          } else {
            for (std::size_t r = 0; r < R; ++r) (acc[h][r] + b).store_unaligned(y + (r0 + r) * Out + oh);
          }
        }
      });
  };
  simd::run_output_rows<In * Out * 4 / Fmt::kGroup, Out, kPanelOutputs>(rows, pool);  // 4, 2 or 1 byte a weight
}

#if defined(PAMOR_NN_SDOT_NEON)
// int8 with the dot-product instructions of ARMv8.2 (`sdot`, __ARM_FEATURE_DOTPROD: the Jetson
// Orin's Cortex-A78AE has them). As the AVX-512 VNNI kernel does, the inputs are quantised per row,
// symmetric, once per call, by the same rule:
//
//   s[r] = max_i |x[r][i]| / 127,  q[r][i] = round_to_nearest_even(x[r][i] * (127 / max_i |x[r][i]|))
//   y[r][o] = float(sum_i w[o][i] q[r][i]) * (s[r] * row_scale[o]) + bias[o]
//
// (a row of zeros gives s = 0, a row holding an inf or NaN gives NaN). sdot multiplies signed by
// signed bytes, so the panels keep the weights as stored. A lane of a weight vector holds one
// output's 4 consecutive weights (panel_layout.hpp, G = 4), and the 4 quantised inputs of the group
// are broadcast to every lane: one sdot adds 16 products, 4 times the fp32 kernel's work per
// instruction. The integer sums are exact, so the only roundings are the quantisation and the
// last line, and the results are those of the AVX-512 VNNI kernels.
namespace sdot {

/// Rows of a block: 20 accumulators + 2 weight vectors + 1 broadcast input of the 32 registers.
inline constexpr std::size_t kRowBlock = 10;
/// Upper bound of the stack buffer for the quantised inputs; more rows are done in groups.
inline constexpr std::size_t kPrepBytes = 64 * 1024;
template <std::size_t In> inline constexpr std::size_t kGroupRows = In <= kPrepBytes ? kPrepBytes / In : 1;

/// Quantises one row of In inputs (In % 4 == 0) into q; returns its scale.
template <std::size_t In> inline float quantise_row(const float* x, std::int8_t* q) noexcept {
  static_assert(In % 4 == 0, "int8 panels take whole groups of 4 inputs");
  float m = 0.0f;
  bool bad = false;
  for (std::size_t i = 0; i < In; ++i) {
    const float a = x[i] < 0.0f ? -x[i] : x[i];
    bad = bad || !(a <= 3.4028235e38f);  // inf or NaN
    m = a > m ? a : m;
  }
  if (bad || m == 0.0f) {
    for (std::size_t i = 0; i < In; ++i) q[i] = 0;
    return bad ? __builtin_nanf("") : 0.0f;
  }
  const float inv = 127.0f / m;
  for (std::size_t i = 0; i < In; i += 4) {
    // FCVTNS: round to nearest, ties to even, whatever FPCR says; |x * inv| <= 127 fits.
    const int32x4_t n = vcvtnq_s32_f32(vmulq_n_f32(vld1q_f32(x + i), inv));
    const int16x4_t h = vqmovn_s32(n);
    const int8x8_t b = vqmovn_s16(vcombine_s16(h, h));
    const std::int32_t quad = vget_lane_s32(vreinterpret_s32_s8(b), 0);
    std::memcpy(q + i, &quad, sizeof quad);
  }
  return m / 127.0f;
}

/// acc[h][r] = the 2 x 4 outputs of one panel against R quantised rows (In bytes apart).
template <std::size_t R, std::size_t In>
PAMOR_NN_NOINLINE void panel_dots(const unsigned char* panel, const std::int8_t* q, int32x4_t (&acc)[2][R]) noexcept {
  int32x4_t a0[R], a1[R];
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) a0[r] = a1[r] = vdupq_n_s32(0);
  for (std::size_t g = 0; g < In / 4; ++g) {
    const unsigned char* w = panel + g * kGroupBytes;
    if (g % 2 == 0) prefetch(w + kPrefetchBytes);  // two 32-byte groups per cache line
    const int8x16_t w0 = vld1q_s8(reinterpret_cast<const std::int8_t*>(w));
    const int8x16_t w1 = vld1q_s8(reinterpret_cast<const std::int8_t*>(w) + 16);
    PAMOR_NN_UNROLL
    for (std::size_t r = 0; r < R; ++r) {
      std::int32_t quad;
      std::memcpy(&quad, q + r * In + 4 * g, sizeof quad);
      const int8x16_t xb = vreinterpretq_s8_s32(vdupq_n_s32(quad));
      a0[r] = vdotq_s32(a0[r], w0, xb);
      a1[r] = vdotq_s32(a1[r], w1, xb);
    }
  }
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) {
    acc[0][r] = a0[r];
    acc[1][r] = a1[r];
  }
}

/// y (Rows x Out) for int8 weights in panels of 8, the inputs quantised per row (above).
template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_i8(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  constexpr std::size_t kPanelBytes = In / 4 * kGroupBytes;
  constexpr std::size_t GR = kGroupRows<In> < Rows ? kGroupRows<In> : Rows;
  const auto* w = static_cast<const unsigned char*>(lw.weight);
  auto group = [&](auto group_rows, std::size_t g0) {
    constexpr std::size_t N = decltype(group_rows)::value;
    alignas(64) std::int8_t q[N * In];
    float scale[N];
    for (std::size_t r = 0; r < N; ++r) scale[r] = quantise_row<In>(x + (g0 + r) * In, q + r * In);
    float* yg = y + g0 * Out;
    auto rows = [&](std::size_t begin, std::size_t end) noexcept {
      for (std::size_t p = begin / kPanelOutputs; p < end / kPanelOutputs; ++p)
        simd::for_row_blocks_of<N, kRowBlock>([&](auto block_rows, std::size_t r0) {
          constexpr std::size_t R = decltype(block_rows)::value;
          int32x4_t acc[2][R];
          panel_dots<R, In>(w + p * kPanelBytes, q + r0 * In, acc);
          for (std::size_t h = 0; h < 2; ++h) {
            const std::size_t o = p * kPanelOutputs + h * kLanes;
            const float32x4_t b = lw.bias ? vld1q_f32(lw.bias + o) : vdupq_n_f32(0.0f);
            const float32x4_t rs = vld1q_f32(lw.row_scale + o);
            for (std::size_t r = 0; r < R; ++r)
              vst1q_f32(yg + (r0 + r) * Out + o, vfmaq_f32(b, vcvtq_f32_s32(acc[h][r]), vmulq_n_f32(rs, scale[r0 + r])));
          }
        });
    };
    simd::run_output_rows<In * Out, Out, kPanelOutputs>(rows, pool);
  };
  for (std::size_t g = 0; g < Rows / GR; ++g) group(std::integral_constant<std::size_t, GR>{}, g * GR);
  if constexpr (Rows % GR > 0) group(std::integral_constant<std::size_t, Rows % GR>{}, Rows / GR * GR);
}

}  // namespace sdot
#endif  // PAMOR_NN_SDOT_NEON

template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_panels(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  static_assert(Out % kPanelOutputs == 0, "panels need whole panels of outputs");
  switch (lw.format) {
    case WeightFormat::f32: return panels_of<PanelF32, Rows, In, Out>(lw, x, y, pool);
    case WeightFormat::bf16:
      if constexpr (In % 2 == 0) return panels_of<PanelBf16, Rows, In, Out>(lw, x, y, pool);
      break;
    case WeightFormat::i8:
#if defined(PAMOR_NN_SDOT_NEON)
      if constexpr (In % 4 == 0) return sdot::linear_i8<Rows, In, Out>(lw, x, y, pool);
#else
      if constexpr (In % 4 == 0) return panels_of<PanelI8, Rows, In, Out>(lw, x, y, pool);
#endif
      break;
  }
}

}  // namespace pamor::nn::vpanel
PAMOR_SIMD_END
#endif  // PAMOR_NN_PANELS_VECTOR
