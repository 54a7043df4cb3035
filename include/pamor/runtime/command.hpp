// What an operator or a program can ask of a running Player. A Command is a fixed-size value (no
// heap, trivially copyable), so it travels through a lock-free queue from any transport thread.
// One command may set several things at once (a prompt and an affect, say): `fields` says which
// members are meant; an `action` (hold, resume, reset, stop) is applied after them.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#include "pamor/model/guidance.hpp"

namespace pamor::runtime {

/// The longest prompt a command carries, in bytes of UTF-8 (longer ones are refused, not cut).
inline constexpr std::size_t kMaxPromptBytes = 255;

enum CommandField : std::uint32_t {
  kSetPrompt = 1u << 0,
  kSetValence = 1u << 1,
  kSetArousal = 1u << 2,
  kSetGuidance = 1u << 3,  ///< text, valence and arousal weights (the guidance variants stay)
  kAllFields = kSetPrompt | kSetValence | kSetArousal | kSetGuidance,
};

enum class CommandAction : std::uint8_t {
  none = 0,
  hold = 1,    ///< stop moving at the next primitive boundary and hold that pose (velocity ramped to zero)
  resume = 2,  ///< after a hold: generate again, starting at rest from the held pose
  reset = 3,   ///< start again from the standing pose (zero joint angles) where the robot stands now
  stop = 4,    ///< like hold, then the player reports finished(); it generates nothing more
};
inline constexpr std::uint8_t kMaxCommandAction = 4;

struct Command {
  std::uint64_t utime = 0;   ///< the sender's time stamp (microseconds, any epoch): echoed in telemetry
  std::uint32_t fields = 0;  ///< CommandField bits
  CommandAction action = CommandAction::none;
  float valence = 0.0f, arousal = 0.0f;          ///< in [-1, 1]; outside: clamped; NaN: the command is refused
  std::array<float, 3> guidance{};               ///< text, valence, arousal weights in [0, 20]
  std::array<char, kMaxPromptBytes + 1> prompt{};  ///< NUL-terminated UTF-8

  /// Sets the prompt; false (and nothing set) when it is empty or longer than kMaxPromptBytes.
  bool set_prompt(const char* text) noexcept {
    const std::size_t n = text ? std::strlen(text) : 0;
    if (n == 0 || n > kMaxPromptBytes) return false;
    std::memcpy(prompt.data(), text, n);
    prompt[n] = '\0';
    fields |= kSetPrompt;
    return true;
  }
  static Command affect(float v, float a) noexcept {
    Command c;
    c.fields = kSetValence | kSetArousal;
    c.valence = v, c.arousal = a;
    return c;
  }
  static Command of(CommandAction what) noexcept {
    Command c;
    c.action = what;
    return c;
  }
};

/// A command as a Player applied it: on its generation thread, before it made step `step` (the
/// count of what it had handed to the stream: primitives, and hold and stop markers). The same
/// commands at the same steps, from the same model, seed and start, give the same primitives:
/// this is what `pamor serve --record` logs and `--replay` plays back (command_log.hpp).
struct AppliedCommand {
  std::uint64_t step = 0;
  Command command;
};

/// Where the stream started to play a primitive: the frame (StreamFrame::sequence) that
/// PrimitiveTelemetry::first_sequence names. `primitive` counts the primitives the stream has
/// taken since start, from 0 (unlike the generator's index, which a reset or resume restarts). A replay needs it only where wall time decided it: a
/// primitive that ends a hold starts when the operator resumed, which the steps alone do not say.
struct PrimitiveStart {
  std::uint64_t primitive = 0, first_frame = 0;
};

/// Told of every command a Player applies, on its generation thread. It must not block or throw:
/// copy the command into a queue and write it elsewhere.
class CommandObserver {
 public:
  virtual void on_applied(const AppliedCommand& c) noexcept = 0;

 protected:
  ~CommandObserver() = default;
};

/// Why a command was not applied (counted per reason in the telemetry).
enum class CommandRejection : std::uint8_t { none, non_finite, unknown_action, unknown_field, bad_prompt, queue_full };

/// Checks what can be checked without the model: known action and fields, a NUL-terminated
/// non-empty prompt where one is set, finite numbers where set. Range is not an error (the player
/// clamps); the prompt's words are checked by the generator (outside the vocabulary: still used).
inline CommandRejection validate(const Command& c) noexcept {
  if (std::uint8_t(c.action) > kMaxCommandAction) return CommandRejection::unknown_action;
  if (c.fields & ~std::uint32_t(kAllFields)) return CommandRejection::unknown_field;
  auto finite = [](float x) { return x - x == 0.0f; };  // false for NaN and +-inf
  if ((c.fields & kSetValence) && !finite(c.valence)) return CommandRejection::non_finite;
  if ((c.fields & kSetArousal) && !finite(c.arousal)) return CommandRejection::non_finite;
  if (c.fields & kSetGuidance)
    for (float g : c.guidance)
      if (!finite(g)) return CommandRejection::non_finite;
  if (c.fields & kSetPrompt) {
    const void* end = std::memchr(c.prompt.data(), '\0', c.prompt.size());
    if (end == nullptr || c.prompt[0] == '\0') return CommandRejection::bad_prompt;
  }
  return CommandRejection::none;
}

}  // namespace pamor::runtime
