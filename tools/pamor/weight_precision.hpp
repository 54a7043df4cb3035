// Storing Linear weight matrices in a narrower precision: bf16 (round to nearest even) or int8
// with one fp32 scale per output row (symmetric: W[o][i] = scale[o] * q[o][i], |q| <= 127). The
// core's kernel reads either directly and accumulates in fp32.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "pamor/io/safetensors_writer.hpp"
#include "pamor/util/error.hpp"

namespace pamor::cli {

enum class Precision { fp32, bf16, int8 };

inline Precision parse_precision(const std::string& s) {
  if (s == "fp32") return Precision::fp32;
  if (s == "bf16") return Precision::bf16;
  if (s == "int8") return Precision::int8;
  throw Error("unknown precision '" + s + "' (fp32, bf16 or int8)");
}
inline const char* precision_name(Precision p) { return p == Precision::fp32 ? "fp32" : p == Precision::bf16 ? "bf16" : "int8"; }

inline std::uint16_t float_to_bf16(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  if ((u & 0x7fffffffu) > 0x7f800000u) return std::uint16_t((u >> 16) | 0x40);  // keep NaN a NaN
  u += 0x7fffu + ((u >> 16) & 1u);                                               // round to nearest even
  return std::uint16_t(u >> 16);
}

/// Adds a [rows, cols] Linear weight named `name` in the given precision (int8 adds `<name>_scale`).
inline void add_weight_matrix(io::SafeTensorsWriter& w, const std::string& name, std::size_t rows, std::size_t cols,
                              const float* values, Precision p) {
  if (p == Precision::fp32) {
    w.add(name, io::Dtype::F32, {rows, cols}, values);
  } else if (p == Precision::bf16) {
    std::vector<std::uint16_t> b(rows * cols);
    for (std::size_t i = 0; i < b.size(); ++i) b[i] = float_to_bf16(values[i]);
    w.add(name, io::Dtype::BF16, {rows, cols}, b.data());
  } else {
    std::vector<std::int8_t> q(rows * cols);
    std::vector<float> scale(rows);
    for (std::size_t r = 0; r < rows; ++r) {
      float m = 0.0f;
      for (std::size_t c = 0; c < cols; ++c) m = std::max(m, std::abs(values[r * cols + c]));
      scale[r] = m > 0.0f ? m / 127.0f : 1.0f;
      for (std::size_t c = 0; c < cols; ++c)
        q[r * cols + c] = std::int8_t(std::lround(std::min(127.0f, std::max(-127.0f, values[r * cols + c] / scale[r]))));
    }
    w.add(name, io::Dtype::I8, {rows, cols}, q.data());
    w.add(name + "_scale", io::Dtype::F32, {rows}, scale.data());
  }
}

}  // namespace pamor::cli
