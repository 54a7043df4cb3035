// A robot stack that compiles the Generator itself from the installed headers (the header-only
// core, as a cross build for the Jetson does): loads a model folder, generates two primitives,
// checks them and names the Linear kernel it was compiled with.
#include <cmath>
#include <cstdio>

#include <pamor/generator.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer_generator MODEL_DIR\n");
    return 2;
  }
  try {
    auto gen = pamor::Generator<pamor::model::SmallPreset>::load(argv[1]);
    gen->set_prompt("walk forward");
    gen->set_arousal(0.5f);
    pamor::RobotPose<float> start;
    start.root_pos = {0.0f, 0.0f, 0.793f};
    gen->reset(start);
    bool finite = true;
    float z = 0.0f;
    for (int k = 0; k < 2; ++k) {
      const pamor::Primitive& p = gen->next();
      for (const auto& f : p.frames) {
        for (float q : f.q) finite = finite && std::isfinite(q);
        z = f.root_pos.z();
      }
    }
    std::printf("generator (%s): 2 primitives, %s, pelvis z %s\n", pamor::nn::linear_kernel_name(), finite ? "finite" : "NOT finite",
                z > 0.3f && z < 1.2f ? "plausible" : "implausible");
    return finite ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer_generator: %s\n", e.what());
    return 1;
  }
}
