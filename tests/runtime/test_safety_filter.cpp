// The safety filter, driven tick by tick with synthetic frames and robot states: the start ramp from
// a non-zero measured pose, the arm-SDK weight ramps, the limits under jumping / out-of-range / NaN
// targets, the frame and state watchdogs (hold, then damp), recovery, and the orderly stop. Expected
// values are worked from the stated config (rates, limits, timings), not read back from the filter.
#define EIGEN_RUNTIME_NO_MALLOC
#include "../support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pamor/runtime/safety_filter.hpp"

namespace {

using namespace pamor;
using namespace pamor::runtime;

constexpr std::size_t kN = g1::kNumJoints;

StreamFrame frame(float value, StreamState st = StreamState::playing) {
  StreamFrame f;
  f.pose.q.fill(value);
  f.state = st;
  return f;
}

JointState robot(float value) {
  JointState s;
  s.q.fill(value);
  return s;
}

// Checks every invariant a command must satisfy, relative to the previous one.
struct InvariantChecker {
  const SafetyFilter& f;
  double dt;
  bool have = false;
  JointArray q{}, v{};
  double worst_v = 0, worst_a = 0;
  int ticks = 0;
  // The robot at rest at `measured` before the first command.
  void start_at(float measured) {
    q.fill(measured);
    v.fill(0.0f);
    have = true;
  }
  void check(const JointCommand& c) {
    const auto& cfg = f.config();
    for (std::size_t i = 0; i < kN; ++i) {
      ASSERT_TRUE(std::isfinite(c.q[i]) && std::isfinite(c.dq[i]) && std::isfinite(c.kp[i]) && std::isfinite(c.kd[i]));
      // Inside the limits, or (a robot that starts outside the margin) never further out than before.
      const float out = std::max({0.0f, f.lower(i) - c.q[i], c.q[i] - f.upper(i)});
      if (have) {
        const float out_before = std::max({0.0f, f.lower(i) - q[i], q[i] - f.upper(i)});
        ASSERT_LE(out, out_before + 1e-6f) << "joint " << i << " left its limits";
      }
      if (have) {
        const double vi = (double(c.q[i]) - q[i]) / dt;
        worst_v = std::max(worst_v, std::fabs(vi));
        worst_a = std::max(worst_a, std::fabs(vi - v[i]) / dt);
        ASSERT_LE(std::fabs(vi), cfg.max_velocity * (1 + 1e-3)) << "joint " << i;
        ASSERT_LE(std::fabs(vi - v[i]) / dt, cfg.max_acceleration * (1 + 1e-3) + 1e-2) << "joint " << i << " tick " << ticks;
        v[i] = float(vi);
      }
      q[i] = c.q[i];
    }
    ASSERT_GE(c.weight, 0.0f);
    ASSERT_LE(c.weight, 1.0f);
    have = true;
    ++ticks;
  }
};

TEST(SafetyFilter, SendsNothingUntilItKnowsWhereTheRobotIs) {
  SafetyFilter f(default_safety_config(CommandMode::lowcmd, 500));
  EXPECT_EQ(f.tick(0.0), nullptr);
  f.on_frame(frame(0.1f), 0.0);
  EXPECT_EQ(f.tick(0.002), nullptr);  // a frame but no robot state
  f.on_state(robot(0.0f), 0.004);
  EXPECT_NE(f.tick(0.004), nullptr);
  EXPECT_EQ(f.state(), SafetyState::starting);

  SafetyFilter g(default_safety_config(CommandMode::lowcmd, 500));
  g.request_stop(0.0);
  EXPECT_EQ(g.tick(0.0), nullptr);  // never engaged: nothing to release
  EXPECT_TRUE(g.finished());
}

TEST(SafetyFilter, StartRampsFromTheMeasuredPoseToTheStream) {
  const double rate = 500, dt = 1 / rate;
  SafetyFilter f(default_safety_config(CommandMode::lowcmd, rate));
  InvariantChecker inv{f, dt};
  inv.start_at(0.3f);
  // Knees bent at 0.3 rad on the robot, the stream asks for 0.8: 0.5 rad of travel is inside the
  // 2 s minimum at 0.5 rad/s, so the ramp lasts exactly 2 s.
  const float from = 0.3f, to = 0.8f;
  double t = 0;
  f.on_state(robot(from), t);
  f.on_frame(frame(to), t);
  const JointCommand* c = f.tick(t);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->q[3], from, 1e-6);  // the first command is where the robot is
  EXPECT_DOUBLE_EQ(f.start_ramp_s(), 2.0);
  inv.check(*c);
  ASSERT_FALSE(HasFatalFailure());
  double reached = -1, knee_speed = 0, knee_before = c->q[3];
  for (int k = 1; k < int(3.0 * rate); ++k) {
    t = k * dt;
    f.on_state(robot(from), t);  // the state just has to be fresh
    f.on_frame(frame(to), t);
    c = f.tick(t);
    ASSERT_NE(c, nullptr);
    inv.check(*c);
    if (k == int(1.0 * rate)) { EXPECT_NEAR(c->q[3], 0.55, 0.01); }  // smoothstep at half time: halfway
    if (reached < 0 && std::fabs(c->q[3] - to) < 1e-4) reached = t;
    knee_speed = std::max(knee_speed, std::fabs(double(c->q[3]) - knee_before) * rate);
    knee_before = c->q[3];
    ASSERT_EQ(c->kp[3], 100.0f);  // Unitree's knee gain, unchanged through the ramp
    ASSERT_EQ(c->weight, 1.0f);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_TRUE(c->enabled[i]);
  }
  EXPECT_NEAR(reached, 2.0, 0.02);
  EXPECT_EQ(f.state(), SafetyState::tracking);
  EXPECT_NEAR(knee_speed, 0.25 * 1.5, 2e-3);  // smoothstep peaks at 1.5x the mean speed (0.25 rad/s)
}

