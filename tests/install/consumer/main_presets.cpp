// A robot stack that links pamor::generator_presets: the Generator of the shipped presets comes
// compiled, so this file only parses the headers. Loads a model folder, generates one primitive.
#include <cstdio>

#include <pamor/generator_presets.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer_presets MODEL_DIR\n");
    return 2;
  }
  try {
    auto gen = pamor::Generator<pamor::model::SmallPreset>::load(argv[1]);
    gen->set_prompt("wave right hand");
    gen->set_valence(0.5f);
    pamor::RobotPose<float> start;
    start.root_pos = {0.0f, 0.0f, 0.793f};
    gen->reset(start);
    const pamor::Primitive& p = gen->next();
    const float z = p.frames[p.frames.size() - 1].root_pos.z();
    std::printf("presets: %zu frames, pelvis z %s, kernel %s\n", p.frames.size(), z > 0.3f && z < 1.2f ? "plausible" : "implausible",
                pamor::Generator<pamor::model::SmallPreset>::kernel_name());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer_presets: %s\n", e.what());
    return 1;
  }
}
