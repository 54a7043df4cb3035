// The LCM messages on memq:// (one lcm::LCM instance publishes and is handled by the test, so
// nothing touches the network): round trips of frame_t, status_t and command_t through the sinks
// and the receiver, and every reason a received command is dropped, from bytes written by hand
// after LCM's encoding rules (big-endian numbers, strings as int32 length with the NUL, then the
// bytes and the NUL), independently of lcm-gen's code.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "pamor/lcm/command_receiver.hpp"
#include "pamor/lcm/messages.hpp"
#include "pamor/lcm/sinks.hpp"

namespace {

using namespace pamor;
namespace pl = pamor::lcm;

// Bytes of a command_t as LCM lays them out.
struct Bytes {
  std::vector<std::uint8_t> b;
  Bytes& u64(std::uint64_t v) {
    for (int i = 7; i >= 0; --i) b.push_back(std::uint8_t(v >> (8 * i)));
    return *this;
  }
  Bytes& u32(std::uint32_t v) {
    for (int i = 3; i >= 0; --i) b.push_back(std::uint8_t(v >> (8 * i)));
    return *this;
  }
  Bytes& u8(std::uint8_t v) {
    b.push_back(v);
    return *this;
  }
  Bytes& f32(float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    return u32(u);
  }
  Bytes& str(const std::string& s) {
    u32(std::uint32_t(s.size() + 1));
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
    return *this;
  }
};

Bytes command_bytes(std::uint32_t fields, std::uint8_t action, float v, float a, const std::string& prompt,
                    std::uint64_t hash = std::uint64_t(pamor::command_t::getHash())) {
  Bytes x;
  x.u64(hash).u64(1234567).u32(fields).u8(action).f32(v).f32(a).f32(5.0f).f32(2.0f).f32(2.0f).str(prompt);
  return x;
}

struct Capture {
  std::vector<pamor::frame_t> frames;
  std::vector<pamor::status_t> statuses;
  void on_frame(const ::lcm::ReceiveBuffer*, const std::string&, const pamor::frame_t* m) { frames.push_back(*m); }
  void on_status(const ::lcm::ReceiveBuffer*, const std::string&, const pamor::status_t* m) { statuses.push_back(*m); }
};

class lcm_memq : public ::testing::Test {
 protected:
  ::lcm::LCM lcm_{"memq://"};
  runtime::CommandQueue queue_;
  std::atomic<std::uint64_t> queue_dropped_{0};
  runtime::CommandPort port_{&queue_, &queue_dropped_};

  void SetUp() override { ASSERT_TRUE(lcm_.good()); }
  // Dispatches one queued message; fails the test rather than hang when there is none.
  void handle_one() { ASSERT_GT(lcm_.handleTimeout(1000), 0) << "no message was delivered"; }
  void publish(const Bytes& x) { ASSERT_EQ(lcm_.publish(pl::kCommandChannel, x.b.data(), unsigned(x.b.size())), 0); }
};

TEST_F(lcm_memq, frame_round_trip) {
  Capture cap;
  lcm_.subscribe(pl::kFrameChannel, &Capture::on_frame, &cap);
  pl::LcmFrameSink sink(lcm_);
  runtime::StreamFrame f;
  f.sequence = 41;
  f.primitive = 5;
  f.t = 0.82;
  f.state = runtime::StreamState::starving;
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) f.pose.q[j] = 0.01f * float(j) - 0.1f, f.qd[j] = -0.5f + 0.03f * float(j);
  f.pose.root_pos = {0.1f, -0.2f, 0.78f};
  f.pose.root_rot = Quat<float>(0.9f, 0.1f, -0.3f, 0.2f).normalized();  // w, x, y, z
  f.valence = 0.5f, f.arousal = -0.25f, f.valence_measured = 0.4f, f.arousal_measured = -0.1f;
  f.command = 3;
  const std::int64_t before = pl::wall_utime();
  sink.on_frame(f);
  handle_one();
  ASSERT_EQ(cap.frames.size(), 1u);
  EXPECT_EQ(sink.published(), 1u);
  const pamor::frame_t& m = cap.frames[0];
  EXPECT_GE(m.utime, before);
  EXPECT_LE(m.utime, pl::wall_utime());
  EXPECT_EQ(m.sequence, 41);
  EXPECT_EQ(m.primitive, 5);
  EXPECT_EQ(m.state, 1);
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    EXPECT_EQ(m.q[j], f.pose.q[j]);
    EXPECT_EQ(m.qd[j], f.qd[j]);
  }
  EXPECT_EQ(m.root_pos[2], 0.78f);
  // x, y, z, w: the w-first constructor above put w = 0.9 (before normalising) last.
  EXPECT_EQ(m.root_quat[0], f.pose.root_rot.x());
  EXPECT_EQ(m.root_quat[3], f.pose.root_rot.w());
  EXPECT_GT(m.root_quat[3], 0.9f);
  EXPECT_EQ(m.valence, 0.5f);
  EXPECT_EQ(m.arousal, -0.25f);
  EXPECT_EQ(m.valence_measured, 0.4f);
  EXPECT_EQ(m.arousal_measured, -0.1f);
  EXPECT_EQ(m.command, 3);
}

