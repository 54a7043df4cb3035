// pamor info (the body is info_command.hpp, compiled per preset).
#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "model_commands.hpp"
#include "model_preset.hpp"

namespace pamor::cli {

int cmd_info(int argc, char** argv) {
  const Args args(argc, argv, command_spec("info"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  return with_model_preset(args.str("--model"), [&](auto preset) { return run_info<decltype(preset)>(args); });
}

}  // namespace pamor::cli
