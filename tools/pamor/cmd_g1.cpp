// pamor g1: the generated stream on a Unitree G1 over DDS, through the safety filter. The control
// loop runs on its own thread at --rate (50 Hz arm_sdk, 500 Hz lowcmd by default): robot state from
// rt/lowstate, the Player's next frame, the filter, one LowCmd out. Commands come from stdin lines
// and, with --lcm-url, from PAMOR_COMMAND. This thread prints safety events as they happen and a
// status line a second. SIGINT/SIGTERM, `stop`, --duration: hold, damp, release, exit 0. docs/g1.md.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#if defined(PAMOR_HAVE_LCM)
#include <lcm/lcm-cpp.hpp>

#include "pamor/lcm/command_receiver.hpp"
#endif

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "kernel_description.hpp"
#include "model_preset.hpp"
#include "pamor/dds/g1_link.hpp"
#include "pamor/generator_presets.hpp"
#include "pamor/runtime/executed_affect.hpp"
#include "pamor/runtime/player.hpp"
#include "pamor/runtime/safe_control_loop.hpp"
#include "stdin_commands.hpp"

namespace pamor::cli {

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler may only touch a lock-free atomic");
extern "C" void on_g1_signal(int) { g_stop.store(true, std::memory_order_relaxed); }

struct G1Settings {
  std::string model, lcm_url;
  runtime::CommandMode mode = runtime::CommandMode::arm_sdk;
  dds::DomainConfig domain;
  double rate = 50.0, duration = 0.0, wait_state = 5.0, stall_after = -1.0, max_velocity = 0.0, max_acceleration = 0.0;
  bool dry_run = false, balance_controller = false, affect_loop = false;
  unsigned mode_machine = 5;
};

void print_event(const runtime::SafetyEvent& e) {
  using K = runtime::SafetyEventKind;
  if (e.kind == K::state_change) {
    std::printf("safety %9.3f s  -> %s\n", e.t, runtime::to_string(runtime::SafetyState(int(e.value))));
  } else if (e.joint >= 0) {
    std::printf("safety %9.3f s  %s: joint %d (%s) %.3f\n", e.t, runtime::to_string(e.kind), int(e.joint),
                g1::kJoints[std::size_t(e.joint)].name, double(e.value));
  } else {
    std::printf("safety %9.3f s  %s\n", e.t, runtime::to_string(e.kind));
  }
}

void print_status(const runtime::SafeLoopStatus& s) {
  const auto& c = s.safety;
  std::printf("status %9.3f s  %-8s sent %llu  states %llu (rejected %llu)  clamps pos %llu vel %llu acc %llu  "
              "frame timeouts %llu  state timeouts %llu  late ticks %llu (worst %.1f ms)\n",
              s.t, runtime::to_string(s.state), (unsigned long long)s.loop.commands_sent, (unsigned long long)s.loop.states_fresh,
              (unsigned long long)s.loop.states_rejected, (unsigned long long)c.position_clamps, (unsigned long long)c.velocity_limits,
              (unsigned long long)c.acceleration_limits, (unsigned long long)c.frame_timeouts, (unsigned long long)c.state_timeouts,
              (unsigned long long)s.loop.late_ticks, s.loop.max_lateness_ms);
}

// Each primitive's telemetry, from the control thread to this one without blocking.
class TelemetryLines final : public runtime::StatusSink {
 public:
  void on_primitive(const runtime::PrimitiveTelemetry& t) noexcept override { queue_.push(t); }
  void on_status(const runtime::PlayerStatus&) noexcept override {}
  void print() {
    runtime::PrimitiveTelemetry t;
    while (queue_.pop(t))
      std::printf("primitive %4llu  %6.1f ms  commanded v %+.2f a %+.2f  measured v %+.2f a %+.2f  misses %llu  commands %llu\n",
                  (unsigned long long)t.primitive, double(t.generation_ms), double(t.valence), double(t.arousal),
                  double(t.valence_measured), double(t.arousal_measured), (unsigned long long)t.deadline_misses,
                  (unsigned long long)t.commands);
  }

