// The safety filter: what stands between a generated stream and a robot's motors.
//
// Every control tick it turns the newest stream frame and the newest robot state into one motor
// command (joint_command.hpp) that is always finite, inside the joint limits, and reachable from the
// previous command within a velocity and an acceleration limit. Around that it runs the life cycle
// of a session on a real robot (docs/g1.md has the numbers and the measured behaviour):
//
//   waiting ──first robot state──▶ engaging ──weight at 1──▶ starting ──ramp done──▶ tracking
//                                  (arm_sdk: weight 0→1        (from the measured pose     │
//                                   at the measured pose)        to the stream over ≥ 2 s)   │
//   any of: no fresh frame for frame_timeout_s, robot state stale or corrupt for             │
//   state_timeout_s, stop requested  ──────────────────────────────────────▶ holding ◀──────┘
//   holding: the last command, velocity braked to zero; a fault that clears goes back to tracking
//   holding for hold_s (or stop) ──▶ damping: kp ramps to 0 (kd kept) and, in arm_sdk mode, the
//   weight ramps to 0, over damp_s  ──▶ stopped (latched: kp 0, kd kept, weight 0)
//
// Single-threaded: the control thread calls everything except pop_event(), which one other thread
// (a logger) may call. Nothing allocates, locks or throws; time is passed in (seconds, monotonic),
// so tests drive it tick by tick.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "pamor/robot/g1_model.hpp"
#include "pamor/runtime/joint_command.hpp"
#include "pamor/runtime/spsc_queue.hpp"
#include "pamor/runtime/stream.hpp"

