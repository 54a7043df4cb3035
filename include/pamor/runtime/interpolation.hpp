// From 20 Hz poses ("knots") to any control rate: joint angles and the root position follow a
// cubic Hermite curve whose tangent at each knot is the centred difference of its neighbours
// (Catmull-Rom), so position and velocity are continuous at every knot, primitive boundaries
// included; the root orientation is slerped between knots. And the hold: from a pose moving with
// velocity v, the velocity falls linearly to zero over T seconds, so the pose comes to rest v T / 2
// further on, with no velocity jump.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "pamor/robot/g1_model.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace pamor::runtime {

/// A pose and its velocity (joint rad/s, root m/s); the orientation's rate is not carried.
struct MovingPose {
  RobotPose<float> pose;
  std::array<float, g1::kNumJoints> qd{};
  Vec3<float> root_velocity = Vec3<float>::Zero();
};

/// The curve between knots k1 and k2 at fraction s in [0, 1), with k0 and k3 their outer neighbours,
/// knots `dt` seconds apart. Joint angles are clamped to the URDF limits (a Hermite curve may
/// overshoot a knot that sits on a limit); the velocity is the curve's.
inline MovingPose catmull_rom(const RobotPose<float>& k0, const RobotPose<float>& k1, const RobotPose<float>& k2,
                              const RobotPose<float>& k3, float s, float dt) noexcept {
  const float s2 = s * s, s3 = s2 * s;
  const float h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const float d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  auto curve = [&](float a, float b, float c, float d, float& value, float& rate) {
    const float m1 = 0.5f * (c - a), m2 = 0.5f * (d - b);
    value = h00 * b + h10 * m1 + h01 * c + h11 * m2;
    rate = (d00 * b + d10 * m1 + d01 * c + d11 * m2) / dt;
  };
  MovingPose out;
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    curve(k0.q[j], k1.q[j], k2.q[j], k3.q[j], out.pose.q[j], out.qd[j]);
    out.pose.q[j] = std::min(std::max(out.pose.q[j], float(g1::kJoints[j].lower)), float(g1::kJoints[j].upper));
  }
  for (int i = 0; i < 3; ++i) curve(k0.root_pos[i], k1.root_pos[i], k2.root_pos[i], k3.root_pos[i], out.pose.root_pos[i], out.root_velocity[i]);
  out.pose.root_rot = k1.root_rot.slerp(s, k2.root_rot).normalized();
  return out;
}

/// The hold: `h` seconds after a pose moving as `from`, its velocity ramped to zero over `ramp`
/// seconds (joints kept within their limits).
inline MovingPose ramp_to_rest(const MovingPose& from, float h, float ramp) noexcept {
  const float t = std::min(h, ramp);
  const float travel = ramp > 0.0f ? t - t * t / (2.0f * ramp) : 0.0f;  // integral of 1 - h / ramp
  const float left = ramp > 0.0f ? std::max(0.0f, 1.0f - h / ramp) : 0.0f;
  MovingPose out = from;
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    out.pose.q[j] = std::min(std::max(from.pose.q[j] + from.qd[j] * travel, float(g1::kJoints[j].lower)), float(g1::kJoints[j].upper));
    out.qd[j] = from.qd[j] * left;
  }
  out.pose.root_pos = from.pose.root_pos + from.root_velocity * travel;
  out.root_velocity = from.root_velocity * left;
  return out;
}

}  // namespace pamor::runtime
