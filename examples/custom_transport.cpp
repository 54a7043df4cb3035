// A transport of your own in one file: the Player streams 50 Hz frames to a sink you write, and
// commands come from a source you write (here: lines on stdin such as "valence 0.5", "arousal -0.3",
// "prompt bow", "hold", "resume", "reset", "stop", and "wait 1.5" to pause a script of them). Replace the bodies with your ROS 2 publisher,
// shared memory or fieldbus; keep the rules: sinks run on the control thread and must not block,
// allocate or throw; a source sends from one thread of its own.
//   example_custom_transport <model dir> [seconds]     (at most `seconds`, default 10; "stop" ends sooner)
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include <pamor/runtime/player.hpp>

namespace rt = pamor::runtime;

// Frame sink: a real one would copy into its message and publish. This one prints one frame a
// second (printf to a terminal is fine in an example, not on a robot's control thread).
class PrintFrame final : public rt::FrameSink {
 public:
  void on_frame(const rt::StreamFrame& f) noexcept override {
    if (f.sequence % 50 == 0)
      std::printf("frame %6llu  t %6.2f s  %-8s  left elbow %+.3f rad (%+.2f rad/s)\n", (unsigned long long)f.sequence, f.t,
                  f.state == rt::StreamState::playing ? "playing" : f.state == rt::StreamState::held ? "held" : f.state == rt::StreamState::stopped ? "stopped" : "late",
                  double(f.pose.q[18]), double(f.qd[18]));
  }
};

// Status sink: one line per primitive that starts playing.
class PrintStatus final : public rt::StatusSink {
 public:
  void on_primitive(const rt::PrimitiveTelemetry& t) noexcept override {
    std::printf("primitive %3llu  %5.1f ms  valence cmd %+.2f meas %+.2f  arousal cmd %+.2f meas %+.2f  misses %llu\n",
                (unsigned long long)t.primitive, double(t.generation_ms), double(t.valence), double(t.valence_measured),
                double(t.arousal), double(t.arousal_measured), (unsigned long long)t.deadline_misses);
  }
  void on_status(const rt::PlayerStatus&) noexcept override {}
};

// Command source: stdin lines -> Commands, on this source's own thread (it looks at `done` every
// 100 ms, so it can be joined).
static void read_commands(rt::CommandPort port, const std::atomic<bool>& done) {
  char line[512];
  pollfd in{STDIN_FILENO, POLLIN, 0};
  while (!done.load()) {
    if (poll(&in, 1, 100) <= 0) continue;
    if (!std::fgets(line, sizeof line, stdin)) break;  // end of input: the stream goes on until its time is up
    line[std::strcspn(line, "\r\n")] = '\0';
    rt::Command c;
    char* value = std::strchr(line, ' ');
    if (value) *value++ = '\0';
    if (!std::strcmp(line, "valence") && value) c.fields = rt::kSetValence, c.valence = std::strtof(value, nullptr);
    else if (!std::strcmp(line, "arousal") && value) c.fields = rt::kSetArousal, c.arousal = std::strtof(value, nullptr);
    else if (!std::strcmp(line, "prompt") && value) c.set_prompt(value);
    else if (!std::strcmp(line, "hold")) c.action = rt::CommandAction::hold;
    else if (!std::strcmp(line, "resume")) c.action = rt::CommandAction::resume;
    else if (!std::strcmp(line, "reset")) c.action = rt::CommandAction::reset;
    else if (!std::strcmp(line, "stop")) c.action = rt::CommandAction::stop;
    else if (!std::strcmp(line, "wait") && value) {  // "wait 1.5": a pause between scripted commands
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(std::max(std::atof(value), 0.0), 60.0)));
      continue;
    } else {
      std::fprintf(stderr, "unknown command '%s'\n", line);
      continue;
    }
    if (!port.send(c)) std::fprintf(stderr, "command queue full: '%s' dropped\n", line);
  }
}

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s <model dir> [seconds]\n", argv[0]);
    return 2;
  }
  const double seconds = argc == 3 ? std::atof(argv[2]) : 10.0;
  if (!(seconds > 0.0 && seconds <= 3600.0)) {
    std::fprintf(stderr, "seconds must be in (0, 3600]\n");
    return 2;
  }
  using Player = rt::Player<pamor::model::SmallPreset>;
  Player::Options o;
  o.rate_hz = 50.0;  // the control rate: explicit, as a robot loop's is
  o.prompt = "walk forward";
  std::unique_ptr<Player> player;
  rt::CommandPort port;
  try {  // everything that allocates or may throw, before the loop
    player = Player::load(argv[1], o);
    port = player->open_port();
    player->start();
  } catch (const pamor::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  std::atomic<bool> done{false};
  std::thread source(read_commands, port, std::cref(done));

  PrintFrame frames;
  PrintStatus status;
  rt::FrameSink* const frame_sinks[] = {&frames};
  rt::StatusSink* const status_sinks[] = {&status};
  const std::atomic<bool> never{false};
  const std::uint64_t n = rt::run_control_loop(*player, frame_sinks, 1, status_sinks, 1, never, seconds);
  done.store(true);
  source.join();
  const rt::PlayerStatus s = player->status();
  std::printf("%s after %llu frames: %llu primitives, %llu deadline misses, %llu commands applied, %llu rejected\n",
              player->finished() ? "finished by stop" : "time up", (unsigned long long)n, (unsigned long long)s.primitives,
              (unsigned long long)s.deadline_misses, (unsigned long long)s.commands_applied, (unsigned long long)s.commands_rejected);
  player->shutdown();
  return 0;
}
