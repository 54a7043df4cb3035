// What a Player emits: a frame per control tick, a telemetry record per primitive, and a status
// snapshot. Plain values (no heap), so transports copy them into their own messages.
#pragma once

#include <array>
#include <cstdint>

#include "pamor/robot/robot_pose.hpp"

namespace pamor::runtime {

/// Why the stream is not following generated motion.
enum class StreamState : std::uint8_t {
  playing = 0,   ///< interpolating generated primitives
  starving = 1,  ///< the next primitive was late (a deadline miss): holding the last pose until it is ready
  held = 2,      ///< an operator hold: holding a pose until resume
  stopped = 3,   ///< after stop: holding the last pose; nothing more is generated
};

/// One control-rate frame. The pose is in the robot's frame conventions (docs/design.md §1): joint
/// angles in SDK order (rad), root position (m) and orientation (unit quaternion, world from pelvis).
struct StreamFrame {
  std::uint64_t sequence = 0;     ///< 0, 1, 2, ... since the player started: a gap means a lost frame
  std::uint64_t primitive = 0;    ///< the generated primitive the frame comes from (the last one, when holding)
  double t = 0.0;                 ///< stream time (s): sequence / rate
  StreamState state = StreamState::playing;
  RobotPose<float> pose;
  std::array<float, g1::kNumJoints> qd{};  ///< joint velocities of the interpolant (rad/s)
  float valence = 0.0f, arousal = 0.0f;            ///< commanded for the primitive being played
  float valence_measured = 0.0f, arousal_measured = 0.0f;  ///< the labeller on that primitive's frames
  std::uint64_t command = 0;      ///< how many commands had taken effect by this frame (changes mark the frame they did)
};

/// One record per generated primitive, in the order they are played.
struct PrimitiveTelemetry {
  std::uint64_t primitive = 0;
  std::uint64_t first_sequence = 0;  ///< the first frame that plays it
  float generation_ms = 0.0f;        ///< wall time of Generator::next() for it
  float valence = 0.0f, arousal = 0.0f, valence_measured = 0.0f, arousal_measured = 0.0f;
  std::uint32_t clamped_joints = 0;
  std::uint64_t deadline_misses = 0;  ///< total so far
  std::uint64_t commands = 0;         ///< total commands taken effect up to and including this primitive
  std::uint64_t last_command_utime = 0;  ///< the sender's stamp of the newest of them (0: none yet)
};

/// A snapshot for status messages.
struct PlayerStatus {
  double rate_hz = 0.0;
  std::uint64_t frames = 0, primitives = 0;
  std::uint64_t deadline_misses = 0;
  std::uint64_t commands_applied = 0, commands_rejected = 0, commands_dropped = 0;  ///< dropped: a full queue
  float generation_ms_last = 0.0f, generation_ms_max = 0.0f;
  StreamState state = StreamState::playing;
  float valence = 0.0f, arousal = 0.0f, valence_measured = 0.0f, arousal_measured = 0.0f;
};

}  // namespace pamor::runtime
