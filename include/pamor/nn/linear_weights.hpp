// A Linear layer's parameters as the kernels see them: views into loaded memory, in one of three
// storage formats (linear_kernel.hpp explains how each is multiplied) and one of two layouts:
// torch's rows, or the panels the loader rearranges them into where the target has panel kernels
// (detail/panel_layout.hpp; which kernel a build has: detail/linear_panels.hpp).
#pragma once

#include <cstdint>

namespace pamor::nn {

enum class WeightFormat : std::uint8_t { f32, bf16, i8 };

inline const char* weight_format_name(WeightFormat f) noexcept {
  switch (f) {
    case WeightFormat::f32: return "f32";
    case WeightFormat::bf16: return "bf16";
    case WeightFormat::i8: return "i8";
  }
  return "?";
}

/// How the weight matrix's elements are ordered in memory.
enum class WeightLayout : std::uint8_t {
  rows,      ///< torch's [out, in], row-major (as in the file)
  panels32,  ///< panels of 32 outputs (the AVX-512 kernels); int8 stored as unsigned w + 128
  panels16,  ///< panels of 16 outputs (the vector kernels on 8-lane ISAs: AVX2)
  panels8,   ///< panels of 8 outputs (the vector kernels on 4-lane ISAs: NEON)
};

inline const char* weight_layout_name(WeightLayout l) noexcept {
  switch (l) {
    case WeightLayout::rows: return "rows";
    case WeightLayout::panels32: return "panels32";
    case WeightLayout::panels16: return "panels16";
    case WeightLayout::panels8: return "panels8";
  }
  return "?";
}

/// A Linear layer's parameters as views into loaded memory (nothing is owned or copied).
struct LinearWeights {
  WeightFormat format = WeightFormat::f32;
  WeightLayout layout = WeightLayout::rows;
  const void* weight = nullptr;       ///< float, uint16_t (bf16 bits) or int8_t (uint8_t in panels)
  const float* row_scale = nullptr;   ///< [out], i8 only
  const float* bias = nullptr;        ///< [out], or nullptr for no bias
};

}  // namespace pamor::nn
