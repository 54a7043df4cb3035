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
// fp32 and bf16 are multiplied in fp32, as the portable row kernel does (the same numbers up to
// the order of the additions; bf16 inputs are not rounded). int8 is too on NEON without the
// dot-product instructions; every AVX2 target and NEON with sdot use integer dot products instead
// (at the end of this file). A 32-bit lane of a weight vector holds one output's G consecutive
// inputs (G = 1 fp32, 2 bf16, 4 int8), and phase k of the vector, the lanes' k-th weights widened
// to fp32 by shifts, meets input G g + k broadcast:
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
// int8 panels on integer dot products (below): sdot where the aarch64 target has the dot-product
// instructions; on every AVX2 target, vpdpbusd where it has AVX-VNNI (-mavxvnni, or -march= a CPU
// with it) and vpmaddubsw + vpmaddwd otherwise.
#if defined(PAMOR_NN_PANELS_VECTOR) && XSIMD_WITH_NEON64 && defined(__ARM_FEATURE_DOTPROD)
#define PAMOR_NN_SDOT_NEON 1
#define PAMOR_NN_INT_DOTS 1
#include <arm_neon.h>
#endif
#if defined(PAMOR_NN_PANELS_VECTOR) && XSIMD_WITH_AVX2
#define PAMOR_NN_INT_DOTS_AVX2 1
#define PAMOR_NN_INT_DOTS 1
#if defined(__AVXVNNI__)
#define PAMOR_NN_AVXVNNI 1
#else
#define PAMOR_NN_MADDUBS 1
#endif
#include <immintrin.h>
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

