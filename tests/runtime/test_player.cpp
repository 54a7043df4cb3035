// The Player on the shipped trained model: at 20 Hz its frames are the Generator's own poses (the
// same seed and prompt, after the fade-in of the first primitive); at 200 Hz the curve is C1 (the
// frame-to-frame differences match the reported velocities, boundaries included); commands take
// effect at a primitive boundary and the frame says where; bad commands are counted and dropped;
// hold ramps to rest and resume plays on; stop finishes; step() allocates nothing.
#define EIGEN_RUNTIME_NO_MALLOC
#include "../support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "pamor/runtime/player.hpp"

namespace {

using namespace pamor;
using Player = runtime::Player<model::SmallPreset>;

Player::Options options(double rate) {
  Player::Options o;
  o.rate_hz = rate;
  o.lead_s = 0.35;  // a loaded test machine (or a sanitizer build) still meets the deadline
  o.prompt = "walk forward";
  o.valence = 0.2f;
  o.arousal = -0.3f;
  o.seed = 11;
  return o;
}

// Steps in real time, so the generation thread has the time a robot loop would give it. While the
// stream plays it also waits, as a simulated clock would, for a primitive the generation thread is
// still making: on a loaded machine (CI runs two test processes on two cores) a late primitive would
// otherwise insert a starving frame and shift the frame arithmetic these tests check. Whether the
// generator keeps up in real time is the benchmark's question (`pamor bench`), not a unit test's.
const runtime::StreamFrame& step_paced(Player& p) {
  std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / p.rate_hz()));
  const runtime::StreamFrame& f = p.step();
  const auto t0 = std::chrono::steady_clock::now();
  while (f.state == runtime::StreamState::playing && p.generating() &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  return f;
}

TEST(Player, At20HzTheFramesAreTheGeneratorsPoses) {
  auto player = Player::load(PAMOR_SHIPPED_MODEL, options(20.0));
  auto gen = Generator<model::SmallPreset>::load(PAMOR_SHIPPED_MODEL);
  gen->set_prompt("walk forward");
  gen->set_valence(0.2f);
  gen->set_arousal(-0.3f);
  gen->set_seed(11);
  RobotPose<float> standing;
  standing.root_pos = Vec3<float>(0.0f, 0.0f, 0.793f);
  gen->reset(standing);
  std::vector<RobotPose<float>> expected;
  for (int k = 0; k < 5; ++k)
    for (const RobotPose<float>& f : gen->next().frames) expected.push_back(f);
  player->start();
  for (std::size_t i = 0; i < expected.size() - 2; ++i) {
    const runtime::StreamFrame& f = step_paced(*player);
    ASSERT_EQ(f.sequence, i);
    ASSERT_EQ(f.state, runtime::StreamState::playing) << i;
    EXPECT_EQ(f.primitive, i / 8) << i;
    if (i < 8) continue;  // the first primitive fades in from the standing pose
    EXPECT_EQ(f.pose.q, expected[i].q) << "frame " << i;
    EXPECT_EQ(f.pose.root_pos, expected[i].root_pos) << "frame " << i;
    EXPECT_NEAR(std::abs(f.pose.root_rot.dot(expected[i].root_rot)), 1.0f, 1e-6f) << "frame " << i;
  }
  EXPECT_EQ(player->status().deadline_misses, 0u);
  runtime::PrimitiveTelemetry t;
  std::size_t records = 0;
  while (player->pop_telemetry(t)) {
    EXPECT_EQ(t.primitive, records);
    EXPECT_EQ(t.first_sequence, records * 8);
    EXPECT_GT(t.generation_ms, 0.0f);
    EXPECT_TRUE(std::abs(t.valence_measured) <= 1.0f && std::abs(t.arousal_measured) <= 1.0f);
    ++records;
  }
  EXPECT_GE(records, 4u);
}