namespace pamor::runtime {

/// The limits and timings; the defaults are the ones docs/g1.md states.
struct SafetyConfig {
  CommandMode mode = CommandMode::arm_sdk;
  double rate_hz = 50.0;               ///< the control tick the filter is called at
  double position_margin = 0.05;       ///< rad kept clear of each URDF limit
  double max_velocity = 8.0;           ///< rad/s per joint (the URDF motors allow 20-37)
  double max_acceleration = 150.0;     ///< rad/s^2 per joint
  double start_ramp_s = 2.0;           ///< at least this long from the measured pose to the stream
  double start_speed = 0.5;            ///< rad/s: the ramp is longer if a joint must travel further
  double weight_ramp_s = 2.0;          ///< arm_sdk weight 0→1 at start and 1→0 at stop (≥ 1 s)
  double frame_timeout_s = 0.2;        ///< no fresh frame for this long → hold
  double state_timeout_s = 0.1;        ///< robot state stale or corrupt for this long → hold
  double hold_s = 0.5;                 ///< holding this long without recovery → damp
  double damp_s = 1.0;                 ///< kp ramps to 0 over this long
  JointArray kp{}, kd{};               ///< per-joint gains while tracking
};

/// Unitree's example gains: legs 60/60/60/100/40/40 (kd 1, knee 2), waist 60/40/40 (kd 1), arms
/// kp 40 kd 1 on rt/lowcmd; the arm SDK example uses kp 60 kd 1.5 on waist and arms.
inline SafetyConfig default_safety_config(CommandMode mode, double rate_hz) {
  SafetyConfig c;
  c.mode = mode;
  c.rate_hz = rate_hz;
  const float leg_kp[6] = {60, 60, 60, 100, 40, 40}, leg_kd[6] = {1, 1, 1, 2, 1, 1};
  for (std::size_t i = 0; i < 6; ++i) {
    c.kp[i] = c.kp[i + 6] = leg_kp[i];
    c.kd[i] = c.kd[i + 6] = leg_kd[i];
  }
  const float waist_kp[3] = {60, 40, 40};
  for (std::size_t i = 12; i < 15; ++i) {
    c.kp[i] = waist_kp[i - 12];
    c.kd[i] = 1;
  }
  for (std::size_t i = 15; i < g1::kNumJoints; ++i) {
    c.kp[i] = 40;
    c.kd[i] = 1;
  }
  if (mode == CommandMode::arm_sdk)
    for (std::size_t i = kFirstArmSdkJoint; i < g1::kNumJoints; ++i) {
      c.kp[i] = 60;
      c.kd[i] = 1.5f;
    }
  return c;
}

enum class SafetyState : std::uint8_t { waiting, engaging, starting, tracking, holding, damping, stopped };

inline const char* to_string(SafetyState s) noexcept {
  switch (s) {
    case SafetyState::waiting: return "waiting";
    case SafetyState::engaging: return "engaging";
    case SafetyState::starting: return "starting";
    case SafetyState::tracking: return "tracking";
    case SafetyState::holding: return "holding";
    case SafetyState::damping: return "damping";
    case SafetyState::stopped: return "stopped";
  }
  return "?";
}

/// Why the filter acted. Each is counted; each state change, timeout and stop is also queued as an
/// event for the log, and so is a clamp or a limit, at most once a second per kind (a fast motion
/// can be limited on many ticks; the counters have them all).
enum class SafetyEventKind : std::uint8_t {
  state_change,       ///< value = the new SafetyState
  position_clamped,   ///< a target beyond a joint limit (joint, value = the target)
  velocity_limited,   ///< a step faster than max_velocity (joint, value = the asked velocity)
  acceleration_limited,
  non_finite_frame,   ///< a frame with NaN/inf: ignored, counted as not fresh
  frame_timeout,      ///< no fresh frame for frame_timeout_s
  state_timeout,      ///< robot state stale for state_timeout_s
  bad_state,          ///< a robot state rejected by the transport (bad CRC, NaN)
  stop_requested,
};

inline const char* to_string(SafetyEventKind k) noexcept {
  switch (k) {
    case SafetyEventKind::state_change: return "state";
    case SafetyEventKind::position_clamped: return "position_clamped";
    case SafetyEventKind::velocity_limited: return "velocity_limited";
    case SafetyEventKind::acceleration_limited: return "acceleration_limited";
    case SafetyEventKind::non_finite_frame: return "non_finite_frame";
    case SafetyEventKind::frame_timeout: return "frame_timeout";
    case SafetyEventKind::state_timeout: return "state_timeout";
    case SafetyEventKind::bad_state: return "bad_state";
    case SafetyEventKind::stop_requested: return "stop_requested";
  }
  return "?";
}

struct SafetyEvent {
  double t = 0.0;
  SafetyEventKind kind = SafetyEventKind::state_change;
  std::int32_t joint = -1;
  float value = 0.0f;
};

struct SafetyCounters {
  std::uint64_t ticks = 0, position_clamps = 0, velocity_limits = 0, acceleration_limits = 0;
  std::uint64_t non_finite_frames = 0, frame_timeouts = 0, state_timeouts = 0, bad_states = 0;
  std::uint64_t holds = 0, damps = 0, events_dropped = 0;
};

class SafetyFilter {
 public:
  explicit SafetyFilter(const SafetyConfig& c) : c_(c), dt_(1.0 / c.rate_hz) {
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      lo_[i] = float(g1::kJoints[i].lower + c.position_margin);
      hi_[i] = float(g1::kJoints[i].upper - c.position_margin);
    }
    first_ = c.mode == CommandMode::arm_sdk ? kFirstArmSdkJoint : 0;
  }

  /// A valid robot state (the transport checked its CRC and values).
  void on_state(const JointState& s, double now) noexcept {
    measured_ = s;
    state_t_ = now;
    have_state_ = true;
  }
  /// A robot state the transport rejected (bad CRC, non-finite): counted; it does not refresh.
  void on_bad_state(double now) noexcept {
    ++n_.bad_states;
    event(now, SafetyEventKind::bad_state);
  }
  /// A frame from the player. Fresh when it follows generated motion (playing) or an operator's
  /// hold/stop; a starving stream (the generator is late) is not fresh.
  void on_frame(const StreamFrame& f, double now) noexcept {
    for (std::size_t i = 0; i < g1::kNumJoints; ++i)
      if (!std::isfinite(f.pose.q[i])) {
        ++n_.non_finite_frames;
        event(now, SafetyEventKind::non_finite_frame, int(i));
        return;
      }
    target_ = f.pose.q;
    have_frame_ = true;
    if (f.state != StreamState::starving) frame_t_ = now;
  }
  /// SIGINT/SIGTERM, an operator's stop or the end of the session: hold, then damp and stop.
  void request_stop(double now) noexcept {
    if (stop_) return;
    stop_ = true;
    event(now, SafetyEventKind::stop_requested);
  }