#if defined(PAMOR_NN_INT_DOTS)
// int8 on integer dot products: `sdot` on aarch64 with the dot-product instructions of ARMv8.2
// (__ARM_FEATURE_DOTPROD: the Jetson Orin's Cortex-A78AE has them), AVX-VNNI's 256-bit `vpdpbusd`
// on x86-64 (__AVXVNNI__: Intel since Alder Lake, AMD since Zen 5), and on other AVX2 CPUs
// `vpmaddubsw` + `vpmaddwd` (below). As the AVX-512 VNNI kernel does, the inputs are quantised per
// row, symmetric, once per call, by the same rule:
//
//   s[r] = max_i |x[r][i]| / 127,  q[r][i] = round_to_nearest_even(x[r][i] * (127 / max_i |x[r][i]|))
//   y[r][o] = float(sum_i w[o][i] q[r][i]) * (s[r] * row_scale[o]) + bias[o]
//
// (a row of zeros gives s = 0, a row holding an inf or NaN gives NaN). A lane of a weight vector
// holds one output's 4 consecutive weights (panel_layout.hpp, G = 4), and the 4 quantised inputs of
// the group are broadcast to every lane: one instruction adds 4 products a lane, 4 times the fp32
// kernel's work. The integer sums are exact, so the only roundings are the quantisation and the
// last line, and the results are those of the AVX-512 VNNI kernels.
//
// The panels keep the signed weights on both ISAs, the same bytes as the fp32-widening kernel
// above reads, so translation units compiled with and without AVX-VNNI share one layout. sdot
// multiplies signed by signed bytes. vpdpbusd multiplies unsigned by signed ones, so there the
// inputs are stored as q + 128 and the 128 * sum_i w[o][i] this adds is taken off again: the panel's
// weights are dotted once with bytes of 128 (panel_sums), before its row blocks.
//
// Without AVX-VNNI, vpmaddubsw multiplies unsigned by signed bytes and adds pairs into int16, with
// saturation. The weights' magnitudes |w| (<= 128, as unsigned bytes) meet the inputs with the
// weights' signs moved onto them (vpsignb: |q| <= 127), so a pair is at most 2 * 128 * 127 = 32512
// and never saturates; vpmaddwd against ones then adds the pairs into int32. The sums are the same
// exact integers, so the results are bit for bit those of the vpdpbusd kernels, from the same
// panels.
namespace idot {

using Acc = Words;  // 4 (NEON) or 8 (AVX2) int32 sums
#if defined(PAMOR_NN_SDOT_NEON)
/// Rows of a block: 20 accumulators + 2 weight vectors + 1 broadcast input of the 32 registers.
inline constexpr std::size_t kRowBlock = 10;
using Quant = std::int8_t;
#elif defined(PAMOR_NN_AVXVNNI)
/// Rows of a block: 10 accumulators + 2 weight vectors + the broadcast input of the 16 registers.
inline constexpr std::size_t kRowBlock = 5;
using Quant = std::uint8_t;  // q + 128
#else
/// Rows of a block: 5, as for vpdpbusd, though 10 accumulators + 2 weight vectors and their
/// magnitudes + the broadcast, its signed copy and the int16 ones are more than 16 registers: GCC 12
/// keeps some accumulators on the stack, and that was still 4 % faster than blocks of 4 (whose 10
/// rows are 3 passes over the panel, not 2) on Zen 5. -DPAMOR_NN_MADDUBS_ROWS=N to measure others.
#if defined(PAMOR_NN_MADDUBS_ROWS)
inline constexpr std::size_t kRowBlock = PAMOR_NN_MADDUBS_ROWS;
#else
inline constexpr std::size_t kRowBlock = 5;
#endif
using Quant = std::int8_t;
#endif
/// The quantised inputs' offset: vpdpbusd takes them as unsigned bytes, q + 128.
inline constexpr int kQuantOffset = std::is_signed_v<Quant> ? 0 : 128;
/// Upper bound of the stack buffer for the quantised inputs; more rows are done in groups.
inline constexpr std::size_t kPrepBytes = 64 * 1024;
template <std::size_t In> inline constexpr std::size_t kGroupRows = In <= kPrepBytes ? kPrepBytes / In : 1;

/// 4 quantised inputs from 4 floats already multiplied by 127 / max: rounded to nearest even
/// whatever the FPU's rounding mode, |v| <= 127 (+ rounding) fits.
inline void quantise_quad(const float* v, Quant* q) noexcept {
#if defined(PAMOR_NN_SDOT_NEON)
  const int32x4_t n = vcvtnq_s32_f32(vld1q_f32(v));  // FCVTNS: nearest, ties to even
  const int16x4_t h = vqmovn_s32(n);
  const int8x8_t b = vqmovn_s16(vcombine_s16(h, h));
  const std::int32_t quad = vget_lane_s32(vreinterpret_s32_s8(b), 0);
  std::memcpy(q, &quad, sizeof quad);
#else
  const __m128i n = _mm_cvtps_epi32(_mm_round_ps(_mm_loadu_ps(v), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
  const __m128i u = _mm_add_epi32(n, _mm_set1_epi32(kQuantOffset));  // 1 .. 255 or -127 .. 127
  const __m128i h = _mm_packs_epi32(u, u);
  const __m128i b = kQuantOffset != 0 ? _mm_packus_epi16(h, _mm_setzero_si128()) : _mm_packs_epi16(h, _mm_setzero_si128());
  const std::int32_t quad = _mm_cvtsi128_si32(b);
  std::memcpy(q, &quad, sizeof quad);
#endif
}

/// Quantises one row of In inputs (In % 4 == 0) into q; returns its scale.
#if defined(PAMOR_NN_INT_DOTS_AVX2)
template <std::size_t In> inline float quantise_row(const float* x, Quant* q) noexcept {
  static_assert(In % 4 == 0, "int8 panels take whole groups of 4 inputs");
  constexpr std::size_t kFull = In / 8 * 8;
  const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 inf = _mm256_set1_ps(__builtin_inff());
  __m256 amax = _mm256_setzero_ps(), bad = _mm256_setzero_ps();  // bad: lanes that saw an inf or NaN
  for (std::size_t i = 0; i < kFull; i += 8) {
    const __m256 a = _mm256_and_ps(_mm256_loadu_ps(x + i), abs_mask);
    bad = _mm256_or_ps(bad, _mm256_cmp_ps(a, inf, _CMP_NLT_UQ));
    amax = _mm256_max_ps(amax, a);
  }
  __m128 m4 = _mm_max_ps(_mm256_castps256_ps128(amax), _mm256_extractf128_ps(amax, 1));
  __m128 bad4 = _mm_or_ps(_mm256_castps256_ps128(bad), _mm256_extractf128_ps(bad, 1));
  if constexpr (In % 8 != 0) {
    const __m128 a = _mm_and_ps(_mm_loadu_ps(x + kFull), _mm256_castps256_ps128(abs_mask));
    bad4 = _mm_or_ps(bad4, _mm_cmp_ps(a, _mm256_castps256_ps128(inf), _CMP_NLT_UQ));
    m4 = _mm_max_ps(m4, a);
  }
  m4 = _mm_max_ps(m4, _mm_movehl_ps(m4, m4));
  const float m = _mm_cvtss_f32(_mm_max_ss(m4, _mm_shuffle_ps(m4, m4, 1)));
  const bool any_bad = _mm_movemask_ps(bad4) != 0;
  if (any_bad || m == 0.0f) {
    std::memset(q, kQuantOffset, In);  // q = 0
    return any_bad ? __builtin_nanf("") : 0.0f;
  }
  const __m256 inv = _mm256_set1_ps(127.0f / m);
  const __m256i offset = _mm256_set1_epi32(kQuantOffset);
  for (std::size_t i = 0; i < kFull; i += 8) {
    // Rounded to nearest even whatever MXCSR says; |x * inv| <= 127 (+ rounding), so q + 128 is
    // 1..255 (vpdpbusd) and q is -127..127 (vpmaddubsw): packing saturates nothing.
    const __m256 v = _mm256_round_ps(_mm256_mul_ps(_mm256_loadu_ps(x + i), inv), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    const __m256i n = _mm256_add_epi32(_mm256_cvtps_epi32(v), offset);
    if constexpr (kQuantOffset != 0) {
      const __m128i w = _mm_packus_epi32(_mm256_castsi256_si128(n), _mm256_extracti128_si256(n, 1));
      _mm_storel_epi64(reinterpret_cast<__m128i*>(q + i), _mm_packus_epi16(w, w));
    } else {
      const __m128i w = _mm_packs_epi32(_mm256_castsi256_si128(n), _mm256_extracti128_si256(n, 1));
      _mm_storel_epi64(reinterpret_cast<__m128i*>(q + i), _mm_packs_epi16(w, w));
    }
  }
  if constexpr (In % 8 != 0) {
    const float* t = x + kFull;
    const float v[4] = {t[0] * (127.0f / m), t[1] * (127.0f / m), t[2] * (127.0f / m), t[3] * (127.0f / m)};
    quantise_quad(v, q + kFull);
  }
  return m / 127.0f;
}
#else
template <std::size_t In> inline float quantise_row(const float* x, Quant* q) noexcept {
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
    const float v[4] = {x[i] * inv, x[i + 1] * inv, x[i + 2] * inv, x[i + 3] * inv};
    quantise_quad(v, q + i);
  }
  return m / 127.0f;
}
#endif

/// A weight vector as the dot product takes it: as loaded, and for vpmaddubsw its magnitudes too
/// (once per load, for every row of the block).
struct Weights {
  Acc w;
#if defined(PAMOR_NN_MADDUBS)
  Acc magnitude;
  explicit Weights(const Acc& v) noexcept : w(v), magnitude(_mm256_abs_epi8(v)) {}
#else
  explicit Weights(const Acc& v) noexcept : w(v) {}
#endif
};

/// acc + the products of a weight vector (each lane one output's 4 weights) with one row's 4
/// quantised inputs (quad), added a lane.
inline Acc dot4(Acc acc, const Weights& w, std::int32_t quad) noexcept {
#if defined(PAMOR_NN_SDOT_NEON)
  return vdotq_s32(acc, vreinterpretq_s8_s32(w.w), vreinterpretq_s8_s32(vdupq_n_s32(quad)));
#elif defined(PAMOR_NN_AVXVNNI)
  return _mm256_dpbusd_avx_epi32(acc, _mm256_set1_epi32(quad), w.w);
#else
  const __m256i signed_q = _mm256_sign_epi8(_mm256_set1_epi32(quad), w.w);  // q * sign(w): |.| <= 127
  const __m256i pairs = _mm256_maddubs_epi16(w.magnitude, signed_q);         // |.| <= 32512: exact
  return _mm256_add_epi32(acc, _mm256_madd_epi16(pairs, _mm256_set1_epi16(1)));
#endif
}

/// acc[h][r] = the 2 x kLanes outputs of one panel against R quantised rows (In bytes apart).
template <std::size_t R, std::size_t In>
PAMOR_NN_NOINLINE void panel_dots(const unsigned char* panel, const Quant* q, Acc (&acc)[2][R]) noexcept {
  Acc a0[R], a1[R];
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) a0[r] = a1[r] = Acc(0);
  constexpr std::size_t kGroupsPerLine = kGroupBytes >= 64 ? 1 : 64 / kGroupBytes;
  for (std::size_t g = 0; g < In / 4; ++g) {
    const unsigned char* w = panel + g * kGroupBytes;
    if constexpr (kGroupsPerLine == 1) {
      for (std::size_t b = 0; b < kGroupBytes; b += 64) prefetch(w + b + kPrefetchBytes);
    } else if (g % kGroupsPerLine == 0) {
      prefetch(w + kPrefetchBytes);
    }
    const Weights w0(Acc::load_unaligned(reinterpret_cast<const std::int32_t*>(w)));
    const Weights w1(Acc::load_unaligned(reinterpret_cast<const std::int32_t*>(w) + kLanes));
    PAMOR_NN_UNROLL
    for (std::size_t r = 0; r < R; ++r) {
      std::int32_t quad;
      std::memcpy(&quad, q + r * In + 4 * g, sizeof quad);
      a0[r] = dot4(a0[r], w0, quad);
      a1[r] = dot4(a1[r], w1, quad);
    }
  }
  PAMOR_NN_UNROLL
  for (std::size_t r = 0; r < R; ++r) {
    acc[0][r] = a0[r];
    acc[1][r] = a1[r];
  }
}

#if defined(PAMOR_NN_AVXVNNI)
/// sums[h] = 128 * the sum of each output's weights in one panel (what vpdpbusd's q + 128 adds).
/// A pass of its own rather than two more accumulators in panel_dots: those would take the 16th
/// register, and GCC then spills every accumulator on every group. It also brings the panel into
/// cache for the row blocks that follow.
template <std::size_t In> PAMOR_NN_NOINLINE void panel_sums(const unsigned char* panel, Acc (&sums)[2]) noexcept {
  Acc s0(0), s1(0);
  for (std::size_t g = 0; g < In / 4; ++g) {
    const unsigned char* w = panel + g * kGroupBytes;
    prefetch(w + kPrefetchBytes);
    s0 = dot4(s0, Weights(Acc::load_unaligned(reinterpret_cast<const std::int32_t*>(w))), std::int32_t(0x80808080u));
    s1 = dot4(s1, Weights(Acc::load_unaligned(reinterpret_cast<const std::int32_t*>(w) + kLanes)), std::int32_t(0x80808080u));
  }
  sums[0] = s0;
  sums[1] = s1;
}
#endif

/// y (Rows x Out) for int8 weights in panels, the inputs quantised per row (above).
template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_i8(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  constexpr std::size_t kPanelBytes = In / 4 * kGroupBytes;
  constexpr std::size_t GR = kGroupRows<In> < Rows ? kGroupRows<In> : Rows;
  const auto* w = static_cast<const unsigned char*>(lw.weight);
  auto group = [&](auto group_rows, std::size_t g0) {
    constexpr std::size_t N = decltype(group_rows)::value;
    alignas(64) Quant q[N * In];
    float scale[N];
    for (std::size_t r = 0; r < N; ++r) scale[r] = quantise_row<In>(x + (g0 + r) * In, q + r * In);
    float* yg = y + g0 * Out;
    auto rows = [&](std::size_t begin, std::size_t end) noexcept {
      for (std::size_t p = begin / kPanelOutputs; p < end / kPanelOutputs; ++p) {
        Acc sums[2] = {Acc(0), Acc(0)};
#if defined(PAMOR_NN_AVXVNNI)
        panel_sums<In>(w + p * kPanelBytes, sums);  // what vpdpbusd's q + 128 adds
#endif
        simd::for_row_blocks_of<N, kRowBlock>([&](auto block_rows, std::size_t r0) {
          constexpr std::size_t R = decltype(block_rows)::value;
          Acc acc[2][R];
          panel_dots<R, In>(w + p * kPanelBytes, q + r0 * In, acc);
          for (std::size_t h = 0; h < 2; ++h) {
            const std::size_t o = p * kPanelOutputs + h * kLanes;
            const Batch b = lw.bias ? Batch::load_unaligned(lw.bias + o) : Batch(0.0f);
            const Batch rs = Batch::load_unaligned(lw.row_scale + o);
            for (std::size_t r = 0; r < R; ++r)
              xsimd::fma(xsimd::batch_cast<float>(acc[h][r] - sums[h]), rs * Batch(scale[r0 + r]), b)
                  .store_unaligned(yg + (r0 + r) * Out + o);
          }
        });
      }
    };
    simd::run_output_rows<In * Out, Out, kPanelOutputs>(rows, pool);
  };
  for (std::size_t g = 0; g < Rows / GR; ++g) group(std::integral_constant<std::size_t, GR>{}, g * GR);
  if constexpr (Rows % GR > 0) group(std::integral_constant<std::size_t, Rows % GR>{}, Rows / GR * GR);
}

}  // namespace idot
#endif  // PAMOR_NN_INT_DOTS

template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_panels(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  static_assert(Out % kPanelOutputs == 0, "panels need whole panels of outputs");
  switch (lw.format) {
    case WeightFormat::f32: return panels_of<PanelF32, Rows, In, Out>(lw, x, y, pool);
    case WeightFormat::bf16:
      if constexpr (In % 2 == 0) return panels_of<PanelBf16, Rows, In, Out>(lw, x, y, pool);
      break;
    case WeightFormat::i8:
#if defined(PAMOR_NN_INT_DOTS)
      if constexpr (In % 4 == 0) return idot::linear_i8<Rows, In, Out>(lw, x, y, pool);
#else
      if constexpr (In % 4 == 0) return panels_of<PanelI8, Rows, In, Out>(lw, x, y, pool);
#endif
      break;
  }
}

}  // namespace pamor::nn::vpanel
PAMOR_SIMD_END
#endif  // PAMOR_NN_PANELS_VECTOR
