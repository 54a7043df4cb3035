// pamor send: one pamor.command_t to a running `pamor serve` (docs/lcm.md).
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "pamor/lcm/messages.hpp"
#include "pamor/util/error.hpp"

namespace pamor::cli {

int cmd_send(int argc, char** argv) {
  namespace ld = lcm_defaults;
  static_assert(runtime::kMaxPromptBytes == 255, "the help text of --prompt states 255 bytes");
  const Args args(argc, argv, command_spec("send"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);

  runtime::Command c;
  std::string what;
  if (args.has("--prompt")) {
    const std::string p = args.str("--prompt");
    if (p.empty() || p.size() > runtime::kMaxPromptBytes)
      throw UsageError("--prompt must be 1.." + std::to_string(runtime::kMaxPromptBytes) + " bytes, got " + std::to_string(p.size()));
    if (p.find('\0') != std::string::npos || !c.set_prompt(p.c_str())) throw UsageError("--prompt cannot be sent");
    what += " prompt \"" + p + "\"";
  }
  if (args.has("--valence")) {
    c.valence = float(args.get_double("--valence", Range::closed(-1.0, 1.0)));
    c.fields |= runtime::kSetValence;
    what += " valence " + number_text(c.valence);
  }
  if (args.has("--arousal")) {
    c.arousal = float(args.get_double("--arousal", Range::closed(-1.0, 1.0)));
    c.fields |= runtime::kSetArousal;
    what += " arousal " + number_text(c.arousal);
  }
  if (args.has("--guidance")) {
    const std::vector<double> g = args.get_doubles("--guidance", ',', 3, Range::closed(0.0, generate_defaults::kMaxGuidance));
    c.guidance = {float(g[0]), float(g[1]), float(g[2])};
    c.fields |= runtime::kSetGuidance;
    what += " guidance " + args.str("--guidance");
  }
  const struct {
    const char* flag;
    runtime::CommandAction action;
  } actions[] = {{"--hold", runtime::CommandAction::hold},
                 {"--resume", runtime::CommandAction::resume},
                 {"--reset", runtime::CommandAction::reset},
                 {"--stop", runtime::CommandAction::stop}};
  std::string action_flag;
  for (const auto& a : actions) {
    if (!args.flag(a.flag)) continue;
    if (!action_flag.empty()) throw UsageError(action_flag + " and " + a.flag + " cannot go in one command");
    action_flag = a.flag;
    c.action = a.action;
    what += std::string(" ") + (a.flag + 2);
  }
  if (what.empty()) throw UsageError("nothing to send: give at least one of --prompt, --valence, --arousal, --guidance, --hold, "
                                     "--resume, --reset, --stop");
  if (runtime::validate(c) != runtime::CommandRejection::none) throw UsageError("the command is not valid");

  const std::string url = args.str("--lcm-url", ld::kUrl), channel = args.str("--channel", ld::kCommandChannel);
  if (channel.empty()) throw UsageError("--channel must not be empty");
  c.utime = std::uint64_t(lcm::wall_utime());
  pamor::command_t msg;
  lcm::to_message(c, msg);
  ::lcm::LCM bus(url);
  if (!bus.good()) throw Error("LCM: cannot open provider '" + url + "'");
  if (bus.publish(channel, &msg) != 0) throw Error("LCM: publishing on " + channel + " via '" + url + "' failed");
  std::printf("sent on %s:%s\n", channel.c_str(), what.c_str());
  return 0;
}

}  // namespace pamor::cli
