// Which panel kernel this build has, and the questions the loader and linear_forward ask of it.
//
//   kPanelOutputs / kPanelLayout            the panel width this build packs for (0 / rows: none)
//   panel_kernel_for(format)                whether a panel kernel multiplies this format here
//   panel_quantises_inputs(format)          whether it rounds / quantises the inputs to do so
//   panels_available(format, in, out)       whether an In x Out matrix is rearranged into panels
//   pack_panels(format, in, out, bytes)     [out, in] rows -> this build's panels, in place
//   linear_panels<Rows, In, Out>(w, x, y, pool)   the product on weights in this build's panels
//
// The choice is made at compile time, from the target flags (cmake/PamorSimd.cmake):
//   AVX-512F + BW      panels of 32 (linear_panels_avx512.hpp): fp32; bf16 on vdpbf16ps with
//                      AVX512-BF16 (rounding the inputs), widened to fp32 otherwise; int8 on
//                      vpdpbusd with AVX512-VNNI, on vpmaddubsw otherwise (both quantising the
//                      inputs, with the same results)
//   AVX2 + FMA         panels of 16 (linear_panels_vector.hpp): fp32 and bf16 in fp32; int8 on
//                      vpdpbusd with AVX-VNNI, on vpmaddubsw otherwise (both quantising the
//                      inputs, as AVX512-VNNI, with the same results)
//   aarch64 NEON       panels of 8 (linear_panels_vector.hpp): fp32 and bf16 in fp32; int8 with
//                      sdot where the target has the dot-product instructions (quantising the
//                      inputs, as AVX512-VNNI), otherwise in fp32
//   otherwise (SSE2)   none: the row kernels of linear_kernel.hpp
// A matrix whose shape the panels do not fit (Out not a multiple of the width, In not of the
// format's group) stays in rows on every build.
#pragma once

#include <cstddef>

#include "pamor/nn/detail/linear_panels_avx512.hpp"
#include "pamor/nn/detail/linear_panels_vector.hpp"
#include "pamor/nn/detail/panel_layout.hpp"
#include "pamor/nn/linear_weights.hpp"
#include "pamor/nn/thread_pool.hpp"

namespace pamor::nn {

#if defined(PAMOR_NN_PANELS512)
inline constexpr std::size_t kPanelOutputs = avx512::kPanelOutputs;
#elif defined(PAMOR_NN_PANELS_VECTOR)
inline constexpr std::size_t kPanelOutputs = vpanel::kPanelOutputs;
#else
inline constexpr std::size_t kPanelOutputs = 0;
#endif
/// The layout the loader gives the matrices it rearranges on this build.
inline constexpr WeightLayout kPanelLayout = panel_layout_of(kPanelOutputs);

/// Whether this build has a panel kernel for format f.
inline constexpr bool panel_kernel_for(WeightFormat f) noexcept {
#if defined(PAMOR_NN_PANELS512) || defined(PAMOR_NN_PANELS_VECTOR)
  (void)f;
  return true;
#else
  (void)f;
  return false;
#endif
}

/// Whether this build's panel kernel for format f rounds or quantises the inputs too (bf16 on
/// AVX512-BF16; int8 on AVX-512, on AVX2 and on NEON sdot) rather than multiplying them as they
/// are, in fp32.
inline constexpr bool panel_quantises_inputs(WeightFormat f) noexcept {
#if defined(PAMOR_NN_PANELS512) && defined(PAMOR_NN_BF16DOT512)
  return f != WeightFormat::f32;
#elif defined(PAMOR_NN_PANELS512)
  return f == WeightFormat::i8;  // vpdpbusd or vpmaddubsw; bf16 widened to fp32
#elif defined(PAMOR_NN_INT_DOTS)
  return f == WeightFormat::i8;  // NEON sdot, AVX2 (vpdpbusd or vpmaddubsw)
#else
  (void)f;
  return false;
#endif
}

/// Whether an In x Out matrix of format f is rearranged into panels on this build.
inline constexpr bool panels_available(WeightFormat f, std::size_t in, std::size_t out) noexcept {
  constexpr std::size_t width = kPanelOutputs > 0 ? kPanelOutputs : 1;  // never 0 in a modulo
  return panel_kernel_for(f) && out % width == 0 && in % panel_group(f) == 0;
}

/// Rearranges an [out, in] matrix of format f into this build's panels, in place (needs
/// panels_available). Load time only: it allocates a copy of the matrix.
inline void pack_panels(WeightFormat f, std::size_t in, std::size_t out, unsigned char* bytes) {
#if defined(PAMOR_NN_PANELS512)
  pack_panels_of(f, in, out, kPanelOutputs, /*offset_i8=*/true, bytes);  // vpdpbusd's unsigned operand
#else
  pack_panels_of(f, in, out, kPanelOutputs, /*offset_i8=*/false, bytes);
#endif
}

/// Which Linear kernel this translation unit was compiled with, in a few words (what `pamor bench`
/// and `pamor info` print): the panels and their ISA, or the row kernels' xsimd arch.
inline const char* linear_kernel_name() noexcept {
#if defined(PAMOR_NN_PANELS512) && defined(PAMOR_NN_VNNI512) && defined(PAMOR_NN_BF16DOT512)
  return "panels32 avx512 (fp32 fma, bf16 vdpbf16ps, int8 vpdpbusd)";
#elif defined(PAMOR_NN_PANELS512) && defined(PAMOR_NN_VNNI512)
  return "panels32 avx512 (fp32 fma, bf16 widened to fp32, int8 vpdpbusd)";
#elif defined(PAMOR_NN_PANELS512) && defined(PAMOR_NN_BF16DOT512)
  return "panels32 avx512 (fp32 fma, bf16 vdpbf16ps, int8 vpmaddubsw)";
#elif defined(PAMOR_NN_PANELS512)
  return "panels32 avx512 (fp32 fma, bf16 widened to fp32, int8 vpmaddubsw)";
#elif defined(PAMOR_NN_PANELS_VECTOR) && defined(PAMOR_NN_SDOT_NEON)
  return "panels8 neon (fp32 fma, bf16 widened to fp32, int8 sdot)";
#elif defined(PAMOR_NN_PANELS_VECTOR) && XSIMD_WITH_NEON64
  return "panels8 neon (every format widened to fp32)";
#elif defined(PAMOR_NN_PANELS_VECTOR) && defined(PAMOR_NN_AVXVNNI)
  return "panels16 avx2+fma (fp32 fma, bf16 widened to fp32, int8 avx-vnni vpdpbusd)";
#elif defined(PAMOR_NN_PANELS_VECTOR)
  return "panels16 avx2+fma (fp32 fma, bf16 widened to fp32, int8 vpmaddubsw)";
#elif defined(PAMOR_NN_PORTABLE_ONLY)
  return "rows (portable only, by request)";
#else
  return "rows (no panel kernel for this target)";
#endif
}

/// y (Rows x Out) = x * W^T + bias for weights in this build's panels (w.layout == kPanelLayout).
template <std::size_t Rows, std::size_t In, std::size_t Out>
inline void linear_panels(const LinearWeights& w, const float* x, float* y, ThreadPool* pool) noexcept {
#if defined(PAMOR_NN_PANELS512)
  avx512::linear_panels<Rows, In, Out>(w, x, y, pool);
#elif defined(PAMOR_NN_PANELS_VECTOR)
  vpanel::linear_panels<Rows, In, Out>(w, x, y, pool);
#else
  (void)w, (void)x, (void)y, (void)pool;
#endif
}

}  // namespace pamor::nn