TEST(Player, At200HzTheCurveIsC1AcrossPrimitiveBoundaries) {
  auto player = Player::load(PAMOR_SHIPPED_MODEL, options(200.0));
  player->start();
  const double dt = 1.0 / 200.0;
  std::vector<runtime::StreamFrame> f;
  for (int i = 0; i < 400; ++i) f.push_back(step_paced(*player));  // 2 s, five boundaries
  ASSERT_EQ(player->status().deadline_misses, 0u);
  double worst = 0.0, largest_qd = 0.0;
  for (std::size_t i = 1; i + 1 < f.size(); ++i)
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
      const double central = (double(f[i + 1].pose.q[j]) - double(f[i - 1].pose.q[j])) / (2 * dt);
      worst = std::max(worst, std::abs(central - double(f[i].qd[j])));
      largest_qd = std::max(largest_qd, std::abs(double(f[i].qd[j])));
    }
  // A velocity jump of v at a knot would show as an error of v / 2 in the central difference.
  std::printf("largest joint speed %.3f rad/s, worst central-difference error %.4f rad/s\n", largest_qd, worst);
  EXPECT_GT(largest_qd, 0.2);
  EXPECT_LT(worst, 0.05 * largest_qd + 0.02);
}

TEST(Player, CommandsTakeEffectAtABoundaryAndTheFrameSaysWhere) {
  auto player = Player::load(PAMOR_SHIPPED_MODEL, options(50.0));
  runtime::CommandPort port = player->open_port();
  player->start();
  for (int i = 0; i < 30; ++i) step_paced(*player);
  runtime::Command c = runtime::Command::affect(0.8f, 0.9f);
  c.utime = 1234;
  ASSERT_TRUE(port.send(c));
  runtime::Command bad = runtime::Command::affect(std::numeric_limits<float>::quiet_NaN(), 0.0f);
  ASSERT_TRUE(port.send(bad));
  runtime::Command empty_prompt;
  empty_prompt.fields = runtime::kSetPrompt;  // and no text
  ASSERT_TRUE(port.send(empty_prompt));
  std::uint64_t changed_at = 0;
  std::uint64_t primitive_at_change = 0;
  for (int i = 0; i < 100 && changed_at == 0; ++i) {
    const runtime::StreamFrame& f = step_paced(*player);
    if (f.command == 1) {
      changed_at = f.sequence;
      primitive_at_change = f.primitive;
      EXPECT_FLOAT_EQ(f.valence, 0.8f);
      EXPECT_FLOAT_EQ(f.arousal, 0.9f);
    } else {
      EXPECT_FLOAT_EQ(f.valence, 0.2f);
    }
  }
  ASSERT_GT(changed_at, 30u) << "the command never took effect";
  // The frame where the count changes is the first of a primitive: 20 knots per second at 50 Hz,
  // so primitive k starts at frame 20 k (knot 8 k).
  ASSERT_EQ(player->status().deadline_misses, 0u);
  EXPECT_EQ(changed_at, primitive_at_change * 20);
  const runtime::PlayerStatus s = player->status();
  EXPECT_EQ(s.commands_applied, 1u);
  EXPECT_EQ(s.commands_rejected, 2u);
  runtime::PrimitiveTelemetry t, newest;
  while (player->pop_telemetry(t)) newest = t;
  EXPECT_EQ(newest.last_command_utime, 1234u);
}

