// pamor generate: the main job (the rollout itself is generate_command.hpp, compiled per preset).
#include "args.hpp"
#include "commands.hpp"
#include "model_commands.hpp"
#include "model_preset.hpp"

namespace pamor::cli {

int cmd_generate(int argc, char** argv) {
  const Args args(argc, argv,
                  {"--model", "--prompt", "--valence", "--arousal", "--seconds", "--seed", "--out", "--fps", "--script",
                   "--threads", "--tokenizer", "--guidance"},
                  {});
  args.str("--out");  // usage errors before the model is read
  args.str("--prompt");
  return with_model_preset(args.str("--model"), [&](auto preset) { return run_generate<decltype(preset)>(args); });
}

}  // namespace pamor::cli
