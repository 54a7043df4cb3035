// The G1 simulated in MuJoCo: motor commands in, joint state and pelvis IMU out, one physics step
// at a time. It knows nothing of any transport; a DDS or in-process loop calls step() at the model's
// rate (2 ms) and copies JointCommand / JointState into its own messages.
#pragma once

#include <array>
#include <string>

#include "pamor/robot/robot_pose.hpp"
#include "pamor/runtime/joint_command.hpp"
#include "pamor/util/error.hpp"

struct mjModel_;
struct mjData_;

namespace pamor::mujoco {

struct PhysicsOptions {
  /// An elastic band holding the pelvis (as Unitree's own MuJoCo simulator offers), so that
  /// whole-body commands can be tried without a balance controller. It carries the robot's weight
  /// and pulls the pelvis to an anchor pose with a spring-damper on position and orientation.
  bool band = false;
  /// Height of the anchor; 0: the pelvis height of the pose the simulation was reset to. The anchor
  /// is always above that pose's pelvis position and has its orientation.
  double band_height = 0.0;
  /// Defaults: with the weight carried, the springs only resist what the motors push with: legs
  /// kicked hard (hip and knee at up to 2/3 of their effort) move the pelvis ~1 cm and tilt it ~1
  /// degree, a limp robot hangs within 3 mm. The damping is about critical for the whole robot
  /// (33 kg, ~3 kg*m^2: 2 sqrt(k m)) and MuJoCo integrates it implicitly, so it stays stable where
  /// only the pelvis (4 kg) moves.
  double band_stiffness = 10000.0;     ///< N/m
  double band_damping = 1200.0;        ///< N*s/m
  double band_rot_stiffness = 2000.0;  ///< N*m/rad
  double band_rot_damping = 150.0;     ///< N*m*s/rad
};

class PhysicsG1 {
 public:
  /// Loads an MJCF scene of the G1 (29 joints, one actuator per joint, a `stand` keyframe) and
  /// resets to the stand pose; throws pamor::Error with MuJoCo's message on failure.
  explicit PhysicsG1(const std::string& mjcf_path, const PhysicsOptions& options = {});
  ~PhysicsG1();
  PhysicsG1(const PhysicsG1&) = delete;
  PhysicsG1& operator=(const PhysicsG1&) = delete;

  /// The MJCF's `stand` keyframe, zero velocity, time 0; the standing controller takes over again.
  void reset_to_stand();
  /// Any pose, zero velocity, time 0; the band (if on) is re-anchored above it. Inline so that
  /// Eigen types stay on the caller's side (see KinematicModel::set_pose).
  void reset(const Pose& pose) {
    const Quat<double> q = pose.root_rot.normalized();
    const double root[3] = {pose.root_pos.x(), pose.root_pos.y(), pose.root_pos.z()};
    const double quat_wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
    reset(root, quat_wxyz, pose.q.data());
  }
  /// The same from plain arrays: root position, unit quaternion (w first), 29 joint angles.
  void reset(const double root[3], const double quat_wxyz[4], const double* q);

  /// Moves the band's anchor (with the band on; otherwise it does nothing): from the next step the
  /// pelvis is pulled toward this pose instead. Fed the generated root every step, the simulated
  /// pelvis follows the motion's own root while the motors track its joints (a kinematic root).
  void set_band_anchor(const double pos[3], const double quat_wxyz[4]);

  /// Whole-body command (what rt/lowcmd carries): from now on it drives all 29 motors.
  void set_lowcmd(const runtime::JointCommand& c);
  /// Arm-SDK command (rt/arm_sdk): the standing controller drives every motor, and on joints
  /// 12..28 its q, dq, kp, kd and tau are each blended as (1 - w) own + w c, w = c.weight clamped
  /// to [0, 1]. A joint that c disables is left to the standing controller.
  void set_arm_sdk(const runtime::JointCommand& c);
  /// Drops the last command: the standing controller alone drives the motors (as after a reset).
  void release();

  /// One physics step of timestep() seconds. Per joint, from the state at the step's start:
  /// tau = clamp(tau_ff + kp (q_des - q) + kd (dq_des - dq), +-URDF effort), 0 for a disabled
  /// motor: a motor driver's PD at the physics rate.
  void step();
  double timestep() const;
  double time() const;

  /// q, dq and the torque applied in the last step; the pelvis IMU (orientation w-first of the
  /// imu_in_pelvis site, world from pelvis; its gyro and accelerometer, pelvis frame); tick = ms of
  /// simulated time; mode_machine 5 (29-DoF rev 1.0), mode_pr 0.
  void read_state(runtime::JointState& out) const;

  /// Root position and orientation and the 29 joint angles now. Inline for the same reason as reset().
  Pose pose() const {
    double root[3], quat_wxyz[4];
    Pose p;
    pose(root, quat_wxyz, p.q.data());
    p.root_pos = {root[0], root[1], root[2]};
    p.root_rot = Quat<double>(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]);
    return p;
  }
  void pose(double root[3], double quat_wxyz[4], double* q) const;

  /// Max over joints and steps since the last reset of |tau| / URDF effort (<= 1 by construction).
  double max_applied_torque_ratio() const { return max_torque_ratio_; }

  /// What the standing controller commands: the stand keyframe's joint angles, zero dq and tau,
  /// its gains (see physics_g1.cpp), all motors enabled.
  const runtime::JointCommand& standing_command() const { return standing_; }
  const PhysicsOptions& options() const { return options_; }

  const mjModel_* model() const { return m_; }
  const mjData_* data() const { return d_; }

 private:
  enum class Mode { standing, arm_sdk, lowcmd };
  void apply_band();

  PhysicsOptions options_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  int key_stand_ = -1;
  int root_qpos_ = -1, root_dof_ = -1, pelvis_site_ = -1, gyro_adr_ = -1, accel_adr_ = -1;
  std::array<int, g1::kNumJoints> qpos_{}, dof_{}, actuator_{};
  runtime::JointCommand standing_{}, command_{};
  Mode mode_ = Mode::standing;
  std::array<double, g1::kNumJoints> tau_{};
  double max_torque_ratio_ = 0.0;
  double anchor_pos_[3] = {0, 0, 0}, anchor_quat_[4] = {1, 0, 0, 0};
};

}  // namespace pamor::mujoco
