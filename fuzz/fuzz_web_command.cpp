// A web view command (plugins/web/include/pamor/web/command_json.hpp): JSON text from a WebSocket.
// What is accepted must pass the runtime's own check with every number in its range.
#include <cmath>
#include <cstring>

#include "fuzz_common.hpp"
#include "pamor/web/command_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor;
  const web::CommandParse p = web::parse_command(fuzz::as_text(data, size));
  if (!p.ok) {
    if (p.error.empty()) fuzz::finding("parse_command refused without a reason");
    return 0;
  }
  const runtime::Command& c = p.command;
  if (runtime::validate(c) != runtime::CommandRejection::none) fuzz::finding("parse_command accepted an invalid command");
  if (!(std::abs(c.valence) <= 1.0f && std::abs(c.arousal) <= 1.0f)) fuzz::finding("parse_command: affect out of range");
  for (float g : c.guidance)
    if (!(g >= 0.0f && g <= web::kMaxGuidanceWeight)) fuzz::finding("parse_command: guidance out of range");
  if (std::memchr(c.prompt.data(), '\0', c.prompt.size()) == nullptr) fuzz::finding("parse_command: prompt not terminated");
  return 0;
}
