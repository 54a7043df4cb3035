// Binding layers to tensors of a loaded safetensors file, by torch's state-dict names.
//
//   linear_weights<In, Out>(file, "decoder.out")              decoder.out.weight [Out, In], .bias [Out]
//   linear_weights<In, Out>(file, w_name, b_name)             explicit names (in_proj_weight / in_proj_bias)
//   layer_norm_weights<W>(file, "final_norm")                 final_norm.weight, final_norm.bias  [W]
//   attention_weights<W>(file, "layers.0.self_attn")          in_proj_weight/bias, out_proj.weight/bias
//   torch_encoder_layer_weights<W, FF>(file, "layers.0")      self_attn, norm1, norm2, linear1, linear2
//   clip_block_weights<W, FF>(file, "transformer.resblocks.0") attn, ln_1, ln_2, mlp.c_fc, mlp.c_proj
//
// A weight matrix may be stored as F32, BF16, or I8 with an F32 per-row scale named
// "<weight name>_scale" [Out] (W = scale[o] * q[o][i]); biases and norms are F32. Every shape is
// checked against the compile-time sizes, so a file of the wrong preset fails here with the
// tensor's name, never later. The views stay valid as long as the SafeTensors object lives.
// Where the target has a panel kernel (detail/linear_panels.hpp), a weight matrix of a shape
// they take is rearranged into panels in the file's buffer the first time a layer binds it; the
// file on disk is untouched, and the tensor's typed access (tensor<T>) is refused from then on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "pamor/io/safetensors.hpp"
#include "pamor/nn/attention.hpp"
#include "pamor/nn/layer_norm.hpp"
#include "pamor/nn/linear.hpp"
#include "pamor/nn/detail/linear_panels.hpp"
#include "pamor/nn/transformer_layer.hpp"

namespace pamor::nn {

/// Layout tag of Linear weights rearranged into this build's panels (io::SafeTensors::rearrange):
/// "LNP" and the panel width, so parts of a program built for different panels never share them.
inline constexpr std::uint32_t kPanelLayoutTag = 0x00504E4Cu | std::uint32_t(kPanelOutputs) << 24;

template <std::size_t In, std::size_t Out>
inline LinearWeights linear_weights(io::SafeTensors& f, const std::string& weight_name, const std::string& bias_name) {
  LinearWeights w;
  const io::TensorInfo& info = f.info(weight_name);
  switch (info.dtype) {
    case io::Dtype::F32: w.format = WeightFormat::f32; break;
    case io::Dtype::BF16: w.format = WeightFormat::bf16; break;
    case io::Dtype::I8: w.format = WeightFormat::i8; break;
    default:
      throw Error(f.source() + ": tensor '" + weight_name + "': dtype " + io::dtype_name(info.dtype) +
                  ", expected F32, BF16 or I8 for a weight matrix");
  }
  if (info.shape.size() != 2 || info.shape[0] != Out || info.shape[1] != In)
    throw Error(f.source() + ": tensor '" + weight_name + "': shape " + io::shape_string(info.shape) + ", expected " +
                io::shape_string({Out, In}));
  if (w.format == WeightFormat::i8) w.row_scale = f.tensor<float>(weight_name + "_scale", {Out});
  if (!bias_name.empty()) w.bias = f.tensor<float>(bias_name, {Out});
  if (panels_available(w.format, In, Out)) {
    // In place, once per file: a second layer built from the same file gets the panels as they are.
    const WeightFormat format = w.format;
    w.weight = f.rearrange(weight_name, kPanelLayoutTag,
                           [format](unsigned char* bytes, std::size_t) { pack_panels(format, In, Out, bytes); });
    w.layout = kPanelLayout;
  } else {
    w.weight = f.bytes(weight_name);
    if (info.layout != 0)
      throw Error(f.source() + ": tensor '" + weight_name + "' was rearranged for another kernel");
  }
  return w;
}

/// `<prefix>.weight` and `<prefix>.bias` (pass with_bias = false for bias=False layers).
template <std::size_t In, std::size_t Out>
inline LinearWeights linear_weights(io::SafeTensors& f, const std::string& prefix, bool with_bias = true) {
  return linear_weights<In, Out>(f, prefix + ".weight", with_bias ? prefix + ".bias" : std::string());
}

template <std::size_t Width>
inline LayerNormWeights layer_norm_weights(const io::SafeTensors& f, const std::string& prefix) {
  return {f.tensor<float>(prefix + ".weight", {Width}), f.tensor<float>(prefix + ".bias", {Width})};
}

template <std::size_t Width>
inline SelfAttentionWeights attention_weights(io::SafeTensors& f, const std::string& prefix) {
  return {linear_weights<Width, 3 * Width>(f, prefix + ".in_proj_weight", prefix + ".in_proj_bias"),
          linear_weights<Width, Width>(f, prefix + ".out_proj")};
}

template <std::size_t Width, std::size_t FF>
inline TransformerLayerWeights torch_encoder_layer_weights(io::SafeTensors& f, const std::string& prefix) {
  TransformerLayerWeights w;
  w.attention = attention_weights<Width>(f, prefix + ".self_attn");
  w.norm1 = layer_norm_weights<Width>(f, prefix + ".norm1");
  w.norm2 = layer_norm_weights<Width>(f, prefix + ".norm2");
  w.ff_in = linear_weights<Width, FF>(f, prefix + ".linear1");
  w.ff_out = linear_weights<FF, Width>(f, prefix + ".linear2");
  return w;
}

template <std::size_t Width, std::size_t FF>
inline TransformerLayerWeights clip_block_weights(io::SafeTensors& f, const std::string& prefix) {
  TransformerLayerWeights w;
  w.attention = attention_weights<Width>(f, prefix + ".attn");
  w.norm1 = layer_norm_weights<Width>(f, prefix + ".ln_1");
  w.norm2 = layer_norm_weights<Width>(f, prefix + ".ln_2");
  w.ff_in = linear_weights<Width, FF>(f, prefix + ".mlp.c_fc");
  w.ff_out = linear_weights<FF, Width>(f, prefix + ".mlp.c_proj");
  return w;
}

}  // namespace pamor::nn
