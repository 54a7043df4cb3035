// The G1 loaded into MuJoCo for kinematic replay: set a pose, read back MuJoCo's own body frames.
// Works with the URDF (a floating base is added on load) and with the MJCF.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "pamor/robot/robot_pose.hpp"
#include "pamor/util/error.hpp"

struct mjModel_;
struct mjData_;

namespace pamor::mujoco {

class KinematicModel {
 public:
  /// Loads a URDF or MJCF file; throws pamor::Error with MuJoCo's message on failure.
  explicit KinematicModel(const std::string& path);
  ~KinematicModel();
  KinematicModel(const KinematicModel&) = delete;
  KinematicModel& operator=(const KinematicModel&) = delete;

  /// Writes the pose into qpos (joints matched by name) and runs MuJoCo's forward kinematics.
  /// Inline on purpose: Eigen's types change size with the caller's SIMD flags (the pamor tool is
  /// built with -march=native, this library is not), so only plain doubles cross into the library.
  void set_pose(const Pose& pose) {
    const Quat<double> q = pose.root_rot.normalized();
    const double root[3] = {pose.root_pos.x(), pose.root_pos.y(), pose.root_pos.z()};
    const double quat_wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
    set_pose(root, quat_wxyz, pose.q.data());
  }
  /// The same from plain arrays: root position, unit quaternion (w first), 29 joint angles.
  void set_pose(const double root[3], const double quat_wxyz[4], const double* q);

  /// World position / rotation of a body, by name; throws if there is no such body. (Returned by
  /// value: Vec3/Mat3 of doubles have the same layout with and without SIMD flags.)
  Vec3<double> body_position(const std::string& body) const;
  Mat3<double> body_rotation(const std::string& body) const;

  const mjModel_* model() const { return m_; }
  mjData_* data() const { return d_; }

 private:
  int body_id(const std::string& body) const;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  int root_qpos_ = -1;                                  // free joint's qpos address
  std::array<int, g1::kNumJoints> joint_qpos_{};        // qpos address of each G1 joint
};

}  // namespace pamor::mujoco
