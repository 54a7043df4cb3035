// LcmCommandReceiver: pamor.command_t messages from an LCM channel (PAMOR_COMMAND) into a Player's
// CommandPort. It decodes the raw bytes itself (decode_command), so a message of another type, a
// truncated one, a NaN, a prompt over runtime::kMaxPromptBytes, an unknown action or unknown field
// bits is counted by reason and dropped with one line on stderr naming the reason; nothing a
// sender does can crash the receiver. docs/lcm.md, "Bad messages".
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <thread>

#include "pamor/lcm/messages.hpp"
#include "pamor/runtime/command_port.hpp"

namespace lcm {
class LCM;
class Subscription;
struct ReceiveBuffer;
}  // namespace lcm

namespace pamor::lcm {

class LcmCommandReceiver {
 public:
  /// Subscribes `lcm` to `channel`; commands go to `port`. Messages are handled by whoever calls
  /// lcm.handle() (a test), or by the receiver's own thread after start(); either way from one
  /// thread only, the port's one producer. `lcm` must outlive the receiver. Throws pamor::Error
  /// when the subscription fails.
  LcmCommandReceiver(::lcm::LCM& lcm, runtime::CommandPort port, std::string channel = kCommandChannel);
  ~LcmCommandReceiver();
  LcmCommandReceiver(const LcmCommandReceiver&) = delete;
  LcmCommandReceiver& operator=(const LcmCommandReceiver&) = delete;

  /// Starts a thread that handles `lcm` (and nothing else may then) until stop(). Throws
  /// pamor::Error when already started.
  void start();
  /// Ends the thread (within about 50 ms); idempotent. The destructor calls it.
  void stop() noexcept;

  /// Messages seen on the channel, accepted into the port, and dropped (each reason; queue_full
  /// for valid commands the port refused).
  std::uint64_t received() const noexcept { return received_.load(std::memory_order_relaxed); }
  std::uint64_t accepted() const noexcept { return accepted_.load(std::memory_order_relaxed); }
  std::uint64_t dropped(CommandDecodeError reason) const noexcept {
    return dropped_[std::size_t(reason)].load(std::memory_order_relaxed);
  }
  std::uint64_t dropped_total() const noexcept;
  const std::string& channel() const noexcept { return channel_; }

 private:
  void on_message(const ::lcm::ReceiveBuffer* rbuf, const std::string& channel);

  ::lcm::LCM* lcm_;
  runtime::CommandPort port_;
  std::string channel_;
  ::lcm::Subscription* subscription_ = nullptr;
  std::thread thread_;
  // The stderr rate limit (receiving thread only).
  static constexpr unsigned kLinesPerSecond = 5;
  std::chrono::steady_clock::time_point line_second_{};
  unsigned lines_this_second_ = 0;
  std::uint64_t lines_suppressed_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> received_{0}, accepted_{0};
  std::array<std::atomic<std::uint64_t>, kCommandDecodeErrors> dropped_{};
};

}  // namespace pamor::lcm
