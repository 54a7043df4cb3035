// The G1's soles and the floor (z = 0): the lowest sole point of a pose, and the vertical lift of
// the root that puts no sole point below the floor. The sole of each *_ankle_roll_link is the URDF's
// four collision spheres, the same points as training/pamor_train/kinematics.py (SOLE_POINTS,
// SOLE_RADIUS, lowest_sole_point) and the retargeter's ground clearance use. Allocation-free: the
// generator lifts every frame it emits with it.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

#include "pamor/kinematics/forward_kinematics.hpp"

namespace pamor {

inline constexpr double kSoleRadius = 0.005;
/// Sphere centres in the ankle-roll link's frame (m).
inline constexpr double kSoleCentres[4][3] = {{-0.05, 0.025, -0.03}, {-0.05, -0.025, -0.03}, {0.12, 0.03, -0.03}, {0.12, -0.03, -0.03}};
/// The joints whose child links are the feet (left_ankle_roll_joint, right_ankle_roll_joint).
inline constexpr std::array<std::size_t, 2> kFootJoints{5, 11};

template <typename T = double> std::array<Vec3<T>, 4> sole_points() noexcept {
  std::array<Vec3<T>, 4> p;
  for (std::size_t i = 0; i < 4; ++i) p[i] = Vec3<T>(T(kSoleCentres[i][0]), T(kSoleCentres[i][1]), T(kSoleCentres[i][2]));
  return p;
}

/// Lowest point of the sole of a foot link (world z, sphere bottoms).
template <typename T> T sole_height(const RigidTransform<T>& foot) noexcept {
  T z = std::numeric_limits<T>::max();
  for (const Vec3<T>& c : sole_points<T>()) z = std::min(z, foot.apply(c).z());
  return z - T(kSoleRadius);
}

/// Lowest point of either sole (world z): the height of the ground contact.
template <typename T> T lowest_sole_point(const LinkFrames<T>& f) noexcept {
  return std::min(sole_height(f.links[kFootJoints[0]]), sole_height(f.links[kFootJoints[1]]));
}
template <typename T> T lowest_sole_point(const RobotPose<T>& pose, const G1Kinematics<T>& fk) noexcept {
  LinkFrames<T> f;
  fk.links(pose, f);
  return lowest_sole_point(f);
}

/// Raises the root so that no sole point is below z = 0 and returns the lift (m); a pose whose soles
/// are at or above the floor is left as it is (lift 0). A pure vertical translation: the joint angles,
/// the orientation and x, y are untouched, so every point of the body rises by the same amount.
template <typename T> T lift_onto_ground(RobotPose<T>& pose, const G1Kinematics<T>& fk) noexcept {
  const T low = lowest_sole_point(pose, fk);
  if (!(low < T(0))) return T(0);  // at or above the floor (or NaN: nothing to measure by)
  pose.root_pos.z() -= low;
  return -low;
}

}  // namespace pamor
