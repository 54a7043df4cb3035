// Smooth primitive boundaries. Each 400 ms primitive is decoded from the two frames before it, but
// its first frame need not continue their position and velocity: joint angles jump at every
// boundary, and the third differences that span one are 1.5–4 × those inside a primitive (measured
// on the shipped model). The blend adds to the first `frames` frames of a primitive a correction
// c(r) that is a cubic Hermite curve in t = r / frames: at t = 0 it moves the frame to where the
// previous motion was heading (its last frame plus its last velocity) and gives the velocity the
// previous motion had, and at t = 1 it is zero with zero slope, so the primitive's own motion takes
// over without a new kink. Joint angles and the pelvis height are blended; x, y and yaw are
// integrated from the model's deltas and already continuous. The features and the history fed back
// to the model are untouched.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "pamor/robot/robot_pose.hpp"

namespace pamor {

/// The Hermite weights of frame r of a primitive blended over `frames` frames: `position` of the
/// offset of frame 0 (1 at r = 0, 0 with zero slope at r = frames) and `velocity` of the velocity
/// mismatch per frame (0 at r = 0 with slope 1, 0 with zero slope at r = frames); both 0 after.
template <typename T> struct BlendWeights {
  T position, velocity;
};
template <typename T> BlendWeights<T> boundary_blend_weights(std::size_t r, std::size_t frames) noexcept {
  if (r >= frames) return {T(0), T(0)};
  const T t = T(r) / T(frames);
  return {T(2) * t * t * t - T(3) * t * t + T(1), (t * t * t - T(2) * t * t + t) * T(frames)};
}

/// Blends the first `frames` poses of `poses[0..n)` (n >= 2) into the motion whose last two poses
/// were `before_last` and `last`. Returns the largest joint offset applied at frame 0 (rad).
template <typename T>
T blend_primitive_start(const RobotPose<T>& before_last, const RobotPose<T>& last, RobotPose<T>* poses, std::size_t n,
                        std::size_t frames) noexcept {
  if (frames == 0 || n < 2) return T(0);
  // Offsets of frame 0 and velocity mismatches (previous motion's last velocity minus the
  // primitive's first), each per frame; a non-finite one is not spread to the neighbours.
  auto finite = [](T x) { return std::isfinite(x) ? x : T(0); };
  T dq[g1::kNumJoints], vq[g1::kNumJoints];
  T largest = T(0);
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    const T v_prev = last.q[j] - before_last.q[j];
    dq[j] = finite(last.q[j] + v_prev - poses[0].q[j]);
    vq[j] = finite(v_prev - (poses[1].q[j] - poses[0].q[j]));
    largest = std::max(largest, std::abs(dq[j]));
  }
  const T vz_prev = last.root_pos.z() - before_last.root_pos.z();
  const T dz = finite(last.root_pos.z() + vz_prev - poses[0].root_pos.z());
  const T vz = finite(vz_prev - (poses[1].root_pos.z() - poses[0].root_pos.z()));
  for (std::size_t r = 0; r < std::min(n, frames); ++r) {
    const BlendWeights<T> w = boundary_blend_weights<T>(r, frames);
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) poses[r].q[j] += w.position * dq[j] + w.velocity * vq[j];
    poses[r].root_pos.z() += w.position * dz + w.velocity * vz;
  }
  return largest;
}

}  // namespace pamor
