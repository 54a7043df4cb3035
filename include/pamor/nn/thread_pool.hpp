// A fixed pool of worker threads for the neural core (docs/design.md §9: multi-threading is optional and
// bounded; a fixed pool created up front, nothing spawns per step).
//
//   nn::ThreadPool pool(2);                  // the caller + 1 worker thread, started here
//   nn::Linear<512, 1536> l(weights, "l", &pool);   // big Linears split their output rows over it
//   pool.run(n, fn, ctx);                    // fn(ctx, i) for every i < n, on all threads at once
//
// Only construction and destruction allocate, start or join threads (and may throw). run() is
// the real-time path: it allocates nothing, takes no mutex and throws nothing. The job is handed
// over through atomics: the caller publishes it by bumping an epoch, every thread (the caller
// included) claims work items from a shared counter until none are left, and the caller returns
// once every worker has checked out of the job, so whatever the workers wrote is visible to it.
// Idle workers spin briefly (a Linear follows the previous one within microseconds), then sleep
// on a futex (Linux; elsewhere they yield), which costs the caller one wake-up syscall per job
// that finds a worker asleep: in practice the first Linear of a primitive.
//
// The caller waits for every worker to check out of a job before it returns (so a job's fields
// are never rewritten under a late worker): on a machine where other processes compete for the
// cores, a descheduled worker stalls the caller, and two threads can then be slower than one.
//
// One pool serves one calling thread at a time: run() is not re-entrant and must not be called
// from two threads at once (each Generator owns its pool). A pool of 1 thread starts no worker and
// run() then simply loops; the layers skip the pool entirely in that case.
#pragma once

#include <atomic>
#include <climits>
#include <cstddef>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include "pamor/util/error.hpp"

namespace pamor::nn {

class ThreadPool {
 public:
  /// Work item i of a job: fn(ctx, i).
  using Task = void (*)(void* ctx, std::size_t item) noexcept;
  /// The most threads a pool takes (the caller included); more would only oversubscribe.
  static constexpr std::size_t kMaxThreads = 64;

  /// `threads` counts the calling thread: 1 starts no worker. Throws pamor::Error when 0 or too
  /// many, and std::system_error when a thread cannot be started.
  explicit ThreadPool(std::size_t threads) : threads_(threads) {
    if (threads == 0 || threads > kMaxThreads) throw Error("thread pool: threads must be 1.." + std::to_string(kMaxThreads));
    workers_.reserve(threads - 1);
    try {
      for (std::size_t t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
    } catch (...) {
      shut_down();
      throw;
    }
  }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  ~ThreadPool() { shut_down(); }

  std::size_t threads() const noexcept { return threads_; }

  /// Runs fn(ctx, i) for i in [0, items) on the caller and every worker; returns when all are done.
  void run(std::size_t items, Task fn, void* ctx) noexcept {
    if (workers_.empty() || items <= 1) {
      for (std::size_t i = 0; i < items; ++i) fn(ctx, i);
      return;
    }
    task_ = fn;
    ctx_ = ctx;
    items_ = items;
    next_.store(0, std::memory_order_relaxed);
    checked_out_.store(0, std::memory_order_relaxed);
    epoch_.fetch_add(1, std::memory_order_seq_cst);  // publishes the fields above
    if (sleepers_.load(std::memory_order_seq_cst) > 0) wake_all();
    claim_and_run();
    const std::size_t workers = workers_.size();
    // A worker that has not checked out yet is normally mid-chunk on another core; on an
    // oversubscribed machine it may be waiting for this core, so after a while give it up.
    for (std::uint32_t spin = 0; checked_out_.load(std::memory_order_acquire) != workers; ++spin) {
      if (spin < kSpinsBeforeYield) pause();
      else std::this_thread::yield();
    }
  }

 private:
  static constexpr std::uint32_t kSpinsBeforeSleep = 1u << 15;
  static constexpr std::uint32_t kSpinsBeforeYield = 1u << 12;

  static void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#elif defined(__aarch64__)
    __asm__ __volatile__("yield");
#endif
  }

  void claim_and_run() noexcept {
    const std::size_t n = items_;
    for (std::size_t i = next_.fetch_add(1, std::memory_order_relaxed); i < n; i = next_.fetch_add(1, std::memory_order_relaxed))
      task_(ctx_, i);
  }

  void work() noexcept {
    // Epoch 0 is the one at construction: a worker that only gets going after the first run() has
    // bumped it must still take part in that job, so it must not read its starting point.
    std::uint32_t seen = 0;
    for (;;) {
      std::uint32_t now = wait_for_new_epoch(seen);
      seen = now;
      if (stop_.load(std::memory_order_acquire)) return;
      claim_and_run();
      checked_out_.fetch_add(1, std::memory_order_release);
    }
  }

  std::uint32_t wait_for_new_epoch(std::uint32_t seen) noexcept {
    for (std::uint32_t spin = 0;; ++spin) {
      const std::uint32_t now = epoch_.load(std::memory_order_acquire);
      if (now != seen) return now;
      if (spin < kSpinsBeforeSleep) {
        pause();
        continue;
      }
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      sleep_while(seen);
      sleepers_.fetch_sub(1, std::memory_order_seq_cst);
      spin = 0;
    }
  }

  void sleep_while(std::uint32_t seen) noexcept {
#if defined(__linux__)
    static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t), "futex word");
    // Returns at once when the epoch has already moved on (the kernel compares it under its lock).
    syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&epoch_), FUTEX_WAIT_PRIVATE, seen, nullptr, nullptr, 0);
#else
    if (epoch_.load(std::memory_order_seq_cst) == seen) std::this_thread::yield();
#endif
  }

  void wake_all() noexcept {
#if defined(__linux__)
    syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&epoch_), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr, nullptr, 0);
#endif
  }

  void shut_down() noexcept {
    stop_.store(true, std::memory_order_release);
    epoch_.fetch_add(1, std::memory_order_seq_cst);
    wake_all();
    for (std::thread& t : workers_)
      if (t.joinable()) t.join();
    workers_.clear();
  }

  std::size_t threads_;
  std::vector<std::thread> workers_;
  // The job: written by the caller before the epoch moves, read by workers after they see it move.
  Task task_ = nullptr;
  void* ctx_ = nullptr;
  std::size_t items_ = 0;
  alignas(64) std::atomic<std::uint32_t> epoch_{0};
  std::atomic<std::uint32_t> sleepers_{0};
  std::atomic<bool> stop_{false};
  alignas(64) std::atomic<std::size_t> next_{0};
  alignas(64) std::atomic<std::size_t> checked_out_{0};
};

}  // namespace pamor::nn
