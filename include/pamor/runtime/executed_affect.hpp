// The executed-affect tap of a robot bridge: a TickObserver (safe_control_loop.hpp) that runs the
// AffectMonitor on the robot's states and, if asked, closes the loop (affect_loop.hpp) on what it
// measures.
//
// Operator commands do not go to the Player directly: each source (stdin, LCM, ...) sends into one
// of the tap's own ports, and the tap, on the control thread, forwards them to the Player through
// the one port it owns. With the loop on, a command's valence and arousal become the loop's target
// instead; everything else (prompt, hold, stop, ...) is forwarded as it is. Once per executed window
// the loop's new valence and arousal go to the Player, and a report (executed, commanded, what the
// generator measured on its own output, the loop's target and command) goes to a queue for printing.
// Nothing here allocates, locks or throws after construction.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "pamor/runtime/affect_loop.hpp"
#include "pamor/runtime/affect_monitor.hpp"
#include "pamor/runtime/command_port.hpp"
#include "pamor/runtime/safe_control_loop.hpp"

namespace pamor::runtime {

struct ExecutedAffectReport {
  ExecutedAffect executed;
  float commanded_v = 0.0f, commanded_a = 0.0f;  ///< what the Player was playing (its frame)
  float generated_v = 0.0f, generated_a = 0.0f;  ///< the labeller on the generated primitive
  bool loop = false;
  float target_v = 0.0f, target_a = 0.0f;        ///< the loop's target (the operator's affect)
  float loop_v = 0.0f, loop_a = 0.0f;            ///< what the loop sent the generator
  bool saturated_v = false, saturated_a = false;
};

class ExecutedAffectTap final : public TickObserver {
 public:
  static constexpr std::size_t kSources = 2;

  /// `player_port`: a port of the Player's (this tap is its only producer, on the control thread).
  ExecutedAffectTap(const affect::VaStats& stats, CommandPort player_port, bool closed_loop, float target_v, float target_a,
                    const AffectLoopGains& gains = {})
      : monitor_(stats), player_(player_port), closed_(closed_loop), loop_(gains) {
    loop_.valence.set_target(target_v);
    loop_.arousal.set_target(target_a);
    loop_.valence.reset();
    loop_.arousal.reset();
  }

  /// A port for operator source i (0 .. kSources-1), each with one producer thread of its own.
  CommandPort source_port(std::size_t i) noexcept { return CommandPort(&sources_[i], &dropped_); }

  /// Where a simulator knows the pelvis position: a 3-double array (x, y, z, m) it keeps current,
  /// read at every tick instead of the estimate (nullptr: estimate it; before the first tick).
  void use_true_root(const double* xyz) noexcept { true_root_ = xyz; }

  void on_tick(const JointState* state, const StreamFrame& f, double now) noexcept override {
    for (CommandQueue& q : sources_) {
      Command c;
      while (q.pop(c)) route(c);
    }
    if (state) monitor_.on_state(*state, now, true_root_);
    ExecutedAffect e;
    while (monitor_.pop(e)) {
      ExecutedAffectReport r;
      r.executed = e;
      r.commanded_v = f.valence, r.commanded_a = f.arousal;
      r.generated_v = f.valence_measured, r.generated_a = f.arousal_measured;
      r.loop = closed_;
      if (closed_) {
        const float v = float(loop_.valence.update(e.valence)), a = float(loop_.arousal.update(e.arousal));
        if (!player_.send(Command::affect(v, a))) ++lost_;
        r.target_v = float(loop_.valence.target()), r.target_a = float(loop_.arousal.target());
        r.loop_v = v, r.loop_a = a;
        r.saturated_v = loop_.valence.saturated(), r.saturated_a = loop_.arousal.saturated();
      }
      if (!reports_.push(r)) ++lost_;
    }
  }

  /// The printing thread's side.
  bool pop_report(ExecutedAffectReport& r) noexcept { return reports_.pop(r); }
  std::uint64_t lost() const noexcept { return lost_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  void route(Command c) noexcept {
    if (closed_ && (c.fields & (kSetValence | kSetArousal))) {
      if (c.fields & kSetValence) loop_.valence.set_target(c.valence);
      if (c.fields & kSetArousal) loop_.arousal.set_target(c.arousal);
      c.fields &= ~std::uint32_t(kSetValence | kSetArousal);
      if (c.fields == 0 && c.action == CommandAction::none) return;
    }
    if (!player_.send(c)) ++lost_;
  }

  AffectMonitor monitor_;
  const double* true_root_ = nullptr;
  CommandPort player_;
  bool closed_;
  AffectLoop loop_;
  std::array<CommandQueue, kSources> sources_;
  std::atomic<std::uint64_t> dropped_{0}, lost_{0};
  SpscQueue<ExecutedAffectReport, 32> reports_;
};

}  // namespace pamor::runtime