TEST(SafetyFilter, LongTravelStretchesTheRampToTheStartSpeed) {
  SafetyFilter f(default_safety_config(CommandMode::lowcmd, 50));
  f.on_state(robot(0.0f), 0);
  f.on_frame(frame(1.5f), 0);
  ASSERT_NE(f.tick(0), nullptr);
  // Joint 4 (ankle pitch) stops at 0.5236 - 0.05; the largest travel is 1.5 rad elsewhere.
  EXPECT_NEAR(f.start_ramp_s(), 1.5 / 0.5, 1e-6);
}

TEST(SafetyFilter, ArmSdkRaisesTheWeightFirstAndDrivesOnlyWaistAndArms) {
  const double rate = 50, dt = 1 / rate;
  SafetyFilter f(default_safety_config(CommandMode::arm_sdk, rate));
  std::vector<float> weights;
  std::vector<float> elbow;
  for (int k = 0; k < int(6 * rate); ++k) {
    const double t = k * dt;
    f.on_state(robot(0.2f), t);
    f.on_frame(frame(0.6f), t);
    const JointCommand* c = f.tick(t);
    ASSERT_NE(c, nullptr);
    weights.push_back(c->weight);
    elbow.push_back(c->q[18]);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_EQ(c->enabled[i], i >= kFirstArmSdkJoint) << i;
    if (t < 2.0) { ASSERT_NEAR(c->q[18], 0.2f, 1e-6) << "moved before the weight was up, t=" << t; }
    ASSERT_EQ(c->kp[18], 60.0f);
    ASSERT_EQ(c->kd[18], 1.5f);
  }
  // 0 -> 1 linearly over weight_ramp_s = 2 s, then 1.
  EXPECT_NEAR(weights[0], 0.0f, 1e-6);
  EXPECT_NEAR(weights[50], 0.5f, 1e-3);
  EXPECT_NEAR(weights[100], 1.0f, 1e-6);
  EXPECT_NEAR(weights.back(), 1.0f, 1e-6);
  EXPECT_NEAR(elbow.back(), 0.6f, 1e-4);  // the 2 s pose ramp after the 2 s weight ramp is over
  EXPECT_EQ(f.state(), SafetyState::tracking);
}

