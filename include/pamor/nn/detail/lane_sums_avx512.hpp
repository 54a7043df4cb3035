// Horizontal sums of many AVX-512 accumulators at once (a transpose-and-add tree).
//
//   __m512 acc[N]; float out[N];
//   avx512::lane_sums<avx512::F32Lanes>(acc, out);   // out[k] = the sum of the 16 lanes of acc[k]
//
// Summing one 16-lane accumulator on its own takes 4 shuffle + add steps that each use a whole
// register for one result; the Linear kernels end every weight-row block with 10-20 of them, which
// at 512 inputs costs about as much as the int8 dot products themselves. Here pairs of accumulators
// share every step: 16 sums cost 15 adds and 30 shuffles instead of 64 + 64. The order of the
// additions is fixed (the same for every call), so results are deterministic; for fp32 it is not
// the order of a sequential loop, which is no more exact.
//
// Only compiled where AVX-512F is (PAMOR_NN_AVX512); callers keep a portable path.
#pragma once

#include <cstddef>
#include <cstdint>

#include "pamor/nn/simd.hpp"

#if defined(__AVX512F__)
#define PAMOR_NN_AVX512 1
#include <immintrin.h>

PAMOR_SIMD_BEGIN
namespace pamor::nn::avx512 {

/// The vector operations the tree needs, for fp32 and int32 lanes.
struct F32Lanes {
  using V = __m512;
  using Scalar = float;
  static V zero() noexcept { return _mm512_setzero_ps(); }
  static V add(V a, V b) noexcept { return _mm512_add_ps(a, b); }
  template <int Imm> static V shuffle128(V a, V b) noexcept { return _mm512_shuffle_f32x4(a, b, Imm); }
  static V unpacklo32(V a, V b) noexcept { return _mm512_unpacklo_ps(a, b); }
  static V unpackhi32(V a, V b) noexcept { return _mm512_unpackhi_ps(a, b); }
  static void store(Scalar* p, V v) noexcept { _mm512_storeu_ps(p, v); }
};

struct I32Lanes {
  using V = __m512i;
  using Scalar = std::int32_t;
  static V zero() noexcept { return _mm512_setzero_si512(); }
  static V add(V a, V b) noexcept { return _mm512_add_epi32(a, b); }
  template <int Imm> static V shuffle128(V a, V b) noexcept { return _mm512_shuffle_i32x4(a, b, Imm); }
  static V unpacklo32(V a, V b) noexcept { return _mm512_unpacklo_epi32(a, b); }
  static V unpackhi32(V a, V b) noexcept { return _mm512_unpackhi_epi32(a, b); }
  static void store(Scalar* p, V v) noexcept { _mm512_storeu_si512(p, v); }
};

/// One level of the tree: out[k] combines in[2k] and in[2k + 1] (a missing odd partner is zero).
template <class L, int Level, std::size_t N>
inline void lane_sums_level(const typename L::V* in, typename L::V* out) noexcept {
  for (std::size_t k = 0; k < (N + 1) / 2; ++k) {
    const typename L::V a = in[2 * k];
    const typename L::V b = 2 * k + 1 < N ? in[2 * k + 1] : L::zero();
    if constexpr (Level == 0) {
      // 128-bit blocks [a0 a1 b0 b1] + [a2 a3 b2 b3]: 8 partial sums of a, then 8 of b.
      out[k] = L::add(L::template shuffle128<0x44>(a, b), L::template shuffle128<0xEE>(a, b));
    } else if constexpr (Level == 1) {
      // [a0 a2 b0 b2] + [a1 a3 b1 b3]: each 128-bit block now holds 4 partial sums of one source.
      out[k] = L::add(L::template shuffle128<0x88>(a, b), L::template shuffle128<0xDD>(a, b));
    } else {
      // Inside every 128-bit block, interleave and add: 2 partial sums per source, then 1.
      out[k] = L::add(L::unpacklo32(a, b), L::unpackhi32(a, b));
    }
  }
}

/// out[k] = the sum of acc[k]'s lanes for k < N (N <= 16), in a fixed order.
template <class L, std::size_t N>
inline void lane_sums16(const typename L::V* acc, typename L::Scalar* out) noexcept {
  static_assert(N >= 1 && N <= 16, "one tree sums at most 16 accumulators");
  constexpr std::size_t N1 = (N + 1) / 2, N2 = (N1 + 1) / 2, N3 = (N2 + 1) / 2;
  typename L::V l1[N1], l2[N2], l3[N3], l4[1];
  lane_sums_level<L, 0, N>(acc, l1);
  lane_sums_level<L, 1, N1>(l1, l2);
  lane_sums_level<L, 2, N2>(l2, l3);
  lane_sums_level<L, 3, N3>(l3, l4);
  // Element e of 128-bit block b of the result is the sum of source b + {0, 8, 4, 12}[e].
  alignas(64) typename L::Scalar lanes[16];
  L::store(lanes, l4[0]);
  constexpr std::size_t kElement[4] = {0, 2, 1, 3};  // source group (k / 4) -> element in the block
  for (std::size_t k = 0; k < N; ++k) out[k] = lanes[4 * (k % 4) + kElement[k / 4]];
}

/// out[k] = the sum of acc[k]'s lanes for every k < N: trees of 16, then one for the rest.
template <class L, std::size_t N>
inline void lane_sums(const typename L::V (&acc)[N], typename L::Scalar* out) noexcept {
  constexpr std::size_t kTrees = N / 16, kRest = N % 16;
  for (std::size_t t = 0; t < kTrees; ++t) lane_sums16<L, 16>(acc + 16 * t, out + 16 * t);
  if constexpr (kRest > 0) lane_sums16<L, kRest>(acc + 16 * kTrees, out + 16 * kTrees);
}

}  // namespace pamor::nn::avx512
PAMOR_SIMD_END

#endif  // __AVX512F__
