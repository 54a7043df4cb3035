// torch.nn.Linear: y = x * W^T + b, W in torch's layout [out, in].
//
//   Linear<In, Out> layer(weights);            // weights: views into a loaded file, checked here
//   layer(x, y);                                // FixedMatrix<Rows, In> -> FixedMatrix<Rows, Out>
//   layer.forward<Rows>(x_ptr, y_ptr);          // the same on raw rows (e.g. some rows of a matrix)
//
// Weights may be fp32, bf16 or int8 with a per-row scale (linear_kernel.hpp); the run-time path
// is noexcept and allocation-free. A default-constructed Linear (for arrays of layers) is unbound:
// assign a bound one before calling it.
#pragma once

#include <cstddef>
#include <string>

#include "pamor/nn/linear_kernel.hpp"
#include "pamor/nn/matrix.hpp"
#include "pamor/util/error.hpp"

namespace pamor::nn {

template <std::size_t In, std::size_t Out> class Linear {
 public:
  static constexpr std::size_t kIn = In;
  static constexpr std::size_t kOut = Out;

  Linear() = default;
  /// Throws pamor::Error when a pointer the format needs is missing (`what` names the layer).
  explicit Linear(const LinearWeights& w, const std::string& what = "linear") : w_(w) {
    if (!w.weight) throw Error(what + ": no weight matrix");
    if (w.format == WeightFormat::i8 && !w.row_scale) throw Error(what + ": int8 weights need a per-row scale");
  }

  const LinearWeights& weights() const noexcept { return w_; }
  bool bound() const noexcept { return w_.weight != nullptr; }

  template <std::size_t Rows> void forward(const float* x, float* y) const noexcept {
    linear_forward<Rows, In, Out>(w_, x, y);
  }
  template <std::size_t Rows> void operator()(const FixedMatrix<Rows, In>& x, FixedMatrix<Rows, Out>& y) const noexcept {
    forward<Rows>(x.data(), y.data());
  }

 private:
  LinearWeights w_{};
};

}  // namespace pamor::nn
