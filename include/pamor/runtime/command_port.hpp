// The producer's end of a Player's command queue. Each command source (an LCM subscriber thread, a
// stdin reader, a web socket) opens its own port and sends from one thread: the queue behind it is
// single-producer, lock-free and bounded, so send() never blocks; a full queue drops the command
// and counts it (status: commands_dropped).
#pragma once

#include <atomic>
#include <cstdint>

#include "pamor/runtime/command.hpp"
#include "pamor/runtime/spsc_queue.hpp"

namespace pamor::runtime {

/// Commands a port holds before send() refuses: ample for a person or a 10 kHz flood's first 2.5 ms
/// between two primitive boundaries; the player drains every port once per control tick.
inline constexpr std::size_t kCommandQueueSlots = 64;
using CommandQueue = SpscQueue<Command, kCommandQueueSlots>;

class CommandPort {
 public:
  CommandPort() = default;  // unconnected: send() returns false
  CommandPort(CommandQueue* queue, std::atomic<std::uint64_t>* dropped) noexcept : queue_(queue), dropped_(dropped) {}

  /// From the port's one producer thread. False when unconnected or the queue is full (counted).
  bool send(const Command& c) noexcept {
    if (queue_ == nullptr) return false;
    if (queue_->push(c)) return true;
    dropped_->fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  bool connected() const noexcept { return queue_ != nullptr; }

 private:
  CommandQueue* queue_ = nullptr;
  std::atomic<std::uint64_t>* dropped_ = nullptr;
};

}  // namespace pamor::runtime
