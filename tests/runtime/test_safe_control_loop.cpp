// The safe control loop end to end in one process: the shipped model's Player, the safety filter
// and an ideal robot double (it reports back the joint angles it was last commanded). A stalled
// generator (Player::pause_generation) must end in hold, damp and release within the stated
// times; a stop request must too; a frame source that jumps, leaves the joint range and sends NaN
// must still produce only commands inside the limits.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "pamor/runtime/player.hpp"
#include "pamor/runtime/safe_control_loop.hpp"

namespace {

using namespace pamor;
using namespace pamor::runtime;

struct Sent {
  double t;
  JointCommand c;
  SafetyState state;
};

// An ideal robot: every enabled motor is where it was last told to be (arm_sdk: blended by the
// weight over the pose it started in).
class IdealRobot final : public RobotLink {
 public:
  IdealRobot(float start, const SafetyFilter& f) : filter_(f) {
    state_.q.fill(start);
    start_ = state_.q;
    t0_ = std::chrono::steady_clock::now();
    sent_.reserve(4096);
  }
  StatePoll poll_state(JointState& out) noexcept override {
    out = state_;
    return StatePoll::fresh;
  }
  void send(const JointCommand& c) noexcept override {
    for (std::size_t i = 0; i < g1::kNumJoints; ++i)
      if (c.enabled[i]) state_.q[i] = c.weight * c.q[i] + (1.0f - c.weight) * start_[i];
    sent_.push_back({std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(), c, filter_.state()});
  }
  const std::vector<Sent>& sent() const { return sent_; }

 private:
  const SafetyFilter& filter_;
  JointState state_;
  JointArray start_{};
  std::chrono::steady_clock::time_point t0_;
  std::vector<Sent> sent_;
};

double first_time_in(const std::vector<Sent>& s, SafetyState st) {
  for (const Sent& x : s)
    if (x.state == st) return x.t;
  return -1.0;
}

void expect_inside_limits(const std::vector<Sent>& s, const SafetyFilter& f) {
  for (const Sent& x : s)
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      ASSERT_TRUE(std::isfinite(x.c.q[i]));
      ASSERT_GE(x.c.q[i], f.lower(i) - 1e-6f) << i;
      ASSERT_LE(x.c.q[i], f.upper(i) + 1e-6f) << i;
    }
}

TEST(SafeControlLoop, AStalledGeneratorIsHeldThenDampedThenReleased) {
  using Player = Player<model::SmallPreset>;
  Player::Options o;
  o.rate_hz = 50.0;
  o.lead_s = 0.35;
  o.prompt = "wave right hand";
  auto player = Player::load(PAMOR_SHIPPED_MODEL, o);
  player->start();
  SafetyFilter safety(default_safety_config(CommandMode::lowcmd, 50.0));
  IdealRobot robot(0.1f, safety);
  std::atomic<bool> stop{false};
  const double stall_at = 3.0;
  std::thread staller([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(stall_at));
    player->pause_generation(true);
  });
  const SafeLoopResult r = run_safe_control_loop(*player, safety, robot, stop, SafeLoopOptions{20.0, 0.2});
  staller.join();
  player->shutdown();

  const auto& s = robot.sent();
  ASSERT_FALSE(s.empty());
  EXPECT_NEAR(s.front().c.q[18], 0.1f, 1e-6);  // starts where the robot is
  const double hold = first_time_in(s, SafetyState::holding), damp = first_time_in(s, SafetyState::damping),
               stopped = first_time_in(s, SafetyState::stopped);
  // The stream plays out what it holds (the primitive playing and the one ready: up to 0.8 s), then
  // frame_timeout_s (0.2 s); 0.15 s of slack for a loaded machine.
  EXPECT_GT(hold, stall_at) << "the stream starved before the stall: " << r.ticks << " ticks, late " << r.late_ticks;
  EXPECT_LT(hold, stall_at + 0.8 + 0.2 + 0.15);
  EXPECT_NEAR(damp - hold, 0.5, 0.05);
  EXPECT_NEAR(stopped - damp, 1.0, 0.05);
  EXPECT_LT(s.back().t, 20.0);  // ended by the watchdog, not the duration
  EXPECT_EQ(s.back().c.kp[18], 0.0f);
  EXPECT_EQ(s.back().c.kd[18], 1.0f);
  EXPECT_EQ(safety.counters().frame_timeouts, 1u);
  EXPECT_EQ(r.states_rejected, 0u);
  expect_inside_limits(s, safety);
}

// Frames from a script: a jump, a target far outside every joint range, and NaN.
class HostileSource {
 public:
  double rate_hz() const { return 50.0; }
  const StreamFrame& step() noexcept {
    const int k = int(f_.sequence++);
    f_.pose.q.fill(k < 150 ? 0.2f : (k / 10) % 2 ? 6.0f : -6.0f);
    if (k % 7 == 3) f_.pose.q[17] = std::numeric_limits<float>::quiet_NaN();
    return f_;
  }
  bool pop_telemetry(PrimitiveTelemetry&) noexcept { return false; }
  PlayerStatus status() const noexcept { return {}; }
  bool finished() const noexcept { return false; }

 private:
  StreamFrame f_;
};

TEST(SafeControlLoop, HostileFramesAndAStopGiveOnlySafeCommandsAndAnOrderlyRelease) {
  HostileSource source;
  SafetyFilter safety(default_safety_config(CommandMode::arm_sdk, 50.0));
  IdealRobot robot(0.0f, safety);
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(6.0));
    stop.store(true);
  });
  run_safe_control_loop(source, safety, robot, stop, SafeLoopOptions{});
  stopper.join();
  const auto& s = robot.sent();
  ASSERT_GT(s.size(), 300u);
  expect_inside_limits(s, safety);
  double worst_v = 0;
  for (std::size_t k = 1; k < s.size(); ++k)
    for (std::size_t i = 0; i < g1::kNumJoints; ++i)
      worst_v = std::max(worst_v, std::fabs(double(s[k].c.q[i]) - s[k - 1].c.q[i]) * 50.0);
  EXPECT_LE(worst_v, safety.config().max_velocity * (1 + 1e-4));
  EXPECT_GT(safety.counters().non_finite_frames, 0u);
  EXPECT_GT(safety.counters().position_clamps, 0u);
  // Stop at 6 s: hold 0.5 s, then the arm-SDK weight goes 1 -> 0 over 2 s.
  const double hold = first_time_in(s, SafetyState::holding), stopped = first_time_in(s, SafetyState::stopped);
  EXPECT_NEAR(hold, 6.0, 0.1);
  EXPECT_NEAR(stopped - hold, 2.5, 0.05);
  EXPECT_EQ(s.back().c.weight, 0.0f);
  // The weight moves at 1/weight_ramp_s = 0.5 per second of the loop's clock, never in a jump.
  for (std::size_t k = 1; k < s.size(); ++k)
    ASSERT_LE(std::fabs(s[k].c.weight - s[k - 1].c.weight), 0.5 * (s[k].t - s[k - 1].t) + 2e-3) << k;
}

}  // namespace
