// Closed-loop affect: adjusts the valence and arousal handed to the generator so that the affect
// the robot executes (affect_monitor.hpp) tracks the operator's target.
//
// The law, per axis, once per executed window (400 ms, the primitive's length):
//   e = target - executed
//   u = target + kp e + i,    i += ki e, but never past where u reaches +-1 in the direction e pushes
//   command = clamp(u, -1, 1)
// The target is fed forward, so with a plant that already executes what it is told the loop does
// nothing; the integral removes the steady error of a plant that scales or offsets the command; the
// conditional integration (and a bound on i) is the anti-windup: with an unreachable target the
// command sits at its limit, the integral stops growing, and when the target comes back into reach
// the loop answers within a window or two instead of unwinding a stored error.
// Gains, from the measured plant (docs/closed-loop.md): a gain g (executed / commanded) of 0.3-1.2
// and a delay of 2-3 windows (a command takes effect at the next primitive boundary at least the
// player's lead ahead, the generator's history carries the old affect a little longer, and the
// result is measured over a window). kp = 0.1 and ki = 0.2 stay stable up to g = 2.2 at a delay of
// 3 windows (3.0 at 2), about 1.8 x the largest gain measured, and settle a step within 4-5 windows
// in simulation. kp 0.2, ki 0.4 track a little tighter there but lose stability from g = 1.1 at a
// delay of 3 (tests/runtime/test_affect_loop.cpp has such plants).
// Real-time: plain arithmetic, no allocation.
#pragma once

#include <algorithm>
#include <cmath>

namespace pamor::runtime {

struct AffectLoopGains {
  double kp = 0.1;         ///< per unit of error
  double ki = 0.2;         ///< per window
  double i_limit = 1.5;    ///< |integral| never exceeds this
};

/// One axis of the loop.
class AffectAxisLoop {
 public:
  explicit AffectAxisLoop(const AffectLoopGains& g = {}) : g_(g) {}
  void set_target(double t) noexcept {
    if (std::isfinite(t)) target_ = std::clamp(t, -1.0, 1.0);
  }
  /// The executed value of the last window -> the next command. A non-finite measurement changes nothing.
  double update(double executed) noexcept {
    if (!std::isfinite(executed)) return command_;
    const double e = target_ - executed;
    // Integrate, but never past the point where the command reaches its limit in the direction the
    // error pushes (the integral may always move back in).
    double i = std::clamp(i_ + g_.ki * e, -g_.i_limit, g_.i_limit);
    const double p = target_ + g_.kp * e;
    if (e > 0.0 && p + i > 1.0) i = std::max(i_, std::min(i, 1.0 - p));
    if (e < 0.0 && p + i < -1.0) i = std::min(i_, std::max(i, -1.0 - p));
    i_ = i;
    const double u = p + i_;
    saturated_ = (e > 0.0 && u >= 1.0 - 1e-9) || (e < 0.0 && u <= -1.0 + 1e-9);
    command_ = std::clamp(u, -1.0, 1.0);
    error_ = e;
    return command_;
  }
  void reset() noexcept { i_ = 0.0, command_ = target_, error_ = 0.0, saturated_ = false; }
  double target() const noexcept { return target_; }
  double command() const noexcept { return command_; }
  double integral() const noexcept { return i_; }
  double error() const noexcept { return error_; }
  /// The last command hit its limit: the target is out of reach with this plant.
  bool saturated() const noexcept { return saturated_; }

 private:
  AffectLoopGains g_;
  double target_ = 0.0, command_ = 0.0, i_ = 0.0, error_ = 0.0;
  bool saturated_ = false;
};

/// Both axes.
struct AffectLoop {
  AffectAxisLoop valence, arousal;
  explicit AffectLoop(const AffectLoopGains& g = {}) : valence(g), arousal(g) {}
};

}  // namespace pamor::runtime