  /// The command to send at `now`, or nullptr while waiting for the first robot state (send nothing:
  /// the filter does not know where the robot is).
  const JointCommand* tick(double now) noexcept {
    ++n_.ticks;
    const bool state_ok = have_state_ && now - state_t_ <= c_.state_timeout_s;
    const bool frame_ok = have_frame_ && now - frame_t_ <= c_.frame_timeout_s;
    if (have_state_ && !state_ok && !state_late_) {
      ++n_.state_timeouts;
      event(now, SafetyEventKind::state_timeout);
    }
    state_late_ = have_state_ && !state_ok;
    if (have_frame_ && !frame_ok && !frame_late_) {
      ++n_.frame_timeouts;
      event(now, SafetyEventKind::frame_timeout);
    }
    frame_late_ = have_frame_ && !frame_ok;

    switch (state_) {
      case SafetyState::waiting:
        if (stop_) {
          enter(SafetyState::stopped, now);
          return nullptr;  // never engaged: nothing to release
        }
        if (!state_ok || !have_frame_) return nullptr;
        begin(now);
        break;
      case SafetyState::engaging:
      case SafetyState::starting:
      case SafetyState::tracking:
        if (stop_ || !state_ok || !frame_ok) enter(SafetyState::holding, now);
        break;
      case SafetyState::holding:
        if (!stop_ && state_ok && frame_ok) resume(now);
        else if (now - since_ >= c_.hold_s) enter(SafetyState::damping, now);
        break;
      case SafetyState::damping:
        if (now - since_ >= std::max(c_.damp_s, weight_release_s())) enter(SafetyState::stopped, now);
        break;
      case SafetyState::stopped: break;
    }
    compute(now);
    return &cmd_;
  }

  SafetyState state() const noexcept { return state_; }
  const SafetyCounters& counters() const noexcept { return n_; }
  /// True once stopped: the last command (kp 0, weight 0) has been computed; send it and exit.
  bool finished() const noexcept { return state_ == SafetyState::stopped; }
  const JointCommand& last_command() const noexcept { return cmd_; }
  const SafetyConfig& config() const noexcept { return c_; }
  /// The joint limits the filter enforces (URDF minus the margin).
  float lower(std::size_t j) const noexcept { return lo_[j]; }
  float upper(std::size_t j) const noexcept { return hi_[j]; }
  /// How long the start ramp is (known once started; 0 before).
  double start_ramp_s() const noexcept { return ramp_s_; }
  /// The logger thread's side of the event queue.
  bool pop_event(SafetyEvent& e) noexcept { return events_.pop(e); }

 private:
  // The arm-SDK weight ramp, never under 1 s (a faster hand-over jolts the arms).
  double weight_ramp_s() const noexcept { return std::max(1.0, c_.weight_ramp_s); }
  double weight_release_s() const noexcept { return c_.mode == CommandMode::arm_sdk ? weight_ramp_s() : 0.0; }

