// pamor serve: a Player streaming over LCM. The control loop runs on its own thread at the
// player's rate and publishes a pamor.frame_t per tick and a pamor.status_t per primitive; commands
// arrive on the receiver's thread; this thread prints a line per primitive and waits for the end
// (a stop command, --duration, SIGINT or SIGTERM). docs/lcm.md.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "kernel_description.hpp"
#include "model_preset.hpp"
#include "pamor/generator_presets.hpp"
#include "pamor/lcm/command_receiver.hpp"
#include "pamor/lcm/sinks.hpp"
#include "pamor/model/model_folder.hpp"
#include "pamor/runtime/command_log.hpp"
#include "pamor/runtime/player.hpp"
#include "pamor/runtime/spsc_queue.hpp"
#if defined(PAMOR_HAVE_WEB)
#include "pamor/web/web_server.hpp"
#include "web_options.hpp"
#endif

namespace pamor::cli {

namespace {

// Set by SIGINT / SIGTERM; the handler does nothing else.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler may only touch a lock-free atomic");
extern "C" void on_stop_signal(int) { g_stop.store(true, std::memory_order_relaxed); }

// Hands each primitive's telemetry from the control thread to the printing thread without
// blocking (a full queue loses a printed line, never a frame).
class TelemetryQueue final : public runtime::StatusSink {
 public:
  void on_primitive(const runtime::PrimitiveTelemetry& t) noexcept override {
    if (!queue_.push(t)) lost_.fetch_add(1, std::memory_order_relaxed);
  }
  void on_status(const runtime::PlayerStatus&) noexcept override {}
  bool pop(runtime::PrimitiveTelemetry& t) noexcept { return queue_.pop(t); }
  std::uint64_t lost() const noexcept { return lost_.load(std::memory_order_relaxed); }

 private:
  runtime::SpscQueue<runtime::PrimitiveTelemetry, 256> queue_;
  std::atomic<std::uint64_t> lost_{0};
};

// --record: the generation thread hands each applied command over without blocking; this
// (printing) thread writes it to LOG.partial, a line at a time and flushed, so that a recording
// cut short by a crash still holds everything before it. At a clean end the end line is added and
// the file renamed to LOG. A write that fails (a full disk) stops the recording, and the partial
// file is removed: a log is either whole or absent.
class CommandRecorder final : public runtime::CommandObserver {
 public:
  CommandRecorder(std::string path, const runtime::CommandLogHeader& h) : path_(std::move(path)), tmp_(path_ + ".partial") {
    out_ = std::fopen(tmp_.c_str(), "wb");
    if (!out_) throw Error(tmp_ + ": cannot open for writing");
    put(runtime::command_log_header_line(h));
    if (failed_) {  // the destructor does not run for a constructor that throws
      std::fclose(out_);
      std::remove(tmp_.c_str());
      throw Error(tmp_ + ": write failed (" + error_ + ")");
    }
  }
  ~CommandRecorder() {
    if (out_) std::fclose(out_);
    if (!done_) std::remove(tmp_.c_str());
  }
  void on_applied(const runtime::AppliedCommand& c) noexcept override {
    if (!queue_.push(c)) lost_.fetch_add(1, std::memory_order_relaxed);
  }
  /// Where the stream started a primitive (printing thread, from its telemetry).
  void started(const runtime::PrimitiveTelemetry& t) { put(runtime::command_log_start_line({taken_++, t.first_sequence})); }
  /// Writes what has arrived (printing thread).
  void drain() {
    runtime::AppliedCommand c;
    while (queue_.pop(c)) {
      ++written_;
      if (!failed_) put(runtime::command_log_line(c));
    }
  }
  /// The end line and the rename; false (and the file removed) if anything was not written.
  /// `lost_starts`: primitives whose telemetry (and so whose start line) the printing queue lost.
  bool finish(std::uint64_t steps, std::uint64_t lost_starts, std::string& why) {
    drain();
    const std::uint64_t lost = lost_.load() + lost_starts;
    put(runtime::command_log_end_line(steps, written_, lost));
    if (!failed_ && std::fclose(out_) != 0) failed_ = true;
    out_ = nullptr;
    if (failed_) return why = tmp_ + ": write failed (" + error_ + "); the recording is removed", false;
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) return why = path_ + ": cannot move the finished log into place", false;
    done_ = true;
    if (lost > 0) return why = path_ + ": " + std::to_string(lost) + " commands or primitive starts came faster than they could be written and are missing", false;
    return true;
  }

