// The pose smoother against its transfer function worked by hand: -3 dB at the cutoff, the gain of a
// steady sinusoid at any frequency, pass-through at Nyquist, no overshoot on a step, the speed gain's
// first frame and its shorter lag, a quaternion whose sign flips, a non-finite frame, and off meaning
// untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "pamor/motion/pose_smoother.hpp"

namespace {

using pamor::PoseSmoother;
using pamor::RobotPose;
constexpr double kFps = 20.0;
constexpr double kPi = 3.14159265358979323846;

RobotPose<double> pose_with_joint(double q5) {
  RobotPose<double> p;
  p.root_pos = pamor::Vec3<double>(0.1, -0.2, 0.79);
  p.q.fill(0.0);
  p.q[5] = q5;
  return p;
}

// |H(e^{jw})| of the cascade of two sections y = a x + (1 - a) y'.
double gain_at(double f_hz, double a) {
  const std::complex<double> zi = std::polar(1.0, -2.0 * kPi * f_hz / kFps);  // z^-1
  const std::complex<double> h = a / (1.0 - (1.0 - a) * zi);
  return std::norm(h);  // |H1|^2 = |H1 H1|
}

TEST(PoseSmoother, WeightMeetsMinusThreeDecibelsAtTheCutoff) {
  for (double fc : {0.5, 1.0, 2.0, 3.0, 6.0, 9.5}) {
    const double a = pamor::smoothing_weight(fc, kFps);
    EXPECT_NEAR(gain_at(fc, a), 1.0 / std::sqrt(2.0), 1e-12) << fc;
    EXPECT_GT(a, 0.0) << fc;
    EXPECT_LT(a, 1.0) << fc;
  }
  EXPECT_EQ(pamor::smoothing_weight(10.0, kFps), 1.0);  // Nyquist and above: passed through
  EXPECT_EQ(pamor::smoothing_weight(40.0, kFps), 1.0);
}

TEST(PoseSmoother, SteadySinusoidComesOutWithTheWorkedGain) {
  PoseSmoother<double> sm;
  sm.configure(2.5, kFps);
  const double s = pamor::smoothing_weight(2.5, kFps);
  for (double f : {0.5, 2.0, 6.0, 9.0}) {
    sm.reset(pose_with_joint(0.0));
    // The amplitude by projection on sin and cos over the last 1000 frames: a whole number of
    // periods at each of these frequencies (50 f of them), so the projection is exact.
    double a = 0.0, b = 0.0;
    for (int n = 0; n < 2000; ++n) {
      const double w = 2.0 * kPi * f * n / kFps;
      RobotPose<double> p = pose_with_joint(0.3 * std::sin(w + 0.1));
      sm.apply(p);
      if (n >= 1000) a += p.q[5] * std::sin(w), b += p.q[5] * std::cos(w);
    }
    EXPECT_NEAR(std::hypot(a, b) * 2.0 / 1000.0, 0.3 * gain_at(f, s), 1e-9) << f;
  }
  EXPECT_GT(gain_at(0.5, s), 0.98);  // slow deliberate motion passes
  EXPECT_LT(gain_at(8.0, s), 0.3);   // fast jitter does not
}

TEST(PoseSmoother, CutoffAtNyquistPassesThrough) {
  PoseSmoother<double> sm;
  sm.configure(10.0, kFps);
  sm.reset(pose_with_joint(0.0));
  for (double x : {1.0, -0.3, 0.25}) {
    RobotPose<double> p = pose_with_joint(x);
    sm.apply(p);
    EXPECT_EQ(p.q[5], x);
  }
}

TEST(PoseSmoother, StepRisesMonotonicallyWithoutOvershootAndSettles) {
  for (double fc : {0.8, 2.0, 3.2}) {
    PoseSmoother<double> sm;
    sm.configure(fc, kFps);
    sm.reset(pose_with_joint(-1.0));
    double prev = -1.0;
    for (int n = 0; n < 200; ++n) {
      RobotPose<double> p = pose_with_joint(2.0);
      sm.apply(p);
      EXPECT_GE(p.q[5], prev - 1e-15) << fc << " " << n;
      EXPECT_LE(p.q[5], 2.0 + 1e-12) << fc << " " << n;
      prev = p.q[5];
      EXPECT_NEAR(p.root_pos.z(), 0.79, 1e-12);  // a constant channel stays put
    }
    EXPECT_NEAR(prev, 2.0, 1e-9) << fc;
  }
}

TEST(PoseSmoother, QuaternionSignFlipsAreNotAveragedAway) {
  PoseSmoother<double> sm;
  sm.configure(2.0, kFps);
  RobotPose<double> p = pose_with_joint(0.0);
  p.root_rot = pamor::Quat<double>(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  sm.reset(p);
  for (int n = 0; n < 20; ++n) {
    RobotPose<double> f = p;
    if (n % 2) f.root_rot.coeffs() = -f.root_rot.coeffs();  // the same orientation
    sm.apply(f);
    EXPECT_NEAR(f.root_rot.angularDistance(p.root_rot), 0.0, 1e-9) << n;
    EXPECT_NEAR(f.root_rot.norm(), 1.0, 1e-12);
  }
}

TEST(PoseSmoother, NonFiniteFramePassesThroughAndRestartsTheStream) {
  PoseSmoother<double> sm;
  sm.configure(2.0, kFps);
  sm.reset(pose_with_joint(0.0));
  RobotPose<double> bad = pose_with_joint(std::numeric_limits<double>::quiet_NaN());
  sm.apply(bad);
  EXPECT_TRUE(std::isnan(bad.q[5]));  // untouched: the generator's clamp deals with it
  RobotPose<double> next = pose_with_joint(0.7);
  sm.apply(next);
  EXPECT_EQ(next.q[5], 0.7);  // restarted at this frame, not smeared with the NaN or the old 0
  RobotPose<double> after = pose_with_joint(0.7);
  sm.apply(after);
  EXPECT_NEAR(after.q[5], 0.7, 1e-12);
}

TEST(PoseSmoother, SpeedGainRaisesTheCutoffAsWorkedByHand) {
  PoseSmoother<double> sm;
  sm.configure(1.0, kFps, 2.0);
  EXPECT_EQ(sm.speed_gain(), 2.0);
  sm.reset(pose_with_joint(0.0));
  RobotPose<double> p = pose_with_joint(0.1);
  sm.apply(p);
  // Speed: a 1 Hz exponential of |0.1 - 0| x 20 = 2 rad/s from rest; cutoff 1 + 2 x speed.
  const double keep = std::exp(-2.0 * kPi / kFps), speed = (1.0 - keep) * 2.0;
  const double a = pamor::smoothing_weight(1.0 + 2.0 * speed, kFps);
  const double y1 = a * 0.1, y2 = a * y1;  // both sections from rest at 0
  EXPECT_NEAR(p.q[5], y2, 1e-12);
  EXPECT_EQ(p.q[4], 0.0);  // a channel at rest stays at rest
}

TEST(PoseSmoother, SpeedGainLagsLessOnFastMotionAndStillNeverOvershoots) {
  PoseSmoother<double> fixed, adaptive;
  fixed.configure(1.0, kFps);
  adaptive.configure(1.0, kFps, 2.0);
  fixed.reset(pose_with_joint(0.0));
  adaptive.reset(pose_with_joint(0.0));
  // A 3 rad/s ramp for 1 s, then held: the adaptive filter trails it by less, and neither output
  // leaves [0, the input so far].
  double lag_fixed = 0.0, lag_adaptive = 0.0;
  for (int n = 1; n <= 60; ++n) {
    const double x = std::min(n, 20) * 3.0 / kFps;
    RobotPose<double> a = pose_with_joint(x), b = pose_with_joint(x);
    fixed.apply(a);
    adaptive.apply(b);
    for (double y : {a.q[5], b.q[5]}) {
      EXPECT_GE(y, 0.0) << n;
      EXPECT_LE(y, x + 1e-12) << n;
    }
    if (n == 20) lag_fixed = x - a.q[5], lag_adaptive = x - b.q[5];
  }
  EXPECT_LT(lag_adaptive, 0.6 * lag_fixed);
  EXPECT_GT(lag_adaptive, 0.0);
}

TEST(PoseSmoother, OffLeavesPosesUntouched) {
  PoseSmoother<double> sm;
  for (double fc : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    sm.configure(fc, kFps);
    EXPECT_FALSE(sm.enabled());
    RobotPose<double> p = pose_with_joint(0.123);
    sm.apply(p);
    EXPECT_EQ(p.q[5], 0.123);
  }
}

}  // namespace
