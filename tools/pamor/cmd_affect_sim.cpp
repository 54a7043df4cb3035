// pamor affect-sim: the whole robot bridge and a simulated G1 in one process, on simulated time —
// the Player, the safety filter, the control loop and the executed-affect tap of `pamor g1`, with
// plugins/mujoco's PhysicsG1 behind an in-process link instead of DDS. It runs as fast as the
// machine allows (the control loop waits for each primitive the stream asks for, as real time
// would give it), so the experiments of docs/closed-loop.md take seconds per rollout.
// Targets change on a schedule; each 400 ms window of the executed motion is one CSV row.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "model_preset.hpp"
#include "mujoco_assets.hpp"
#include "pamor/generator_presets.hpp"
#include "pamor/mujoco/physics_g1.hpp"
#include "pamor/mujoco/simulated_link.hpp"
#include "pamor/runtime/executed_affect.hpp"
#include "pamor/runtime/player.hpp"
#include "pamor/runtime/safe_control_loop.hpp"

namespace pamor::cli {

namespace {

struct TargetChange {
  double t = 0.0;
  float v = 0.0f, a = 0.0f;
};

// "T:V,A;T:V,A;..." (seconds of simulated time, then the target valence and arousal).
std::vector<TargetChange> parse_schedule(const std::string& text) {
  std::vector<TargetChange> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find(';', at), text.size());
    const std::string item = text.substr(at, end - at);
    at = end + 1;
    if (item.empty()) continue;
    TargetChange c;
    double t, v, a;
    char tail;
    if (std::sscanf(item.c_str(), "%lf:%lf,%lf%c", &t, &v, &a, &tail) != 3)
      throw UsageError("--schedule: '" + item + "' is not T:VALENCE,AROUSAL");
    if (!(t >= 0.0 && t <= 1e6) || !(v >= -1.0 && v <= 1.0) || !(a >= -1.0 && a <= 1.0))
      throw UsageError("--schedule: '" + item + "': time must be >= 0 and valence, arousal in [-1, 1]");
    if (!out.empty() && t < out.back().t) throw UsageError("--schedule: times must not decrease");
    c.t = t, c.v = float(v), c.a = float(a);
    out.push_back(c);
  }
  return out;
}

// The generated root of the newest frame, for the band to follow.
class RootFollower final : public runtime::FrameSink {
 public:
  void on_frame(const runtime::StreamFrame& f) noexcept override {
    pos[0] = f.pose.root_pos.x(), pos[1] = f.pose.root_pos.y(), pos[2] = f.pose.root_pos.z();
    quat[0] = f.pose.root_rot.w(), quat[1] = f.pose.root_rot.x(), quat[2] = f.pose.root_rot.y(), quat[3] = f.pose.root_rot.z();
  }
  double pos[3] = {0, 0, 0}, quat[4] = {1, 0, 0, 0};
};

