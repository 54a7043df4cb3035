// A physics-simulated G1 in the same process: whole-body joint commands at 50 Hz (as a motion
// player sends them), the motors' PD at the simulator's 500 Hz, the joint state read back.
//   example_simulate_in_process [scene.xml]
// The pelvis hangs in the simulator's elastic band, so no balance controller is needed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <pamor/mujoco/physics_g1.hpp>

#ifndef PAMOR_DEFAULT_SCENE
#define PAMOR_DEFAULT_SCENE "assets/g1/mjcf/scene.xml"
#endif

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: %s [scene.xml]\n", argv[0]);
    return 2;
  }
  pamor::mujoco::PhysicsOptions options;
  options.band = true;
  std::unique_ptr<pamor::mujoco::PhysicsG1> sim;
  try {
    sim = std::make_unique<pamor::mujoco::PhysicsG1>(argc == 2 ? argv[1] : PAMOR_DEFAULT_SCENE, options);
  } catch (const pamor::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }

  // Every joint held at the stand pose with the simulator's own standing gains; the right arm
  // (shoulder 22..elbow 25) gets Unitree's arm gains and waves.
  pamor::runtime::JointCommand cmd = sim->standing_command();
  const pamor::runtime::JointCommand stand = cmd;
  for (std::size_t i = 22; i <= 25; ++i) cmd.kp[i] = 60.0f, cmd.kd[i] = 1.5f;

  const double pi = 3.14159265358979323846, period = 0.02;  // commands at 50 Hz
  const int steps_per_command = static_cast<int>(std::lround(period / sim->timestep()));
  pamor::runtime::JointState state;
  double sum_sq = 0.0;
  int n = 0;
  for (int c = 0; c < 100; ++c) {  // 2 s
    // Raise the arm sideways over the first second, then wave the forearm at 1 Hz.
    const double t = c * period, u = std::min(t, 1.0), up = u * u * (3.0 - 2.0 * u);
    cmd.q[23] = static_cast<float>(stand.q[23] - 1.0 * up);                               // shoulder roll out
    cmd.q[25] = static_cast<float>(stand.q[25] - 0.8 * up + 0.4 * up * std::sin(2.0 * pi * t));  // elbow
    sim->set_lowcmd(cmd);
    for (int k = 0; k < steps_per_command; ++k) {
      sim->step();
      sim->read_state(state);  // what a transport would publish every step
      for (std::size_t i = 22; i <= 25; ++i) {
        const double e = state.q[i] - cmd.q[i];
        sum_sq += e * e;
        ++n;
      }
    }
  }
  // Most of the error is lag: a PD with no velocity feed-forward behind a target that moves in 20 ms steps.
  const double rms = std::sqrt(sum_sq / n);
  const pamor::Pose pose = sim->pose();
  std::printf("simulated %.2f s in %d steps; right arm tracking rms %.4f rad, max torque %.0f%% of effort\n",
              sim->time(), n / 4, rms, 100.0 * sim->max_applied_torque_ratio());
  std::printf("pelvis at (%.3f %.3f %.3f) m in the band\n", pose.root_pos.x(), pose.root_pos.y(), pose.root_pos.z());
  return std::isfinite(rms) ? 0 : 1;
}
