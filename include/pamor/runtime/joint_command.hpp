// What goes to the G1's motors and what comes back from them, as plain values in Unitree's joint
// order (docs/design.md §1). Transports (DDS, a simulator) copy these into their own messages; the
// safety filter (safety_filter.hpp) produces the commands and reads the state.
#pragma once

#include <array>
#include <cstdint>

#include "pamor/robot/g1_model.hpp"

namespace pamor::runtime {

using JointArray = std::array<float, g1::kNumJoints>;

/// Which motors a command drives.
enum class CommandMode : std::uint8_t {
  /// Waist and arms only (joints 12..28), blended over the robot's own controller by `weight`
  /// (Unitree's arm SDK: `rt/arm_sdk`, the weight travels in motor slot 29).
  arm_sdk = 0,
  /// All 29 joints (`rt/lowcmd`): the robot's own balance controller must be off.
  lowcmd = 1,
};

inline constexpr std::size_t kFirstArmSdkJoint = 12;  ///< waist yaw; the arm SDK drives 12..28

/// One motor command per joint: tau = tau_ff + kp (q - q_meas) + kd (dq - dq_meas).
struct JointCommand {
  JointArray q{}, dq{}, tau{}, kp{}, kd{};
  /// arm_sdk: blend weight of this command over the robot's controller, in [0, 1]. lowcmd: unused (1).
  float weight = 0.0f;
  /// false: the motor is disabled (no torque at all). The safety filter keeps them enabled and damps
  /// by kp = 0 instead, so that a stopped robot is not limp.
  std::array<bool, g1::kNumJoints> enabled{};
};

/// What the robot reports each tick.
struct JointState {
  JointArray q{}, dq{}, tau{};
  std::array<float, 4> imu_quat_wxyz{1.0f, 0.0f, 0.0f, 0.0f};  ///< pelvis IMU, world from pelvis
  std::array<float, 3> imu_gyro{}, imu_accel{};                 ///< rad/s, m/s^2, pelvis frame
  std::uint32_t tick = 0;                                       ///< the robot's ms counter
  std::uint8_t mode_pr = 0, mode_machine = 0;                   ///< echoed back in every lowcmd
};

}  // namespace pamor::runtime
