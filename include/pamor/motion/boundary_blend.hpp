// Smooth primitive boundaries. Each 400 ms primitive is decoded from the two frames before it, but
// its first frame need not continue their velocity: joint angles jump in speed at every boundary,
// and the third differences that span one are 1.5–4 × those inside a primitive (measured on the
// shipped model). The blend adds to the first frames of a primitive the offset between the frame
// the previous motion predicts (constant velocity from its last two frames) and the frame the
// model made, faded out with a half cosine: frame 0 gets all of it, frame `frames` and later none.
// Joint angles and the pelvis height are blended; x, y and yaw are integrated from the model's
// deltas and already continuous. The features and the history fed back to the model are untouched.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "pamor/motion/robot_pose.hpp"

namespace pamor {

/// The weight of the boundary offset on frame r of a primitive blended over `frames` frames:
/// 1 at r = 0, falling as a half cosine to 0 at r = frames (and 0 after).
template <typename T> T boundary_blend_weight(std::size_t r, std::size_t frames) noexcept {
  if (r >= frames) return T(0);
  return T(0.5) * (T(1) + std::cos(T(3.14159265358979323846) * T(r) / T(frames)));
}

/// Blends the first `frames` poses of `poses[0..n)` into the motion whose last two poses were
/// `before_last` and `last`. Returns the largest joint offset applied at frame 0 (rad).
template <typename T>
T blend_primitive_start(const RobotPose<T>& before_last, const RobotPose<T>& last, RobotPose<T>* poses, std::size_t n,
                        std::size_t frames) noexcept {
  if (frames == 0 || n == 0) return T(0);
  T q_offset[g1::kNumJoints];
  T largest = T(0);
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    q_offset[j] = (T(2) * last.q[j] - before_last.q[j]) - poses[0].q[j];
    if (!std::isfinite(q_offset[j])) q_offset[j] = T(0);  // a non-finite frame is not spread to its neighbours
    largest = std::max(largest, std::abs(q_offset[j]));
  }
  T z_offset = (T(2) * last.root_pos.z() - before_last.root_pos.z()) - poses[0].root_pos.z();
  if (!std::isfinite(z_offset)) z_offset = T(0);
  for (std::size_t r = 0; r < std::min(n, frames); ++r) {
    const T w = boundary_blend_weight<T>(r, frames);
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) poses[r].q[j] += w * q_offset[j];
    poses[r].root_pos.z() += w * z_offset;
  }
  return largest;
}

}  // namespace pamor
