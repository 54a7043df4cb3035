// A fixed pool of worker threads for the neural core (docs/design.md §9: multi-threading is optional and
// bounded; a fixed pool created up front, nothing spawns per step).
//
//   nn::ThreadPool pool(2);                  // the caller + 1 worker thread, started here
//   nn::Linear<512, 1536> l(weights, "l", &pool);   // big Linears split their output rows over it
//   pool.run(n, fn, ctx);                    // fn(ctx, i) for every i < n, on all threads at once
//
// Only construction and destruction allocate, start or join threads (and may throw). run() is
// the real-time path: it allocates nothing, takes no mutex and throws nothing. The job is handed
// over through atomics: the caller writes it, then publishes one word holding the job's item count
// and a claim counter, and bumps an epoch to wake the workers. Every thread (the caller included)
// claims items with one fetch_add on that word, and counts each item it finishes. The caller
// returns once every item is finished, so whatever the workers wrote is visible to it.
// Idle workers spin briefly (a Linear follows the previous one within microseconds), then sleep
// on a futex (Linux; elsewhere they yield), which costs the caller one wake-up syscall per job
// that finds a worker asleep: in practice the first Linear of a primitive.
//
// The caller waits only for items a worker has claimed, never for a worker that has not started:
// on a machine where other processes compete for the cores, a worker that is descheduled when a
// job arrives simply finds no item left when it runs again (the caller has done them). One that
// loses its core mid-item still holds the caller up, once: after such a wait the caller runs the
// next jobs alone before trying the workers again (longer after each stall that follows soon after
// another), so N threads are not much slower than one. A claim is valid only while the job it came from is
// unfinished, and the job's fields are not rewritten until every claimed item is finished, so a
// late worker can never run an item of the wrong job or read a half-written one.
//
// One pool serves one calling thread at a time: run() is not re-entrant and must not be called
// from two threads at once (each Generator owns its pool). A pool of 1 thread starts no worker and
// run() then simply loops; the layers skip the pool entirely in that case.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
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
  /// A wait for a worker's item past this (and past twice the caller's own part of the job) means
  /// the worker was descheduled: the scheduler's slices are milliseconds, an item of the largest
  /// Linear (the paper preset's, split 8 ways) a few hundred microseconds. A few primitives' worth
  /// of jobs then run on the caller alone: kSerialJobsMin after a first stall, twice as many
  /// after each further one up to kSerialJobsMax, and half as many again after every
  /// kCleanJobsToRelax parallel jobs without a stall.
  static constexpr std::chrono::microseconds kStall{1000};
  static constexpr std::uint32_t kSerialJobsMin = 32, kSerialJobsMax = 4096, kCleanJobsToRelax = 1024;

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
    if (serial_jobs_ > 0) --serial_jobs_;
    if (workers_.empty() || items <= 1 || items > kMaxItems || serial_jobs_ > 0) {
      for (std::size_t i = 0; i < items; ++i) fn(ctx, i);
      return;
    }
    // The previous job is finished (every item done), so nobody holds a claim and no worker reads
    // these fields now; a stale claim on the previous word returns an index past its count.
    task_.store(fn, std::memory_order_relaxed);
    ctx_.store(ctx, std::memory_order_relaxed);
    done_.store(0, std::memory_order_relaxed);
    job_.store(std::uint64_t(items) << 32, std::memory_order_release);  // publishes the fields above
    epoch_.fetch_add(1, std::memory_order_seq_cst);
    if (sleepers_.load(std::memory_order_seq_cst) > 0) wake_all();
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    claim_and_run();
    const Clock::time_point own_done = Clock::now();
    // Only items already claimed by a worker can still be running; wait for those. A worker's last
    // item normally ends within about an item's time of the caller's last one; a wait longer than
    // kStall and than twice the caller's own share means the worker lost its core mid-item
    // (another process wants it). The next jobs then run on the caller alone, which is never
    // slower than one thread, and the workers are tried again after them.
    bool waited = false;
    for (std::uint32_t spin = 0; done_.load(std::memory_order_acquire) != items; ++spin) {
      waited = true;
      if (spin < kSpinsBeforeYield) pause();
      else std::this_thread::yield();
    }
    if (waited) {
      const Clock::duration wait = Clock::now() - own_done;
      if (wait > kStall && wait > 2 * (own_done - start)) {
        // Back off: each stall soon after another doubles the serial stretch (contention that
        // lasts), a long clean run of parallel jobs halves it again (a one-off).
        serial_jobs_ = backoff_;
        backoff_ = std::min(2 * backoff_, kSerialJobsMax);
        clean_jobs_ = 0;
        ++stalls_;
        return;
      }
    }
    if (++clean_jobs_ >= kCleanJobsToRelax && backoff_ > kSerialJobsMin) {
      backoff_ /= 2;
      clean_jobs_ = 0;
    }
  }

  /// Jobs that waited too long for a descheduled worker (each followed by jobs on the caller alone).
  std::uint64_t stalls() const noexcept { return stalls_; }

 private:
  static constexpr std::uint32_t kSpinsBeforeSleep = 1u << 15;
  /// Items of one job (the claim counter's 32 bits, with room for every thread's one failed claim).
  static constexpr std::size_t kMaxItems = std::size_t(1) << 30;
  static constexpr std::uint32_t kSpinsBeforeYield = 1u << 12;

  static void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#elif defined(__aarch64__)
    __asm__ __volatile__("yield");
#endif
  }

  /// Claims and runs items of the published job until none is left (any thread).
  void claim_and_run() noexcept {
    for (;;) {
      const std::uint64_t claim = job_.fetch_add(1, std::memory_order_acq_rel);
      const std::size_t items = std::size_t(claim >> 32), i = std::size_t(claim & 0xffffffffu);
      if (i >= items) return;
      // A valid claim: this job cannot finish before this item does, so its fields stay as published.
      task_.load(std::memory_order_relaxed)(ctx_.load(std::memory_order_relaxed), i);
      done_.fetch_add(1, std::memory_order_acq_rel);
    }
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
  // The caller's own (run() is never called from two threads at once).
  std::uint32_t serial_jobs_ = 0, backoff_ = kSerialJobsMin, clean_jobs_ = 0;
  std::uint64_t stalls_ = 0;
  // The job: written by the caller while no claim is valid, read by a thread holding a valid claim.
  std::atomic<Task> task_{nullptr};
  std::atomic<void*> ctx_{nullptr};
  // Item count (high 32 bits) and the next item to claim (low 32 bits).
  alignas(64) std::atomic<std::uint64_t> job_{0};
  alignas(64) std::atomic<std::size_t> done_{0};
  alignas(64) std::atomic<std::uint32_t> epoch_{0};
  std::atomic<std::uint32_t> sleepers_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace pamor::nn
