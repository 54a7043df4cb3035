// The boundary blend on hand-made motion: frame 0 continues the previous velocity exactly, the
// offset fades along a cubic Hermite curve and is gone from frame `frames` on, x, y and the orientation are
// never touched, and a non-finite pose is not spread to its neighbours.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pamor/motion/boundary_blend.hpp"

namespace {

using pamor::RobotPose;

RobotPose<double> pose(double q, double z) {
  RobotPose<double> p;
  p.root_pos = pamor::Vec3<double>(1.0, 2.0, z);
  p.q.fill(q);
  return p;
}

TEST(BoundaryBlend, FrameZeroContinuesThePreviousMotionAndTheCorrectionFades) {
  // Previous motion moves at +0.1 rad per frame; the new primitive starts 0.5 rad off and still.
  const RobotPose<double> a = pose(0.0, 0.70), b = pose(0.1, 0.72);
  RobotPose<double> p[8];
  for (auto& f : p) f = pose(0.7, 0.80);
  const double largest = pamor::blend_primitive_start(a, b, p, 8, 4);
  EXPECT_NEAR(largest, 0.5, 1e-12);                          // predicted 0.2, generated 0.7
  EXPECT_NEAR(p[0].q[5], 0.2, 1e-12);                        // = 2 * 0.1 - 0.0
  EXPECT_NEAR(p[0].root_pos.z(), 0.74, 1e-12);               // = 2 * 0.72 - 0.70
  // Hand-worked Hermite weights at t = r / 4: offset d = -0.5, velocity mismatch e = +0.1 per frame.
  for (int r = 0; r < 4; ++r) {
    const double t = r / 4.0;
    const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = (t * t * t - 2 * t * t + t) * 4;
    EXPECT_NEAR(p[r].q[5], 0.7 - 0.5 * h00 + 0.1 * h10, 1e-12) << r;
  }
  for (int r = 4; r < 8; ++r) EXPECT_EQ(p[r].q[5], 0.7) << r;  // from frame 4 on: as generated
  for (const auto& f : p) {
    EXPECT_EQ(f.root_pos.x(), 1.0);
    EXPECT_EQ(f.root_pos.y(), 2.0);
    EXPECT_EQ(f.root_rot.coeffs(), RobotPose<double>().root_rot.coeffs());
  }
}

TEST(BoundaryBlend, ContinuousMotionIsUnchangedAndZeroFramesIsOff) {
  // A primitive that already continues the previous velocity gets no offset.
  const RobotPose<double> a = pose(0.0, 0.7), b = pose(0.1, 0.7);
  RobotPose<double> p[8];
  for (int r = 0; r < 8; ++r) p[r] = pose(0.2 + 0.1 * r, 0.7);
  EXPECT_NEAR(pamor::blend_primitive_start(a, b, p, 8, 4), 0.0, 1e-12);
  for (int r = 0; r < 8; ++r) EXPECT_NEAR(p[r].q[0], 0.2 + 0.1 * r, 1e-12);
  RobotPose<double> q[8];
  for (auto& f : q) f = pose(1.0, 0.8);
  EXPECT_EQ(pamor::blend_primitive_start(a, b, q, 8, 0), 0.0);
  for (const auto& f : q) EXPECT_EQ(f.q[0], 1.0);
}

TEST(BoundaryBlend, NonFiniteInputIsNotSpread) {
  RobotPose<double> a = pose(0.0, 0.7), b = pose(0.1, 0.7);
  b.q[3] = std::numeric_limits<double>::quiet_NaN();
  b.root_pos.z() = std::numeric_limits<double>::infinity();
  RobotPose<double> p[8];
  for (auto& f : p) f = pose(0.5, 0.8);
  pamor::blend_primitive_start(a, b, p, 8, 3);
  for (const auto& f : p) {
    EXPECT_EQ(f.q[3], 0.5);
    EXPECT_EQ(f.root_pos.z(), 0.8);
    EXPECT_TRUE(std::isfinite(f.q[4]));
  }
}

TEST(BoundaryBlend, HermiteWeights) {
  EXPECT_EQ(pamor::boundary_blend_weights<double>(0, 4).position, 1.0);
  EXPECT_EQ(pamor::boundary_blend_weights<double>(0, 4).velocity, 0.0);
  EXPECT_NEAR(pamor::boundary_blend_weights<double>(1, 2).position, 0.5, 1e-15);     // 2/8 - 3/4 + 1
  EXPECT_NEAR(pamor::boundary_blend_weights<double>(1, 2).velocity, 0.25, 1e-15);    // (1/8 - 1/2 + 1/2) * 2
  EXPECT_EQ(pamor::boundary_blend_weights<double>(3, 3).position, 0.0);
  EXPECT_EQ(pamor::boundary_blend_weights<double>(7, 3).velocity, 0.0);
}

}  // namespace