 private:
  void put(const std::string& line) {
    if (failed_) return;
    if (std::fwrite(line.data(), 1, line.size(), out_) != line.size() || std::fflush(out_) != 0) {
      failed_ = true;
      error_ = std::strerror(errno);
      std::fprintf(stderr, "pamor serve: %s: write failed (%s): recording stopped\n", tmp_.c_str(), error_.c_str());
    }
  }
  std::string path_, tmp_, error_;
  std::FILE* out_ = nullptr;
  bool failed_ = false, done_ = false;
  std::uint64_t written_ = 0, taken_ = 0;
  runtime::SpscQueue<runtime::AppliedCommand, 1024> queue_;
  std::atomic<std::uint64_t> lost_{0};
};

void print_primitive(const runtime::PrimitiveTelemetry& t) {
  std::printf("primitive %4llu  %6.1f ms  commanded v %+.2f a %+.2f  measured v %+.2f a %+.2f  misses %llu  commands %llu\n",
              (unsigned long long)t.primitive, double(t.generation_ms), double(t.valence), double(t.arousal),
              double(t.valence_measured), double(t.arousal_measured), (unsigned long long)t.deadline_misses,
              (unsigned long long)t.commands);
  std::fflush(stdout);
}

struct ServeSettings {
  std::string model, url, frame_channel, status_channel, command_channel;
  double duration = 0.0;
  std::string http_address, http_token;  // http_address empty: no web view
  std::uint16_t http_port = 0;
  std::string record;                // --record LOG
  std::optional<runtime::CommandLog> replay;  // --replay LOG, read before the model
  std::string replay_path;
};

#if defined(PAMOR_HAVE_WEB)
/// The hello message's extra members: the model, the kernel, the rate and the prompts it knows.
std::string web_hello(const std::string& model_dir, double rate_hz) {
  const model::ModelFolder folder = model::ModelFolder::open(model_dir, /*verify_digests=*/false);
  std::string prompts;
  for (const model::ModelAction& a : folder.actions) prompts += (prompts.empty() ? "" : ",") + json::quote(a.name);
  return "{\"model\":" + json::quote(model_dir) + ",\"preset\":" + json::quote(folder.preset) + ",\"kernel\":" +
         json::quote(kernel_description()) + ",\"rate_hz\":" + json::number(rate_hz) + ",\"prompts\":[" + prompts + "]}";
}
#endif

template <class Preset> int run_serve(const Args& args, const ServeSettings& s) {
  namespace ld = lcm_defaults;
  namespace gd = generate_defaults;
  typename runtime::Player<Preset>::Options opt;
  opt.rate_hz = args.get_double("--rate", ld::kRate, Range::closed(ld::kMinRate, ld::kMaxRate));
  opt.prompt = args.str("--prompt", "");
  opt.valence = float(args.get_double("--valence", 0.0, Range::closed(-1.0, 1.0)));
  opt.arousal = float(args.get_double("--arousal", 0.0, Range::closed(-1.0, 1.0)));
  opt.seed = std::uint64_t(args.get_int("--seed", gd::kSeed, 0, gd::kMaxSeed));
  opt.generator.threads = args.get_size("--threads", gd::kThreads, 1, kMaxThreads);
  if (s.replay) {  // the log's start settings; any also given must agree
    const runtime::CommandLogHeader& h = s.replay->header;
    auto agree = [&](const char* option, bool same) {
      if (args.has(option) && !same) throw UsageError(std::string(option) + " differs from the replayed log's (leave it out)");
    };
    agree("--prompt", opt.prompt == h.prompt);
    agree("--valence", opt.valence == h.valence);
    agree("--arousal", opt.arousal == h.arousal);
    agree("--seed", opt.seed == h.seed);
    agree("--threads", opt.generator.threads == h.threads);
    opt.prompt = h.prompt, opt.valence = h.valence, opt.arousal = h.arousal, opt.seed = h.seed, opt.generator.threads = std::size_t(h.threads);
    const std::string preset = model::ModelFolder::open(s.model, /*verify_digests=*/false).preset;
    if (preset != h.preset) throw Error("--replay: the log was recorded with a " + h.preset + " model, " + s.model + " is " + preset);
  }

  // The publishers share one instance (both run on the control thread); the receiver has its own.
  ::lcm::LCM publisher(s.url), subscriber(s.url);
  if (!publisher.good() || !subscriber.good()) throw Error("LCM: cannot open provider '" + s.url + "'");

  std::unique_ptr<runtime::Player<Preset>> player = runtime::Player<Preset>::load(s.model, opt);
  std::unique_ptr<CommandRecorder> recorder;
  if (!s.record.empty()) {
    runtime::CommandLogHeader h;
    h.model = s.model, h.preset = player->generator().model_folder().preset, h.prompt = opt.prompt;
    h.valence = opt.valence, h.arousal = opt.arousal, h.seed = opt.seed, h.rate_hz = opt.rate_hz, h.threads = opt.generator.threads;
    recorder = std::make_unique<CommandRecorder>(s.record, h);
    player->observe_commands(recorder.get());
  }
  if (s.replay) player->replay_commands(s.replay->commands, s.replay->starts);
  lcm::LcmFrameSink frames(publisher, s.frame_channel);
  lcm::LcmStatusSink status(publisher, s.model, s.status_channel, kernel_description());
  TelemetryQueue printed;
  lcm::LcmCommandReceiver receiver(subscriber, player->open_port(), s.command_channel);
  runtime::FrameSink* frame_sinks[2] = {&frames, nullptr};
  runtime::StatusSink* status_sinks[3] = {&status, &printed, nullptr};
  std::size_t n_frame_sinks = 1, n_status_sinks = 2;
#if defined(PAMOR_HAVE_WEB)
  std::unique_ptr<web::WebServer> web_view;
  if (!s.http_address.empty()) {
    web::WebOptions wo;
    wo.address = s.http_address;
    wo.port = s.http_port;
    wo.token = s.http_token;
    std::tie(wo.static_dir, wo.robot_dir) = web_dirs("index.html");
    wo.hello_json = web_hello(s.model, opt.rate_hz);
    web_view = std::make_unique<web::WebServer>(wo, player->open_port());
    frame_sinks[n_frame_sinks++] = web_view.get();
    status_sinks[n_status_sinks++] = web_view.get();
  }
#endif

  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  std::printf("serving %s at %s Hz on %s: frames %s, status %s, commands %s\n", s.model.c_str(), number_text(opt.rate_hz).c_str(),
              s.url.c_str(), s.frame_channel.c_str(), s.status_channel.c_str(), s.command_channel.c_str());
  std::printf("kernel %s\n", kernel_description().c_str());
#if defined(PAMOR_HAVE_WEB)
  if (web_view) {
    web_view->start();
    std::printf("web view %s\n", web_view->url().c_str());
  }
#endif
  std::fflush(stdout);
  receiver.start();
  player->start();

  std::atomic<bool> loop_done{false};
  std::uint64_t emitted = 0;
  std::exception_ptr failure;
  std::thread control([&] {
    try {
      emitted = runtime::run_control_loop(*player, frame_sinks, n_frame_sinks, status_sinks, n_status_sinks, g_stop, s.duration);
    } catch (...) {
      failure = std::current_exception();
    }
    loop_done.store(true);
  });
  runtime::PrimitiveTelemetry t;
  auto take = [&](const runtime::PrimitiveTelemetry& x) {
    print_primitive(x);
    if (recorder) recorder->started(x);
  };
  while (!loop_done.load()) {
    while (printed.pop(t)) take(t);
    if (recorder) recorder->drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  control.join();
  while (printed.pop(t)) take(t);
  receiver.stop();
#if defined(PAMOR_HAVE_WEB)
  if (web_view) {
    web_view->stop();
    const web::WebCounters c = web_view->counters();
    std::printf("web view: %llu HTTP requests (%llu refused), %llu viewers, %llu messages: %llu commands, %llu refused, %llu closed oversized\n",
                (unsigned long long)c.http_requests, (unsigned long long)c.http_refused, (unsigned long long)c.connections,
                (unsigned long long)c.messages, (unsigned long long)c.commands, (unsigned long long)c.refused_messages,
                (unsigned long long)c.closed_oversized);
  }
#endif
  // The control thread has ended: this thread may now query the player and publish the last status.
  const runtime::PlayerStatus last = player->status();
  status.on_status(last);
  player->shutdown();
  if (failure) std::rethrow_exception(failure);
  std::string record_error;
  const bool recorded = !recorder || recorder->finish(last.primitives, printed.lost(), record_error);

  std::printf("stopped (%s): %llu frames, %llu primitives, %llu deadline misses, %llu non-finite frames replaced; commands %llu applied, "
              "%llu rejected, %llu dropped; LCM messages %llu received, %llu bad\n",
              g_stop.load() ? "signal" : player->finished() ? "stop command" : "duration", (unsigned long long)emitted,
              (unsigned long long)last.primitives, (unsigned long long)last.deadline_misses,
              (unsigned long long)player->non_finite_frames(), (unsigned long long)last.commands_applied,
              (unsigned long long)last.commands_rejected, (unsigned long long)last.commands_dropped,
              (unsigned long long)receiver.received(),
              (unsigned long long)(receiver.dropped_total() - receiver.dropped(lcm::CommandDecodeError::queue_full)));
  if (frames.failed() + status.failed() > 0)
    std::fprintf(stderr, "pamor serve: %llu frame and %llu status publishes failed\n", (unsigned long long)frames.failed(),
                 (unsigned long long)status.failed());
  if (printed.lost() > 0) std::fprintf(stderr, "pamor serve: %llu primitive lines not printed (printing fell behind)\n",
                                       (unsigned long long)printed.lost());
  if (s.replay) {
    std::printf("replayed %s: %zu commands%s\n", s.replay_path.c_str(), s.replay->commands.size(),
                s.replay->complete ? "" : " (the log was cut short: it has no end line)");
  }
  if (!recorded) {
    std::fprintf(stderr, "pamor serve: --record: %s\n", record_error.c_str());
    return 1;
  }
  if (recorder) std::printf("recorded %s\n", s.record.c_str());
  return 0;
}

}  // namespace

int cmd_serve(int argc, char** argv) {
  namespace ld = lcm_defaults;
  static_assert(ld::kRate == 50.0, "docs/lcm.md states a 50 Hz default");
  const Args args(argc, argv, command_spec("serve"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  if (args.str("--transport") != "lcm") throw UsageError("--transport must be lcm, got '" + args.str("--transport") + "'");
  ServeSettings s;
  if (args.has("--record") && args.has("--replay")) throw UsageError("--record and --replay are each other's opposite: give one");
  if (args.has("--replay")) {
    s.replay_path = args.str("--replay");
    s.replay = runtime::read_command_log(s.replay_path);
    if (s.replay->lost > 0)
      std::fprintf(stderr, "pamor serve: %s lost %llu commands while recording: this replay will differ from the run\n",
                   s.replay_path.c_str(), (unsigned long long)s.replay->lost);
  } else {
    args.str("--prompt");  // required without a log
  }
  if (args.has("--record")) {
    s.record = args.str("--record");
    if (s.record.empty()) throw UsageError("--record needs a file name");
    std::error_code ec;
    if (std::filesystem::exists(s.record, ec)) throw Error(s.record + ": already exists (--record writes a new log)");
  }
  s.model = args.str("--model");
  s.url = args.str("--lcm-url", ld::kUrl);
  s.frame_channel = args.str("--frame-channel", ld::kFrameChannel);
  s.status_channel = args.str("--status-channel", ld::kStatusChannel);
  s.command_channel = args.str("--command-channel", ld::kCommandChannel);
  for (const std::string* c : {&s.frame_channel, &s.status_channel, &s.command_channel})
    if (c->empty()) throw UsageError("a channel name must not be empty");
  s.duration = args.get_double("--duration", 0.0, Range::closed(0.0, ld::kMaxDuration));
  if (args.has("--http")) {
#if defined(PAMOR_HAVE_WEB)
    const HttpSpec h = parse_http_spec(args.str("--http"));
    s.http_address = h.address;
    s.http_port = h.port;
    s.http_token = args.str("--http-token", "");
#else
    throw Error("--http needs the web plugin, which this pamor was built without (apt-get install libboost-dev, rebuild)");
#endif
  } else if (args.has("--http-token")) {
    throw UsageError("--http-token without --http");
  }
  // The argument checks of the model-independent options, before the model is read.
  args.get_double("--rate", ld::kRate, Range::closed(ld::kMinRate, ld::kMaxRate));
  args.get_double("--valence", 0.0, Range::closed(-1.0, 1.0));
  args.get_double("--arousal", 0.0, Range::closed(-1.0, 1.0));
  return with_model_preset(s.model, [&](auto preset) { return run_serve<decltype(preset)>(args, s); });
}

}  // namespace pamor::cli
