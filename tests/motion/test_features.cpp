#include <gtest/gtest.h>

#include <random>

#include "pamor/motion/features.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"
#include "test_util.hpp"

namespace {

namespace F = pamor::feature;
using pamor::Vec3;

pamor::Quat<double> ypr(double yaw, double pitch, double roll) {
  return pamor::Quat<double>(pamor::ypr_matrix<double>(yaw, pitch, roll));
}

// Real G1 motion at 20 Hz: encode, then decode from frame 0's heading, gives frames 1..N-1 back.
TEST(Features, RoundTripOnRealClips) {
  for (const char* clip : {"B_HandsUp.csv", "M_ShortMove14.csv"}) {
    const pamor::Motion m = pamor::resample(pamor::read_motion_csv(pamor::test::fixture(clip), 60), 20);
    const auto f = pamor::encode_features(m);
    ASSERT_EQ(f.size(), m.frames.size() - 1);
    const pamor::Pose& p0 = m.frames[0];
    const pamor::HeadingState<double> start{p0.root_pos.x(), p0.root_pos.y(),
                                            pamor::yaw_pitch_roll<double>(p0.root_rot.toRotationMatrix()).yaw};
    const pamor::Motion back = pamor::decode_features(f, 20, start);
    double worst = 0;
    for (std::size_t t = 0; t < f.size(); ++t) worst = pamor::test::worse(worst, pamor::test::pose_distance(back.frames[t], m.frames[t + 1]));
    EXPECT_LT(worst, 1e-9) << clip;
  }
}

// Walking forward at 1.2 m/s while facing 120 degrees: the delta is (0.06, 0, 0) per 20 Hz frame in
// the heading frame, whatever the world direction.
TEST(Features, RootDeltaIsInTheHeadingFrame) {
  pamor::Motion m;
  m.fps = 20;
  const double yaw = 2.0 * pamor::kPi<double> / 3.0;
  for (int t = 0; t < 3; ++t) {
    pamor::Pose p;
    p.root_rot = ypr(yaw, 0, 0);
    p.root_pos = Vec3<double>(std::cos(yaw), std::sin(yaw), 0) * (0.06 * t) + Vec3<double>(0, 0, 0.793);
    m.frames.push_back(p);
  }
  const auto f = pamor::encode_features(m);
  for (const auto& fr : f) {
    EXPECT_NEAR(fr[F::kRootDelta], 0.06, 1e-12);
    EXPECT_NEAR(fr[F::kRootDelta + 1], 0.0, 1e-12);
    EXPECT_NEAR(fr[F::kRootDelta + 2], 0.0, 1e-12);
    EXPECT_NEAR(fr[F::kYawDelta], 0.0, 1e-12);
    EXPECT_NEAR(fr[F::kHeight], 0.793, 1e-12);
    EXPECT_NEAR(fr[F::kSinRoll], 0.0, 1e-12);
    EXPECT_NEAR(fr[F::kCosPitch], 1.0, 1e-12);
  }
}

// Turning across the +-pi seam: 3.1 rad to -3.1 rad is a +0.0832 rad turn, not -6.2.
TEST(Features, YawDeltaWrapsAcrossPi) {
  pamor::Motion m;
  m.fps = 20;
  m.frames.resize(2);
  m.frames[0].root_rot = ypr(3.1, 0, 0);
  m.frames[1].root_rot = ypr(-3.1, 0, 0);
  const auto f = pamor::encode_features(m);
  EXPECT_NEAR(f[0][F::kYawDelta], 2 * pamor::kPi<double> - 6.2, 1e-12);
}

TEST(Features, RollPitchAndJoints) {
  pamor::Motion m;
  m.fps = 20;
  m.frames.resize(2);
  m.frames[1].root_rot = ypr(0.4, -0.3, 0.2);
  m.frames[0].q[7] = 0.1;
  m.frames[1].q[7] = 0.25;
  const auto f = pamor::encode_features(m);
  EXPECT_NEAR(f[0][F::kSinRoll], std::sin(0.2), 1e-12);
  EXPECT_NEAR(f[0][F::kCosRoll], std::cos(0.2), 1e-12);
  EXPECT_NEAR(f[0][F::kSinPitch], std::sin(-0.3), 1e-12);
  EXPECT_NEAR(f[0][F::kYawDelta], 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(f[0][F::kJoints + 7], 0.25);
  EXPECT_NEAR(f[0][F::kJointDeltas + 7], 0.15, 1e-15);
}

// Zero pose with the pelvis at 0.793 m puts the ankles at 0.036 m: standing still is contact;
// lifted 0.2 m, or sliding at 1 m/s, is not.
TEST(Features, FootContact) {
  auto contacts = [](double lift, double speed) {
    pamor::Motion m;
    m.fps = 20;
    m.frames.resize(2);
    m.frames[0].root_pos = {0, 0, 0.793 + lift};
    m.frames[1].root_pos = {speed / 20.0, 0, 0.793 + lift};
    const auto f = pamor::encode_features(m);
    return std::pair<double, double>(f[0][F::kContactLeft], f[0][F::kContactRight]);
  };
  EXPECT_EQ(contacts(0, 0), std::make_pair(1.0, 1.0));
  EXPECT_EQ(contacts(0.2, 0), std::make_pair(0.0, 0.0));
  EXPECT_EQ(contacts(0, 1.0), std::make_pair(0.0, 0.0));
  EXPECT_EQ(contacts(0, 0.3), std::make_pair(1.0, 1.0));
}

TEST(Features, DecodeDefaultStartsAtTheOriginFacingX) {
  pamor::Motion m = pamor::resample(pamor::read_motion_csv(pamor::test::fixture("M_ShortMove14.csv"), 60), 20);
  const auto f = pamor::encode_features(m);
  const pamor::Motion d = pamor::decode_features(f, 20);
  // Frame k decoded = frame k+1 seen from frame 0's heading frame.
  const pamor::Pose& p0 = m.frames[0];
  const double yaw0 = pamor::yaw_pitch_roll<double>(p0.root_rot.toRotationMatrix()).yaw;
  const pamor::Mat3<double> Rinv = pamor::rot_z(-yaw0);
  for (std::size_t k = 0; k < d.frames.size(); ++k) {
    const Vec3<double> want = Rinv * (m.frames[k + 1].root_pos - p0.root_pos);
    EXPECT_NEAR(d.frames[k].root_pos.x(), want.x(), 1e-9);
    EXPECT_NEAR(d.frames[k].root_pos.y(), want.y(), 1e-9);
    EXPECT_NEAR(d.frames[k].root_pos.z(), m.frames[k + 1].root_pos.z(), 1e-12);
  }
}

TEST(Features, NeedsTwoFrames) {
  pamor::Motion m;
  m.fps = 20;
  m.frames.resize(1);
  EXPECT_THROW(pamor::encode_features(m), pamor::Error);
}

TEST(Features, FloatPathMatchesDouble) {
  const pamor::Motion m = pamor::resample(pamor::read_motion_csv(pamor::test::fixture("B_HandsUp.csv"), 60), 20);
  const auto fd = pamor::encode_features(m);
  const pamor::G1Kinematics<float> fk;
  auto to_float = [](const pamor::Pose& p) {
    pamor::RobotPose<float> r;
    r.root_pos = p.root_pos.cast<float>();
    r.root_rot = p.root_rot.cast<float>();
    for (std::size_t j = 0; j < p.q.size(); ++j) r.q[j] = float(p.q[j]);
    return r;
  };
  double worst = 0;
  for (std::size_t t = 1; t < m.frames.size(); ++t) {
    const auto a = to_float(m.frames[t - 1]), b = to_float(m.frames[t]);
    pamor::FeatureFrame<float> ff;
    pamor::encode_feature_frame(a, b, fk.keypoints(a), fk.keypoints(b), 20.0f, ff);
    for (std::size_t i = 0; i < pamor::kFeatureDim; ++i)
      if (i != F::kContactLeft && i != F::kContactRight) worst = pamor::test::worse(worst, std::abs(double(ff[i]) - fd[t - 1][i]));
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
