// Per-frame and per-primitive valence-arousal labels against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "affect_test_util.hpp"
#include "pamor/affect/va_labeller.hpp"

namespace {

using pamor::affect::Cues;
using pamor::affect::VaLabel;
using pamor::affect::VaStats;

// The hand set of test_va_stats.cpp: s = 1..5 (mean 3, std sqrt2), bz and theta constant,
// speed = 1,1,1,1,6 (mean 2, std 2), accel = 0,2,4,6,8 (mean 4, std 2 sqrt2);
// q_v = +-0.8 sqrt2, q_a = (-0.5 - 0.8 sqrt2, 1 + 0.8 sqrt2).
std::vector<Cues> hand_rows() {
  auto row = [](double s, double speed, double accel) { return Cues{s, 0.75, -0.1, speed, accel}; };
  return {row(1, 1, 0), row(2, 1, 2), row(3, 1, 4), row(4, 1, 6), row(5, 6, 8)};
}

// v = clip(2 (v_raw - q10) / (q90 - q10) - 1) with q90 - q10 = 1.6 sqrt2:
//   s=1: v_raw = -sqrt2:   2 (-0.2 sqrt2) / (1.6 sqrt2) - 1 = -1.25 -> clipped to -1
//   s=2: v_raw = -1/sqrt2: 2 (0.3 / 1.6) - 1 = -0.625
//   s=3: 0;  s=4: +0.625;  s=5: +1.25 -> clipped to +1
// a (range 1.5 + 1.6 sqrt2): frame 0 a_raw = q10 - 0.2 sqrt2 -> below -1, clipped;
//   frame 1: a_raw - q10 = 0.3 sqrt2 -> 0.6 sqrt2 / (1.5 + 1.6 sqrt2) - 1 = -0.774492...
//   frame 4: a_raw = 2 + sqrt2 > q90 -> clipped to +1.
// numpy gives a = [-1, -0.77449206, -0.39864549, -0.02279892, 1].
TEST(VaLabeller, FrameLabelsByHand) {
  const std::vector<Cues> rows = hand_rows();
  const VaStats st = pamor::affect::compute_va_stats(rows);
  const std::vector<VaLabel> labels = pamor::affect::label_frames(rows, st);
  ASSERT_EQ(labels.size(), 5u);
  const double r2 = std::sqrt(2.0);
  EXPECT_EQ(labels[0].v, -1.0);
  EXPECT_NEAR(labels[1].v, -0.625, 1e-12);
  EXPECT_NEAR(labels[2].v, 0.0, 1e-12);
  EXPECT_NEAR(labels[3].v, 0.625, 1e-12);
  EXPECT_EQ(labels[4].v, 1.0);
  EXPECT_EQ(labels[0].a, -1.0);
  EXPECT_NEAR(labels[1].a, 0.6 * r2 / (1.5 + 1.6 * r2) - 1.0, 1e-12);
  EXPECT_NEAR(labels[1].a, -0.77449206, 1e-8);
  EXPECT_NEAR(labels[2].a, -0.39864549, 1e-8);
  EXPECT_NEAR(labels[3].a, -0.02279892, 1e-8);
  EXPECT_EQ(labels[4].a, 1.0);
}

TEST(VaLabeller, LabelsStayInsideTheUnitRange) {
  std::mt19937 rng(11);
  std::normal_distribution<double> wide(0.0, 50.0);
  const VaStats st = pamor::affect::compute_va_stats(hand_rows());
  for (int i = 0; i < 1000; ++i) {
    const Cues c{wide(rng), wide(rng), wide(rng), wide(rng), wide(rng)};
    const VaLabel l = pamor::affect::label_frame(c, st);
    EXPECT_GE(l.v, -1.0);
    EXPECT_LE(l.v, 1.0);
    EXPECT_GE(l.a, -1.0);
    EXPECT_LE(l.a, 1.0);
  }
  // Rescaling by hand: the anchors map to -1 and +1, their midpoint to 0.
  EXPECT_EQ(pamor::affect::rescale_score(-2.0, {-2.0, 4.0}), -1.0);
  EXPECT_EQ(pamor::affect::rescale_score(4.0, {-2.0, 4.0}), 1.0);
  EXPECT_EQ(pamor::affect::rescale_score(1.0, {-2.0, 4.0}), 0.0);
  EXPECT_EQ(pamor::affect::rescale_score(2.5, {-2.0, 4.0}), 0.5);  // 2 * 4.5 / 6 - 1
  // Equal anchors (a constant score): the floored range keeps the result finite.
  EXPECT_EQ(pamor::affect::rescale_score(0.0, {0.0, 0.0}), -1.0);
  EXPECT_EQ(pamor::affect::rescale_score(1.0, {0.0, 0.0}), 1.0);
}

// Stats that make v = raw / 100 (mean 0, std 1, q_v = (-100, 100): 2 (raw + 100) / 200 - 1) and
// a = raw / 1000; row i carries s = i and speed = 2i, so frame i's v = i/100 and a = 2i/1000.
// Primitive k averages rows 8k .. 8k+7: v = (8k + 3.5) / 100, a = 2 (8k + 3.5) / 1000.
// 27 rows hold 3 whole primitives (rows 0..23); rows 24..26 are a partial window, dropped.
TEST(VaLabeller, PrimitivesAverageTheirEightFutureFrames) {
  VaStats st;
  st.mean = Cues{0, 0, 0, 0, 0};
  st.std = Cues{1, 1, 1, 1, 1};
  st.q_v = {-100.0, 100.0};
  st.q_a = {-1000.0, 1000.0};
  std::vector<Cues> rows;
  for (int i = 0; i < 27; ++i) rows.push_back(Cues{double(i), 0, 0, 2.0 * i, 0});
  const std::vector<VaLabel> prims = pamor::affect::label_primitives(rows, st);
  ASSERT_EQ(prims.size(), 3u);
  for (std::size_t k = 0; k < prims.size(); ++k) {
    EXPECT_NEAR(prims[k].v, (8.0 * double(k) + 3.5) / 100.0, 1e-12) << "primitive " << k;
    EXPECT_NEAR(prims[k].a, 2.0 * (8.0 * double(k) + 3.5) / 1000.0, 1e-12) << "primitive " << k;
  }
  EXPECT_EQ(pamor::affect::num_primitives(0), 0u);
  EXPECT_EQ(pamor::affect::num_primitives(7), 0u);
  EXPECT_EQ(pamor::affect::num_primitives(8), 1u);   // a 10-frame clip
  EXPECT_EQ(pamor::affect::num_primitives(15), 1u);  // 17 frames
  EXPECT_EQ(pamor::affect::num_primitives(16), 2u);  // 18 frames: windows 0..9 and 8..17
  EXPECT_TRUE(pamor::affect::label_primitives(std::vector<Cues>(7), st).empty());
}

// From frames: a clip whose pelvis rises 1 cm per frame, so frame t's bz = 0.5 + 0.01 t and, with
// stats mean 0 / std 1 / q_v = (-100, 100), frame t's v = (0.5 + 0.01 t + s + theta) / 100 where s and
// theta are the same in every frame. Primitive k's future frames are 8k+2 .. 8k+9, mean t = 8k + 5.5:
// v_k - v_0 = 0.01 * 8k / 100. 29 frames = 27 cue rows = 3 primitives.
TEST(VaLabeller, ClipPrimitivesUseFutureFrames) {
  std::mt19937 rng(12);
  pamor::Pose p = affect_test::random_pose(rng);
  std::vector<pamor::Pose> clip;
  for (int t = 0; t < 29; ++t) {
    p.root_pos.z() = 0.5 + 0.01 * t;
    clip.push_back(p);
  }
  VaStats st;
  st.mean = Cues{0, 0, 0, 0, 0};
  st.std = Cues{1, 1, 1, 1, 1};
  st.q_v = {-100.0, 100.0};
  st.q_a = {-100.0, 100.0};
  const std::vector<VaLabel> prims = pamor::affect::label_clip_primitives(clip, 20.0, st, "rise.csv");
  ASSERT_EQ(prims.size(), 3u);
  const pamor::affect::Cues c = pamor::affect::compute_cues({p, p, p}, 20.0)[0];
  EXPECT_NEAR(prims[0].v, (0.5 + 0.01 * 5.5 + c.s + c.theta) / 100.0, 1e-12);
  EXPECT_NEAR(prims[1].v - prims[0].v, 0.01 * 8.0 / 100.0, 1e-12);
  EXPECT_NEAR(prims[2].v - prims[0].v, 0.01 * 16.0 / 100.0, 1e-12);
  // Speed 0.2 m/s (1 cm per frame at 20 fps), accel 0: a = (0.2 + 0) / 100 for every primitive.
  for (const VaLabel& l : prims) EXPECT_NEAR(l.a, 0.2 / 100.0, 1e-10);
  EXPECT_THROW(pamor::affect::label_clip_primitives({p, p}, 20.0, st), pamor::Error);
}

}  // namespace
