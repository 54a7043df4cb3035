// Forward kinematics against hand-checked values; the MuJoCo comparison is in plugins/mujoco/tests.
#include <gtest/gtest.h>

#include "pamor/kinematics/forward_kinematics.hpp"

namespace {

using pamor::Vec3;

// Zero pose with the pelvis at (0, 0, 0.793): world positions from the G1 reference sheet
// (MuJoCo FK of the rev_1_0 model, 4 decimals).
TEST(Kinematics, ZeroPoseKeypoints) {
  pamor::Pose pose;
  pose.root_pos = {0, 0, 0.793};
  const auto k = pamor::G1Kinematics<double>().keypoints(pose);
  const double tol = 1e-4;
  auto near = [&](std::size_t i, Vec3<double> want) {
    EXPECT_LT((k[i] - want).norm(), tol) << pamor::kKeypointNames[i] << ": " << k[i].transpose();
  };
  near(pamor::kPelvis, {0, 0, 0.793});
  near(pamor::kLeftHip, {0, 0.1165, 0.6598});
  near(pamor::kRightHip, {0, -0.1165, 0.6598});
  near(pamor::kLeftKnee, {0, 0.1186, 0.3537});
  near(pamor::kRightKnee, {0, -0.1186, 0.3537});
  near(pamor::kLeftAnkle, {0, 0.1185, 0.0361});
  near(pamor::kRightAnkle, {0, -0.1185, 0.0361});
  near(pamor::kLeftShoulder, {0, 0.1406, 1.0820});
  near(pamor::kRightShoulder, {0, -0.1406, 1.0820});
  near(pamor::kLeftElbow, {0.0158, 0.1468, 0.8982});
  near(pamor::kRightElbow, {0.0158, -0.1468, 0.8982});
  near(pamor::kLeftWrist, {0.1998, 0.1487, 0.8882});
  near(pamor::kRightWrist, {0.1998, -0.1487, 0.8882});
  // Chest: torso_link sits at (-0.0039635, 0, 0.044) above the pelvis; the offset is added to it.
  near(pamor::kChest, {-0.0039635 + 0.0039563, 0, 0.793 + 0.044 + 0.24778});
}

// A quarter turn of the left elbow (axis y of its frame) swings the forearm from forward to down.
// Seen in the elbow's parent frame, Ry(+90 deg) maps (x, y, z) to (z, y, -x).
TEST(Kinematics, ElbowQuarterTurnByHand) {
  pamor::Pose pose;
  const pamor::G1Kinematics<double> fk;
  auto forearm = [&](double elbow) {
    pose.q[18] = elbow;
    pamor::LinkFrames<double> f;
    fk.links(pose, f);
    const auto k = pamor::G1Kinematics<double>::keypoints(f);
    return Vec3<double>(f.links[17].R.transpose() * (k[pamor::kLeftWrist] - k[pamor::kLeftElbow]));
  };
  const Vec3<double> d0 = forearm(0.0), d1 = forearm(pamor::kPi<double> / 2);
  EXPECT_NEAR(d0.x(), 0.1 + 0.038 + 0.046, 1e-12);  // wrist roll, pitch and yaw origins along x
  EXPECT_NEAR(d1.x(), d0.z(), 1e-12);
  EXPECT_NEAR(d1.y(), d0.y(), 1e-12);
  EXPECT_NEAR(d1.z(), -d0.x(), 1e-12);
}

// Moving and turning the root moves every keypoint rigidly.
TEST(Kinematics, RootPoseIsARigidMotion) {
  pamor::Pose a;
  for (std::size_t i = 0; i < pamor::g1::kNumJoints; ++i) a.q[i] = 0.1 * double(i % 7) - 0.3;
  pamor::Pose b = a;
  b.root_pos = {1.0, -2.0, 0.5};
  b.root_rot = pamor::Quat<double>(Eigen::AngleAxisd(0.7, Vec3<double>(0.2, 0.3, 0.9).normalized()));
  const pamor::G1Kinematics<double> fk;
  const auto ka = fk.keypoints(a), kb = fk.keypoints(b);
  for (std::size_t i = 0; i < pamor::kNumKeypoints; ++i)
    EXPECT_LT((b.root_rot * ka[i] + b.root_pos - kb[i]).norm(), 1e-12);
}

// float and double agree to float precision.
TEST(Kinematics, FloatMatchesDouble) {
  pamor::RobotPose<float> pf;
  pamor::Pose pd;
  for (std::size_t i = 0; i < pamor::g1::kNumJoints; ++i) {
    pd.q[i] = 0.05 * double(i) - 0.7;
    pf.q[i] = float(pd.q[i]);
  }
  const auto kf = pamor::G1Kinematics<float>().keypoints(pf);
  const auto kd = pamor::G1Kinematics<double>().keypoints(pd);
  for (std::size_t i = 0; i < pamor::kNumKeypoints; ++i) EXPECT_LT((kf[i].cast<double>() - kd[i]).norm(), 1e-5);
}

}  // namespace
