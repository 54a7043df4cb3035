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

/// Runs until the safety filter has stopped. `frame_sinks` see every frame the Player emits (to log
/// what was asked); `status_sinks` get each primitive's telemetry and a player status.
template <class P>
SafeLoopResult run_safe_control_loop(P& player, SafetyFilter& safety, RobotLink& link, const std::atomic<bool>& stop,
                                     const SafeLoopOptions& o, FrameSink* const* frame_sinks = nullptr,
                                     std::size_t n_frame_sinks = 0, StatusSink* const* status_sinks = nullptr,
                                     std::size_t n_status_sinks = 0) {
  if (std::fabs(player.rate_hz() - safety.config().rate_hz) > 1e-9)
    throw Error("the player runs at " + std::to_string(player.rate_hz()) + " Hz but the safety filter at " +
                std::to_string(safety.config().rate_hz) + " Hz");
  using Clock = std::chrono::steady_clock;
  const double rate = player.rate_hz();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
  const auto t0 = Clock::now();
  auto next = t0;
  SafeLoopResult r;
  double stopped_at = -1.0, status_at = 0.0;
  bool stop_sent = false;
  JointState state;
  for (;;) {
    std::this_thread::sleep_until(next);
    const auto wake = Clock::now();
    const double late_ms = std::chrono::duration<double, std::milli>(wake - next).count();
    if (late_ms > 500.0 / rate) ++r.late_ticks;
    if (late_ms > r.max_lateness_ms) r.max_lateness_ms = late_ms;
    next += period;
    if (wake > next + 4 * period) next = wake;  // far behind (a stall): resume the schedule from now
    const double now = std::chrono::duration<double>(wake - t0).count();

    const JointState* fresh = nullptr;
    switch (link.poll_state(state)) {
      case StatePoll::fresh:
        safety.on_state(state, now);
        ++r.states_fresh;
        fresh = &state;
        break;
      case StatePoll::rejected:
        safety.on_bad_state(now);
        ++r.states_rejected;
        break;
      case StatePoll::none: break;
    }
    const StreamFrame& f = player.step();
    safety.on_frame(f, now);
    if (o.observer) o.observer->on_tick(fresh, f, now);
    for (std::size_t i = 0; i < n_frame_sinks; ++i) frame_sinks[i]->on_frame(f);
    forward_telemetry(player, status_sinks, n_status_sinks);
    const bool time_up = o.duration_s > 0.0 && now >= o.duration_s;
    if (!stop_sent && (stop.load(std::memory_order_acquire) || time_up || player.finished())) {
      safety.request_stop(now);
      stop_sent = true;
    }
    if (const JointCommand* c = safety.tick(now)) {
      link.send(*c);
      ++r.commands_sent;
    }
    ++r.ticks;
    if (o.status && now >= status_at) {
      status_at = now + o.status_period_s;
      o.status->push(SafeLoopStatus{now, safety.state(), safety.counters(), r});
    }
    if (safety.finished()) {
      if (stopped_at < 0.0) stopped_at = now;
      if (now - stopped_at >= o.linger_s) break;
    }
  }
  return r;
}

}  // namespace pamor::runtime
