// The stream's LCM publishers: LcmFrameSink sends a pamor.frame_t per control tick (PAMOR_FRAME),
// LcmStatusSink a pamor.status_t per primitive (PAMOR_STATUS). Both encode into a buffer sized
// once in the constructor and hand it to LCM, so on the control thread they neither allocate nor
// throw (runtime/transport.hpp); a failed publish is counted, not raised. docs/lcm.md.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "pamor/lcm/messages.hpp"
#include "pamor/runtime/transport.hpp"

namespace lcm {
class LCM;
}

namespace pamor::lcm {

class LcmFrameSink final : public runtime::FrameSink {
 public:
  /// Publishes on `channel` through `lcm`, which must outlive the sink. Sinks that share one
  /// lcm::LCM must all run on the same thread (the control thread).
  explicit LcmFrameSink(::lcm::LCM& lcm, std::string channel = kFrameChannel);
  void on_frame(const runtime::StreamFrame& frame) noexcept override;

  std::uint64_t published() const noexcept { return published_.load(std::memory_order_relaxed); }
  std::uint64_t failed() const noexcept { return failed_.load(std::memory_order_relaxed); }
  const std::string& channel() const noexcept { return channel_; }

 private:
  ::lcm::LCM* lcm_;
  std::string channel_;
  pamor::frame_t msg_{};
  std::vector<std::uint8_t> buffer_;
  std::atomic<std::uint64_t> published_{0}, failed_{0};
};

class LcmStatusSink final : public runtime::StatusSink {
 public:
  /// `model` (the folder served) and `kernel` (what generates it, e.g. nn::linear_kernel_name())
  /// go into every status_t; they fix the encoded size.
  LcmStatusSink(::lcm::LCM& lcm, const std::string& model, std::string channel = kStatusChannel, const std::string& kernel = "");
  /// Nothing is sent per primitive: status_t carries its numbers, published by on_status().
  void on_primitive(const runtime::PrimitiveTelemetry&) noexcept override {}
  void on_status(const runtime::PlayerStatus& status) noexcept override;

  std::uint64_t published() const noexcept { return published_.load(std::memory_order_relaxed); }
  std::uint64_t failed() const noexcept { return failed_.load(std::memory_order_relaxed); }
  const std::string& channel() const noexcept { return channel_; }

 private:
  ::lcm::LCM* lcm_;
  std::string channel_;
  pamor::status_t msg_{};
  std::vector<std::uint8_t> buffer_;
  std::atomic<std::uint64_t> published_{0}, failed_{0};
};

}  // namespace pamor::lcm
