// One frame of G1 motion: what a motion CSV row holds (docs/design.md §2).
#pragma once

#include <array>
#include <vector>

#include "pamor/math/rotation.hpp"
#include "pamor/robot/g1_model.hpp"

namespace pamor {

template <typename T> struct RobotPose {
  Vec3<T> root_pos = Vec3<T>::Zero();        ///< pelvis origin in the world, m
  Quat<T> root_rot = Quat<T>::Identity();    ///< pelvis orientation, unit quaternion
  std::array<T, g1::kNumJoints> q{};          ///< joint angles in Unitree's order, rad
};

using Pose = RobotPose<double>;

/// A clip: frames at a fixed rate. The CSV carries no rate, so it travels with the frames.
struct Motion {
  std::vector<Pose> frames;
  double fps = 0.0;
};

}  // namespace pamor