TEST(SafetyFilter, JumpingOutOfRangeAndNanTargetsNeverReachTheCommand) {
  const double rate = 500, dt = 1 / rate;
  SafetyFilter f(default_safety_config(CommandMode::lowcmd, rate));
  InvariantChecker inv{f, dt};
  inv.start_at(0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::uint64_t bad_frames = 0;
  for (int k = 0; k < int(10 * rate); ++k) {  // the start ramp takes 3.04 rad / 0.5 rad/s here
    const double t = k * dt;
    f.on_state(robot(0.0f), t);
    StreamFrame fr = frame((k / 50) % 2 ? 4.0f : -4.0f);  // ±4 rad, past every limit, switching every 0.1 s
    if (k % 97 == 13) fr.pose.q[5] = nan;
    if (k % 89 == 13) fr.pose.q[20] = std::numeric_limits<float>::infinity();
    bad_frames += k % 97 == 13 || k % 89 == 13;
    f.on_frame(fr, t);
    const JointCommand* c = f.tick(t);
    ASSERT_NE(c, nullptr);
    inv.check(*c);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(f.state(), SafetyState::tracking);  // a bad frame now and then is not a timeout
  EXPECT_GT(f.counters().position_clamps, 0u);
  EXPECT_GT(f.counters().velocity_limits, 0u);
  EXPECT_GT(f.counters().acceleration_limits, 0u);
  EXPECT_EQ(f.counters().non_finite_frames, bad_frames);
  // It moves as fast as it is allowed to: the velocity limit is reached.
  EXPECT_GT(inv.worst_v, 0.99 * f.config().max_velocity);
}

TEST(SafetyFilter, NoFreshFrameHoldsThenDampsThenStops) {
  const double rate = 500, dt = 1 / rate;
  for (const CommandMode mode : {CommandMode::lowcmd, CommandMode::arm_sdk}) {
    SafetyFilter f(default_safety_config(mode, rate));
    InvariantChecker inv{f, dt};
    inv.start_at(0.1f);
    const double stall = 6.0;  // the generator stalls here (tracking since 4 s in both modes)
    double hold_at = -1, damp_at = -1, stop_at = -1;
    float weight_at_damp = -1;
    for (int k = 0; k < int(10 * rate); ++k) {
      const double t = k * dt;
      f.on_state(robot(0.1f), t);
      // A moving target, so the hold has a velocity to brake.
      f.on_frame(frame(0.3f + 0.2f * float(std::sin(2 * t)), t < stall ? StreamState::playing : StreamState::starving), t);
      const JointCommand* c = f.tick(t);
      ASSERT_NE(c, nullptr);
      inv.check(*c);
      if (hold_at < 0 && f.state() == SafetyState::holding) hold_at = t;
      if (damp_at < 0 && f.state() == SafetyState::damping) damp_at = t, weight_at_damp = c->weight;
      if (stop_at < 0 && f.state() == SafetyState::stopped) stop_at = t;
      if (f.state() == SafetyState::damping) {
        const double s = (t - damp_at) / 1.0;
        ASSERT_NEAR(c->kp[16], 40.0 * (mode == CommandMode::arm_sdk ? 1.5 : 1.0) * std::max(0.0, 1 - s), 1e-3);
        ASSERT_EQ(c->kd[16], mode == CommandMode::arm_sdk ? 1.5f : 1.0f);  // kd kept
      }
      if (f.state() == SafetyState::stopped) {
        ASSERT_EQ(c->kp[16], 0.0f);
        ASSERT_GT(c->kd[16], 0.0f);
        if (mode == CommandMode::arm_sdk) { ASSERT_EQ(c->weight, 0.0f); }
      }
    }
    EXPECT_NEAR(hold_at, stall + 0.2, 2 * dt);       // frame_timeout_s
    EXPECT_NEAR(damp_at, hold_at + 0.5, 2 * dt);     // hold_s
    const double release = mode == CommandMode::arm_sdk ? 2.0 : 1.0;  // the weight ramp outlasts damp_s
    EXPECT_NEAR(stop_at, damp_at + release, 2 * dt);
    if (mode == CommandMode::arm_sdk) { EXPECT_NEAR(weight_at_damp, 1.0f, 2e-3); }
    EXPECT_EQ(f.counters().frame_timeouts, 1u);
    EXPECT_EQ(f.counters().holds, 1u);
    EXPECT_EQ(f.counters().damps, 1u);
    EXPECT_TRUE(f.finished());
  }
}

TEST(SafetyFilter, StaleOrCorruptRobotStateHoldsAndRecoversIfItComesBack) {
  const double rate = 500, dt = 1 / rate;
  SafetyFilter f(default_safety_config(CommandMode::lowcmd, rate));
  InvariantChecker inv{f, dt};
  inv.start_at(0.4f);
  double hold_at = -1, back_at = -1;
  for (int k = 0; k < int(8 * rate); ++k) {
    const double t = k * dt;
    const bool corrupt = t >= 3.0 && t < 3.3;  // 0.3 s of bad CRCs: longer than 0.1 s, shorter than hold
    if (corrupt) f.on_bad_state(t);
    else f.on_state(robot(0.4f), t);
    f.on_frame(frame(0.5f), t);
    const JointCommand* c = f.tick(t);
    ASSERT_NE(c, nullptr);
    inv.check(*c);
    if (hold_at < 0 && f.state() == SafetyState::holding) hold_at = t;
    if (hold_at > 0 && back_at < 0 && f.state() == SafetyState::starting) back_at = t;
  }
  EXPECT_NEAR(hold_at, 3.0 + 0.1, 2 * dt);
  EXPECT_NEAR(back_at, 3.3, 2 * dt);  // the first good state after the fault
  EXPECT_EQ(f.state(), SafetyState::tracking);  // re-ramped (2 s) and tracking again by 8 s
  EXPECT_EQ(f.counters().bad_states, std::uint64_t(0.3 * rate));
  EXPECT_EQ(f.counters().state_timeouts, 1u);
  EXPECT_EQ(f.counters().damps, 0u);

  // Gone for good: hold, then damp.
  SafetyFilter g(default_safety_config(CommandMode::lowcmd, rate));
  double damp_at = -1;
  for (int k = 0; k < int(6 * rate); ++k) {
    const double t = k * dt;
    if (t < 3.0) g.on_state(robot(0.4f), t);
    g.on_frame(frame(0.5f), t);
    ASSERT_NE(g.tick(t), nullptr);
    if (damp_at < 0 && g.state() == SafetyState::damping) damp_at = t;
  }
  EXPECT_NEAR(damp_at, 3.0 + 0.1 + 0.5, 2 * dt);
}

TEST(SafetyFilter, StopIsAnOrderlyHoldDampAndRelease) {
  const double rate = 50, dt = 1 / rate;
  SafetyFilter f(default_safety_config(CommandMode::arm_sdk, rate));
  double stop_at = -1;
  std::vector<SafetyState> seen;
  SafetyEvent e;
  for (int k = 0; k < int(12 * rate) && !f.finished(); ++k) {
    const double t = k * dt;
    f.on_state(robot(0.0f), t);
    f.on_frame(frame(0.2f), t);
    if (k == int(6 * rate)) f.request_stop(t);
    ASSERT_NE(f.tick(t), nullptr);
    while (f.pop_event(e))
      if (e.kind == SafetyEventKind::state_change) seen.push_back(SafetyState(int(e.value)));
    stop_at = t;
  }
  EXPECT_TRUE(f.finished());
  EXPECT_NEAR(stop_at, 6.0 + 0.5 + 2.0, 2 * dt);  // hold_s, then the 2 s weight release
  const std::vector<SafetyState> expected = {SafetyState::engaging, SafetyState::starting, SafetyState::tracking,
                                             SafetyState::holding, SafetyState::damping, SafetyState::stopped};
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(f.last_command().weight, 0.0f);
}

TEST(SafetyFilter, TickAllocatesNothing) {
  SafetyFilter f(default_safety_config(CommandMode::lowcmd, 500));
  f.on_state(robot(0.0f), 0);
  f.on_frame(frame(0.3f), 0);
  const long before = pamor::test::g_allocations.load();
  for (int k = 0; k < 2000; ++k) {
    f.on_state(robot(0.0f), k * 0.002);
    f.on_frame(frame(k % 2 ? 3.0f : -3.0f), k * 0.002);
    f.tick(k * 0.002);
  }
  EXPECT_EQ(pamor::test::g_allocations.load(), before);
}

}  // namespace
