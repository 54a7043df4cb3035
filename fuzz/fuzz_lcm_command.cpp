// LCM command bytes as the receiver gets them (plugins/lcm: decode_command, what
// LcmCommandReceiver runs on every message). An accepted command must pass the runtime's check,
// and, re-encoded as a pamor.command_t by lcm-gen's code, decode to the same command.
#include <cstring>
#include <vector>

#include "fuzz_common.hpp"
#include "pamor/lcm/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor;
  runtime::Command c;
  if (lcm::decode_command(data, size, c) != lcm::CommandDecodeError::none) return 0;
  if (runtime::validate(c) != runtime::CommandRejection::none) fuzz::finding("decode_command accepted an invalid command");
  pamor::command_t msg;
  lcm::to_message(c, msg);
  std::vector<std::uint8_t> bytes(std::size_t(msg.getEncodedSize()));
  if (msg.encode(bytes.data(), 0, int(bytes.size())) != int(bytes.size())) fuzz::finding("command_t did not encode");
  runtime::Command back;
  if (lcm::decode_command(bytes.data(), bytes.size(), back) != lcm::CommandDecodeError::none)
    fuzz::finding("a re-encoded command no longer decodes");
  if (back.fields != c.fields || back.action != c.action || std::memcmp(back.prompt.data(), c.prompt.data(), c.prompt.size()) != 0)
    fuzz::finding("a re-encoded command decodes differently");
  return 0;
}
