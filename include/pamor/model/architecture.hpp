// Compile-time architectures of the networks (docs/design.md §6) and the checks that a weights file was
// written for the architecture this build was compiled for.
//
//   MotionArch<Width, FF, Heads, PriorLayers, MvaeLayers>   MVAE + priors
//   TextArch<Width, Heads, Layers, Context>                 CLIP-architecture text encoder (FF = 4 Width)
//   Preset<MotionArch, TextArch>                            what a model folder holds
//
// Sizes are template parameters so every activation buffer is fixed at compile time; a file whose
// config disagrees is rejected at load time with both values in the message.
#pragma once

#include <cstddef>
#include <string>

#include "pamor/io/json.hpp"
#include "pamor/io/safetensors.hpp"
#include "pamor/util/error.hpp"

namespace pamor::model {

inline constexpr std::size_t kLatentDim = 128;
inline constexpr std::size_t kFeatures = 69;
inline constexpr std::size_t kHistoryFrames = 2;
inline constexpr std::size_t kFutureFrames = 8;
inline constexpr std::size_t kTextEmbedDim = 512;
inline constexpr std::size_t kVocabSize = 49408;
inline constexpr int kTrainSteps = 100;
inline constexpr std::size_t kSampleSteps = 10;

template <std::size_t Width, std::size_t FF, std::size_t Heads, std::size_t PriorLayers, std::size_t MvaeLayers>
struct MotionArch {
  static constexpr std::size_t kWidth = Width, kFF = FF, kHeads = Heads;
  static constexpr std::size_t kPriorLayers = PriorLayers, kMvaeLayers = MvaeLayers;
};

template <std::size_t Width, std::size_t Heads, std::size_t Layers, std::size_t Context = 77> struct TextArch {
  static constexpr std::size_t kWidth = Width, kHeads = Heads, kLayers = Layers, kContext = Context;
  static constexpr std::size_t kFF = 4 * Width;  // CLIP's MLP ratio
};

template <class Motion_, class Text_> struct Preset {
  using Motion = Motion_;
  using Text = Text_;
};

/// The shipped size, the paper's size (with the real CLIP ViT-B/32 text tower), and a test size.
using SmallPreset = Preset<MotionArch<256, 512, 4, 4, 5>, TextArch<256, 4, 2>>;
using PaperPreset = Preset<MotionArch<512, 1024, 4, 8, 9>, TextArch<512, 8, 12>>;
using TinyPreset = Preset<MotionArch<64, 128, 4, 2, 2>, TextArch<64, 4, 2>>;

/// Reads the `config` JSON of a component file and checks it against the compiled sizes.
class ConfigCheck {
 public:
  ConfigCheck(const io::SafeTensors& f, const char* component) : f_(f) {
    const std::string* format = f.find_metadata("format");
    if (!format || *format != "pamor")
      throw Error(f.source() + ": not a PAMoR weights file (metadata 'format' is not \"pamor\")");
    const std::string* version = f.find_metadata("format_version");
    if (!version || *version != "1")
      throw Error(f.source() + ": unsupported format_version " + (version ? *version : std::string("(missing)")) + ", this build reads 1");
    const std::string* comp = f.find_metadata("component");
    if (!comp || *comp != component)
      throw Error(f.source() + ": component is " + (comp ? "'" + *comp + "'" : std::string("missing")) + ", expected '" + component + "'");
    config_ = json::parse(f.metadata("config"), f.source() + " (metadata 'config')");
  }

  /// Requires config[key] == expected (an integer field).
  ConfigCheck& expect(const char* key, std::size_t expected) {
    const json::Value* v = config_.find(key);
    if (!v || !v->is_number()) throw Error(f_.source() + ": config has no number '" + key + "'");
    if (v->as_number() != double(expected))
      throw Error(f_.source() + ": config " + key + " = " + json::number(v->as_number()) + ", but this build expects " +
                  std::to_string(expected) + " (a model of another preset?)");
    return *this;
  }

  std::string text(const char* key) const {
    const json::Value* v = config_.find(key);
    if (!v || !v->is_string()) throw Error(f_.source() + ": config has no string '" + key + "'");
    return v->as_string();
  }

 private:
  const io::SafeTensors& f_;
  json::Value config_;
};

}  // namespace pamor::model
