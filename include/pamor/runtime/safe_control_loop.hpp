// The control loop of a robot bridge: each tick, the newest robot state and the Player's next frame
// go into the safety filter, and its command goes to the robot link. It ends, in order, only through
// the filter: a stop request (the `stop` flag, the duration, or the Player finishing after an
// operator's stop) makes the filter hold, damp and release; the loop sends that last command for
// linger_s more and returns. Real-time: nothing allocates, locks or throws once running.
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>

#include "pamor/runtime/robot_link.hpp"
#include "pamor/runtime/safety_filter.hpp"
#include "pamor/runtime/stream.hpp"
#include "pamor/runtime/transport.hpp"
#include "pamor/util/error.hpp"

namespace pamor::runtime {

struct SafeLoopResult {
  std::uint64_t ticks = 0, commands_sent = 0, states_fresh = 0, states_rejected = 0;
  std::uint64_t late_ticks = 0;  ///< ticks that started more than half a period late
  double max_lateness_ms = 0;    ///< the worst start delay of a tick
};

/// A snapshot the loop hands to another thread (a status printer) now and then.
struct SafeLoopStatus {
  double t = 0.0;
  SafetyState state = SafetyState::waiting;
  SafetyCounters safety{};
  SafeLoopResult loop{};
};
using SafeLoopStatusQueue = SpscQueue<SafeLoopStatus, 8>;

/// Sees every tick from inside the loop, on the control thread (an executed-affect monitor, a
/// closed loop on it): must not block, allocate or throw.
class TickObserver {
 public:
  virtual ~TickObserver() = default;
  /// `state`: the robot state that arrived this tick, checked (nullptr: none new). `frame`: the
  /// Player's frame of this tick.
  virtual void on_tick(const JointState* state, const StreamFrame& frame, double now) noexcept = 0;
};

struct SafeLoopOptions {
  double duration_s = 0.0;  ///< then an orderly stop (0: run until stopped)
  double linger_s = 0.2;    ///< keep sending the final (released) command this long before returning
  SafeLoopStatusQueue* status = nullptr;  ///< if set: a snapshot every status_period_s (dropped when full)
  TickObserver* observer = nullptr;       ///< if set: called every tick
  double status_period_s = 1.0;
};

/// One tick of a robot bridge at a time, on whatever clock the caller keeps: run_safe_control_loop
/// below paces it by the wall clock; a simulation in the same process (pamor affect-sim) steps it on
/// simulated time, as fast as it can. `frame_sinks` see every frame the Player emits (to log what was
/// asked); `status_sinks` get each primitive's telemetry and a player status.
template <class P> class SafeControlLoop {
 public:
  SafeControlLoop(P& player, SafetyFilter& safety, RobotLink& link, const SafeLoopOptions& o, FrameSink* const* frame_sinks = nullptr,
                  std::size_t n_frame_sinks = 0, StatusSink* const* status_sinks = nullptr, std::size_t n_status_sinks = 0)
      : player_(player), safety_(safety), link_(link), o_(o), frame_sinks_(frame_sinks), n_frame_sinks_(n_frame_sinks),
        status_sinks_(status_sinks), n_status_sinks_(n_status_sinks) {
    if (std::fabs(player.rate_hz() - safety.config().rate_hz) > 1e-9)
      throw Error("the player runs at " + std::to_string(player.rate_hz()) + " Hz but the safety filter at " +
                  std::to_string(safety.config().rate_hz) + " Hz");
  }

  /// One tick at `now` (s from the loop's start, increasing). `stop`: an orderly stop is asked for.
  /// False once the filter has stopped and the final command has been sent for linger_s.
  bool tick(double now, bool stop) noexcept {
    const JointState* fresh = nullptr;
    switch (link_.poll_state(state_)) {
      case StatePoll::fresh:
        safety_.on_state(state_, now);
        ++r_.states_fresh;
        fresh = &state_;
        break;
      case StatePoll::rejected:
        safety_.on_bad_state(now);
        ++r_.states_rejected;
        break;
      case StatePoll::none: break;
    }
    const StreamFrame& f = player_.step();
    safety_.on_frame(f, now);
    if (o_.observer) o_.observer->on_tick(fresh, f, now);
    for (std::size_t i = 0; i < n_frame_sinks_; ++i) frame_sinks_[i]->on_frame(f);
    forward_telemetry(player_, status_sinks_, n_status_sinks_);
    const bool time_up = o_.duration_s > 0.0 && now >= o_.duration_s;
    if (!stop_sent_ && (stop || time_up || player_.finished())) {
      safety_.request_stop(now);
      stop_sent_ = true;
    }
    if (const JointCommand* c = safety_.tick(now)) {
      link_.send(*c);
      ++r_.commands_sent;
    }
    ++r_.ticks;
    if (o_.status && now >= status_at_) {
      status_at_ = now + o_.status_period_s;
      o_.status->push(SafeLoopStatus{now, safety_.state(), safety_.counters(), r_});
    }
    if (safety_.finished()) {
      if (stopped_at_ < 0.0) stopped_at_ = now;
      if (now - stopped_at_ >= o_.linger_s) return false;
    }
    return true;
  }

  /// A tick started `late_ms` after its time (the caller's clock); `late` if that counts as late.
  void note_lateness(double late_ms, bool late) noexcept {
    if (late) ++r_.late_ticks;
    if (late_ms > r_.max_lateness_ms) r_.max_lateness_ms = late_ms;
  }
  const SafeLoopResult& result() const noexcept { return r_; }

 private:
  P& player_;
  SafetyFilter& safety_;
  RobotLink& link_;
  SafeLoopOptions o_;
  FrameSink* const* frame_sinks_;
  std::size_t n_frame_sinks_;
  StatusSink* const* status_sinks_;
  std::size_t n_status_sinks_;
  SafeLoopResult r_;
  JointState state_;
  double stopped_at_ = -1.0, status_at_ = 0.0;
  bool stop_sent_ = false;
};

/// Runs a SafeControlLoop at the player's rate on this thread (steady_clock, sleep_until) until the
/// safety filter has stopped.
template <class P>
SafeLoopResult run_safe_control_loop(P& player, SafetyFilter& safety, RobotLink& link, const std::atomic<bool>& stop,
                                     const SafeLoopOptions& o, FrameSink* const* frame_sinks = nullptr,
                                     std::size_t n_frame_sinks = 0, StatusSink* const* status_sinks = nullptr,
                                     std::size_t n_status_sinks = 0) {
  SafeControlLoop<P> loop(player, safety, link, o, frame_sinks, n_frame_sinks, status_sinks, n_status_sinks);
  using Clock = std::chrono::steady_clock;
  const double rate = player.rate_hz();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
  const auto t0 = Clock::now();
  auto next = t0;
  for (;;) {
    std::this_thread::sleep_until(next);
    const auto wake = Clock::now();
    const double late_ms = std::chrono::duration<double, std::milli>(wake - next).count();
    loop.note_lateness(late_ms, late_ms > 500.0 / rate);
    next += period;
    if (wake > next + 4 * period) next = wake;  // far behind (a stall): resume the schedule from now
    const double now = std::chrono::duration<double>(wake - t0).count();
    if (!loop.tick(now, stop.load(std::memory_order_acquire))) break;
  }
  return loop.result();
}

}  // namespace pamor::runtime
