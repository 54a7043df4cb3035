// pamor sim: a simulated G1 (plugins/mujoco PhysicsG1) on the G1's own DDS topics (plugins/dds):
// rt/lowcmd (CRC checked) and rt/arm_sdk drive its motors, rt/lowstate goes out every physics step
// (2 ms, 500 Hz) with the simulator's signature, so `pamor g1 --mode lowcmd` knows it may start.
// Paced to real time by sleep_until. Optionally records the executed motion, and the commanded one,
// as motion CSVs, and renders the last pose. docs/g1.md.
#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "mujoco_assets.hpp"
#include "pamor/dds/channel.hpp"
#include "pamor/dds/g1_link.hpp"
#include "pamor/dds/messages.hpp"
#include "pamor/model/model_folder.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/mujoco/physics_g1.hpp"
#include "pamor/runtime/affect_monitor.hpp"
#if defined(PAMOR_HAVE_MUJOCO_RENDER)
#include "pamor/mujoco/image.hpp"
#include "pamor/mujoco/offscreen_renderer.hpp"
#endif

namespace pamor::cli {

namespace {

std::atomic<bool> g_sim_stop{false};
extern "C" void on_sim_signal(int) { g_sim_stop.store(true, std::memory_order_relaxed); }

}  // namespace

int cmd_sim(int argc, char** argv) {
  namespace sd = sim_defaults;
  const Args args(argc, argv, command_spec("sim"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  dds::DomainConfig dc;
  dc.domain = std::uint32_t(args.get_int("--domain", sd::kDomain, 0, 232));
  dc.iface = args.str("--iface", sd::kIface);
  const double duration = args.get_double("--duration", 0.0, Range::closed(0.0, sd::kMaxDuration));
  const double record_fps = args.get_double("--record-fps", sd::kRecordFps, Range::closed(1.0, 500.0));
  const std::string scene = args.str("--scene", default_g1_scene());
  const std::string record = args.str("--record", ""), record_cmd = args.str("--record-commanded", "");
  const std::string render = args.str("--render", "");
  if (args.flag("--headless") && !render.empty()) throw UsageError("--headless and --render: choose one");
#if !defined(PAMOR_HAVE_MUJOCO_RENDER)
  if (!render.empty()) throw UsageError("--render: this build has no MuJoCo renderer (docs/mujoco.md)");
#endif
  // With --model: the executed affect, per 400 ms window, with the model's statistics and the true pelvis.
  std::unique_ptr<runtime::AffectMonitor> monitor;
  if (args.has("--model")) monitor = std::make_unique<runtime::AffectMonitor>(model::ModelFolder::open(args.str("--model")).va_stats);
  mujoco::PhysicsOptions po;
  po.band = args.flag("--band");
  mujoco::PhysicsG1 sim(scene, po);

  dds::Domain domain(dc);
  dds::Reader<dds::LowCmd> lowcmd(domain, dds::kLowCmdTopic), arm_sdk(domain, dds::kArmSdkTopic);
  dds::Writer<dds::LowState> lowstate(domain, dds::kLowStateTopic);

  struct sigaction sa {};
  sa.sa_handler = on_sim_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  // Recording: preallocated for the run (or an hour), so the stepping loop does not allocate.
  const double dt = sim.timestep();
  const std::size_t every = std::max<std::size_t>(1, std::size_t(std::lround(1.0 / (record_fps * dt))));
  const double rec_fps = 1.0 / (double(every) * dt);
  const std::size_t cap = std::size_t((duration > 0 ? duration : 3600.0) * rec_fps) + 2;
  Motion executed, commanded;
  executed.fps = commanded.fps = rec_fps;
  if (!record.empty()) executed.frames.reserve(cap);
  if (!record_cmd.empty()) commanded.frames.reserve(cap);

  std::printf("sim: G1 on domain %u, interface %s, band %s, %s; rt/lowstate every %g ms\n", unsigned(dc.domain),
              dc.iface.empty() ? "(default)" : dc.iface.c_str(), po.band ? "on" : "off", scene.c_str(), dt * 1e3);
  std::fflush(stdout);

  dds::LowCmd cmd_msg{};
  dds::LowState state_msg{};
  runtime::JointCommand cmd, last_cmd = sim.standing_command();
  runtime::JointState st;
  std::uint64_t steps = 0, n_lowcmd = 0, n_arm = 0, bad_lowcmd = 0, bad_arm = 0, late = 0;
  double min_pelvis = 1e9, lateness_max_ms = 0;
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
  const auto t0 = Clock::now();
  auto next = t0;
  const std::uint64_t limit = duration > 0 ? std::uint64_t(std::llround(duration / dt)) : 0;
  while (!g_sim_stop.load(std::memory_order_relaxed) && (limit == 0 || steps < limit)) {
    std::this_thread::sleep_until(next);
    const auto wake = Clock::now();
    const double late_ms = std::chrono::duration<double, std::milli>(wake - next).count();
    if (late_ms > 1.0) ++late;
    lateness_max_ms = std::max(lateness_max_ms, late_ms);
    next += period;
    if (wake > next + 10 * period) next = wake;

    if (lowcmd.take_latest(cmd_msg) > 0) {
      if (dds::read_lowcmd(cmd_msg, true, cmd) == dds::MessageCheck::ok) {
        sim.set_lowcmd(cmd);
        last_cmd = cmd;
        ++n_lowcmd;
      } else {
        ++bad_lowcmd;  // the motors keep the last good command, as the robot's would
      }
    }
    if (arm_sdk.take_latest(cmd_msg) > 0) {
      if (dds::read_lowcmd(cmd_msg, false, cmd) == dds::MessageCheck::ok) {
        sim.set_arm_sdk(cmd);
        for (std::size_t i = runtime::kFirstArmSdkJoint; i < g1::kNumJoints; ++i) last_cmd.q[i] = cmd.q[i];
        last_cmd.weight = cmd.weight;
        ++n_arm;
      } else {
        ++bad_arm;
      }
    }
    sim.step();
    ++steps;
    sim.read_state(st);
    dds::fill_lowstate(st, true, state_msg);
    lowstate.write(state_msg);

    if (monitor) {
      const Pose p = sim.pose();
      const double root[3] = {p.root_pos.x(), p.root_pos.y(), p.root_pos.z()};
      monitor->on_state(st, sim.time(), root);
      runtime::ExecutedAffect e;
      while (monitor->pop(e)) {
        std::printf("executed window %4llu  t %7.2f s  v %+.2f a %+.2f (true root)\n", (unsigned long long)e.window, e.t_end,
                    double(e.valence), double(e.arousal));
        std::fflush(stdout);
      }
    }
    if (steps % every == 0) {
      const Pose p = sim.pose();
      min_pelvis = std::min(min_pelvis, p.root_pos.z());
      if (!record.empty() && executed.frames.size() < cap) executed.frames.push_back(p);
      if (!record_cmd.empty() && commanded.frames.size() < cap) {
        Pose c = p;  // the executed root: only the joints were commanded
        for (std::size_t i = 0; i < g1::kNumJoints; ++i) c.q[i] = double(last_cmd.q[i]);
        commanded.frames.push_back(c);
      }
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!record.empty()) write_motion_csv(record, executed);
  if (!record_cmd.empty()) write_motion_csv(record_cmd, commanded);
#if defined(PAMOR_HAVE_MUJOCO_RENDER)
  if (!render.empty()) {
    mujoco::OffscreenRenderer r(scene, 640, 800);
    const Pose p = sim.pose();
    mujoco::CameraView cam;
    cam.lookat = {p.root_pos.x(), p.root_pos.y(), 0.8};
    mujoco::write_png(render, r.render(p, cam, nullptr, "pamor sim", "t " + number_text(sim.time()) + " s"));
  }
#endif
  std::printf("sim stopped (%s): %llu steps, %.1f s simulated in %.1f s; rt/lowcmd %llu ok, %llu rejected; rt/arm_sdk %llu ok, "
              "%llu rejected; lowest pelvis %.3f m; max torque %.0f %% of the URDF effort; late steps %llu (worst %.2f ms)\n",
              g_sim_stop.load() ? "signal" : "duration", (unsigned long long)steps, sim.time(), wall, (unsigned long long)n_lowcmd,
              (unsigned long long)bad_lowcmd, (unsigned long long)n_arm, (unsigned long long)bad_arm, min_pelvis, 100.0 * sim.max_applied_torque_ratio(),
              (unsigned long long)late, lateness_max_ms);
  return 0;
}

}  // namespace pamor::cli
