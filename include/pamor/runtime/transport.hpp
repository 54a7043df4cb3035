// The transport interface: how a Player's stream reaches a robot stack and how commands come back.
// A transport (LCM, DDS, a user's ROS 2 node, shared memory) implements whichever of the three it
// needs, in one file (examples/custom_transport.cpp):
// - FrameSink::on_frame: every control tick, on the control thread;
// - StatusSink::on_primitive / on_status: once per primitive that starts playing, on the control thread;
// - a command source holds a CommandPort and calls send() from its own (single) thread.
// Sinks run inside the control loop: they must not block, allocate or throw (copy into a
// preallocated message and hand it to the OS, or to a queue of your own).
#pragma once

#include "pamor/runtime/command.hpp"
#include "pamor/runtime/stream.hpp"

namespace pamor::runtime {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void on_frame(const StreamFrame& frame) noexcept = 0;
};

class StatusSink {
 public:
  virtual ~StatusSink() = default;
  virtual void on_primitive(const PrimitiveTelemetry& t) noexcept = 0;
  virtual void on_status(const PlayerStatus& s) noexcept = 0;
};

/// Hands each primitive's telemetry the player has queued, and a status after it, to the sinks
/// (control thread; what run_control_loop and run_safe_control_loop do every tick).
template <class P> void forward_telemetry(P& player, StatusSink* const* sinks, std::size_t n) noexcept {
  PrimitiveTelemetry t;
  while (player.pop_telemetry(t)) {
    const PlayerStatus s = player.status();
    for (std::size_t i = 0; i < n; ++i) {
      sinks[i]->on_primitive(t);
      sinks[i]->on_status(s);
    }
  }
}

}  // namespace pamor::runtime
