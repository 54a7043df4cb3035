// The 69-d motion feature of docs/design.md §4 (paper eq. 1), frame t from frames t and t-1:
//   [sin roll, cos roll, sin pitch, cos pitch, d_yaw, contact_L, contact_R, db_x, db_y, db_z,
//    b_z, q (29), dq (29)]
// with d_yaw wrapped to (-pi, pi], db the root displacement in the previous frame's heading frame
// and contacts from the ankle keypoints. Decoding integrates yaw and x, y from the deltas.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/robot/robot_pose.hpp"
#include "pamor/util/error.hpp"

namespace pamor {

inline constexpr std::size_t kFeatureDim = 69;
inline constexpr double kFeatureFps = 20.0;  ///< the native rate features are defined at

/// Offsets of the feature groups.
namespace feature {
inline constexpr std::size_t kSinRoll = 0, kCosRoll = 1, kSinPitch = 2, kCosPitch = 3, kYawDelta = 4,
                             kContactLeft = 5, kContactRight = 6, kRootDelta = 7, kHeight = 10, kJoints = 11,
                             kJointDeltas = 11 + g1::kNumJoints;
/// A foot is in contact when its ankle keypoint is this low (m; standing flat puts it at 0.036)
/// and moves horizontally slower than this (m/s).
inline constexpr double kContactHeight = 0.10;
inline constexpr double kContactSpeed = 0.4;
}  // namespace feature

template <typename T> using FeatureFrame = std::array<T, kFeatureDim>;

/// Column names for feature CSV headers.
inline std::vector<std::string> feature_names() {
  std::vector<std::string> n{"sin_roll", "cos_roll", "sin_pitch", "cos_pitch", "yaw_delta", "contact_left",
                             "contact_right", "root_dx", "root_dy", "root_dz", "root_height"};
  auto base = [](const char* joint) {
    std::string s(joint);
    return s.substr(0, s.size() - 6);  // drop "_joint"
  };
  for (const auto& j : g1::kJoints) n.push_back("q_" + base(j.name));
  for (const auto& j : g1::kJoints) n.push_back("dq_" + base(j.name));
  return n;
}

/// One feature frame from poses t-1 and t and their keypoints, at `fps`.
template <typename T>
void encode_feature_frame(const RobotPose<T>& prev, const RobotPose<T>& cur, const Keypoints<T>& kp_prev,
                          const Keypoints<T>& kp_cur, T fps, FeatureFrame<T>& f) noexcept {
  using std::cos; using std::sin;
  namespace F = feature;
  const YawPitchRoll<T> e0 = yaw_pitch_roll<T>(prev.root_rot.toRotationMatrix());
  const YawPitchRoll<T> e1 = yaw_pitch_roll<T>(cur.root_rot.toRotationMatrix());
  f[F::kSinRoll] = sin(e1.roll);
  f[F::kCosRoll] = cos(e1.roll);
  f[F::kSinPitch] = sin(e1.pitch);
  f[F::kCosPitch] = cos(e1.pitch);
  f[F::kYawDelta] = wrap_angle<T>(e1.yaw - e0.yaw);
  const std::size_t ankle[2] = {kLeftAnkle, kRightAnkle};
  for (int side = 0; side < 2; ++side) {
    const Vec3<T> d = kp_cur[ankle[side]] - kp_prev[ankle[side]];
    const T horizontal_speed = std::hypot(d.x(), d.y()) * fps;
    const bool contact = kp_cur[ankle[side]].z() < T(F::kContactHeight) && horizontal_speed < T(F::kContactSpeed);
    f[F::kContactLeft + side] = contact ? T(1) : T(0);
  }
  const Vec3<T> db = rot_z<T>(-e0.yaw) * (cur.root_pos - prev.root_pos);
  for (int k = 0; k < 3; ++k) f[F::kRootDelta + k] = db[k];
  f[F::kHeight] = cur.root_pos.z();
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    f[F::kJoints + j] = cur.q[j];
    f[F::kJointDeltas + j] = cur.q[j] - prev.q[j];
  }
}

/// Where decoding stands: the integrated heading and horizontal position.
template <typename T> struct HeadingState {
  T x = T(0), y = T(0), yaw = T(0);
};

/// Turns a feature frame into a pose, advancing the integrated heading state.
template <typename T> void decode_feature_frame(const FeatureFrame<T>& f, HeadingState<T>& s, RobotPose<T>& out) noexcept {
  using std::atan2; using std::cos; using std::sin;
  namespace F = feature;
  const T c = cos(s.yaw), sn = sin(s.yaw);  // the previous frame's heading rotates the delta
  s.x += c * f[F::kRootDelta] - sn * f[F::kRootDelta + 1];
  s.y += sn * f[F::kRootDelta] + c * f[F::kRootDelta + 1];
  s.yaw = wrap_angle<T>(s.yaw + f[F::kYawDelta]);
  const T roll = atan2(f[F::kSinRoll], f[F::kCosRoll]);
  const T pitch = atan2(f[F::kSinPitch], f[F::kCosPitch]);
  out.root_pos = Vec3<T>(s.x, s.y, f[F::kHeight]);
  out.root_rot = Quat<T>(ypr_matrix<T>(s.yaw, pitch, roll));
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) out.q[j] = f[F::kJoints + j];
}

/// Features of a whole clip at its own rate: N frames give N-1 feature frames.
inline std::vector<FeatureFrame<double>> encode_features(const Motion& m) {
  if (m.frames.size() < 2) throw Error("features: need at least 2 frames, got " + std::to_string(m.frames.size()));
  if (!(m.fps > 0.0)) throw Error("features: the frame rate must be positive");
  const G1Kinematics<double> fk;
  std::vector<FeatureFrame<double>> out(m.frames.size() - 1);
  Keypoints<double> prev = fk.keypoints(m.frames[0]);
  for (std::size_t t = 1; t < m.frames.size(); ++t) {
    const Keypoints<double> cur = fk.keypoints(m.frames[t]);
    encode_feature_frame(m.frames[t - 1], m.frames[t], prev, cur, m.fps, out[t - 1]);
    prev = cur;
  }
  return out;
}

/// Decodes feature frames into a clip. `start` is the heading frame of the frame before the first
/// feature frame; with the default the clip starts at the origin facing +x.
inline Motion decode_features(const std::vector<FeatureFrame<double>>& features, double fps,
                              HeadingState<double> start = {}) {
  Motion m;
  m.fps = fps;
  m.frames.resize(features.size());
  for (std::size_t t = 0; t < features.size(); ++t) decode_feature_frame(features[t], start, m.frames[t]);
  return m;
}

}  // namespace pamor
