// The executed-affect monitor fed a real clip (g1-moves B_HandsUp, 60 fps) as a robot would report
// it, state by state: with the true pelvis position its windows must be the offline labeller's
// primitive labels of the same clip (resampled to 20 Hz the same way); with the pelvis estimated
// from the joints and the IMU alone they must stay close; a 50 Hz state stream gives the same
// windows as 60 Hz; a NaN state is ignored; on_state allocates nothing.
#define EIGEN_RUNTIME_NO_MALLOC
#include "../support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "pamor/affect/va_stats.hpp"
#include "pamor/kinematics/ground_contact.hpp"
#include "pamor/model/model_folder.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"
#include "pamor/runtime/affect_monitor.hpp"

namespace {

using namespace pamor;
using namespace pamor::runtime;

const char* kClip = PAMOR_ASSETS_DIR "/motions/g1-moves/B_HandsUp.csv";

runtime::JointState state_of(const Pose& p) {
  runtime::JointState s;
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) s.q[i] = float(p.q[i]);
  const Quat<double> q = p.root_rot.normalized();
  s.imu_quat_wxyz = {float(q.w()), float(q.x()), float(q.y()), float(q.z())};
  return s;
}

struct Fixture {
  Motion clip = read_motion_csv(kClip, 60.0);
  Motion at20 = resample(clip, 20.0);
  affect::VaStats stats = affect::compute_va_stats(affect::compute_cues(at20.frames, 20.0));
  std::vector<affect::VaLabel> offline = affect::label_clip_primitives(at20.frames, 20.0, stats);
};

std::vector<ExecutedAffect> run(AffectMonitor& m, const Motion& m_in, bool truth) {
  std::vector<ExecutedAffect> out;
  for (std::size_t k = 0; k < m_in.frames.size(); ++k) {
    const Pose& p = m_in.frames[k];
    const double root[3] = {p.root_pos.x(), p.root_pos.y(), p.root_pos.z()};
    m.on_state(state_of(p), double(k) / m_in.fps, truth ? root : nullptr);
    ExecutedAffect e;
    while (m.pop(e)) out.push_back(e);
  }
  return out;
}

TEST(AffectMonitor, WithTheTrueRootItIsTheOfflineLabeller) {
  Fixture f;
  ASSERT_GT(f.offline.size(), 5u);
  AffectMonitor m(f.stats);
  const auto w = run(m, f.clip, true);
  ASSERT_EQ(w.size(), f.offline.size());
  double spread = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    EXPECT_EQ(w[k].window, k);
    EXPECT_EQ(w[k].root, RootSource::ground_truth);
    EXPECT_NEAR(w[k].valence, f.offline[k].v, 2e-4) << k;  // float joint angles, as a robot reports them
    EXPECT_NEAR(w[k].arousal, f.offline[k].a, 2e-4) << k;
    EXPECT_NEAR(w[k].t_end, (8.0 * double(k) + 9.0) / 20.0, 1e-9);
    spread = std::max(spread, std::fabs(f.offline[k].v - f.offline[0].v) + std::fabs(f.offline[k].a - f.offline[0].a));
  }
  EXPECT_GT(spread, 0.3);  // the clip's affect varies: matching it is not matching a constant
}

TEST(AffectMonitor, AFiftyHertzStreamGivesTheSameWindows) {
  Fixture f;
  const Motion at50 = resample(f.clip, 50.0);
  AffectMonitor m60(f.stats), m50(f.stats);
  const auto a = run(m60, f.clip, true), b = run(m50, at50, true);
  ASSERT_GE(a.size(), b.size());
  ASSERT_GE(b.size() + 1, a.size());
  // Two interpolations (60 -> 50 -> 20 Hz) instead of one: close, not equal.
  for (std::size_t k = 0; k < b.size(); ++k) {
    EXPECT_NEAR(a[k].valence, b[k].valence, 0.02) << k;
    EXPECT_NEAR(a[k].arousal, b[k].arousal, 0.05) << k;
  }
}

TEST(AffectMonitor, EstimatedRootFollowsTheTrueOne) {
  Fixture f;
  // The shipped model's statistics: the pelvis height's spread over its corpus is 2 cm, so a 1 cm
  // error in the height moves valence by about 0.2. A robot's soles are on its floor; the clip's
  // are not exactly on z = 0, so the truth here is the clip with each frame's lower sole put on the
  // floor: the height is then what the estimate computes, and what is compared is the stance-foot
  // odometry of the horizontal motion (the speed and acceleration cues).
  const affect::VaStats stats = model::ModelFolder::open(PAMOR_SHIPPED_MODEL).va_stats;
  Motion grounded = f.clip;
  const G1Kinematics<double> fk;
  double worst_offset = 0;
  for (Pose& p : grounded.frames) {
    const double low = lowest_sole_point(p, fk);
    worst_offset = std::max(worst_offset, std::fabs(low));
    p.root_pos.z() -= low;
  }
  AffectMonitor truth(stats), est(stats);
  const auto a = run(truth, grounded, true), b = run(est, f.clip, false);
  ASSERT_EQ(a.size(), b.size());
  double worst_v = 0, worst_a = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(b[k].root, RootSource::estimated);
    worst_v = std::max(worst_v, double(std::fabs(a[k].valence - b[k].valence)));
    worst_a = std::max(worst_a, double(std::fabs(a[k].arousal - b[k].arousal)));
  }
  std::printf("clip soles up to %.4f m off the floor; estimated vs grounded true root: worst valence difference %.4f, "
              "arousal %.4f over %zu windows\n", worst_offset, worst_v, worst_a, a.size());
  EXPECT_LT(worst_v, 2e-3);  // the same height; valence has no speed term
  EXPECT_LT(worst_a, 0.05);  // odometry: the clip's feet slide a little where the estimate assumes they do not
}

TEST(AffectMonitor, BadStatesAreIgnoredAndNothingIsAllocated) {
  Fixture f;
  AffectMonitor m(f.stats);
  JointState bad = state_of(f.clip.frames[0]);
  bad.q[4] = std::numeric_limits<float>::quiet_NaN();
  const long before = pamor::test::g_allocations.load();
  std::size_t windows = 0;
  for (std::size_t k = 0; k < f.clip.frames.size(); ++k) {
    const double t = double(k) / 60.0;
    if (k % 5 == 2) m.on_state(bad, t);  // skipped: the next good state interpolates across it
    m.on_state(state_of(f.clip.frames[k]), t + 1e-4);
    ExecutedAffect e;
    while (m.pop(e)) {
      ++windows;
      ASSERT_TRUE(std::isfinite(e.valence) && std::isfinite(e.arousal));
    }
  }
  EXPECT_EQ(pamor::test::g_allocations.load(), before);
  EXPECT_EQ(windows, f.offline.size());
}

}  // namespace
