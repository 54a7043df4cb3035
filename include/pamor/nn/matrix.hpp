// Storage for the network's activations and views over borrowed float data.
//
//   FixedMatrix<Rows, Cols>  row-major floats in a 64-byte-aligned std::array: sized at compile time,
//                            so a model's activations never touch the heap. Rows are tokens (batch
//                            entries stacked one after another), columns are channels.
//   ConstMatrixView          rows x cols floats that live elsewhere (a loaded weights file).
//
// Weight matrices are never FixedMatrix members: at paper size they are megabytes, Eigen refuses
// fixed-size objects over 128 KiB and a model must not copy what the file already holds.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace pamor::nn {

/// Alignment of every activation buffer: one cache line, a whole AVX-512 register.
inline constexpr std::size_t kActivationAlignment = 64;

template <std::size_t Rows, std::size_t Cols> struct FixedMatrix {
  static_assert(Rows > 0 && Cols > 0, "FixedMatrix needs at least one row and one column");
  static constexpr std::size_t kRows = Rows;
  static constexpr std::size_t kCols = Cols;
  static constexpr std::size_t kSize = Rows * Cols;

  alignas(kActivationAlignment) std::array<float, kSize> values{};

  float* data() noexcept { return values.data(); }
  const float* data() const noexcept { return values.data(); }
  float* row(std::size_t r) noexcept { return values.data() + r * Cols; }
  const float* row(std::size_t r) const noexcept { return values.data() + r * Cols; }
  float& operator()(std::size_t r, std::size_t c) noexcept { return values[r * Cols + c]; }
  float operator()(std::size_t r, std::size_t c) const noexcept { return values[r * Cols + c]; }

  /// An Eigen view for tools and tests (dynamic-size map: no size limit, no allocation).
  using EigenMap = Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
  using ConstEigenMap = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
  EigenMap eigen() noexcept { return EigenMap(data(), Eigen::Index(Rows), Eigen::Index(Cols)); }
  ConstEigenMap eigen() const noexcept { return ConstEigenMap(data(), Eigen::Index(Rows), Eigen::Index(Cols)); }
};

/// rows x cols row-major floats owned by someone else (typically a loaded weights file).
struct ConstMatrixView {
  const float* data = nullptr;
  std::size_t rows = 0;
  std::size_t cols = 0;

  const float* row(std::size_t r) const noexcept { return data + r * cols; }
  float operator()(std::size_t r, std::size_t c) const noexcept { return data[r * cols + c]; }
};

}  // namespace pamor::nn