TEST_F(lcm_memq, status_round_trip) {
  Capture cap;
  lcm_.subscribe("MY_STATUS", &Capture::on_status, &cap);
  pl::LcmStatusSink sink(lcm_, "weights/pamor-small", "MY_STATUS", "panels16 avx2+fma");
  runtime::PlayerStatus s;
  s.rate_hz = 50.0;
  s.frames = 200, s.primitives = 11, s.deadline_misses = 1;
  s.commands_applied = 2, s.commands_rejected = 3, s.commands_dropped = 4;
  s.generation_ms_last = 12.5f, s.generation_ms_max = 40.25f;
  s.state = runtime::StreamState::held;
  s.valence = -0.5f, s.arousal = 0.75f, s.valence_measured = -0.4f, s.arousal_measured = 0.6f;
  sink.on_primitive(runtime::PrimitiveTelemetry{});  // publishes nothing
  sink.on_status(s);
  handle_one();
  ASSERT_EQ(cap.statuses.size(), 1u);
  const pamor::status_t& m = cap.statuses[0];
  EXPECT_EQ(m.rate_hz, 50.0);
  EXPECT_EQ(m.frames, 200);
  EXPECT_EQ(m.primitives, 11);
  EXPECT_EQ(m.deadline_misses, 1);
  EXPECT_EQ(m.commands_applied, 2);
  EXPECT_EQ(m.commands_rejected, 3);
  EXPECT_EQ(m.commands_dropped, 4);
  EXPECT_EQ(m.generation_ms_last, 12.5f);
  EXPECT_EQ(m.generation_ms_max, 40.25f);
  EXPECT_EQ(m.state, 2);
  EXPECT_EQ(m.valence, -0.5f);
  EXPECT_EQ(m.arousal_measured, 0.6f);
  EXPECT_EQ(m.kernel, "panels16 avx2+fma");
  EXPECT_EQ(m.model, "weights/pamor-small");
  EXPECT_EQ(lcm_.handleTimeout(0), 0) << "on_primitive published something";
}

