// A command from the web view, as JSON text, into a runtime::Command (docs/web.md):
//
//   {"type": "command", "prompt": "wave right hand", "valence": 0.6, "arousal": -0.2,
//    "guidance": [5, 3, 3], "action": "hold" | "resume" | "reset"}
//
// Every member but "type" is optional, and at least one must be there. The rules are strict, like
// those of the other transports: an unknown member, a wrong type, an empty or over-long prompt, or
// "stop" (the web view may pause the robot, not end the server) refuses the whole message with a
// reason. Numbers out of range are clamped, as the player clamps live commands: valence and arousal
// to [-1, 1], guidance weights to [0, kMaxGuidanceWeight]. JSON has no NaN or infinity, so every
// number that parses is finite.
#pragma once

#include <algorithm>
#include <string>
#include <string_view>

#include "pamor/io/json.hpp"
#include "pamor/runtime/command.hpp"

namespace pamor::web {

/// The largest guidance weight a command may set (the other transports' bound).
inline constexpr float kMaxGuidanceWeight = 20.0f;

struct CommandParse {
  bool ok = false;
  runtime::Command command;
  std::string error;  ///< why it was refused (empty when ok)
};

inline CommandParse parse_command(std::string_view text) {
  CommandParse out;
  auto refuse = [&](std::string why) {
    out.ok = false;
    out.error = std::move(why);
    return out;
  };
  json::Value doc;
  try {
    doc = json::parse(text, "command");
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  if (!doc.is_object()) return refuse("a command is a JSON object");
  const json::Value* type = doc.find("type");
  if (!type || !type->is_string() || type->as_string() != "command") return refuse("\"type\" must be \"command\"");
  runtime::Command& c = out.command;
  for (const auto& [key, v] : doc.as_object()) {
    if (key == "type") continue;
    if (key == "prompt") {
      if (!v.is_string()) return refuse("\"prompt\" must be a string");
      if (v.as_string().find('\0') != std::string::npos) return refuse("\"prompt\" holds a NUL character");
      if (!c.set_prompt(v.as_string().c_str()))
        return refuse("\"prompt\" must be 1 to " + std::to_string(runtime::kMaxPromptBytes) + " bytes");
    } else if (key == "valence" || key == "arousal") {
      if (!v.is_number()) return refuse("\"" + key + "\" must be a number");
      const float x = std::clamp(float(v.as_number()), -1.0f, 1.0f);
      if (key == "valence") c.valence = x, c.fields |= runtime::kSetValence;
      else c.arousal = x, c.fields |= runtime::kSetArousal;
    } else if (key == "guidance") {
      if (!v.is_array() || v.as_array().size() != 3) return refuse("\"guidance\" must be [text, valence, arousal] weights");
      for (std::size_t i = 0; i < 3; ++i) {
        if (!v.as_array()[i].is_number()) return refuse("\"guidance\" must hold three numbers");
        c.guidance[i] = std::clamp(float(v.as_array()[i].as_number()), 0.0f, kMaxGuidanceWeight);
      }
      c.fields |= runtime::kSetGuidance;
    } else if (key == "action") {
      const std::string a = v.is_string() ? v.as_string() : "";
      if (a == "hold") c.action = runtime::CommandAction::hold;
      else if (a == "resume") c.action = runtime::CommandAction::resume;
      else if (a == "reset") c.action = runtime::CommandAction::reset;
      else return refuse("\"action\" must be \"hold\", \"resume\" or \"reset\"");
    } else {
      return refuse("unknown member \"" + key + "\"");
    }
  }
  if (c.fields == 0 && c.action == runtime::CommandAction::none) return refuse("the command sets nothing");
  if (runtime::validate(c) != runtime::CommandRejection::none) return refuse("the command is not valid");
  out.ok = true;
  return out;
}

}  // namespace pamor::web
