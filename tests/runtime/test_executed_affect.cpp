// The executed-affect tap between operator sources, the robot's states and the Player: open loop it
// forwards every command as it is and reports each window; closed loop it keeps the operator's
// valence and arousal as the target, forwards the rest (a prompt, a stop), and sends the loop's
// command once per window. Fed a vendored clip as the robot's states; the Player's side is a
// command queue the test reads. With the loop closed and a true root given, the control thread's
// side allocates nothing.
#define EIGEN_RUNTIME_NO_MALLOC
#include "../support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "pamor/affect/va_stats.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/runtime/executed_affect.hpp"

namespace {

using namespace pamor;
using namespace pamor::runtime;

struct Rig {
  Motion clip = read_motion_csv(PAMOR_ASSETS_DIR "/motions/g1-moves/B_HandsUp.csv", 60.0);
  affect::VaStats stats = affect::compute_va_stats(affect::compute_cues(clip.frames, 60.0));
  CommandQueue to_player;
  std::atomic<std::uint64_t> dropped{0};
  CommandPort player_port{&to_player, &dropped};

  // Plays the clip's first `n` frames as robot states at 60 Hz through the tap.
  void play(ExecutedAffectTap& tap, std::size_t n, std::vector<ExecutedAffectReport>& reports, double* root = nullptr) {
    StreamFrame f;
    f.valence = 0.25f, f.arousal = -0.5f, f.valence_measured = 0.2f, f.arousal_measured = -0.4f;
    for (std::size_t k = 0; k < n && k < clip.frames.size(); ++k) {
      JointState s;
      const Pose& p = clip.frames[k];
      for (std::size_t i = 0; i < g1::kNumJoints; ++i) s.q[i] = float(p.q[i]);
      s.imu_quat_wxyz = {float(p.root_rot.w()), float(p.root_rot.x()), float(p.root_rot.y()), float(p.root_rot.z())};
      if (root) root[0] = p.root_pos.x(), root[1] = p.root_pos.y(), root[2] = p.root_pos.z();
      tap.on_tick(&s, f, double(k) / 60.0);
      ExecutedAffectReport r;
      while (tap.pop_report(r)) {
        if (reports.size() < reports.capacity()) reports.push_back(r);
      }
    }
  }
  std::vector<Command> drained() {
    std::vector<Command> out;
    Command c;
    while (to_player.pop(c)) out.push_back(c);
    return out;
  }
};

TEST(ExecutedAffectTap, OpenLoopForwardsCommandsAndReportsEachWindow) {
  Rig rig;
  ExecutedAffectTap tap(rig.stats, rig.player_port, false, 0.25f, -0.5f);
  CommandPort op = tap.source_port(0);
  ASSERT_TRUE(op.send(Command::affect(0.7f, 0.1f)));
  std::vector<ExecutedAffectReport> reports;
  reports.reserve(64);
  rig.play(tap, 200, reports);  // 3.3 s: 8 windows
  const auto sent = rig.drained();
  ASSERT_EQ(sent.size(), 1u);  // the operator's command, as it was, and nothing of the tap's own
  EXPECT_EQ(sent[0].fields, std::uint32_t(kSetValence | kSetArousal));
  EXPECT_FLOAT_EQ(sent[0].valence, 0.7f);
  ASSERT_EQ(reports.size(), 8u);
  for (const auto& r : reports) {
    EXPECT_FALSE(r.loop);
    EXPECT_EQ(r.executed.root, RootSource::estimated);
    EXPECT_FLOAT_EQ(r.commanded_v, 0.25f);
    EXPECT_FLOAT_EQ(r.generated_a, -0.4f);
  }
}

TEST(ExecutedAffectTap, ClosedLoopTakesTheAffectAsTargetAndSendsOneCommandAWindow) {
  Rig rig;
  ExecutedAffectTap tap(rig.stats, rig.player_port, true, 0.0f, 0.0f);
  CommandPort op = tap.source_port(1);
  Command c = Command::affect(0.6f, -0.2f);
  ASSERT_TRUE(c.set_prompt("bow"));
  ASSERT_TRUE(op.send(c));
  ASSERT_TRUE(op.send(Command::affect(0.3f, 0.0f)));  // only a new target: nothing to forward
  std::vector<ExecutedAffectReport> reports;
  reports.reserve(64);
  rig.play(tap, 200, reports);
  const auto sent = rig.drained();
  ASSERT_EQ(reports.size(), 8u);
  ASSERT_EQ(sent.size(), 1u + reports.size());
  EXPECT_EQ(sent[0].fields, std::uint32_t(kSetPrompt));  // the prompt went on, its affect did not
  EXPECT_STREQ(sent[0].prompt.data(), "bow");
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const auto& r = reports[k];
    EXPECT_TRUE(r.loop);
    EXPECT_FLOAT_EQ(r.target_v, 0.3f);
    EXPECT_FLOAT_EQ(r.target_a, 0.0f);
    const Command& u = sent[1 + k];
    EXPECT_EQ(u.fields, std::uint32_t(kSetValence | kSetArousal));
    EXPECT_FLOAT_EQ(u.valence, r.loop_v);
    EXPECT_FLOAT_EQ(u.arousal, r.loop_a);
    EXPECT_GE(u.valence, -1.0f);
    EXPECT_LE(u.valence, 1.0f);
  }
  // The clip does not respond to the commands (a plant of gain 0): each command is the PI law on the
  // executed values reported so far, u_k = T + kp e_k + ki (e_0 + ... + e_k), while unsaturated.
  const AffectLoopGains g;
  double sum_v = 0, sum_a = 0;
  std::size_t checked = 0;
  for (const auto& r : reports) {
    const double ev = 0.3 - r.executed.valence, ea = 0.0 - r.executed.arousal;
    sum_v += ev, sum_a += ea;
    if (r.saturated_v || r.saturated_a) break;
    EXPECT_NEAR(r.loop_v, std::clamp(0.3 + g.kp * ev + g.ki * sum_v, -1.0, 1.0), 1e-5);
    EXPECT_NEAR(r.loop_a, std::clamp(0.0 + g.kp * ea + g.ki * sum_a, -1.0, 1.0), 1e-5);
    ++checked;
  }
  EXPECT_GE(checked, 3u);
}