TEST_F(lcm_memq, command_round_trip) {
  pl::LcmCommandReceiver rx(lcm_, port_);
  runtime::Command c = runtime::Command::affect(0.75f, -0.5f);
  ASSERT_TRUE(c.set_prompt("wave right hand"));
  c.fields |= runtime::kSetGuidance;
  c.guidance = {4.0f, 1.5f, 2.5f};
  c.action = runtime::CommandAction::reset;
  c.utime = 987654321;
  pamor::command_t msg;
  pl::to_message(c, msg);
  // lcm-gen's encoder and the layout written by hand agree byte for byte.
  std::vector<std::uint8_t> generated(std::size_t(msg.getEncodedSize()));
  ASSERT_EQ(msg.encode(generated.data(), 0, int(generated.size())), int(generated.size()));
  Bytes hand;
  hand.u64(std::uint64_t(pamor::command_t::getHash())).u64(987654321).u32(runtime::kSetPrompt | runtime::kSetValence |
                                                                          runtime::kSetArousal | runtime::kSetGuidance);
  hand.u8(3).f32(0.75f).f32(-0.5f).f32(4.0f).f32(1.5f).f32(2.5f).str("wave right hand");
  EXPECT_EQ(generated, hand.b);

  ASSERT_EQ(lcm_.publish(pl::kCommandChannel, &msg), 0);
  handle_one();
  EXPECT_EQ(rx.received(), 1u);
  EXPECT_EQ(rx.accepted(), 1u);
  EXPECT_EQ(rx.dropped_total(), 0u);
  runtime::Command got;
  ASSERT_TRUE(queue_.pop(got));
  EXPECT_EQ(got.utime, 987654321u);
  EXPECT_EQ(got.fields, c.fields);
  EXPECT_EQ(got.action, runtime::CommandAction::reset);
  EXPECT_EQ(got.valence, 0.75f);
  EXPECT_EQ(got.arousal, -0.5f);
  EXPECT_EQ(got.guidance, c.guidance);
  EXPECT_STREQ(got.prompt.data(), "wave right hand");
  EXPECT_FALSE(queue_.pop(got));
}

TEST_F(lcm_memq, prompt_of_exactly_255_bytes_is_taken) {
  pl::LcmCommandReceiver rx(lcm_, port_);
  publish(command_bytes(runtime::kSetPrompt, 0, 0, 0, std::string(runtime::kMaxPromptBytes, 'a')));
  handle_one();
  EXPECT_EQ(rx.accepted(), 1u);
  runtime::Command got;
  ASSERT_TRUE(queue_.pop(got));
  EXPECT_EQ(std::strlen(got.prompt.data()), runtime::kMaxPromptBytes);
}

struct BadCase {
  const char* name;
  Bytes bytes;
  pl::CommandDecodeError why;
};

