// The five cues of docs/design.md §5 on constructed motions whose values can be worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "affect_test_util.hpp"
#include "pamor/affect/cues.hpp"

namespace {

using pamor::Pose;
using pamor::Vec3;
using pamor::affect::compute_cues;
using pamor::affect::Cues;

constexpr double kFps = 20.0;

std::string error_of(const std::vector<Pose>& frames, double fps) {
  try {
    compute_cues(frames, fps, "clip.csv");
  } catch (const pamor::Error& e) {
    return e.what();
  }
  return "";
}

// Every keypoint moves by the same d per frame, so each |p_t - p_{t-1}| = |d| and every second
// difference is 0. v = d * fps = (0.3, -0.2, 0.1) m/s: speed = sqrt(0.09 + 0.04 + 0.01) = sqrt(0.14).
TEST(Cues, ConstantVelocityGivesThatSpeedAndNoAcceleration) {
  std::mt19937 rng(1);
  const Pose base = affect_test::random_pose(rng);
  const Vec3<double> velocity(0.3, -0.2, 0.1);
  std::vector<Pose> clip(6, base);
  for (std::size_t t = 0; t < clip.size(); ++t) clip[t].root_pos = base.root_pos + velocity * (double(t) / kFps);
  const std::vector<Cues> rows = compute_cues(clip, kFps);
  ASSERT_EQ(rows.size(), clip.size() - 2);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(rows[i].speed, std::sqrt(0.14), 1e-9) << "row " << i;
    EXPECT_NEAR(rows[i].accel, 0.0, 1e-9) << "row " << i;
    // Row i is frame i + 2: the pelvis rises 0.1 / 20 = 0.005 m per frame from 0.75 m.
    EXPECT_NEAR(rows[i].bz, 0.75 + 0.005 * double(i + 2), 1e-12) << "row " << i;
    EXPECT_NEAR(rows[i].s, rows[0].s, 1e-12);
    EXPECT_NEAR(rows[i].theta, rows[0].theta, 1e-12);
  }
}

// p(t) = p0 + a tau^2 / 2 with tau = t / fps: p_t - 2 p_{t-1} + p_{t-2} = a / fps^2 exactly, so
// accel = |a| = |(1.2, 0, -0.5)| = sqrt(1.44 + 0.25) = 1.3 m/s^2, and
// speed_t = |p_t - p_{t-1}| fps = |a| (t^2 - (t-1)^2) / (2 fps) = 1.3 (2t - 1) / 40 m/s.
TEST(Cues, ConstantAccelerationGivesThatAcceleration) {
  std::mt19937 rng(2);
  const Pose base = affect_test::random_pose(rng);
  const Vec3<double> a(1.2, 0.0, -0.5);
  std::vector<Pose> clip(7, base);
  for (std::size_t t = 0; t < clip.size(); ++t) {
    const double tau = double(t) / kFps;
    clip[t].root_pos = base.root_pos + 0.5 * a * tau * tau;
  }
  const std::vector<Cues> rows = compute_cues(clip, kFps);
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t = double(i + 2);
    EXPECT_NEAR(rows[i].accel, 1.3, 1e-9) << "row " << i;
    EXPECT_NEAR(rows[i].speed, 1.3 * (2.0 * t - 1.0) / 40.0, 1e-9) << "row " << i;
  }
  // The frame rate scales the differences: the same frames at 10 fps are 2x slower, 4x less accelerated.
  const std::vector<Cues> slow = compute_cues(clip, 10.0);
  EXPECT_NEAR(slow[0].speed, rows[0].speed / 2.0, 1e-12);
  EXPECT_NEAR(slow[0].accel, rows[0].accel / 4.0, 1e-12);
}

