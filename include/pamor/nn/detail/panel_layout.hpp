// The panel layout of a Linear's weights, independent of any instruction set: how an [out, in]
// matrix is rearranged (once, at load time) so that a panel kernel streams it front to back.
//
//   panel_group(format)                                   inputs per group: 1 fp32, 2 bf16, 4 int8
//   pack_panels_of(format, in, out, width, offset_i8, bytes)   [out, in] rows -> panels, in place
//
// A panel holds `width` consecutive outputs; inside it, groups of G consecutive inputs, each group
// `width` outputs x G elements, output-major:
//
//   packed[((p * (In / G) + g) * width + j) * G + k] = W[width p + j][G g + k]
//
// so one vector load is (vector bytes / G / element size) outputs' G inputs, the operand of a
// multiply against one input group broadcast to every lane. The width is the kernel's: 32 for the
// AVX-512 kernels (two 16-lane vectors), two vectors of xsimd's lanes for the others (16 on AVX2,
// 8 on NEON). The AVX-512 int8 kernel multiplies unsigned by signed bytes, so it stores w + 128
// (offset_i8); the others keep the signed weights.
#pragma once

#include <cstddef>
#include <cstring>
#include <vector>

#include "pamor/nn/linear_weights.hpp"

namespace pamor::nn {

inline constexpr std::size_t panel_group(WeightFormat f) noexcept {
  return f == WeightFormat::f32 ? 1 : f == WeightFormat::bf16 ? 2 : 4;
}
inline constexpr std::size_t weight_element_bytes(WeightFormat f) noexcept {
  return f == WeightFormat::f32 ? 4 : f == WeightFormat::bf16 ? 2 : 1;
}

/// The layout value of panels `width` outputs wide (rows for a width no kernel uses).
inline constexpr WeightLayout panel_layout_of(std::size_t width) noexcept {
  return width == 32 ? WeightLayout::panels32 : width == 16 ? WeightLayout::panels16 : width == 8 ? WeightLayout::panels8 : WeightLayout::rows;
}

/// Rearranges an [out, in] matrix of format f into panels of `width` outputs, in place
/// (out % width == 0, in % panel_group(f) == 0). Load time only: it allocates a copy of the matrix.
inline void pack_panels_of(WeightFormat f, std::size_t in, std::size_t out, std::size_t width, bool offset_i8, unsigned char* bytes) {
  const std::size_t g = panel_group(f), elem = weight_element_bytes(f);
  const std::vector<unsigned char> rows(bytes, bytes + in * out * elem);
  const std::size_t groups = in / g;
  for (std::size_t p = 0; p < out / width; ++p)
    for (std::size_t q = 0; q < groups; ++q)
      for (std::size_t j = 0; j < width; ++j) {
        unsigned char* dst = bytes + ((p * groups + q) * width + j) * g * elem;
        std::memcpy(dst, rows.data() + ((p * width + j) * in + q * g) * elem, g * elem);
        if (f == WeightFormat::i8 && offset_i8)
          for (std::size_t k = 0; k < g; ++k) dst[k] = static_cast<unsigned char>(dst[k] ^ 0x80u);  // w + 128
      }
}

}  // namespace pamor::nn
