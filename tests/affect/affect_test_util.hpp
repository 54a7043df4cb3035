// Shared helpers of the affect tests: seeded generic poses and rigid changes of a whole clip.
#pragma once

#include <random>
#include <vector>

#include "pamor/math/rotation.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace affect_test {

/// A generic pose: joint angles uniform in [-0.5, 0.5] rad, a moderate root tilt, pelvis at 0.75 m.
inline pamor::Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-0.5, 0.5), tilt(-0.2, 0.2), yaw(-3.0, 3.0);
  pamor::Pose p;
  for (double& q : p.q) q = angle(rng);
  p.root_pos = {angle(rng), angle(rng), 0.75};
  p.root_rot = pamor::Quat<double>(pamor::ypr_matrix(yaw(rng), tilt(rng), tilt(rng)));
  return p;
}

/// The same motion turned by `yaw` about the world z axis and then shifted by (dx, dy) horizontally.
inline std::vector<pamor::Pose> turned_and_shifted(std::vector<pamor::Pose> clip, double yaw, double dx, double dy) {
  const pamor::Mat3<double> Rz = pamor::rot_z(yaw);
  for (pamor::Pose& p : clip) {
    p.root_pos = Rz * p.root_pos + pamor::Vec3<double>(dx, dy, 0.0);
    p.root_rot = pamor::Quat<double>(Rz) * p.root_rot;
  }
  return clip;
}

}  // namespace affect_test
