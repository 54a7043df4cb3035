// Conversions between the runtime's values and the LCM messages, and the strict command decoder
// (docs/lcm.md, "Bad messages").
#include "pamor/lcm/messages.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

namespace pamor::lcm {

std::int64_t wall_utime() noexcept {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

void to_message(const runtime::StreamFrame& f, std::int64_t utime, pamor::frame_t& out) noexcept {
  out.utime = utime;
  out.sequence = static_cast<std::int64_t>(f.sequence);
  out.primitive = static_cast<std::int64_t>(f.primitive);
  out.state = static_cast<std::int8_t>(f.state);
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    out.q[j] = f.pose.q[j];
    out.qd[j] = f.qd[j];
  }
  for (int i = 0; i < 3; ++i) out.root_pos[i] = f.pose.root_pos[i];
  // Eigen stores x, y, z, w, the order frame_t documents.
  out.root_quat[0] = f.pose.root_rot.x();
  out.root_quat[1] = f.pose.root_rot.y();
  out.root_quat[2] = f.pose.root_rot.z();
  out.root_quat[3] = f.pose.root_rot.w();
  out.valence = f.valence;
  out.arousal = f.arousal;
  out.valence_measured = f.valence_measured;
  out.arousal_measured = f.arousal_measured;
  out.command = static_cast<std::int64_t>(f.command);
}

void to_message(const runtime::PlayerStatus& s, std::int64_t utime, pamor::status_t& out) noexcept {
  out.utime = utime;
  out.rate_hz = s.rate_hz;
  out.frames = static_cast<std::int64_t>(s.frames);
  out.primitives = static_cast<std::int64_t>(s.primitives);
  out.deadline_misses = static_cast<std::int64_t>(s.deadline_misses);
  out.commands_applied = static_cast<std::int64_t>(s.commands_applied);
  out.commands_rejected = static_cast<std::int64_t>(s.commands_rejected);
  out.commands_dropped = static_cast<std::int64_t>(s.commands_dropped);
  out.generation_ms_last = s.generation_ms_last;
  out.generation_ms_max = s.generation_ms_max;
  out.state = static_cast<std::int8_t>(s.state);
  out.valence = s.valence;
  out.arousal = s.arousal;
  out.valence_measured = s.valence_measured;
  out.arousal_measured = s.arousal_measured;
}

void to_message(const runtime::Command& c, pamor::command_t& out) {
  out.utime = static_cast<std::int64_t>(c.utime);
  out.fields = static_cast<std::int32_t>(c.fields);
  out.action = static_cast<std::int8_t>(c.action);
  out.valence = c.valence;
  out.arousal = c.arousal;
  for (int i = 0; i < 3; ++i) out.guidance[i] = c.guidance[std::size_t(i)];
  out.prompt.clear();
  if (c.fields & runtime::kSetPrompt) {
    const void* end = std::memchr(c.prompt.data(), '\0', c.prompt.size());
    const std::size_t n = end ? std::size_t(static_cast<const char*>(end) - c.prompt.data()) : c.prompt.size();
    out.prompt.assign(c.prompt.data(), n);
  }
}

const char* reason_text(CommandDecodeError e) noexcept {
  switch (e) {
    case CommandDecodeError::none: return "ok";
    case CommandDecodeError::wrong_fingerprint: return "wrong fingerprint (not a pamor.command_t)";
    case CommandDecodeError::truncated: return "truncated";
    case CommandDecodeError::trailing_bytes: return "bytes after the message";
    case CommandDecodeError::non_finite: return "NaN or infinite number";
    case CommandDecodeError::long_prompt: return "prompt longer than 255 bytes";
    case CommandDecodeError::bad_prompt: return "empty prompt or NUL inside it";
    case CommandDecodeError::unknown_action: return "unknown action";
    case CommandDecodeError::unknown_fields: return "unknown field bits";
    case CommandDecodeError::queue_full: return "command queue full";
  }
  return "unknown";
}

namespace {

// LCM encodes every number big-endian (docs/lcm.md).
struct Reader {
  const unsigned char* p;
  std::size_t size, pos = 0;
  bool take(std::size_t n) noexcept {
    if (size - pos < n) return false;
    pos += n;
    return true;
  }
  std::uint64_t be(std::size_t at, std::size_t n) const noexcept {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v = (v << 8) | p[at + i];
    return v;
  }
  bool u64(std::uint64_t& v) noexcept { return take(8) ? (v = be(pos - 8, 8), true) : false; }
  bool u32(std::uint32_t& v) noexcept { return take(4) ? (v = std::uint32_t(be(pos - 4, 4)), true) : false; }
  bool u8(std::uint8_t& v) noexcept { return take(1) ? (v = p[pos - 1], true) : false; }
  bool f32(float& v) noexcept {
    std::uint32_t bits = 0;
    if (!u32(bits)) return false;
    std::memcpy(&v, &bits, sizeof v);
    return true;
  }
};

bool finite(float x) noexcept { return std::isfinite(x); }

}  // namespace

CommandDecodeError decode_command(const void* data, std::size_t size, runtime::Command& out) noexcept {
  using E = CommandDecodeError;
  if (data == nullptr) return E::truncated;
  Reader r{static_cast<const unsigned char*>(data), size};
  std::uint64_t hash = 0;
  if (!r.u64(hash)) return E::truncated;
  if (hash != static_cast<std::uint64_t>(pamor::command_t::getHash())) return E::wrong_fingerprint;
  std::uint64_t utime = 0;
  std::uint32_t fields = 0, prompt_len = 0;
  std::uint8_t action = 0;
  float v = 0, a = 0, g[3] = {0, 0, 0};
  if (!r.u64(utime) || !r.u32(fields) || !r.u8(action) || !r.f32(v) || !r.f32(a) || !r.f32(g[0]) || !r.f32(g[1]) ||
      !r.f32(g[2]) || !r.u32(prompt_len))
    return E::truncated;
  // The string: int32 length counting its terminating NUL, then the bytes and the NUL.
  const auto len = static_cast<std::int32_t>(prompt_len);
  if (len < 1 || std::size_t(len) > size - r.pos) return E::truncated;
  const char* text = reinterpret_cast<const char*>(r.p + r.pos);
  r.pos += std::size_t(len);
  if (r.pos != size) return E::trailing_bytes;
  const std::size_t n = std::size_t(len) - 1;
  if (text[n] != '\0') return E::truncated;

  if (fields & ~std::uint32_t(runtime::kAllFields)) return E::unknown_fields;
  if (action > runtime::kMaxCommandAction) return E::unknown_action;
  if (((fields & runtime::kSetValence) && !finite(v)) || ((fields & runtime::kSetArousal) && !finite(a)) ||
      ((fields & runtime::kSetGuidance) && !(finite(g[0]) && finite(g[1]) && finite(g[2]))))
    return E::non_finite;
  if (n > runtime::kMaxPromptBytes) return E::long_prompt;
  if (std::memchr(text, '\0', n) != nullptr) return E::bad_prompt;
  if ((fields & runtime::kSetPrompt) && n == 0) return E::bad_prompt;

  out = runtime::Command{};
  out.utime = utime;
  out.fields = fields;
  out.action = static_cast<runtime::CommandAction>(action);
  out.valence = v;
  out.arousal = a;
  out.guidance = {g[0], g[1], g[2]};
  if (fields & runtime::kSetPrompt) {
    std::memcpy(out.prompt.data(), text, n);
    out.prompt[n] = '\0';
  }
  // The runtime's own check, so the two can never disagree on what reaches the player.
  switch (runtime::validate(out)) {
    case runtime::CommandRejection::none: return E::none;
    case runtime::CommandRejection::non_finite: return E::non_finite;
    case runtime::CommandRejection::unknown_action: return E::unknown_action;
    case runtime::CommandRejection::unknown_field: return E::unknown_fields;
    case runtime::CommandRejection::bad_prompt:
    case runtime::CommandRejection::queue_full: return E::bad_prompt;
  }
  return E::bad_prompt;
}

}  // namespace pamor::lcm
