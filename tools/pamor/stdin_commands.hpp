// Operator commands typed (or piped) on stdin, one per line, for the commands that drive a robot:
//   valence V | arousal A | prompt WORDS | hold | resume | reset | stop
// Read on a thread of their own into a CommandPort; an unknown or malformed line is named on stderr
// and skipped. End of input ends the reading, not the run.
#pragma once

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "pamor/runtime/command_port.hpp"

namespace pamor::cli {

/// Parses one line; false (and a message on stderr) when it is not a command.
inline bool parse_command_line(char* line, runtime::Command& c) {
  line[std::strcspn(line, "\r\n")] = '\0';
  char* value = std::strchr(line, ' ');
  if (value) *value++ = '\0';
  char* end = nullptr;
  if ((!std::strcmp(line, "valence") || !std::strcmp(line, "arousal")) && value) {
    const float v = std::strtof(value, &end);
    if (end == value || *end != '\0') {
      std::fprintf(stderr, "'%s %s': not a number\n", line, value);
      return false;
    }
    if (line[0] == 'v') c.fields = runtime::kSetValence, c.valence = v;
    else c.fields = runtime::kSetArousal, c.arousal = v;
    return true;  // out of range is clamped by the player, NaN refused there
  }
  if (!std::strcmp(line, "prompt") && value) {
    if (c.set_prompt(value)) return true;
    std::fprintf(stderr, "prompt: 1..%zu bytes\n", runtime::kMaxPromptBytes);
    return false;
  }
  const struct {
    const char* word;
    runtime::CommandAction action;
  } actions[] = {{"hold", runtime::CommandAction::hold},
                 {"resume", runtime::CommandAction::resume},
                 {"reset", runtime::CommandAction::reset},
                 {"stop", runtime::CommandAction::stop}};
  for (const auto& a : actions)
    if (!std::strcmp(line, a.word) && !value) {
      c.action = a.action;
      return true;
    }
  if (line[0] != '\0') std::fprintf(stderr, "unknown command '%s' (valence V, arousal A, prompt P, hold, resume, reset, stop)\n", line);
  return false;
}

/// Reads stdin until `done` or end of input (it looks at `done` every 100 ms, so it can be joined).
class StdinCommands {
 public:
  explicit StdinCommands(runtime::CommandPort port) : port_(port) {}
  ~StdinCommands() { stop(); }
  void start() {
    thread_ = std::thread([this] { run(); });
  }
  void stop() {
    done_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  std::uint64_t sent() const { return sent_.load(); }

 private:
  void run() {
    char line[512];
    pollfd in{STDIN_FILENO, POLLIN, 0};
    while (!done_.load()) {
      if (poll(&in, 1, 100) <= 0) continue;
      if (!std::fgets(line, sizeof line, stdin)) break;
      runtime::Command c;
      if (!parse_command_line(line, c)) continue;
      if (port_.send(c)) ++sent_;
      else std::fprintf(stderr, "command queue full: dropped\n");
    }
  }
  runtime::CommandPort port_;
  std::atomic<bool> done_{false};
  std::atomic<std::uint64_t> sent_{0};
  std::thread thread_;
};

}  // namespace pamor::cli
