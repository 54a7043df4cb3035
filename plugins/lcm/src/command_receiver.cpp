// LcmCommandReceiver (docs/lcm.md, "Bad messages").
#include "pamor/lcm/command_receiver.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>

#include "pamor/util/error.hpp"

namespace pamor::lcm {

LcmCommandReceiver::LcmCommandReceiver(::lcm::LCM& lcm, runtime::CommandPort port, std::string channel)
    : lcm_(&lcm), port_(port), channel_(std::move(channel)) {
  if (!lcm.good()) throw Error("LCM: the command receiver's LCM instance failed to initialise");
  if (channel_.empty()) throw Error("LCM: the command channel name is empty");
  // LCM treats the channel as a regular expression; an exact name is what is meant.
  std::string pattern;
  for (char c : channel_) {
    if (std::string("\\^$.|?*+()[]{}").find(c) != std::string::npos) pattern += '\\';
    pattern += c;
  }
  subscription_ = lcm.subscribe(pattern, &LcmCommandReceiver::on_message, this);
  if (subscription_ == nullptr) throw Error("LCM: cannot subscribe to channel '" + channel_ + "'");
}

LcmCommandReceiver::~LcmCommandReceiver() {
  stop();
  if (subscription_ != nullptr) lcm_->unsubscribe(subscription_);
}

void LcmCommandReceiver::start() {
  if (thread_.joinable()) throw Error("LCM: the command receiver is already started");
  stop_.store(false);
  thread_ = std::thread([this] {
    while (!stop_.load(std::memory_order_relaxed))
      if (lcm_->handleTimeout(50) < 0) break;  // the instance failed: nothing more will arrive
  });
}

void LcmCommandReceiver::stop() noexcept {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

std::uint64_t LcmCommandReceiver::dropped_total() const noexcept {
  std::uint64_t n = 0;
  for (const auto& d : dropped_) n += d.load(std::memory_order_relaxed);
  return n;
}

void LcmCommandReceiver::on_message(const ::lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  received_.fetch_add(1, std::memory_order_relaxed);
  runtime::Command c;
  CommandDecodeError why = decode_command(rbuf->data, rbuf->data_size, c);
  if (why == CommandDecodeError::none) {
    if (port_.send(c)) {
      accepted_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    why = CommandDecodeError::queue_full;
  }
  dropped_[std::size_t(why)].fetch_add(1, std::memory_order_relaxed);
  // At most kLinesPerSecond lines a second: a flooding sender must not turn stderr (a terminal, a
  // journal) into the bottleneck. The rest are counted and summed up in the next second's first line.
  const auto now = std::chrono::steady_clock::now();
  if (now - line_second_ >= std::chrono::seconds(1)) {
    if (lines_suppressed_ > 0)
      std::fprintf(stderr, "pamor lcm: ... and %llu more dropped messages on %s in the last second(s), not shown\n",
                   (unsigned long long)lines_suppressed_, channel.c_str());
    line_second_ = now, lines_this_second_ = 0, lines_suppressed_ = 0;
  }
  if (lines_this_second_ < kLinesPerSecond) {
    ++lines_this_second_;
    std::fprintf(stderr, "pamor lcm: dropped a message on %s (%u bytes): %s\n", channel.c_str(), unsigned(rbuf->data_size),
                 reason_text(why));
  } else {
    ++lines_suppressed_;
  }
}

}  // namespace pamor::lcm
