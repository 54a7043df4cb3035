// Shared by the tests in tests/nn: loading the golden files written by make_golden.py (PyTorch's
// outputs) and comparing against them.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "pamor/io/safetensors.hpp"

namespace golden {

inline pamor::io::SafeTensors open(const std::string& name) {
  return pamor::io::SafeTensors::load(std::string(PAMOR_NN_GOLDEN_DIR) + "/" + name);
}

/// max |got - want| / max |want|: relative to the output's scale, so near-zero entries do not
/// turn rounding noise into huge element-wise ratios.
inline double relative_error(const float* got, const float* want, std::size_t n) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    diff = std::max(diff, std::abs(double(got[i]) - double(want[i])));
    scale = std::max(scale, std::abs(double(want[i])));
  }
  return scale > 0.0 ? diff / scale : diff;
}

inline double relative_error(const float* got, const double* want, std::size_t n) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    diff = std::max(diff, std::abs(double(got[i]) - want[i]));
    scale = std::max(scale, std::abs(want[i]));
  }
  return scale > 0.0 ? diff / scale : diff;
}

/// Copies a tensor of exactly `n` floats into `out` (the test's activation buffer).
inline void copy_tensor(const pamor::io::SafeTensors& f, const std::string& name, float* out, std::size_t n) {
  const auto t = f.tensor<float>(name);
  ASSERT_EQ(t.numel, n) << name;
  std::copy(t.data, t.data + n, out);
}

inline const float* expect_floats(const pamor::io::SafeTensors& f, const std::string& name, std::size_t n) {
  const auto t = f.tensor<float>(name);
  EXPECT_EQ(t.numel, n) << name;
  return t.data;
}

inline constexpr double kTolerance = 1e-5;

}  // namespace golden
