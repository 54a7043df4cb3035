// Prints the compiled network sizes (pamor/model/architecture.hpp) as JSON, for check_presets.py,
// which compares them with the PyTorch reference's presets (training/pamor_train/config.py).
#include <cstdio>

#include "pamor/model/architecture.hpp"

namespace {

template <class P> void print_preset(const char* name, bool last) {
  using M = typename P::Motion;
  using T = typename P::Text;
  std::printf("    \"%s\": {\n", name);
  std::printf("      \"mvae\": {\"d_model\": %zu, \"ff\": %zu, \"heads\": %zu, \"layers\": %zu},\n", M::kWidth, M::kFF, M::kHeads,
              M::kMvaeLayers);
  std::printf("      \"prior\": {\"d_model\": %zu, \"ff\": %zu, \"heads\": %zu, \"layers\": %zu},\n", M::kWidth, M::kFF, M::kHeads,
              M::kPriorLayers);
  std::printf("      \"text_encoder\": {\"width\": %zu, \"heads\": %zu, \"layers\": %zu, \"context\": %zu}\n", T::kWidth,
              T::kHeads, T::kLayers, T::kContext);
  std::printf("    }%s\n", last ? "" : ",");
}

}  // namespace

int main() {
  namespace m = pamor::model;
  std::printf("{\n  \"constants\": {\"latent\": %zu, \"features\": %zu, \"history\": %zu, \"future\": %zu, \"embed_dim\": %zu, "
              "\"vocab\": %zu, \"train_steps\": %d, \"sample_steps\": %zu},\n",
              m::kLatentDim, m::kFeatures, m::kHistoryFrames, m::kFutureFrames, m::kTextEmbedDim, m::kVocabSize, m::kTrainSteps,
              m::kSampleSteps);
  std::printf("  \"presets\": {\n");
  print_preset<m::TinyPreset>("tiny", false);
  print_preset<m::SmallPreset>("small", false);
  print_preset<m::PaperPreset>("paper", true);
  std::printf("  }\n}\n");
  return 0;
}
