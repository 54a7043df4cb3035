// A bounded single-producer single-consumer queue: one thread push()es, one other thread pop()s,
// neither ever blocks, locks or allocates (the storage is a member array). A full queue refuses the
// push (the caller counts it); nothing is ever overwritten. Capacity is N - 1 (one slot tells full
// from empty).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <type_traits>

namespace pamor::runtime {

template <typename T, std::size_t N> class SpscQueue {
  static_assert(N >= 2, "an SPSC ring needs at least two slots");
  static_assert(std::is_trivially_copyable_v<T>, "queued values are copied in and out as they are");

 public:
  /// Producer thread only. False when the queue is full (the value is not queued).
  bool push(const T& value) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = (head + 1) % N;
    if (next == tail_.load(std::memory_order_acquire)) return false;
    slots_[head] = value;
    head_.store(next, std::memory_order_release);
    return true;
  }

  /// Consumer thread only. False when the queue is empty (`out` untouched).
  bool pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = slots_[tail];
    tail_.store((tail + 1) % N, std::memory_order_release);
    return true;
  }

  /// Either thread; a snapshot that may be stale by the time it is read.
  bool empty() const noexcept { return head_.load(std::memory_order_acquire) == tail_.load(std::memory_order_acquire); }
  static constexpr std::size_t capacity() noexcept { return N - 1; }

 private:
  alignas(64) std::atomic<std::size_t> head_{0};  // next slot to write (producer)
  alignas(64) std::atomic<std::size_t> tail_{0};  // next slot to read (consumer)
  std::array<T, N> slots_{};
};

}  // namespace pamor::runtime
