// What the web view's server sends, as JSON text (docs/web.md has every member):
//   hello       once per connection: the protocol version, the joints in the order of "q", the
//               limits commands are clamped to, and the caller's extra members (model, prompts, ...)
//   frame       the latest pose: root position and orientation, the 29 joint angles, the commanded
//               and measured valence and arousal, the stream state
//   primitive   one per generated primitive: generation time against the deadline, commanded and
//               measured affect, deadline misses and commands so far
//   status      the player's counters, at most once a second
//   error       why a message from the browser was refused
// Non-finite numbers (JSON has none) are written as null.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>

#include "pamor/io/json.hpp"
#include "pamor/robot/g1_model.hpp"
#include "pamor/runtime/stream.hpp"
#include "pamor/web/command_json.hpp"

namespace pamor::web {

inline constexpr int kProtocolVersion = 1;
/// A primitive's deadline: the 400 ms of motion it adds.
inline constexpr double kDeadlineMs = 400.0;

namespace detail {
inline void put(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", x);
  out += buf;
}
inline const char* state_name(runtime::StreamState s) {
  switch (s) {
    case runtime::StreamState::playing: return "playing";
    case runtime::StreamState::starving: return "starving";
    case runtime::StreamState::held: return "held";
    case runtime::StreamState::stopped: return "stopped";
  }
  return "unknown";
}
/// ,"valence":v,"arousal":a,"valence_measured":vm,"arousal_measured":am
inline void put_affect(std::string& o, float v, float a, float vm, float am) {
  const std::pair<const char*, float> members[] = {{"valence", v}, {"arousal", a}, {"valence_measured", vm}, {"arousal_measured", am}};
  for (const auto& [key, x] : members) {
    o += ",\"";
    o += key;
    o += "\":";
    put(o, x);
  }
}
}  // namespace detail

/// What a frame message carries, as a plain value: the control thread copies a StreamFrame into
/// one (no allocation) and queues it; the server thread writes it as JSON.
struct FrameSnapshot {
  std::uint64_t sequence = 0, primitive = 0, commands = 0;
  double t = 0.0;
  runtime::StreamState state = runtime::StreamState::playing;
  float root[3] = {0, 0, 0};
  float quat[4] = {0, 0, 0, 1};  ///< x, y, z, w
  float q[g1::kNumJoints] = {};
  float valence = 0, arousal = 0, valence_measured = 0, arousal_measured = 0;
};

inline FrameSnapshot snapshot_of(const runtime::StreamFrame& f) noexcept {
  FrameSnapshot s;
  s.sequence = f.sequence;
  s.primitive = f.primitive;
  s.commands = f.command;
  s.t = f.t;
  s.state = f.state;
  for (int i = 0; i < 3; ++i) s.root[i] = f.pose.root_pos[i];
  s.quat[0] = f.pose.root_rot.x(), s.quat[1] = f.pose.root_rot.y(), s.quat[2] = f.pose.root_rot.z(), s.quat[3] = f.pose.root_rot.w();
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) s.q[i] = f.pose.q[i];
  s.valence = f.valence, s.arousal = f.arousal, s.valence_measured = f.valence_measured, s.arousal_measured = f.arousal_measured;
  return s;
}

inline std::string frame_json(const FrameSnapshot& f) {
  std::string o;
  o.reserve(640);
  o += "{\"type\":\"frame\",\"seq\":" + std::to_string(f.sequence) + ",\"primitive\":" + std::to_string(f.primitive) + ",\"t\":";
  detail::put(o, f.t);
  o += ",\"state\":\"";
  o += detail::state_name(f.state);
  o += "\",\"root\":[";
  for (int i = 0; i < 3; ++i) {
    if (i) o += ',';
    detail::put(o, double(f.root[i]));
  }
  o += "],\"quat\":[";  // x, y, z, w
  for (int i = 0; i < 4; ++i) {
    if (i) o += ',';
    detail::put(o, double(f.quat[i]));
  }
  o += "],\"q\":[";
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    if (i) o += ',';
    detail::put(o, double(f.q[i]));
  }
  o += "]";
  detail::put_affect(o, f.valence, f.arousal, f.valence_measured, f.arousal_measured);
  o += ",\"commands\":" + std::to_string(f.commands) + "}";
  return o;
}

inline std::string primitive_json(const runtime::PrimitiveTelemetry& t) {
  std::string o = "{\"type\":\"primitive\",\"primitive\":" + std::to_string(t.primitive) + ",\"generation_ms\":";
  detail::put(o, t.generation_ms);
  o += ",\"deadline_ms\":";
  detail::put(o, kDeadlineMs);
  detail::put_affect(o, t.valence, t.arousal, t.valence_measured, t.arousal_measured);
  o += ",\"clamped_joints\":" + std::to_string(t.clamped_joints) + ",\"deadline_misses\":" + std::to_string(t.deadline_misses) +
       ",\"commands\":" + std::to_string(t.commands) + "}";
  return o;
}

inline std::string status_json(const runtime::PlayerStatus& s) {
  std::string o = "{\"type\":\"status\",\"rate_hz\":";
  detail::put(o, s.rate_hz);
  o += ",\"frames\":" + std::to_string(s.frames) + ",\"primitives\":" + std::to_string(s.primitives) +
       ",\"deadline_misses\":" + std::to_string(s.deadline_misses) + ",\"commands_applied\":" + std::to_string(s.commands_applied) +
       ",\"commands_rejected\":" + std::to_string(s.commands_rejected) + ",\"commands_dropped\":" + std::to_string(s.commands_dropped) +
       ",\"generation_ms_last\":";
  detail::put(o, s.generation_ms_last);
  o += ",\"generation_ms_max\":";
  detail::put(o, s.generation_ms_max);
  o += ",\"state\":\"";
  o += detail::state_name(s.state);
  o += "\"}";
  return o;
}

inline std::string error_json(std::string_view why) { return "{\"type\":\"error\",\"message\":" + json::quote(why) + "}"; }

/// The hello message. `extra` is the text of a JSON object whose members are added (may be empty).
inline std::string hello_json(std::string_view extra, std::size_t max_message_bytes, double max_commands_per_second, double frame_hz) {
  std::string o = "{\"type\":\"hello\",\"version\":" + std::to_string(kProtocolVersion) + ",\"joints\":[";
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) o += (i ? "," : "") + json::quote(g1::kJoints[i].name);
  o += "],\"limits\":{\"valence\":[-1,1],\"arousal\":[-1,1],\"guidance\":[0,";
  detail::put(o, kMaxGuidanceWeight);
  o += "],\"max_message_bytes\":" + std::to_string(max_message_bytes) + ",\"max_commands_per_second\":";
  detail::put(o, max_commands_per_second);
  o += "},\"frame_hz\":";
  detail::put(o, frame_hz);
  o += ",\"deadline_ms\":";
  detail::put(o, kDeadlineMs);
  if (!extra.empty()) {
    const json::Value e = json::parse(extra, "hello extra");  // checked once, at start-up
    for (const auto& [k, v] : e.as_object()) o += "," + json::quote(k) + ":" + json::dump(v);
  }
  o += "}";
  return o;
}

}  // namespace pamor::web