 private:
  runtime::SpscQueue<runtime::PrimitiveTelemetry, 64> queue_;
};

void print_executed(const runtime::ExecutedAffectReport& r) {
  std::printf("executed window %4llu  v %+.2f a %+.2f (%s root)  commanded v %+.2f a %+.2f  generated v %+.2f a %+.2f",
              (unsigned long long)r.executed.window, double(r.executed.valence), double(r.executed.arousal),
              r.executed.root == runtime::RootSource::estimated ? "estimated" : "true", double(r.commanded_v), double(r.commanded_a),
              double(r.generated_v), double(r.generated_a));
  if (r.loop)
    std::printf("  loop target v %+.2f a %+.2f -> sends v %+.2f%s a %+.2f%s", double(r.target_v), double(r.target_a), double(r.loop_v),
                r.saturated_v ? " (at its limit)" : "", double(r.loop_a), r.saturated_a ? " (at its limit)" : "");
  std::printf("\n");
}

void print_message(const dds::LowCmd& m, runtime::CommandMode mode, bool full) {
  std::printf("  %s: mode_pr %u mode_machine %u weight(slot 29 q) %.3f crc 0x%08X\n", dds::command_topic(mode), unsigned(m.mode_pr),
              unsigned(m.mode_machine), double(m.motor_cmd[29].q), unsigned(m.crc));
  if (!full) return;
  std::printf("  %-4s %-28s %4s %9s %9s %7s %6s\n", "slot", "joint", "mode", "q", "dq", "kp", "kd");
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    const auto& c = m.motor_cmd[i];
    if (!c.mode) continue;
    std::printf("  %-4zu %-28s %4u %+9.4f %+9.4f %7.2f %6.2f\n", i, g1::kJoints[i].name, unsigned(c.mode), double(c.q), double(c.dq),
                double(c.kp), double(c.kd));
  }
}

