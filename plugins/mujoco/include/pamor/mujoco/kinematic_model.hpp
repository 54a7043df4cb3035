// The G1 loaded into MuJoCo for kinematic replay: set a pose, read back MuJoCo's own body frames.
// Works with the URDF (a floating base is added on load) and with the MJCF.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "pamor/motion/robot_pose.hpp"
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
  void set_pose(const Pose& pose);

  /// World position / rotation of a body, by name; throws if there is no such body.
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