// Zero pose, pelvis at 0.793 m: the kinematics reference sheet (MuJoCo, 4 decimals) puts the wrists
// at (0.1998, +-0.1487, 0.8882) and the chest at (0.0000, 0, 1.0848). |wL - wR| = 0.2974,
// |wL - c| = |(0.1998, 0.1487, -0.1966)| = 0.31730, so s = 0.2974 + 2 * 0.31730 = 0.93200.
TEST(Cues, ArmExpansivenessOfTheZeroPose) {
  Pose p;
  p.root_pos = {0, 0, 0.793};
  const std::vector<Cues> rows = compute_cues({p, p, p}, kFps);
  EXPECT_NEAR(rows[0].s, 0.93200, 5e-4);
  EXPECT_NEAR(rows[0].bz, 0.793, 1e-15);
  EXPECT_NEAR(rows[0].theta, 0.0, 1e-15);
  EXPECT_EQ(rows[0].speed, 0.0);
  EXPECT_EQ(rows[0].accel, 0.0);
}

// Shoulder roll abducts the arms (left +, right -, by the URDF limits): the wrists move apart and
// away from the chest, so every side of the triangle grows.
TEST(Cues, SpreadingTheArmsRaisesExpansiveness) {
  std::mt19937 rng(3);
  Pose p = affect_test::random_pose(rng);
  double previous = -1.0;
  for (double roll : {0.0, 0.3, 0.6, 0.9, 1.2}) {
    p.q[16] = roll;   // left_shoulder_roll
    p.q[23] = -roll;  // right_shoulder_roll
    p.q[15] = p.q[22] = 0.0;  // shoulder pitch: arms hanging
    const double s = compute_cues({p, p, p}, kFps)[0].s;
    EXPECT_GT(s, previous + 0.01) << "roll " << roll;
    previous = s;
  }
}

// R = Rz(yaw) Ry(pitch) Rx(roll): theta is -pitch whatever the yaw and roll, so pitching back by
// 0.25 rad raises theta by exactly 0.25.
TEST(Cues, LeaningBackRaisesTiltByThePitch) {
  std::mt19937 rng(4);
  Pose p = affect_test::random_pose(rng);
  auto theta = [&](double pitch) {
    p.root_rot = pamor::Quat<double>(pamor::ypr_matrix(0.7, pitch, 0.15));
    return compute_cues({p, p, p}, kFps)[0].theta;
  };
  EXPECT_NEAR(theta(0.1), -0.1, 1e-12);
  EXPECT_NEAR(theta(0.1 - 0.25) - theta(0.1), 0.25, 1e-12);
  EXPECT_NEAR(theta(-1.2), 1.2, 1e-12);
}

// The sign by geometry: with theta > 0 the chest lies behind the pelvis along the heading. At zero
// joint angles the chest sits at (0.0039563 - 0.0039635, 0, 0.044 + 0.24778) = (-7.2e-6, 0, 0.29178)
// in the pelvis frame (torso_link origin plus the chest offset); Ry(-0.3) turns its forward
// component into -7.2e-6 cos 0.3 - 0.29178 sin 0.3 = -0.08623 m.
TEST(Cues, PositiveTiltMeansTheChestIsBehind) {
  Pose p;
  const double yaw = 2.0;
  p.root_rot = pamor::Quat<double>(pamor::ypr_matrix(yaw, -0.3, 0.0));
  const auto k = pamor::G1Kinematics<double>().keypoints(p);
  const Vec3<double> heading(std::cos(yaw), std::sin(yaw), 0.0);
  EXPECT_NEAR((k[pamor::kChest] - k[pamor::kPelvis]).dot(heading), -7.2e-6 * std::cos(0.3) - 0.29178 * std::sin(0.3),
              1e-9);
  EXPECT_NEAR(compute_cues({p, p, p}, kFps)[0].theta, 0.3, 1e-12);
}

