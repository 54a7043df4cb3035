// Shared by the tests in tests/nn: loading the golden files written by make_golden.py (PyTorch's
// outputs); the comparison itself is tests/support/compare.hpp.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <string>

#include "../support/compare.hpp"
#include "pamor/io/safetensors.hpp"

namespace golden {

inline pamor::io::SafeTensors open(const std::string& name) {
  return pamor::io::SafeTensors::load(std::string(PAMOR_NN_GOLDEN_DIR) + "/" + name);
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
