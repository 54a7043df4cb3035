// Stance-foot pinning on hand-made pose sequences: the planted feet's sole centres (computed here
// from the link frames) stay put while the root drifts, a foot in the air is not pinned, a foot
// half-way between the contact heights is pinned by the hand-worked fraction, a body turning on
// planted feet is turned back, and nothing but the root's x, y and yaw changes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pamor/kinematics/stance_foot.hpp"

namespace {

using pamor::Pose;
using pamor::Vec3;

const pamor::G1Kinematics<double> kFk;

Vec3<double> sole_centre(const Pose& p, std::size_t foot) {
  pamor::LinkFrames<double> f;
  kFk.links(p, f);
  Vec3<double> c = Vec3<double>::Zero();
  for (const auto& s : pamor::kSoleCentres) c += f.links[pamor::kFootJoints[foot]].apply(Vec3<double>(s[0], s[1], s[2])) / 4.0;
  return c;
}

Pose standing(double x, double y) {
  Pose p;
  p.root_pos = {x, y, 0.793};  // the zero pose stands flat at this height
  return p;
}

Pose right_foot_raised(double x, double y) {  // hip and knee bent: the right sole well off the floor
  Pose p = standing(x, y);
  p.q[6] = -0.6;  // right hip pitch
  p.q[9] = 1.2;   // right knee
  return p;
}

TEST(StanceFoot, BothFeetPlantedHoldStillWhileTheRootDrifts) {
  pamor::StanceFootPinning<double> pin;
  Pose first = standing(0.0, 0.0);
  EXPECT_EQ(pin.apply(first, kFk), 0.0);  // the first frame has nothing to compare with
  const Vec3<double> left0 = sole_centre(first, 0), right0 = sole_centre(first, 1);
  for (int k = 1; k <= 10; ++k) {
    Pose p = standing(0.01 * k, -0.004 * k);  // the decoded root slides 1 cm a frame forward
    const double shift = pin.apply(p, kFk);
    EXPECT_NEAR(shift, std::hypot(0.01, 0.004), 1e-12) << k;
    EXPECT_NEAR((sole_centre(p, 0) - left0).norm(), 0.0, 1e-12) << k;
    EXPECT_NEAR((sole_centre(p, 1) - right0).norm(), 0.0, 1e-12) << k;
    EXPECT_NEAR(p.root_pos.z(), 0.793, 0.0);  // only x, y move
  }
  EXPECT_NEAR(pin.offset_x(), -0.1, 1e-12);
  EXPECT_NEAR(pin.offset_y(), 0.04, 1e-12);
}

TEST(StanceFoot, OnlyThePlantedFootIsPinned) {
  Pose probe = right_foot_raised(0.0, 0.0);
  pamor::LinkFrames<double> f;
  kFk.links(probe, f);
  ASSERT_GT(pamor::sole_height(f.links[11]), 0.05);          // the right foot is in the air
  ASSERT_NEAR(pamor::sole_height(f.links[5]), 0.0, 0.002);   // the left stands
  pamor::StanceFootPinning<double> pin;
  pin.apply(probe, kFk);
  const Vec3<double> left0 = sole_centre(probe, 0);
  for (int k = 1; k <= 5; ++k) {
    Pose p = right_foot_raised(0.02 * k, 0.0);
    EXPECT_NEAR(pin.apply(p, kFk), 0.02, 1e-12);  // the left foot's drift, all of it (weight 1, the right's 0)
    EXPECT_NEAR((sole_centre(p, 0) - left0).norm(), 0.0, 1e-12);
  }
}

TEST(StanceFoot, AFootTwistingOnTheFloorIsTurnedBack) {
  // The decoded body turns 0.02 rad a frame about the pelvis with both feet planted: the fit turns it
  // back about the feet, so every sole point stays put and the emitted yaw stays 0.
  pamor::StanceFootPinning<double> pin;
  Pose first = standing(0.0, 0.0);
  pin.apply(first, kFk);
  const Vec3<double> left0 = sole_centre(first, 0), right0 = sole_centre(first, 1);
  for (int k = 1; k <= 5; ++k) {
    Pose p = standing(0.0, 0.0);
    p.root_rot = pamor::Quat<double>(Eigen::AngleAxisd(0.02 * k, Vec3<double>::UnitZ()));
    pin.apply(p, kFk);
    EXPECT_NEAR((sole_centre(p, 0) - left0).norm(), 0.0, 1e-9) << k;
    EXPECT_NEAR((sole_centre(p, 1) - right0).norm(), 0.0, 1e-9) << k;
    EXPECT_NEAR(p.root_rot.angularDistance(pamor::Quat<double>::Identity()), 0.0, 1e-9) << k;
  }
  EXPECT_NEAR(pin.offset_yaw(), -0.1, 1e-9);
}

TEST(StanceFoot, FeetInTheAirAreNotCorrected) {
  pamor::StanceFootPinning<double> pin;
  Pose a = standing(0.0, 0.0);
  a.root_pos.z() += 0.2;  // a jump: both soles 20 cm up
  pin.apply(a, kFk);
  Pose b = standing(0.05, 0.0);
  b.root_pos.z() += 0.2;
  EXPECT_EQ(pin.apply(b, kFk), 0.0);
  EXPECT_EQ(b.root_pos.x(), 0.05);
}

TEST(StanceFoot, PartialContactIsPinnedByItsWeight) {
  // Both soles 3.5 cm up: weight (0.05 - 0.035) / (0.05 - 0.02) = 0.5 each; the mean drift times
  // the larger weight is half the drift.
  const double up = 0.035 - pamor::lowest_sole_point(standing(0.0, 0.0), kFk);
  EXPECT_NEAR(pamor::StanceFootPinning<double>::contact_weight(0.035), 0.5, 1e-12);
  pamor::StanceFootPinning<double> pin;
  Pose a = standing(0.0, 0.0);
  a.root_pos.z() += up;
  pin.apply(a, kFk);
  Pose b = standing(0.04, 0.0);
  b.root_pos.z() += up;
  EXPECT_NEAR(pin.apply(b, kFk), 0.02, 1e-9);
  EXPECT_NEAR(b.root_pos.x(), 0.02, 1e-9);
}

TEST(StanceFoot, ResetForgetsTheContactAndTheOffset) {
  pamor::StanceFootPinning<double> pin;
  Pose a = standing(0.0, 0.0), b = standing(0.03, 0.0);
  pin.apply(a, kFk);
  pin.apply(b, kFk);
  ASSERT_NEAR(pin.offset_x(), -0.03, 1e-12);
  pin.reset();
  EXPECT_EQ(pin.offset_x(), 0.0);
  Pose c = standing(0.5, 0.0);  // a new start far away: not pulled back
  EXPECT_EQ(pin.apply(c, kFk), 0.0);
  EXPECT_EQ(c.root_pos.x(), 0.5);
}

TEST(StanceFoot, NonFinitePoseEndsTheContactWithoutSpreadingNaN) {
  pamor::StanceFootPinning<double> pin;
  Pose a = standing(0.0, 0.0);
  pin.apply(a, kFk);
  Pose bad = standing(0.01, 0.0);
  bad.q[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(pin.apply(bad, kFk), 0.0);
  EXPECT_TRUE(std::isfinite(pin.offset_x()) && std::isfinite(pin.offset_y()));
  Pose c = standing(0.02, 0.0);
  EXPECT_EQ(pin.apply(c, kFk), 0.0);  // no previous frame to compare with after the bad one
  Pose d = standing(0.03, 0.0);
  EXPECT_NEAR(pin.apply(d, kFk), 0.01, 1e-12);
}

}  // namespace