TEST(Cues, RaisingTheRootRaisesHeightByTheAmount) {
  std::mt19937 rng(5);
  Pose p = affect_test::random_pose(rng);
  const Cues low = compute_cues({p, p, p}, kFps)[0];
  p.root_pos.z() += 0.123;
  const Cues high = compute_cues({p, p, p}, kFps)[0];
  EXPECT_NEAR(high.bz - low.bz, 0.123, 1e-12);
  EXPECT_NEAR(high.s, low.s, 1e-12);
  EXPECT_NEAR(high.theta, low.theta, 1e-12);
}

// None of the cues depends on where the robot stands or which way it faces.
TEST(Cues, TurningAndShiftingAClipChangesNoCue) {
  std::mt19937 rng(6);
  std::vector<Pose> clip;
  Pose p = affect_test::random_pose(rng);
  std::normal_distribution<double> step(0.0, 0.05);
  for (int t = 0; t < 12; ++t) {
    for (double& q : p.q) q += step(rng);
    p.root_pos += Vec3<double>(step(rng), step(rng), 0.2 * step(rng));
    p.root_rot = p.root_rot * pamor::Quat<double>(pamor::ypr_matrix(step(rng), step(rng), step(rng)));
    clip.push_back(p);
  }
  const std::vector<Cues> a = compute_cues(clip, kFps);
  for (double yaw : {0.4, -2.5, 3.1}) {
    const std::vector<Cues> b = compute_cues(affect_test::turned_and_shifted(clip, yaw, 3.0, -1.5), kFps);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (std::size_t c = 0; c < pamor::affect::kNumCues; ++c)
        EXPECT_NEAR(cue(a[i], c), cue(b[i], c), 1e-9) << pamor::affect::kCueNames[c] << " row " << i;
    }
  }
  // ... while the clip is generic enough that the cues do vary.
  EXPECT_GT(std::abs(a[0].speed - a[5].speed) + std::abs(a[0].s - a[5].s), 1e-3);
}

TEST(Cues, BadInputIsAClearError) {
  std::mt19937 rng(7);
  const Pose p = affect_test::random_pose(rng);
  EXPECT_NE(error_of({p, p}, kFps).find("clip.csv: cues need at least 3 frames, got 2"), std::string::npos);
  EXPECT_NE(error_of({}, kFps).find("got 0"), std::string::npos);
  EXPECT_NE(error_of({p, p, p}, 0.0).find("clip.csv: fps must be positive"), std::string::npos);
  EXPECT_NE(error_of({p, p, p}, -20.0).find("fps must be positive"), std::string::npos);
  EXPECT_NE(error_of({p, p, p}, std::nan("")).find("fps must be positive"), std::string::npos);
  EXPECT_NE(error_of({p, p, p}, std::numeric_limits<double>::infinity()).find("fps"), std::string::npos);
  Pose bad = p;
  bad.q[3] = std::nan("");
  EXPECT_NE(error_of({p, p, bad, p}, kFps).find("clip.csv: frame 2: non-finite angle of joint left_knee"),
            std::string::npos)
      << error_of({p, p, bad, p}, kFps);
  bad = p;
  bad.root_pos.y() = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of({bad, p, p}, kFps).find("frame 0: non-finite root position"), std::string::npos);
  bad = p;
  bad.root_rot.coeffs().setZero();
  EXPECT_NE(error_of({p, bad, p}, kFps).find("frame 1: root quaternion has (near) zero norm"), std::string::npos);
  bad = p;
  bad.root_rot.w() = std::nan("");
  EXPECT_NE(error_of({p, p, bad}, kFps).find("frame 2: non-finite root quaternion"), std::string::npos);
}

// An unnormalised quaternion means the same rotation (the CSV may carry rounding).
TEST(Cues, QuaternionScaleDoesNotMatter) {
  std::mt19937 rng(8);
  const Pose p = affect_test::random_pose(rng);
  Pose scaled = p;
  scaled.root_rot.coeffs() *= 1.7;
  EXPECT_NEAR(compute_cues({p, p, p}, kFps)[0].theta, compute_cues({scaled, scaled, scaled}, kFps)[0].theta, 1e-12);
}

}  // namespace
