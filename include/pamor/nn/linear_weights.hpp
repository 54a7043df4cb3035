// A Linear layer's parameters as the kernels see them: views into loaded memory, in one of three
// storage formats (linear_kernel.hpp explains how each is multiplied).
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

/// A Linear layer's parameters as views into loaded memory (nothing is owned or copied).
struct LinearWeights {
  WeightFormat format = WeightFormat::f32;
  const void* weight = nullptr;       ///< [out, in] row-major: float, uint16_t (bf16 bits) or int8_t
  const float* row_scale = nullptr;   ///< [out], i8 only
  const float* bias = nullptr;        ///< [out], or nullptr for no bias
};

}  // namespace pamor::nn
