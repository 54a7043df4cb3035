// A RobotLink onto a PhysicsG1 in the same process: what the safety filter sends drives the
// simulated motors (rt/lowcmd or rt/arm_sdk semantics, as `pamor sim` gives them over DDS), and the
// state after the newest physics step comes back as a fresh robot state. The caller steps the
// physics between control ticks and says so (stepped()), so a simulation can run on its own clock,
// faster than real time, through the same safety filter and control loop as a real robot.
#pragma once

#include <cstdint>

#include "pamor/mujoco/physics_g1.hpp"
#include "pamor/runtime/robot_link.hpp"

namespace pamor::mujoco {

class SimulatedLink final : public runtime::RobotLink {
 public:
  SimulatedLink(PhysicsG1& sim, runtime::CommandMode mode) : sim_(sim), mode_(mode) {}

  /// The state after the newest step, once per stepped() call; `none` in between.
  runtime::StatePoll poll_state(runtime::JointState& out) noexcept override {
    if (!fresh_) return runtime::StatePoll::none;
    sim_.read_state(out);
    fresh_ = false;
    return runtime::StatePoll::fresh;
  }
  void send(const runtime::JointCommand& c) noexcept override {
    if (mode_ == runtime::CommandMode::lowcmd) sim_.set_lowcmd(c);
    else sim_.set_arm_sdk(c);
    ++sent_;
  }
  /// The caller stepped the physics: a new state is there to poll.
  void stepped() noexcept { fresh_ = true; }
  std::uint64_t sent() const noexcept { return sent_; }

 private:
  PhysicsG1& sim_;
  runtime::CommandMode mode_;
  bool fresh_ = true;
  std::uint64_t sent_ = 0;
};

}  // namespace pamor::mujoco