TEST(Player, SteppedFasterThanRealTimeItMissesNothingIfTheCallerWaitsWhileGenerating) {
  // Simulated time (pamor affect-sim): 500 Hz frames as fast as the CPU allows. Waiting while
  // generating() holds gives every primitive in time; not waiting starves the stream.
  for (const bool wait : {true, false}) {
    auto player = Player::load(PAMOR_SHIPPED_MODEL, options(500.0));
    player->start();
    bool asked = false;
    for (int i = 0; i < 2000; ++i) {  // 4 s of stream: 10 primitives
      const runtime::StreamFrame& f = player->step();
      if (wait) {
        ASSERT_EQ(f.state, runtime::StreamState::playing) << i;
      }
      asked |= player->generating();
      const auto t0 = std::chrono::steady_clock::now();
      while (wait && player->generating()) {
        ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(30));
        std::this_thread::yield();
      }
    }
    EXPECT_TRUE(asked);
    if (wait) {
      EXPECT_EQ(player->status().deadline_misses, 0u);
      EXPECT_GE(player->status().primitives, 10u);
    } else {
      EXPECT_GT(player->status().deadline_misses, 0u);
    }
  }
}

TEST(Player, HoldRampsToRestResumePlaysOnStopFinishes) {
  auto player = Player::load(PAMOR_SHIPPED_MODEL, options(50.0));
  runtime::CommandPort port = player->open_port();
  player->start();
  for (int i = 0; i < 25; ++i) step_paced(*player);
  ASSERT_TRUE(port.send(runtime::Command::of(runtime::CommandAction::hold)));
  int held = 0;
  runtime::StreamFrame last;
  for (int i = 0; i < 120 && held < 20; ++i) {
    last = step_paced(*player);
    if (last.state == runtime::StreamState::held) ++held;
  }
  ASSERT_EQ(held, 20) << "never held";
  for (float v : last.qd) EXPECT_EQ(v, 0.0f);  // 20 frames = 0.4 s > the 0.1 s ramp
  const runtime::StreamFrame still = step_paced(*player);
  EXPECT_EQ(still.pose.q, last.pose.q);
  ASSERT_TRUE(port.send(runtime::Command::of(runtime::CommandAction::resume)));
  bool playing = false;
  for (int i = 0; i < 60 && !playing; ++i) playing = step_paced(*player).state == runtime::StreamState::playing;
  EXPECT_TRUE(playing);
  EXPECT_EQ(player->status().deadline_misses, 0u);
  ASSERT_TRUE(port.send(runtime::Command::of(runtime::CommandAction::stop)));
  for (int i = 0; i < 200 && !player->finished(); ++i) step_paced(*player);
  EXPECT_TRUE(player->finished());
  EXPECT_EQ(player->step().state, runtime::StreamState::stopped);
}

TEST(Player, RunControlLoopStopsOnTheFlagAndTheDuration) {
  auto player = Player::load(PAMOR_SHIPPED_MODEL, options(100.0));
  player->start();
  std::atomic<bool> stop{false};
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t n = runtime::run_control_loop(*player, nullptr, 0, nullptr, 0, stop, 0.5);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(n, 50u);
  EXPECT_GT(s, 0.45);
}

TEST(Player, StepAllocatesNothing) {
  auto player = Player::load(PAMOR_SHIPPED_MODEL, options(50.0));
  runtime::CommandPort port = player->open_port();
  player->start();
  for (int i = 0; i < 5; ++i) step_paced(*player);
  long allocations = 0;
  {
    test::NoAllocationScope scope;  // counts every thread: the generation thread's next() too
    for (int i = 0; i < 60; ++i) {
      if (i == 10) port.send(runtime::Command::affect(-0.5f, 0.5f));
      step_paced(*player);
    }
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0);
}

TEST(Player, BadOptionsAreRefused) {
  Player::Options o = options(10.0);
  EXPECT_THROW(Player::load(PAMOR_SHIPPED_MODEL, o), Error);
  o = options(50.0);
  o.prompt.clear();
  EXPECT_THROW(Player::load(PAMOR_SHIPPED_MODEL, o), Error);
  auto p = Player::load(PAMOR_SHIPPED_MODEL, options(50.0));
  for (std::size_t i = 0; i < runtime::kMaxCommandPorts; ++i) p->open_port();
  EXPECT_THROW(p->open_port(), Error);
  p->start();
  EXPECT_THROW(p->start(), Error);
}

}  // namespace