template <class Preset> int run_g1(const Args& args, const G1Settings& s) {
  namespace gd = generate_defaults;
  typename runtime::Player<Preset>::Options opt;
  opt.rate_hz = s.rate;
  opt.prompt = args.str("--prompt");
  opt.valence = float(args.get_double("--valence", 0.0, Range::closed(-1.0, 1.0)));
  opt.arousal = float(args.get_double("--arousal", 0.0, Range::closed(-1.0, 1.0)));
  opt.seed = std::uint64_t(args.get_int("--seed", gd::kSeed, 0, gd::kMaxSeed));
  opt.generator.threads = args.get_size("--threads", gd::kThreads, 1, kMaxThreads);

  // The robot first: a missing or wrong robot is refused before the model is loaded.
  dds::G1LinkOptions lo;
  lo.domain = s.domain;
  lo.mode = s.mode;
  lo.send = !s.dry_run;
  dds::G1Link link(lo);
  const std::string where = "domain " + std::to_string(s.domain.domain) + (s.domain.iface.empty() ? "" : ", interface " + s.domain.iface);

  runtime::JointState state;
  const bool have_state = link.wait_for_state(s.dry_run ? std::min(s.wait_state, 2.0) : s.wait_state, state);
  if (!have_state && !s.dry_run)
    throw Error("no valid rt/lowstate on " + where + " within " + number_text(s.wait_state) +
                " s (is the robot or 'pamor sim' running there? bad CRCs: " + std::to_string(link.counters().bad_crc) +
                "); nothing was sent");
  // The model and the joint order are the 29-DoF G1's (mode_machine 5); other G1 variants use the
  // motor slots differently (the 23-DoF robot, the dual-arm one), so a wrong robot is refused.
  if (have_state && state.mode_machine != s.mode_machine) {
    const std::string why = "the robot on " + where + " reports mode_machine " + std::to_string(unsigned(state.mode_machine)) +
                            ", not " + std::to_string(s.mode_machine) +
                            " (the 29-DoF G1 rev 1.0 this model and joint order are for); pass --mode-machine N only if that "
                            "robot has the same 29 joints in the same motor slots";
    if (!s.dry_run) throw Error("refusing to start: " + why);
    std::printf("note: a real run would refuse: %s\n", why.c_str());
  }
  if (s.mode == runtime::CommandMode::lowcmd && !s.balance_controller && !(have_state && link.peer_is_simulator())) {
    const std::string why = "rt/lowcmd drives all 29 joints and the G1 falls unless a balance controller runs; the peer on " + where +
                            " is not 'pamor sim'. Use --mode arm_sdk on a real robot, or pass --i-have-a-balance-controller";
    if (!s.dry_run) throw Error("refusing to start: " + why);
    std::printf("note: a real run would refuse: %s\n", why.c_str());
  }

  std::unique_ptr<runtime::Player<Preset>> player = runtime::Player<Preset>::load(s.model, opt);
  runtime::SafetyConfig sc = runtime::default_safety_config(s.mode, s.rate);
  sc.max_velocity = s.max_velocity;
  sc.max_acceleration = s.max_acceleration;
  runtime::SafetyFilter safety(sc);
  if (s.dry_run) {
    if (have_state)
      std::printf("dry run on %s: robot state from rt/lowstate (mode_machine %u%s)\n", where.c_str(), unsigned(state.mode_machine),
                  link.peer_is_simulator() ? ", pamor sim" : "");
    else
      std::printf("dry run on %s: no rt/lowstate in 2 s, assuming every joint at 0 rad\n", where.c_str());
    std::printf("would publish %s at %s Hz; the first messages, 1 / rate apart:\n", dds::command_topic(s.mode), number_text(s.rate).c_str());
    player->start();
    const double dt = 1.0 / s.rate;
    for (int k = 0; k < 5; ++k) {
      std::this_thread::sleep_for(std::chrono::duration<double>(dt));
      safety.on_state(state, k * dt);
      safety.on_frame(player->step(), k * dt);
      if (const runtime::JointCommand* c = safety.tick(k * dt)) link.send(*c);
      std::printf("message %d (t = %.3f s, %s):\n", k + 1, k * dt, runtime::to_string(safety.state()));
      print_message(link.last_message(), s.mode, k == 0);
    }
    std::printf("dry run: nothing was sent\n");
    player->shutdown();
    return 0;
  }

  // Operator commands reach the Player through the executed-affect tap, which with --affect-loop
  // turns their valence and arousal into the loop's target.
  auto tap = std::make_unique<runtime::ExecutedAffectTap>(player->generator().va_stats(), player->open_port(), s.affect_loop,
                                                          opt.valence, opt.arousal);
  StdinCommands stdin_commands(tap->source_port(0));
#if defined(PAMOR_HAVE_LCM)
  std::unique_ptr<::lcm::LCM> lcm_bus;
  std::unique_ptr<lcm::LcmCommandReceiver> receiver;
  if (!s.lcm_url.empty()) {
    lcm_bus = std::make_unique<::lcm::LCM>(s.lcm_url);
    if (!lcm_bus->good()) throw Error("LCM: cannot open provider '" + s.lcm_url + "'");
    receiver = std::make_unique<lcm::LcmCommandReceiver>(*lcm_bus, tap->source_port(1));
  }
#endif

  struct sigaction sa {};
  sa.sa_handler = on_g1_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  std::printf("g1: %s on %s at %s Hz, %s; robot at mode_machine %u%s; start ramp >= %s s\n", dds::command_topic(s.mode), where.c_str(),
              number_text(s.rate).c_str(), s.model.c_str(), unsigned(state.mode_machine), link.peer_is_simulator() ? " (pamor sim)" : "",
              number_text(safety.config().start_ramp_s).c_str());
  std::printf("g1: kernel %s\n", kernel_description().c_str());
  std::fflush(stdout);
  stdin_commands.start();
#if defined(PAMOR_HAVE_LCM)
  if (receiver) receiver->start();
#endif
  player->start();

  runtime::SafeLoopStatusQueue statuses;
  TelemetryLines telemetry;
  runtime::StatusSink* const status_sinks[] = {&telemetry};
  runtime::SafeLoopOptions lopt;
  lopt.duration_s = s.duration;
  lopt.status = &statuses;
  lopt.observer = tap.get();
  std::atomic<bool> loop_done{false};
  runtime::SafeLoopResult result;
  std::exception_ptr failure;
  std::thread control([&] {
    try {
      result = runtime::run_safe_control_loop(*player, safety, link, g_stop, lopt, nullptr, 0, status_sinks, 1);
    } catch (...) {
      failure = std::current_exception();
    }
    loop_done.store(true);
  });
  std::optional<std::thread> staller;
  if (s.stall_after >= 0.0)
    staller.emplace([&] {  // fault injection: the generator stops producing (docs/g1.md, testing)
      const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(s.stall_after);
      while (!loop_done.load() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (!loop_done.load()) {
        player->pause_generation(true);
        std::printf("fault injection: generation stalled\n");
        std::fflush(stdout);
      }
    });
  runtime::SafetyEvent e;
  runtime::SafeLoopStatus st;
  const auto drain = [&] {
    while (safety.pop_event(e)) print_event(e);
    while (statuses.pop(st)) print_status(st);
    telemetry.print();
    runtime::ExecutedAffectReport rep;
    while (tap->pop_report(rep)) print_executed(rep);
    std::fflush(stdout);
  };
  while (!loop_done.load()) {
    drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  control.join();
  if (staller) staller->join();
  drain();
  stdin_commands.stop();
#if defined(PAMOR_HAVE_LCM)
  if (receiver) receiver->stop();
#endif
  player->shutdown();
  if (failure) std::rethrow_exception(failure);

  const auto& c = safety.counters();
  const auto& n = link.counters();
  std::printf("stopped (%s): %llu ticks, %llu commands sent (%llu failed), robot states %llu ok, %llu bad CRC, %llu non-finite; "
              "holds %llu, damps %llu, frame timeouts %llu, state timeouts %llu; clamps: position %llu, velocity %llu, "
              "acceleration %llu; non-finite frames %llu; late ticks %llu (worst %.2f ms)\n",
              g_stop.load() ? "signal" : player->finished() ? "stop command" : s.duration > 0 ? "duration or fault" : "fault",
              (unsigned long long)result.ticks, (unsigned long long)n.sent, (unsigned long long)n.send_failed,
              (unsigned long long)n.states, (unsigned long long)n.bad_crc, (unsigned long long)n.non_finite, (unsigned long long)c.holds,
              (unsigned long long)c.damps, (unsigned long long)c.frame_timeouts, (unsigned long long)c.state_timeouts,
              (unsigned long long)c.position_clamps, (unsigned long long)c.velocity_limits, (unsigned long long)c.acceleration_limits,
              (unsigned long long)c.non_finite_frames, (unsigned long long)result.late_ticks, result.max_lateness_ms);
  return 0;
}

}  // namespace

int cmd_g1(int argc, char** argv) {
  namespace gd = g1_defaults;
  const Args args(argc, argv, command_spec("g1"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  G1Settings s;
  s.model = args.str("--model");
  args.str("--prompt");
  const std::string mode = args.str("--mode", "arm_sdk");
  if (mode == "arm_sdk") s.mode = runtime::CommandMode::arm_sdk;
  else if (mode == "lowcmd") s.mode = runtime::CommandMode::lowcmd;
  else throw UsageError("--mode must be arm_sdk or lowcmd, got '" + mode + "'");
  s.rate = args.get_double("--rate", s.mode == runtime::CommandMode::arm_sdk ? gd::kArmSdkRate : gd::kLowCmdRate,
                           Range::closed(gd::kMinRate, gd::kMaxRate));
  s.domain.domain = std::uint32_t(args.get_int("--domain", gd::kDomain, 0, 232));
  s.domain.iface = args.str("--iface", "");
  s.duration = args.get_double("--duration", 0.0, Range::closed(0.0, gd::kMaxDuration));
  s.wait_state = args.get_double("--wait-state", gd::kWaitState, Range::closed(0.1, 600.0));
  s.stall_after = args.has("--fault-stall-after") ? args.get_double("--fault-stall-after", Range::closed(0.0, gd::kMaxDuration)) : -1.0;
  s.max_velocity = args.get_double("--max-velocity", runtime::SafetyConfig{}.max_velocity, Range::closed(0.1, gd::kMaxVelocity));
  s.max_acceleration =
      args.get_double("--max-acceleration", runtime::SafetyConfig{}.max_acceleration, Range::closed(1.0, gd::kMaxAcceleration));
  s.mode_machine = unsigned(args.get_int("--mode-machine", 5, 0, 255));
  s.dry_run = args.flag("--dry-run");
  s.affect_loop = args.flag("--affect-loop");
  s.balance_controller = args.flag("--i-have-a-balance-controller");
  s.lcm_url = args.str("--lcm-url", "");
#if !defined(PAMOR_HAVE_LCM)
  if (!s.lcm_url.empty()) throw UsageError("--lcm-url: this build has no LCM plugin (docs/lcm.md)");
#endif
  args.get_double("--valence", 0.0, Range::closed(-1.0, 1.0));
  args.get_double("--arousal", 0.0, Range::closed(-1.0, 1.0));
  return with_model_preset(s.model, [&](auto preset) { return run_g1<decltype(preset)>(args, s); });
}

}  // namespace pamor::cli