TEST_F(lcm_memq, every_bad_message_is_counted_and_dropped) {
  using E = pl::CommandDecodeError;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Bytes good = command_bytes(runtime::kSetValence | runtime::kSetArousal, 0, 0.5f, 0.5f, "");
  Bytes truncated = good;
  truncated.b.resize(good.b.size() - 3);
  Bytes trailing = good;
  trailing.u8(0);
  Bytes zero_len;  // the string's length says 0: not even its NUL
  zero_len.u64(std::uint64_t(pamor::command_t::getHash())).u64(1).u32(0).u8(0).f32(0).f32(0).f32(0).f32(0).f32(0).u32(0);
  Bytes huge_len;  // a length far beyond the message
  huge_len.u64(std::uint64_t(pamor::command_t::getHash())).u64(1).u32(0).u8(0).f32(0).f32(0).f32(0).f32(0).f32(0).u32(0x7fffffff);
  Bytes negative_len;
  negative_len.u64(std::uint64_t(pamor::command_t::getHash())).u64(1).u32(0).u8(0).f32(0).f32(0).f32(0).f32(0).f32(0).u32(0xffffffff);
  Bytes inner_nul = command_bytes(runtime::kSetPrompt, 0, 0, 0, std::string("wave\0bow", 8));
  Bytes guidance_inf;
  guidance_inf.u64(std::uint64_t(pamor::command_t::getHash())).u64(1).u32(runtime::kSetGuidance).u8(0);
  guidance_inf.f32(0).f32(0).f32(1).f32(std::numeric_limits<float>::infinity()).f32(1).str("");
  const std::vector<BadCase> cases = {
      {"wrong hash", command_bytes(runtime::kSetValence, 0, 0.5f, 0, "", std::uint64_t(pamor::frame_t::getHash())), E::wrong_fingerprint},
      {"hash only half there", Bytes{std::vector<std::uint8_t>(good.b.begin(), good.b.begin() + 4)}, E::truncated},
      {"empty", Bytes{}, E::truncated},
      {"truncated", truncated, E::truncated},
      {"trailing byte", trailing, E::trailing_bytes},
      {"zero string length", zero_len, E::truncated},
      {"huge string length", huge_len, E::truncated},
      {"negative string length", negative_len, E::truncated},
      {"NaN valence", command_bytes(runtime::kSetValence, 0, nan, 0, ""), E::non_finite},
      {"NaN arousal", command_bytes(runtime::kSetArousal, 0, 0, nan, ""), E::non_finite},
      {"infinite guidance", guidance_inf, E::non_finite},
      {"long prompt", command_bytes(runtime::kSetPrompt, 0, 0, 0, std::string(runtime::kMaxPromptBytes + 1, 'a')), E::long_prompt},
      {"empty prompt set", command_bytes(runtime::kSetPrompt, 0, 0, 0, ""), E::bad_prompt},
      {"NUL inside prompt", inner_nul, E::bad_prompt},
      {"action 5", command_bytes(0, 5, 0, 0, ""), E::unknown_action},
      {"action -1", command_bytes(0, 0xff, 0, 0, ""), E::unknown_action},
      {"field bit 4", command_bytes(1u << 4, 0, 0, 0, ""), E::unknown_fields},
      {"field bit 31", command_bytes(1u << 31, 0, 0, 0, ""), E::unknown_fields},
  };
  pl::LcmCommandReceiver rx(lcm_, port_);
  std::uint64_t expected_total = 0;
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    const std::uint64_t before = rx.dropped(c.why);
    runtime::Command out;
    EXPECT_EQ(pl::decode_command(c.bytes.b.data(), c.bytes.b.size(), out), c.why);
    publish(c.bytes);
    handle_one();
    EXPECT_EQ(rx.dropped(c.why), before + 1);
    EXPECT_EQ(rx.dropped_total(), ++expected_total);
  }
  EXPECT_EQ(rx.accepted(), 0u);
  EXPECT_EQ(rx.received(), cases.size());
  runtime::Command got;
  EXPECT_FALSE(queue_.pop(got)) << "a bad message reached the player's queue";
  // The same bytes with the fields fixed go through: the cases fail for the reason named.
  publish(good);
  handle_one();
  EXPECT_EQ(rx.accepted(), 1u);
  EXPECT_TRUE(queue_.pop(got));
  EXPECT_EQ(got.valence, 0.5f);
}

TEST_F(lcm_memq, a_full_queue_drops_and_counts) {
  pl::LcmCommandReceiver rx(lcm_, port_);
  const Bytes hold = command_bytes(0, 1, 0, 0, "");
  for (std::size_t i = 0; i <= runtime::CommandQueue::capacity(); ++i) {
    publish(hold);
    handle_one();
  }
  EXPECT_EQ(rx.accepted(), runtime::CommandQueue::capacity());
  EXPECT_EQ(rx.dropped(pl::CommandDecodeError::queue_full), 1u);
  EXPECT_EQ(queue_dropped_.load(), 1u);
}

TEST_F(lcm_memq, the_receiver_thread_delivers_and_stops) {
  pl::LcmCommandReceiver rx(lcm_, port_);
  rx.start();
  EXPECT_THROW(rx.start(), Error);
  publish(command_bytes(0, 4, 0, 0, ""));
  runtime::Command got;
  bool popped = false;
  for (int i = 0; i < 200 && !popped; ++i) {
    popped = queue_.pop(got);
    if (!popped) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(popped);
  EXPECT_EQ(got.action, runtime::CommandAction::stop);
  rx.stop();
  rx.stop();
}

TEST(lcm_messages, decode_never_reads_a_null_buffer) {
  runtime::Command out;
  EXPECT_EQ(pl::decode_command(nullptr, 0, out), pl::CommandDecodeError::truncated);
  for (int e = 0; e < int(pl::kCommandDecodeErrors); ++e) EXPECT_STRNE(pl::reason_text(pl::CommandDecodeError(e)), "unknown");
}

}  // namespace
