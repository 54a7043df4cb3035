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
// order of the additions; bf16 and int8 inputs are not rounded): a 32-bit lane of a weight vector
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

template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_panels(const LinearWeights& lw, const float* x, float* y, ThreadPool* pool) noexcept {
  static_assert(Out % kPanelOutputs == 0, "panels need whole panels of outputs");
  switch (lw.format) {
    case WeightFormat::f32: return panels_of<PanelF32, Rows, In, Out>(lw, x, y, pool);
    case WeightFormat::bf16:
      if constexpr (In % 2 == 0) return panels_of<PanelBf16, Rows, In, Out>(lw, x, y, pool);
      break;
    case WeightFormat::i8:
      if constexpr (In % 4 == 0) return panels_of<PanelI8, Rows, In, Out>(lw, x, y, pool);
      break;
  }
}

}  // namespace pamor::nn::vpanel
PAMOR_SIMD_END
#endif  // PAMOR_NN_PANELS_VECTOR
