// A command log: what a Player was started with and every command it applied, at the step it
// applied it (command.hpp, AppliedCommand). Replayed into a Player loaded from the same model, it
// gives the same primitives. `pamor serve --record LOG` writes one and `--replay LOG` plays it.
//
// The file is JSON lines (docs/runtime.md):
//   {"format":"pamor-command-log","version":1,"model":"weights/pamor-small","preset":"small",
//    "prompt":"walk forward","valence":0.2,"arousal":-0.3,"seed":1,"rate_hz":50,"threads":1}
//   {"step":3,"utime":1734870000000000,"valence":0.8}
//   {"step":5,"utime":1734870000400000,"prompt":"wave right hand","action":"hold"}
//   {"primitive":6,"first_frame":131}
//   {"end":true,"steps":120,"commands":2,"lost":0}
// "primitive" lines say where the stream started each primitive (PrimitiveStart): a replay needs
// them where a hold ended, whose length was the operator's.
// Numbers are written so that they read back exactly (floats included). A log without its end
// line was cut short (the recorder was killed): it reads as incomplete, and replays as far as it goes.
#pragma once

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "pamor/io/json.hpp"
#include "pamor/runtime/command.hpp"
#include "pamor/util/error.hpp"

namespace pamor::runtime {

inline constexpr const char* kCommandLogFormat = "pamor-command-log";
inline constexpr std::uintmax_t kMaxCommandLogBytes = 256u << 20;  ///< 256 MiB: about 2.5 million commands

/// How the recorded Player was started: what a replay must start the same way.
struct CommandLogHeader {
  std::string model, preset, prompt;
  float valence = 0.0f, arousal = 0.0f;
  std::uint64_t seed = 1;
  double rate_hz = 50.0;
  std::uint64_t threads = 1;
};

struct CommandLog {
  CommandLogHeader header;
  std::vector<AppliedCommand> commands;
  std::vector<PrimitiveStart> starts;  ///< by increasing primitive
  bool complete = false;    ///< the end line is there
  std::uint64_t steps = 0;  ///< from the end line
  std::uint64_t lost = 0;   ///< commands the recorder could not write (from the end line): the replay differs
};

namespace command_log_detail {

inline constexpr const char* kActions[] = {"none", "hold", "resume", "reset", "stop"};

/// Exactly representable in a double and so in JSON: seeds and time stamps up to 2^53.
inline std::uint64_t whole(const json::Value& v, const std::string& what) {
  const double x = v.as_number();
  if (!(x >= 0.0 && x <= 9007199254740992.0) || x != double(std::uint64_t(x))) throw Error(what + " must be a whole number in [0, 2^53]");
  return std::uint64_t(x);
}
inline float single(const json::Value& v, const std::string& what) {
  const double x = v.as_number();
  if (!(x >= -3.4e38 && x <= 3.4e38)) throw Error(what + " is out of a float's range");
  return float(x);
}

}  // namespace command_log_detail

inline std::string command_log_header_line(const CommandLogHeader& h) {
  return std::string("{\"format\":\"") + kCommandLogFormat + "\",\"version\":1,\"model\":" + json::quote(h.model) +
         ",\"preset\":" + json::quote(h.preset) + ",\"prompt\":" + json::quote(h.prompt) + ",\"valence\":" + json::number(h.valence) +
         ",\"arousal\":" + json::number(h.arousal) + ",\"seed\":" + std::to_string(h.seed) + ",\"rate_hz\":" + json::number(h.rate_hz) +
         ",\"threads\":" + std::to_string(h.threads) + "}\n";
}

/// One applied command as a line: only the fields it sets. Throws pamor::Error for a command a
/// Player would not apply (non-finite numbers, no NUL in the prompt): those are never recorded.
inline std::string command_log_line(const AppliedCommand& a) {
  const Command& c = a.command;
  if (validate(c) != CommandRejection::none) throw Error("command log: not an applicable command");
  std::string s = "{\"step\":" + std::to_string(a.step) + ",\"utime\":" + std::to_string(c.utime);
  if (c.fields & kSetPrompt) s += ",\"prompt\":" + json::quote(c.prompt.data());
  if (c.fields & kSetValence) s += ",\"valence\":" + json::number(c.valence);
  if (c.fields & kSetArousal) s += ",\"arousal\":" + json::number(c.arousal);
  if (c.fields & kSetGuidance)
    s += ",\"guidance\":[" + json::number(c.guidance[0]) + "," + json::number(c.guidance[1]) + "," + json::number(c.guidance[2]) + "]";
  if (c.action != CommandAction::none) s += std::string(",\"action\":\"") + command_log_detail::kActions[std::size_t(c.action)] + "\"";
  return s + "}\n";
}

inline std::string command_log_start_line(const PrimitiveStart& p) {
  return "{\"primitive\":" + std::to_string(p.primitive) + ",\"first_frame\":" + std::to_string(p.first_frame) + "}\n";
}

inline std::string command_log_end_line(std::uint64_t steps, std::uint64_t commands, std::uint64_t lost) {
  return "{\"end\":true,\"steps\":" + std::to_string(steps) + ",\"commands\":" + std::to_string(commands) +
         ",\"lost\":" + std::to_string(lost) + "}\n";
}

/// Reads a log; throws pamor::Error naming the line for anything that is not one. Unknown members
/// are refused (a newer format is not silently half-read); commands must come in step order.
inline CommandLog parse_command_log(std::string_view text, const std::string& name) {
  namespace d = command_log_detail;
  CommandLog log;
  std::size_t line_no = 0, from = 0;
  bool have_header = false;
  while (from < text.size()) {
    std::size_t to = text.find('\n', from);
    const bool last_unterminated = to == std::string_view::npos;
    if (last_unterminated) to = text.size();
    const std::string_view line = text.substr(from, to - from);
    from = to + 1;
    ++line_no;
    const std::string where = name + ":" + std::to_string(line_no);
    if (line.empty()) throw Error(where + ": an empty line");
    if (log.complete) throw Error(where + ": a line after the end line");
    if (last_unterminated && have_header) break;  // the recorder was cut off mid-line: the log ends before it
    const json::Value v = json::parse(line, where);  // its errors name `where` already
    if (!v.is_object()) throw Error(where + ": not a JSON object");
    try {
      if (!have_header) {
        const json::Value* f = v.find("format");
        if (!f || !f->is_string() || f->as_string() != kCommandLogFormat) throw Error("not a pamor command log (its first line names format " + std::string(kCommandLogFormat) + ")");
        if (v.at("version").as_number() != 1) throw Error("version " + json::number(v.at("version").as_number()) + " is not 1");
        for (const auto& [key, value] : v.as_object())
          if (key != "format" && key != "version" && key != "model" && key != "preset" && key != "prompt" && key != "valence" &&
              key != "arousal" && key != "seed" && key != "rate_hz" && key != "threads")
            throw Error("unknown member \"" + key + "\"");
        CommandLogHeader& h = log.header;
        h.model = v.at("model").as_string();
        h.preset = v.at("preset").as_string();
        h.prompt = v.at("prompt").as_string();
        h.valence = d::single(v.at("valence"), "valence");
        h.arousal = d::single(v.at("arousal"), "arousal");
        h.seed = d::whole(v.at("seed"), "seed");
        h.rate_hz = v.at("rate_hz").as_number();
        h.threads = d::whole(v.at("threads"), "threads");
        if (h.prompt.empty() || h.prompt.size() > kMaxPromptBytes || h.prompt.find('\0') != std::string::npos)
          throw Error("the prompt must be 1.." + std::to_string(kMaxPromptBytes) + " bytes");
        if (!(h.rate_hz >= 20.0 && h.rate_hz <= 1000.0)) throw Error("rate_hz must be in [20, 1000]");
        if (h.threads < 1 || h.threads > 256) throw Error("threads must be in [1, 256]");
        have_header = true;
        continue;
      }
      if (const json::Value* e = v.find("end")) {
        if (!e->is_bool() || !e->as_bool()) throw Error("\"end\" must be true");
        for (const auto& [key, value] : v.as_object())
          if (key != "end" && key != "steps" && key != "commands" && key != "lost") throw Error("unknown member \"" + key + "\"");
        log.steps = d::whole(v.at("steps"), "steps");
        log.lost = d::whole(v.at("lost"), "lost");
        if (d::whole(v.at("commands"), "commands") != log.commands.size())
          throw Error("the end line counts " + json::number(v.at("commands").as_number()) + " commands, the log holds " +
                      std::to_string(log.commands.size()));
        log.complete = true;
        continue;
      }
      if (const json::Value* p = v.find("primitive")) {
        if (v.as_object().size() != 2) throw Error("a primitive line holds \"primitive\" and \"first_frame\" only");
        const PrimitiveStart ps{d::whole(*p, "primitive"), d::whole(v.at("first_frame"), "first_frame")};
        if (!log.starts.empty() && ps.primitive <= log.starts.back().primitive) throw Error("primitives out of order");
        log.starts.push_back(ps);
        continue;
      }
      AppliedCommand a;
      Command& c = a.command;
      for (const auto& [key, value] : v.as_object()) {
        if (key == "step") a.step = d::whole(value, "step");
        else if (key == "utime") c.utime = d::whole(value, "utime");
        else if (key == "prompt") {
          const std::string& p = value.as_string();
          if (p.find('\0') != std::string::npos || !c.set_prompt(p.c_str())) throw Error("the prompt must be 1.." + std::to_string(kMaxPromptBytes) + " bytes");
        } else if (key == "valence") c.fields |= kSetValence, c.valence = d::single(value, "valence");
        else if (key == "arousal") c.fields |= kSetArousal, c.arousal = d::single(value, "arousal");
        else if (key == "guidance") {
          const json::Value::Array& g = value.as_array();
          if (g.size() != 3) throw Error("guidance must hold 3 numbers");
          for (std::size_t i = 0; i < 3; ++i) c.guidance[i] = d::single(g[i], "guidance");
          c.fields |= kSetGuidance;
        } else if (key == "action") {
          std::size_t k = 1;
          while (k <= kMaxCommandAction && value.as_string() != d::kActions[k]) ++k;
          if (k > kMaxCommandAction) throw Error("unknown action \"" + value.as_string() + "\"");
          c.action = CommandAction(k);
        } else {
          throw Error("unknown member \"" + key + "\"");
        }
      }
      if (!v.find("step")) throw Error("a command needs its \"step\"");
      if (a.step == 0) throw Error("step 0 is the first primitive, which no command precedes");
      if (!log.commands.empty() && a.step < log.commands.back().step) throw Error("steps out of order");
      if (c.fields == 0 && c.action == CommandAction::none) throw Error("a command that sets nothing");
      if (validate(c) != CommandRejection::none) throw Error("not a command a player applies");
      log.commands.push_back(a);
    } catch (const Error& e) {
      const std::string what = e.what();
      throw Error(what.rfind(name, 0) == 0 ? what : where + ": " + what);
    }
  }
  if (!have_header) throw Error(name + ": empty (a command log starts with its header line)");
  return log;
}

inline CommandLog read_command_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path + ": cannot open for reading");
  const std::streamoff size = in.tellg();
  if (size < 0 || std::uintmax_t(size) > kMaxCommandLogBytes)
    throw Error(path + ": larger than a command log may be (" + std::to_string(kMaxCommandLogBytes >> 20) + " MiB)");
  std::string text(std::size_t(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  if (!in) throw Error(path + ": read failed");
  return parse_command_log(text, path);
}

}  // namespace pamor::runtime
