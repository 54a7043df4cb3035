// The G1 over DDS as a runtime::RobotLink: robot states from rt/lowstate (CRC and values checked),
// motor commands to rt/arm_sdk (waist and arms, weighted over Unitree's own controller) or
// rt/lowcmd (all 29 joints, mode_pr and mode_machine echoed from the robot's state, CRC set).
// docs/g1.md. poll_state() and send() run on the control thread: no allocation, no lock, no throw.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "pamor/dds/channel.hpp"
#include "pamor/dds/messages.hpp"
#include "pamor/runtime/robot_link.hpp"

namespace pamor::dds {

inline const char* command_topic(runtime::CommandMode m) noexcept {
  return m == runtime::CommandMode::arm_sdk ? kArmSdkTopic : kLowCmdTopic;
}

struct G1LinkOptions {
  DomainConfig domain;
  runtime::CommandMode mode = runtime::CommandMode::arm_sdk;
  /// false: build every message but never create the command writer (a dry run sends nothing).
  bool send = true;
};

struct G1LinkCounters {
  std::uint64_t states = 0, bad_crc = 0, non_finite = 0;  ///< rt/lowstate samples, by verdict
  std::uint64_t sent = 0, send_failed = 0, values_replaced = 0;  ///< commands; non-finite values zeroed on the way out
};

class G1Link final : public runtime::RobotLink {
 public:
  explicit G1Link(const G1LinkOptions& o);
  ~G1Link() override;

  runtime::StatePoll poll_state(runtime::JointState& out) noexcept override;
  void send(const runtime::JointCommand& c) noexcept override;

  /// Setup, not real time: polls until a valid state arrives or `timeout_s` passes.
  bool wait_for_state(double timeout_s, runtime::JointState& out);
  /// The newest valid state came from `pamor sim` (its signature in LowState.reserve[0]).
  bool peer_is_simulator() const noexcept { return simulator_; }
  /// Readers matched on the command topic (0 in a dry run).
  std::size_t command_subscribers() const noexcept;
  const G1LinkCounters& counters() const noexcept { return n_; }
  /// The last message built by send(), as it went (or, in a dry run, would go) on the wire.
  const LowCmd& last_message() const noexcept { return msg_; }
  const G1LinkOptions& options() const noexcept { return o_; }

 private:
  G1LinkOptions o_;
  Domain domain_;
  Reader<LowState> state_reader_;
  std::unique_ptr<Writer<LowCmd>> writer_;
  LowState sample_{};
  LowCmd msg_{};
  std::uint8_t mode_pr_ = 0, mode_machine_ = 0;
  bool simulator_ = false;
  G1LinkCounters n_;
};

}  // namespace pamor::dds
