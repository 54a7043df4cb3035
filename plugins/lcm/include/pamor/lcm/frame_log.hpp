// Reading a recorded PAMoR stream back: the pamor.frame_t events of an lcm-logger log, checked
// event by event (a truncated or corrupt log is an error, not a shorter stream), with what was
// skipped and where the sequence has gaps. `pamor log2csv` builds on it (docs/lcm.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pamor/lcm/messages.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace pamor::lcm {

struct FrameLog {
  struct Gap {
    std::int64_t after = 0, next = 0;  ///< sequence numbers either side of the missing ones
  };
  std::vector<pamor::frame_t> frames;  ///< in log order, without those out of order
  std::uint64_t events = 0;            ///< every event of the log
  std::uint64_t other_channels = 0;    ///< events on other channels (skipped)
  std::uint64_t not_frames = 0;        ///< events on the frame channel that do not decode as frame_t (skipped)
  std::uint64_t out_of_order = 0;      ///< frames whose sequence is not above the one before (skipped)
  std::vector<Gap> gaps;               ///< forward jumps of the sequence by more than 1
  double status_rate_hz = 0.0;         ///< rate_hz of the last status_t in the log, on any channel (0: none)
};

/// Reads every event of `path`; keeps the frame_t ones on `channel`. Throws pamor::Error naming
/// the file (and the byte offset) when it cannot be opened, is not an LCM log, or ends inside an
/// event or has bytes between events.
FrameLog read_frame_log(const std::string& path, const std::string& channel);

/// Frames per second measured from the frames' utime: (sequence span) / (utime span), or the median
/// interval of consecutive frames where the two differ by more than 1 % (the sender's wall clock
/// was stepped during the log). 0 when there are fewer than two frames or no time passed.
double measured_rate(const FrameLog& log) noexcept;

/// The pose a frame carries (root position, quaternion x, y, z, w, joint angles).
Pose pose_of(const pamor::frame_t& f);

}  // namespace pamor::lcm
