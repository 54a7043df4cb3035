#include <gtest/gtest.h>

#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"
#include "test_util.hpp"

namespace {

TEST(Resample, SixtyToTwentyKeepsEveryThirdFrame) {
  const pamor::Motion m = pamor::read_motion_csv(pamor::test::fixture("B_HandsUp.csv"), 60);
  const pamor::Motion r = pamor::resample(m, 20);
  // 442 frames span 441/60 s = 7.35 s; at 20 Hz the last sample at or before that is 147/20 s.
  ASSERT_EQ(r.frames.size(), 148u);
  EXPECT_EQ(r.fps, 20);
  for (std::size_t k = 0; k < r.frames.size(); ++k) EXPECT_LT(pamor::test::pose_distance(r.frames[k], m.frames[3 * k]), 1e-12);
}

TEST(Resample, MidpointsAreLinearAndSlerped) {
  pamor::Motion m;
  m.fps = 10;
  m.frames.resize(2);
  m.frames[1].root_pos = {1.0, -2.0, 0.5};
  m.frames[1].root_rot = pamor::Quat<double>(Eigen::AngleAxisd(pamor::kPi<double> / 2, pamor::Vec3<double>::UnitZ()));
  m.frames[1].q[5] = 0.4;
  const pamor::Motion r = pamor::resample(m, 20);
  ASSERT_EQ(r.frames.size(), 3u);
  const pamor::Pose& mid = r.frames[1];
  EXPECT_NEAR(mid.root_pos.x(), 0.5, 1e-12);
  EXPECT_NEAR(mid.root_pos.y(), -1.0, 1e-12);
  EXPECT_NEAR(mid.q[5], 0.2, 1e-12);
  // Half of a quarter turn about z is an eighth turn about z.
  const Eigen::AngleAxisd aa(mid.root_rot);
  EXPECT_NEAR(aa.angle(), pamor::kPi<double> / 4, 1e-12);
  EXPECT_NEAR(aa.axis().z(), 1.0, 1e-12);
  EXPECT_LT(pamor::test::pose_distance(r.frames[2], m.frames[1]), 1e-12);
}

TEST(Resample, SlerpTakesTheShortArc) {
  pamor::Motion m;
  m.fps = 1;
  m.frames.resize(2);
  m.frames[0].root_rot = pamor::Quat<double>(Eigen::AngleAxisd(0.1, pamor::Vec3<double>::UnitZ()));
  // -q is the same rotation; interpolation must not swing the long way round.
  m.frames[1].root_rot.coeffs() = -pamor::Quat<double>(Eigen::AngleAxisd(0.3, pamor::Vec3<double>::UnitZ())).coeffs();
  const pamor::Motion r = pamor::resample(m, 2);
  EXPECT_NEAR(pamor::yaw_pitch_roll<double>(r.frames[1].root_rot.toRotationMatrix()).yaw, 0.2, 1e-12);
}

TEST(Resample, RejectsBadRates) {
  pamor::Motion m;
  m.fps = 30;
  m.frames.resize(4);
  EXPECT_THROW(pamor::resample(m, 0), pamor::Error);
  EXPECT_THROW(pamor::resample(m, -1), pamor::Error);
  m.fps = 0;
  EXPECT_THROW(pamor::resample(m, 20), pamor::Error);
}

}  // namespace