  void begin(double now) noexcept {
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      q_[i] = std::isfinite(measured_.q[i]) ? measured_.q[i] : 0.0f;  // where the robot is, even outside the margin
      v_[i] = 0.0f;
    }
    plan_ramp();
    enter(c_.mode == CommandMode::arm_sdk ? SafetyState::engaging : SafetyState::starting, now);
  }

  // The start ramp goes from the present command to the stream; it is longer than start_ramp_s when
  // a joint would otherwise move faster than start_speed on average.
  void plan_ramp() noexcept {
    double travel = 0.0;
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      start_[i] = std::clamp(q_[i], lo_[i], hi_[i]);
      if (i >= first_) travel = std::max(travel, double(std::fabs(std::clamp(target_[i], lo_[i], hi_[i]) - start_[i])));
    }
    ramp_s_ = std::max(c_.start_ramp_s, travel / c_.start_speed);
  }

  // A fault that cleared while holding: the arm-SDK weight goes on rising from where it was, and the
  // motion ramps to the stream again from where the hold left it.
  void resume(double now) noexcept {
    if (resume_state_ == SafetyState::engaging) {
      enter(SafetyState::engaging, now);
      since_ = now - double(weight_) * weight_ramp_s();
      return;
    }
    plan_ramp();
    enter(SafetyState::starting, now);
  }

  void enter(SafetyState s, double now) noexcept {
    if (s == SafetyState::holding) {
      ++n_.holds;
      resume_state_ = state_;
    } else if (s == SafetyState::damping) {
      ++n_.damps;
      damp_weight_ = weight_;
    }
    since_ = now;
    state_ = s;
    event(now, SafetyEventKind::state_change, -1, float(int(s)));
  }

  void compute(double now) noexcept {
    const double t = now - since_;
    std::array<float, g1::kNumJoints> goal{};
    float kp_scale = 1.0f;
    switch (state_) {
      case SafetyState::waiting: goal = q_; break;
      case SafetyState::engaging: {
        goal = start_;
        weight_ = float(std::min(1.0, t / weight_ramp_s()));
        if (weight_ >= 1.0f) enter(SafetyState::starting, now);
        break;
      }
      case SafetyState::starting: {
        const double s = std::min(1.0, t / ramp_s_);
        const double blend = s * s * (3.0 - 2.0 * s);  // smoothstep: zero velocity at both ends
        for (std::size_t i = 0; i < g1::kNumJoints; ++i) goal[i] = float(start_[i] + blend * (target_[i] - start_[i]));
        weight_ = c_.mode == CommandMode::arm_sdk ? 1.0f : 0.0f;
        if (s >= 1.0) enter(SafetyState::tracking, now);
        break;
      }
      case SafetyState::tracking: goal = target_; break;
      case SafetyState::holding: goal = q_; break;  // asks for no motion: the limiter brakes to a stop
      case SafetyState::damping: {
        goal = q_;
        const double s = std::min(1.0, t / c_.damp_s);
        kp_scale = float(1.0 - s);
        if (c_.mode == CommandMode::arm_sdk)
          weight_ = float(damp_weight_ * std::max(0.0, 1.0 - t / weight_release_s()));
        break;
      }
      case SafetyState::stopped:
        goal = q_;
        kp_scale = 0.0f;
        weight_ = 0.0f;
        break;
    }
    limit(goal, now, state_ == SafetyState::damping || state_ == SafetyState::stopped);
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      cmd_.q[i] = q_[i];
      cmd_.dq[i] = state_ == SafetyState::damping || state_ == SafetyState::stopped ? 0.0f : v_[i];
      cmd_.tau[i] = 0.0f;
      cmd_.kp[i] = c_.kp[i] * kp_scale;
      cmd_.kd[i] = c_.kd[i];
      cmd_.enabled[i] = i >= first_;
    }
    cmd_.weight = c_.mode == CommandMode::arm_sdk ? std::clamp(weight_, 0.0f, 1.0f) : 1.0f;
  }

  // Position limits first, then a velocity limit that also brakes in time to stop at the goal,
  // then the acceleration limit; the position limit is re-applied last, so it always holds.
  void limit(const std::array<float, g1::kNumJoints>& goal, double now, bool frozen) noexcept {
    bool clamped = false, vel = false, acc = false;
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      if (frozen) {  // damping: keep the last position, no motion asked
        v_[i] = 0.0f;
        continue;
      }
      float g = goal[i];
      if (g < lo_[i] || g > hi_[i]) {
        ++n_.position_clamps;
        if (!clamped_before_) event(now, SafetyEventKind::position_clamped, int(i), g);
        clamped = true;
        g = std::clamp(g, lo_[i], hi_[i]);
      }
      const double err = double(g) - double(q_[i]);
      double v = err / dt_;
      const double vmax = std::min(c_.max_velocity, braking_speed(std::fabs(err)));
      if (std::fabs(v) > vmax) {
        if (std::fabs(v) > c_.max_velocity) {
          ++n_.velocity_limits;
          if (!vel_before_) event(now, SafetyEventKind::velocity_limited, int(i), float(v));
          vel = true;
        }
        v = std::copysign(vmax, v);
      }
      const double dv = v - double(v_[i]), dv_max = c_.max_acceleration * dt_;
      if (std::fabs(dv) > dv_max) {
        ++n_.acceleration_limits;
        if (!acc_before_) event(now, SafetyEventKind::acceleration_limited, int(i), float(dv / dt_));
        acc = true;
        v = double(v_[i]) + std::copysign(dv_max, dv);
      }
      double q = double(q_[i]) + v * dt_;
      q = std::clamp(q, double(std::min(lo_[i], q_[i])), double(std::max(hi_[i], q_[i])));  // never further out
      v_[i] = float((q - double(q_[i])) / dt_);
      q_[i] = float(q);
    }
    clamped_before_ = clamped;
    vel_before_ = vel;
    acc_before_ = acc;
  }

  // The fastest speed for this tick from which braking by max_acceleration a tick, (n + r) a dt,
  // (n - 1 + r) a dt, ..., r a dt, covers exactly `distance` (m): ticks later it stops on the goal
  // without passing it, so the position limit never has to cut a velocity short.
  double braking_speed(double distance) const noexcept {
    const double adt = c_.max_acceleration * dt_;
    const double e = distance / (adt * dt_);  // in units of a dt^2
    const double n = std::floor((std::sqrt(1.0 + 8.0 * e) - 1.0) / 2.0);
    const double r = std::min(1.0, (e - n * (n + 1.0) / 2.0) / (n + 1.0));
    return (n + r) * adt;
  }

  void event(double now, SafetyEventKind k, int joint = -1, float value = 0.0f) noexcept {
    if (k == SafetyEventKind::position_clamped || k == SafetyEventKind::velocity_limited ||
        k == SafetyEventKind::acceleration_limited || k == SafetyEventKind::non_finite_frame ||
        k == SafetyEventKind::bad_state) {
      double& last = last_logged_[std::size_t(k)];
      if (now - last < 1.0) return;
      last = now;
    }
    if (!events_.push(SafetyEvent{now, k, joint, value})) ++n_.events_dropped;
  }

  SafetyConfig c_;
  double dt_;
  std::size_t first_ = 0;  // the first joint the mode drives
  std::array<float, g1::kNumJoints> lo_{}, hi_{};
  JointState measured_{};
  std::array<float, g1::kNumJoints> target_{}, start_{}, q_{}, v_{};
  JointCommand cmd_{};
  SafetyState state_ = SafetyState::waiting, resume_state_ = SafetyState::waiting;
  double since_ = 0.0, state_t_ = 0.0, frame_t_ = 0.0, ramp_s_ = 0.0;
  float weight_ = 0.0f, damp_weight_ = 0.0f;
  bool have_state_ = false, have_frame_ = false, stop_ = false, state_late_ = false, frame_late_ = false;
  bool clamped_before_ = false, vel_before_ = false, acc_before_ = false;
  SafetyCounters n_{};
  std::array<double, 16> last_logged_ = [] {
    std::array<double, 16> a{};
    a.fill(-1e300);
    return a;
  }();
  SpscQueue<SafetyEvent, 256> events_;
};

}  // namespace pamor::runtime
