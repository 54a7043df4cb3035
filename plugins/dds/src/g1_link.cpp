#include "pamor/dds/g1_link.hpp"

#include <chrono>
#include <thread>

namespace pamor::dds {

G1Link::G1Link(const G1LinkOptions& o) : o_(o), domain_(o.domain), state_reader_(domain_, kLowStateTopic) {
  if (o.send) writer_ = std::make_unique<Writer<LowCmd>>(domain_, command_topic(o.mode));
}

G1Link::~G1Link() = default;

runtime::StatePoll G1Link::poll_state(runtime::JointState& out) noexcept {
  if (state_reader_.take_latest(sample_) == 0) return runtime::StatePoll::none;
  switch (read_lowstate(sample_, out)) {
    case MessageCheck::ok:
      ++n_.states;
      mode_pr_ = out.mode_pr;
      mode_machine_ = out.mode_machine;
      simulator_ = is_simulator(sample_);
      return runtime::StatePoll::fresh;
    case MessageCheck::bad_crc: ++n_.bad_crc; break;
    case MessageCheck::non_finite: ++n_.non_finite; break;
  }
  return runtime::StatePoll::rejected;
}

void G1Link::send(const runtime::JointCommand& c) noexcept {
  n_.values_replaced += fill_lowcmd(c, o_.mode, mode_pr_, mode_machine_, msg_);
  if (!writer_) return;
  if (writer_->write(msg_)) ++n_.sent;
  else ++n_.send_failed;
}

bool G1Link::wait_for_state(double timeout_s, runtime::JointState& out) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (poll_state(out) == runtime::StatePoll::fresh) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

std::size_t G1Link::command_subscribers() const noexcept { return writer_ ? writer_->matched_readers() : 0; }

}  // namespace pamor::dds
