// Changing a clip's frame rate: linear interpolation for positions and joint angles, slerp for the
// root orientation.
#pragma once

#include <cmath>

#include "pamor/robot/robot_pose.hpp"
#include "pamor/util/error.hpp"

namespace pamor {

/// Pose a fraction `u` in [0, 1] of the way from a to b.
template <typename T> RobotPose<T> interpolate(const RobotPose<T>& a, const RobotPose<T>& b, T u) noexcept {
  RobotPose<T> p;
  p.root_pos = a.root_pos + u * (b.root_pos - a.root_pos);
  p.root_rot = a.root_rot.slerp(u, b.root_rot);  // Eigen's slerp takes the shorter arc
  for (std::size_t j = 0; j < p.q.size(); ++j) p.q[j] = a.q[j] + u * (b.q[j] - a.q[j]);
  return p;
}

/// Resamples to `fps_out`. Output frame k sits at time k / fps_out; the clip keeps its span, so
/// it ends at the last output time not after the input's last frame.
inline Motion resample(const Motion& in, double fps_out) {
  if (!(in.fps > 0.0) || !(fps_out > 0.0) || !std::isfinite(fps_out) || !std::isfinite(in.fps))
    throw Error("resample: frame rates must be positive");
  Motion out;
  out.fps = fps_out;
  if (in.frames.empty()) return out;
  if (in.fps == fps_out) {
    out.frames = in.frames;
    return out;
  }
  const double last = double(in.frames.size() - 1);
  const std::size_t n = std::size_t(std::floor(last * fps_out / in.fps + 1e-9)) + 1;
  out.frames.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double src = std::min(double(k) * in.fps / fps_out, last);
    const std::size_t i = std::min(std::size_t(src), in.frames.size() - 1);
    const std::size_t i1 = std::min(i + 1, in.frames.size() - 1);
    out.frames.push_back(interpolate(in.frames[i], in.frames[i1], src - double(i)));
  }
  return out;
}

}  // namespace pamor
