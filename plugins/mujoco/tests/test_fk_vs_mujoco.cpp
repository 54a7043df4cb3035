// The core's forward kinematics against MuJoCo's own, on the vendored URDF and MJCF.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/mujoco/kinematic_model.hpp"

namespace {

pamor::Pose random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  pamor::Pose p;
  p.root_pos = {2.0 * u(rng), 2.0 * u(rng), 0.8 + 0.3 * u(rng)};
  p.root_rot = pamor::Quat<double>(u(rng), u(rng), u(rng), u(rng)).normalized();
  for (std::size_t i = 0; i < pamor::g1::kNumJoints; ++i) {
    const auto& j = pamor::g1::kJoints[i];
    p.q[i] = j.lower + (j.upper - j.lower) * (0.5 + 0.5 * u(rng));
  }
  return p;
}

void expect_matches_mujoco(const std::string& file, double tol_rot) {
  pamor::mujoco::KinematicModel mj(file);
  const pamor::G1Kinematics<double> fk;
  std::mt19937_64 rng(42);
  double worst_p = 0, worst_R = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const pamor::Pose pose = random_pose(rng);
    mj.set_pose(pose);
    pamor::LinkFrames<double> f;
    fk.links(pose, f);
    worst_p = std::max(worst_p, (f.pelvis.p - mj.body_position("pelvis")).norm());
    for (std::size_t i = 0; i < pamor::g1::kNumJoints; ++i) {
      const std::string link = pamor::g1::kJoints[i].child_link;
      worst_p = std::max(worst_p, (f.links[i].p - mj.body_position(link)).norm());
      worst_R = std::max(worst_R, (f.links[i].R - mj.body_rotation(link)).cwiseAbs().maxCoeff());
    }
    // The chest keypoint is a point fixed in torso_link.
    const auto k = pamor::G1Kinematics<double>::keypoints(f);
    const pamor::Vec3<double> chest = mj.body_rotation("torso_link") * pamor::G1Kinematics<double>::chest_offset() +
                                      mj.body_position("torso_link");
    worst_p = std::max(worst_p, (k[pamor::kChest] - chest).norm());
  }
  EXPECT_LT(worst_p, 1e-6) << file;
  EXPECT_LT(worst_R, tol_rot) << file;
  std::printf("%s: worst position error %.3g m, rotation %.3g\n", file.c_str(), worst_p, worst_R);
}

TEST(FkVsMujoco, UrdfThousandRandomConfigurations) {
  expect_matches_mujoco(PAMOR_ASSETS_DIR "/g1/urdf/g1_29dof_rev_1_0.urdf", 1e-6);
}

TEST(FkVsMujoco, MjcfThousandRandomConfigurations) {
  // The MJCF stores its body orientations as quaternions rounded to ~7 digits (the URDF has exact
  // rpy), so rotations agree to 1e-5 there; positions still to 1e-6 m.
  expect_matches_mujoco(PAMOR_ASSETS_DIR "/g1/mjcf/g1.xml", 1e-5);
}

TEST(FkVsMujoco, MissingFileIsAClearError) {
  EXPECT_THROW({ pamor::mujoco::KinematicModel m("/nonexistent/g1.urdf"); }, pamor::Error);
  EXPECT_THROW({ pamor::mujoco::KinematicModel m("/nonexistent/g1.xml"); }, pamor::Error);
}

}  // namespace