TEST(ExecutedAffectTap, ClosedLoopWithTheTrueRootAllocatesNothingOnTheControlThread) {
  Rig rig;
  ExecutedAffectTap tap(rig.stats, rig.player_port, true, 0.4f, 0.2f);
  double root[3] = {0, 0, 0};
  tap.use_true_root(root);
  std::vector<ExecutedAffectReport> reports;
  reports.reserve(64);
  std::size_t commands = 0;
  const long before = pamor::test::g_allocations.load();
  {
    // The whole clip (7.4 s, 18 windows), the player's side drained as the Player would.
    StreamFrame f;
    for (std::size_t k = 0; k < rig.clip.frames.size(); ++k) {
      JointState s;
      const Pose& p = rig.clip.frames[k];
      for (std::size_t i = 0; i < g1::kNumJoints; ++i) s.q[i] = float(p.q[i]);
      s.imu_quat_wxyz = {float(p.root_rot.w()), float(p.root_rot.x()), float(p.root_rot.y()), float(p.root_rot.z())};
      root[0] = p.root_pos.x(), root[1] = p.root_pos.y(), root[2] = p.root_pos.z();
      tap.on_tick(&s, f, double(k) / 60.0);
      ExecutedAffectReport r;
      while (tap.pop_report(r))
        if (reports.size() < reports.capacity()) reports.push_back(r);
      Command c;
      while (rig.to_player.pop(c)) ++commands;
    }
  }
  EXPECT_EQ(pamor::test::g_allocations.load(), before);
  ASSERT_GE(reports.size(), 17u);
  EXPECT_EQ(commands, reports.size());  // one loop command a window
  for (const auto& r : reports) EXPECT_EQ(r.executed.root, RootSource::ground_truth);
}

}  // namespace
