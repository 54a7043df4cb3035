// A command log (include/pamor/runtime/command_log.hpp): `pamor serve --replay LOG` reads it. What
// is accepted must be what a Player applies, in step order, and must write back to text that reads
// back to the same commands (the format round-trips).
#include "fuzz_common.hpp"
#include "pamor/runtime/command_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor;
  runtime::CommandLog log;
  try {
    log = runtime::parse_command_log(fuzz::as_text(data, size), "log");
  } catch (const Error&) {
    return 0;
  }
  std::string text = runtime::command_log_header_line(log.header);
  for (std::size_t i = 0; i < log.commands.size(); ++i) {
    const runtime::AppliedCommand& a = log.commands[i];
    if (runtime::validate(a.command) != runtime::CommandRejection::none) fuzz::finding("an accepted command a player would refuse");
    if (a.step == 0 || (i > 0 && a.step < log.commands[i - 1].step)) fuzz::finding("accepted steps out of order");
    text += runtime::command_log_line(a);
  }
  for (const runtime::PrimitiveStart& p : log.starts) text += runtime::command_log_start_line(p);
  const runtime::CommandLog back = runtime::parse_command_log(text, "rewritten");
  if (back.commands.size() != log.commands.size() || back.starts.size() != log.starts.size()) fuzz::finding("the round trip lost lines");
  for (std::size_t i = 0; i < log.commands.size(); ++i) {
    const runtime::Command &x = log.commands[i].command, &y = back.commands[i].command;
    if (x.fields != y.fields || x.action != y.action || x.utime != y.utime || back.commands[i].step != log.commands[i].step ||
        ((x.fields & runtime::kSetValence) && x.valence != y.valence) || ((x.fields & runtime::kSetArousal) && x.arousal != y.arousal) ||
        ((x.fields & runtime::kSetPrompt) && std::string(x.prompt.data()) != y.prompt.data()))
      fuzz::finding("a command did not survive the round trip");
  }
  if (back.header.prompt != log.header.prompt || back.header.seed != log.header.seed || back.header.valence != log.header.valence)
    fuzz::finding("the header did not survive the round trip");
  return 0;
}
