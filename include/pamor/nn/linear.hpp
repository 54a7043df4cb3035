// torch.nn.Linear: y = x * W^T + b, W in torch's layout [out, in].
//
//   Linear<In, Out> layer(weights);            // weights: views into a loaded file, checked here
//   layer(x, y);                                // FixedMatrix<Rows, In> -> FixedMatrix<Rows, Out>
//   layer.forward<Rows>(x_ptr, y_ptr);          // the same on raw rows (e.g. some rows of a matrix)
//   Linear<In, Out> par(weights, "name", &pool); // big enough ones split over a ThreadPool's threads
//
// Weights may be fp32, bf16 or int8 with a per-row scale (linear_kernel.hpp), in rows or in the
// panels this build's kernel takes (detail/linear_panels.hpp); the run-time path is noexcept and
// allocation-free. A default-constructed Linear (for arrays of layers) is unbound:
// assign a bound one before calling it.
#pragma once

#include <cstddef>
#include <string>

#include "pamor/nn/detail/linear_kernel.hpp"
#include "pamor/nn/matrix.hpp"
#include "pamor/util/error.hpp"

namespace pamor::nn {

template <std::size_t In, std::size_t Out> class Linear {
 public:
  static constexpr std::size_t kIn = In;
  static constexpr std::size_t kOut = Out;

  Linear() = default;
  /// Throws pamor::Error when a pointer the format needs is missing (`what` names the layer).
  /// `pool` (optional, must outlive the layer) lends its threads to every call.
  explicit Linear(const LinearWeights& w, const std::string& what = "linear", ThreadPool* pool = nullptr) : w_(w), pool_(pool) {
    if (!w.weight) throw Error(what + ": no weight matrix");
    if (w.format == WeightFormat::i8 && !w.row_scale) throw Error(what + ": int8 weights need a per-row scale");
    // Panels packed by a part of the program compiled for another kernel (other -m flags) would be
    // read as rows here: refuse them at bind time instead.
    constexpr std::size_t width = kPanelOutputs > 0 ? kPanelOutputs : 1;
    if (w.layout != WeightLayout::rows && (w.layout != kPanelLayout || Out % width != 0 || !panel_kernel_for(w.format)))
      throw Error(what + ": weights in " + weight_layout_name(w.layout) + ", but this build's kernels take " +
                  weight_format_name(w.format) + " weights of this shape in " +
                  (panels_available(w.format, In, Out) ? weight_layout_name(kPanelLayout) : "rows") + " only");
  }

  const LinearWeights& weights() const noexcept { return w_; }
  bool bound() const noexcept { return w_.weight != nullptr; }
  ThreadPool* pool() const noexcept { return pool_; }

  template <std::size_t Rows> void forward(const float* x, float* y) const noexcept {
    linear_forward<Rows, In, Out>(w_, x, y, pool_);
  }
  template <std::size_t Rows> void operator()(const FixedMatrix<Rows, In>& x, FixedMatrix<Rows, Out>& y) const noexcept {
    forward<Rows>(x.data(), y.data());
  }

 private:
  LinearWeights w_{};
  ThreadPool* pool_ = nullptr;
};

}  // namespace pamor::nn
