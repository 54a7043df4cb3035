// pamor generate: the main job (the rollout itself is generate_command.hpp, compiled per preset).
#include <string>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "model_commands.hpp"
#include "model_preset.hpp"

namespace pamor::cli {

int cmd_generate(int argc, char** argv) {
  const Args args(argc, argv, command_spec("generate"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  // Usage errors before the model is read.
  if (args.has("--batch")) {
    // A batch takes every rollout's conditions from its jobs file.
    for (const char* single : {"--prompt", "--out", "--valence", "--arousal", "--seconds", "--seed", "--script", "--guidance",
                               "--guidance-steps", "--guidance-rescale"})
      if (args.has(single)) throw UsageError(std::string(single) + " is for a single rollout; with --batch each job sets its own");
    args.str("--results");
  } else {
    if (args.has("--results")) throw UsageError("--results goes with --batch");
    args.str("--out");
    args.str("--prompt");
  }
  return with_model_preset(args.str("--model"), [&](auto preset) { return run_generate<decltype(preset)>(args); });
}

}  // namespace pamor::cli
