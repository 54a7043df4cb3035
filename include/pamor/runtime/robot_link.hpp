// The robot side of a bridge: where motor commands go and robot states come from. A DDS link to a
// G1 (plugins/dds), a simulator in the same process, or a test double implements it; the safe
// control loop (safe_control_loop.hpp) drives it. Both calls run on the control thread and must not
// block, allocate or throw.
#pragma once

#include "pamor/runtime/joint_command.hpp"

namespace pamor::runtime {

enum class StatePoll : unsigned char {
  none,      ///< no new state since the last poll
  fresh,     ///< a new state, checked (CRC, finite values): `out` holds it
  rejected,  ///< new states came, but the newest failed its checks (bad CRC, NaN): `out` untouched
};

class RobotLink {
 public:
  virtual ~RobotLink() = default;
  /// The newest robot state since the last poll.
  virtual StatePoll poll_state(JointState& out) noexcept = 0;
  /// Sends one command (the safety filter's output).
  virtual void send(const JointCommand& c) noexcept = 0;
};

}  // namespace pamor::runtime
