// LcmFrameSink and LcmStatusSink (docs/lcm.md).
#include "pamor/lcm/sinks.hpp"

#include <lcm/lcm-cpp.hpp>

#include "pamor/util/error.hpp"

namespace pamor::lcm {

namespace {

// Encodes `msg` into `buffer` (sized for it) and publishes the bytes: no allocation on the way.
template <class Msg>
bool publish_encoded(::lcm::LCM& lcm, const std::string& channel, const Msg& msg, std::vector<std::uint8_t>& buffer) noexcept {
  const int n = msg.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  if (n < 0) return false;
  return lcm.publish(channel, buffer.data(), static_cast<unsigned>(n)) == 0;
}

}  // namespace

LcmFrameSink::LcmFrameSink(::lcm::LCM& lcm, std::string channel) : lcm_(&lcm), channel_(std::move(channel)) {
  if (!lcm.good()) throw Error("LCM: the frame sink's LCM instance failed to initialise");
  if (channel_.empty()) throw Error("LCM: the frame channel name is empty");
  buffer_.resize(std::size_t(msg_.getEncodedSize()));
}

void LcmFrameSink::on_frame(const runtime::StreamFrame& frame) noexcept {
  to_message(frame, wall_utime(), msg_);
  (publish_encoded(*lcm_, channel_, msg_, buffer_) ? published_ : failed_).fetch_add(1, std::memory_order_relaxed);
}

LcmStatusSink::LcmStatusSink(::lcm::LCM& lcm, const std::string& model, std::string channel, const std::string& kernel)
    : lcm_(&lcm), channel_(std::move(channel)) {
  if (!lcm.good()) throw Error("LCM: the status sink's LCM instance failed to initialise");
  if (channel_.empty()) throw Error("LCM: the status channel name is empty");
  msg_.model = model;  // both fixed from here on, and with them the encoded size
  msg_.kernel = kernel;
  buffer_.resize(std::size_t(msg_.getEncodedSize()));
}

void LcmStatusSink::on_status(const runtime::PlayerStatus& status) noexcept {
  to_message(status, wall_utime(), msg_);
  (publish_encoded(*lcm_, channel_, msg_, buffer_) ? published_ : failed_).fetch_add(1, std::memory_order_relaxed);
}

}  // namespace pamor::lcm
