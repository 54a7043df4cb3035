// Forward kinematics of the G1 (g1_29dof_rev_1_0) and the 14 keypoints of docs/design.md §3.
#pragma once

#include <array>
#include <cstddef>

#include "pamor/math/rotation.hpp"
#include "pamor/robot/robot_pose.hpp"
#include "pamor/robot/g1_model.hpp"

namespace pamor {

template <typename T> struct RigidTransform {
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> p = Vec3<T>::Zero();
  Vec3<T> apply(const Vec3<T>& x) const noexcept { return R * x + p; }
};

/// World frames of the pelvis and of the child link of every joint (`links[i]` belongs to joint i).
template <typename T> struct LinkFrames {
  RigidTransform<T> pelvis;
  std::array<RigidTransform<T>, g1::kNumJoints> links;
};

enum Keypoint : std::size_t {
  kPelvis, kChest, kLeftHip, kRightHip, kLeftKnee, kRightKnee, kLeftAnkle, kRightAnkle,
  kLeftShoulder, kRightShoulder, kLeftElbow, kRightElbow, kLeftWrist, kRightWrist, kNumKeypoints
};

inline constexpr std::array<const char*, kNumKeypoints> kKeypointNames{
    "pelvis", "chest", "left_hip", "right_hip", "left_knee", "right_knee", "left_ankle", "right_ankle",
    "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist"};

template <typename T> using Keypoints = std::array<Vec3<T>, kNumKeypoints>;

/// The G1's kinematic tree with the fixed joint transforms precomputed in the scalar type T
/// (double for tools and tests, float in the real-time path). Build it once; evaluation is
/// allocation-free and noexcept.
template <typename T> class G1Kinematics {
 public:
  /// Keypoint -> joint whose child link carries it (the chest lives on torso_link, joint 14).
  static constexpr std::array<int, kNumKeypoints> kKeypointJoint{-1, 14, 1, 7, 3, 9, 5, 11, 16, 23, 18, 25, 21, 28};
  /// Chest point in torso_link: midway between the two shoulder-pitch joint origins.
  static Vec3<T> chest_offset() noexcept { return Vec3<T>(T(0.0039563), T(0), T(0.24778)); }

  G1Kinematics() noexcept {
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      const auto& j = g1::kJoints[i];
      origin_R_[i] = rpy_matrix<T>(T(j.rpy[0]), T(j.rpy[1]), T(j.rpy[2]));
      origin_p_[i] = Vec3<T>(T(j.xyz[0]), T(j.xyz[1]), T(j.xyz[2]));
      axis_[i] = Vec3<T>(T(j.axis[0]), T(j.axis[1]), T(j.axis[2])).normalized();
      parent_[i] = j.parent;
    }
  }

  void links(const RobotPose<T>& pose, LinkFrames<T>& out) const noexcept {
    out.pelvis.R = pose.root_rot.normalized().toRotationMatrix();
    out.pelvis.p = pose.root_pos;
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      const RigidTransform<T>& parent = parent_[i] < 0 ? out.pelvis : out.links[std::size_t(parent_[i])];
      RigidTransform<T>& child = out.links[i];
      child.p = parent.R * origin_p_[i] + parent.p;
      child.R = parent.R * origin_R_[i] * axis_angle_matrix<T>(axis_[i], pose.q[i]);
    }
  }

  static Keypoints<T> keypoints(const LinkFrames<T>& f) noexcept {
    Keypoints<T> k;
    k[kPelvis] = f.pelvis.p;
    for (std::size_t i = 1; i < kNumKeypoints; ++i) k[i] = f.links[std::size_t(kKeypointJoint[i])].p;
    k[kChest] = f.links[14].apply(chest_offset());
    return k;
  }

  Keypoints<T> keypoints(const RobotPose<T>& pose) const noexcept {
    LinkFrames<T> f;
    links(pose, f);
    return keypoints(f);
  }

 private:
  std::array<Mat3<T>, g1::kNumJoints> origin_R_;
  std::array<Vec3<T>, g1::kNumJoints> origin_p_;
  std::array<Vec3<T>, g1::kNumJoints> axis_;
  std::array<int, g1::kNumJoints> parent_{};
};

}  // namespace pamor
