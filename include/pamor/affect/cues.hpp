// The five kinematic cues behind valence and arousal (docs/design.md §5, paper eqs. 2-3), per frame, read
// off the 14 forward-kinematics keypoints.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/math/rotation.hpp"
#include "pamor/robot/robot_pose.hpp"
#include "pamor/util/error.hpp"

namespace pamor::affect {

/// One frame's cues. Valence reads the first three (posture), arousal the last two (energy).
struct Cues {
  double s = 0.0;      ///< arm expansiveness |wL - wR| + |wL - c| + |wR - c| (wrists, chest), m
  double bz = 0.0;     ///< root (pelvis) height, m
  double theta = 0.0;  ///< trunk tilt = -pitch of R = Rz(yaw) Ry(pitch) Rx(roll); > 0 leaning back, rad
  double speed = 0.0;  ///< mean over keypoints of |p_t - p_{t-1}| * fps, m/s
  double accel = 0.0;  ///< mean over keypoints of |p_t - 2 p_{t-1} + p_{t-2}| * fps^2, m/s^2
};

inline constexpr std::size_t kNumCues = 5;
/// Cue names in Cues' field order; also the keys of the stats JSON.
inline constexpr std::array<const char*, kNumCues> kCueNames{"s", "bz", "theta", "speed", "accel"};

/// The i-th cue in kCueNames order (i < kNumCues), for loops over all five.
inline double& cue(Cues& c, std::size_t i) noexcept {
  switch (i) {
    case 0: return c.s;
    case 1: return c.bz;
    case 2: return c.theta;
    case 3: return c.speed;
    default: return c.accel;
  }
}
inline double cue(const Cues& c, std::size_t i) noexcept {
  const double values[kNumCues] = {c.s, c.bz, c.theta, c.speed, c.accel};
  return i < kNumCues ? values[i] : c.accel;
}

/// The first frame that has cues: frames 0 and 1 only supply the differences.
inline constexpr std::size_t kFirstCueFrame = 2;

namespace detail {

inline void check_pose(const Pose& p, std::size_t frame, const std::string& source) {
  auto bad = [&](const std::string& what) {
    return Error(source + ": frame " + std::to_string(frame) + ": " + what);
  };
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p.root_pos[i])) throw bad("non-finite root position");
  const auto& c = p.root_rot.coeffs();
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(c[i])) throw bad("non-finite root quaternion");
  // A zero quaternion cannot be normalised into a rotation.
  if (c.norm() < 1e-6) throw bad("root quaternion has (near) zero norm");
  for (std::size_t j = 0; j < p.q.size(); ++j)
    if (!std::isfinite(p.q[j])) throw bad(std::string("non-finite angle of joint ") + g1::kJoints[j].name);
}

inline double mean_distance(const Keypoints<double>& a, const Keypoints<double>& b) noexcept {
  double sum = 0.0;
  for (std::size_t k = 0; k < kNumKeypoints; ++k) sum += (a[k] - b[k]).norm();
  return sum / double(kNumKeypoints);
}

}  // namespace detail

/// The cues of frame t given the keypoints of frames t-2, t-1, t and frame t's root orientation.
inline Cues cues_of_frame(const Keypoints<double>& k2, const Keypoints<double>& k1, const Keypoints<double>& k0,
                          const Quat<double>& root_rot_t, double fps) noexcept {
  Cues c;
  const Vec3<double>& wl = k0[kLeftWrist];
  const Vec3<double>& wr = k0[kRightWrist];
  const Vec3<double>& chest = k0[kChest];
  c.s = (wl - wr).norm() + (wl - chest).norm() + (wr - chest).norm();
  c.bz = k0[kPelvis].z();
  c.theta = -yaw_pitch_roll<double>(root_rot_t.normalized().toRotationMatrix()).pitch;
  c.speed = detail::mean_distance(k0, k1) * fps;
  double accel = 0.0;
  for (std::size_t k = 0; k < kNumKeypoints; ++k) accel += (k0[k] - 2.0 * k1[k] + k2[k]).norm();
  c.accel = accel / double(kNumKeypoints) * fps * fps;
  return c;
}

/// The cues of frames 2 .. N-1 of a clip sampled at `fps` (row i belongs to frame i + 2), so
/// N frames give N - 2 rows. The caller resamples to 20 Hz first; `fps` scales the differences.
/// Throws pamor::Error (prefixed by `source`) for fewer than 3 frames, a non-positive or
/// non-finite fps, or a frame with non-finite values or a zero quaternion.
inline std::vector<Cues> compute_cues(const std::vector<Pose>& frames, double fps, const G1Kinematics<double>& fk,
                                      const std::string& source = "<motion>") {
  if (!(std::isfinite(fps) && fps > 0.0)) throw Error(source + ": fps must be positive, got " + std::to_string(fps));
  if (frames.size() < kFirstCueFrame + 1)
    throw Error(source + ": cues need at least 3 frames, got " + std::to_string(frames.size()));
  for (std::size_t t = 0; t < frames.size(); ++t) detail::check_pose(frames[t], t, source);

  std::vector<Cues> rows;
  rows.reserve(frames.size() - kFirstCueFrame);
  // A ring of the last three frames' keypoints: each frame's kinematics is evaluated once.
  Keypoints<double> k2 = fk.keypoints(frames[0]), k1 = fk.keypoints(frames[1]);
  for (std::size_t t = kFirstCueFrame; t < frames.size(); ++t) {
    const Keypoints<double> k0 = fk.keypoints(frames[t]);
    rows.push_back(cues_of_frame(k2, k1, k0, frames[t].root_rot, fps));
    k2 = k1;
    k1 = k0;
  }
  return rows;
}

/// As above, with a kinematics model built for the call.
inline std::vector<Cues> compute_cues(const std::vector<Pose>& frames, double fps,
                                      const std::string& source = "<motion>") {
  return compute_cues(frames, fps, G1Kinematics<double>(), source);
}

}  // namespace pamor::affect