template <class Preset> int run_affect_sim(const Args& args) {
  namespace gd = generate_defaults;
  const std::string model = args.str("--model");
  typename runtime::Player<Preset>::Options opt;
  opt.rate_hz = args.get_double("--rate", 500.0, Range::closed(50.0, 500.0));
  opt.prompt = args.str("--prompt");
  opt.valence = float(args.get_double("--valence", 0.0, Range::closed(-1.0, 1.0)));
  opt.arousal = float(args.get_double("--arousal", 0.0, Range::closed(-1.0, 1.0)));
  opt.seed = std::uint64_t(args.get_int("--seed", gd::kSeed, 0, gd::kMaxSeed));
  opt.generator.threads = args.get_size("--threads", gd::kThreads, 1, kMaxThreads);
  const double duration = args.get_double("--duration", 20.0, Range::closed(1.0, 3600.0));
  const std::vector<TargetChange> schedule = parse_schedule(args.str("--schedule", ""));
  const std::string root = args.str("--root", "follow");
  if (root != "follow" && root != "fixed") throw UsageError("--root must be follow or fixed, got '" + root + "'");
  const std::string measure = args.str("--measure-root", "true");
  if (measure != "true" && measure != "estimated") throw UsageError("--measure-root must be true or estimated, got '" + measure + "'");
  const double kp_scale = args.get_double("--kp-scale", 1.0, Range::closed(0.1, 4.0));
  const bool closed = args.flag("--affect-loop");
  runtime::AffectLoopGains gains;
  gains.kp = args.get_double("--loop-kp", gains.kp, Range::closed(0.0, 2.0));
  gains.ki = args.get_double("--loop-ki", gains.ki, Range::closed(0.0, 2.0));
  const std::string csv_path = args.str("--csv", "");

  mujoco::PhysicsOptions po;
  po.band = true;  // no balance controller here: the band carries the weight (docs/closed-loop.md)
  mujoco::PhysicsG1 sim(args.str("--scene", default_g1_scene()), po);
  const double dt = sim.timestep();
  const int steps_per_tick = int(std::lround(1.0 / (opt.rate_hz * dt)));
  if (steps_per_tick < 1 || std::fabs(steps_per_tick * dt * opt.rate_hz - 1.0) > 1e-6)
    throw UsageError("--rate must divide the physics rate (" + number_text(1.0 / dt) + " Hz)");

  std::unique_ptr<runtime::Player<Preset>> player = runtime::Player<Preset>::load(model, opt);
  runtime::SafetyConfig sc = runtime::default_safety_config(runtime::CommandMode::lowcmd, opt.rate_hz);
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) sc.kp[i] = float(sc.kp[i] * kp_scale);
  runtime::SafetyFilter safety(sc);
  mujoco::SimulatedLink link(sim, runtime::CommandMode::lowcmd);
  runtime::ExecutedAffectTap tap(player->generator().va_stats(), player->open_port(), closed, opt.valence, opt.arousal, gains);
  runtime::CommandPort operator_port = tap.source_port(0);
  double true_root[3] = {0, 0, 0};
  if (measure == "true") tap.use_true_root(true_root);

  RootFollower follower;
  runtime::FrameSink* const sinks[] = {&follower};
  runtime::SafeLoopOptions lo;
  lo.duration_s = duration;
  lo.observer = &tap;
  runtime::SafeControlLoop<runtime::Player<Preset>> loop(*player, safety, link, lo, sinks, 1);

  // Written beside the target and renamed at the end, so a failed run leaves no half-written file.
  const std::string partial = csv_path + ".partial";
  std::unique_ptr<std::ofstream> csv;
  if (!csv_path.empty()) {
    csv = std::make_unique<std::ofstream>(partial);
    if (!*csv) throw Error("cannot write " + partial);
    *csv << "window,t_end,target_v,target_a,commanded_v,commanded_a,generated_v,generated_a,executed_v,executed_a,loop_v,loop_a,"
            "saturated_v,saturated_a,safety_state,position_clamps,velocity_limits,acceleration_limits,holds\n";
  }
  std::printf("affect-sim: \"%s\" seed %llu, %s loop, root %s (measured: %s), tracking kp x %s, %s Hz control, %g ms physics\n",
              opt.prompt.c_str(), (unsigned long long)opt.seed, closed ? "closed" : "open", root.c_str(), measure.c_str(),
              number_text(kp_scale).c_str(), number_text(opt.rate_hz).c_str(), dt * 1e3);
  std::fflush(stdout);

  struct RemovePartial {
    const std::string& path;
    bool keep = false;
    ~RemovePartial() {
      if (!keep) std::remove(path.c_str());
    }
  } cleanup{partial, csv_path.empty()};
  player->start();
  const auto wall0 = std::chrono::steady_clock::now();
  float target_v = opt.valence, target_a = opt.arousal;
  std::size_t next_change = 0;
  std::uint64_t windows = 0;
  runtime::JointState st;
  for (std::uint64_t k = 0;; ++k) {
    const double now = double(k) / opt.rate_hz;
    while (next_change < schedule.size() && schedule[next_change].t <= now) {
      target_v = schedule[next_change].v, target_a = schedule[next_change].a;
      if (!operator_port.send(runtime::Command::affect(target_v, target_a))) throw Error("affect-sim: command queue full");
      ++next_change;
    }
    if (!loop.tick(now, false)) break;
    // The primitive the stream asked for, before simulated time moves on (real time has the lead
    // for it; here the wall clock waits instead).
    const auto asked = std::chrono::steady_clock::now();
    while (player->generating()) {
      if (std::chrono::steady_clock::now() - asked > std::chrono::seconds(30)) throw Error("affect-sim: the generator stopped answering");
      std::this_thread::yield();
    }
    if (root == "follow") sim.set_band_anchor(follower.pos, follower.quat);
    for (int s = 0; s < steps_per_tick; ++s) sim.step();
    link.stepped();
    const Pose p = sim.pose();
    true_root[0] = p.root_pos.x(), true_root[1] = p.root_pos.y(), true_root[2] = p.root_pos.z();
    runtime::ExecutedAffectReport r;
    while (tap.pop_report(r)) {
      ++windows;
      const auto& c = safety.counters();
      if (csv)
        *csv << r.executed.window << ',' << r.executed.t_end << ',' << (closed ? r.target_v : target_v) << ','
             << (closed ? r.target_a : target_a) << ',' << r.commanded_v << ',' << r.commanded_a << ',' << r.generated_v << ','
             << r.generated_a << ',' << r.executed.valence << ',' << r.executed.arousal << ',' << r.loop_v << ',' << r.loop_a << ','
             << int(r.saturated_v) << ',' << int(r.saturated_a) << ',' << runtime::to_string(safety.state()) << ','
             << c.position_clamps << ',' << c.velocity_limits << ',' << c.acceleration_limits << ',' << c.holds << '\n';
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  player->shutdown();
  if (csv) {
    csv->close();
    if (!*csv) throw Error("writing " + partial + " failed");
    if (std::rename(partial.c_str(), csv_path.c_str()) != 0) throw Error("cannot rename " + partial + " to " + csv_path);
    cleanup.keep = true;
  }
  const auto& c = safety.counters();
  const runtime::PlayerStatus ps = player->status();
  std::printf("affect-sim: %.1f s simulated in %.1f s (%.0f x real time); %llu windows; primitives %llu, deadline misses %llu; "
              "clamps: position %llu, velocity %llu, acceleration %llu; holds %llu, damps %llu; max torque %.0f %% of the URDF effort\n",
              sim.time(), wall, sim.time() / std::max(wall, 1e-9), (unsigned long long)windows, (unsigned long long)ps.primitives,
              (unsigned long long)ps.deadline_misses, (unsigned long long)c.position_clamps, (unsigned long long)c.velocity_limits,
              (unsigned long long)c.acceleration_limits, (unsigned long long)c.holds, (unsigned long long)c.damps,
              100.0 * sim.max_applied_torque_ratio());
  return 0;
}

}  // namespace

int cmd_affect_sim(int argc, char** argv) {
  const Args args(argc, argv, command_spec("affect-sim"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const std::string model = args.str("--model");
  args.str("--prompt");
  return with_model_preset(model, [&](auto preset) { return run_affect_sim<decltype(preset)>(args); });
}

}  // namespace pamor::cli
