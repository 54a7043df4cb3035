// pamor serve: a Player streaming over LCM. The control loop runs on its own thread at the
// player's rate and publishes a pamor.frame_t per tick and a pamor.status_t per primitive; commands
// arrive on the receiver's thread; this thread prints a line per primitive and waits for the end
// (a stop command, --duration, SIGINT or SIGTERM). docs/lcm.md.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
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
#include "pamor/runtime/player.hpp"
#include "pamor/runtime/spsc_queue.hpp"
#if defined(PAMOR_HAVE_WEB)
#include "pamor/model/model_folder.hpp"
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
  opt.prompt = args.str("--prompt");
  opt.valence = float(args.get_double("--valence", 0.0, Range::closed(-1.0, 1.0)));
  opt.arousal = float(args.get_double("--arousal", 0.0, Range::closed(-1.0, 1.0)));
  opt.seed = std::uint64_t(args.get_int("--seed", gd::kSeed, 0, gd::kMaxSeed));
  opt.generator.threads = args.get_size("--threads", gd::kThreads, 1, kMaxThreads);

  // The publishers share one instance (both run on the control thread); the receiver has its own.
  ::lcm::LCM publisher(s.url), subscriber(s.url);
  if (!publisher.good() || !subscriber.good()) throw Error("LCM: cannot open provider '" + s.url + "'");

  std::unique_ptr<runtime::Player<Preset>> player = runtime::Player<Preset>::load(s.model, opt);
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
  while (!loop_done.load()) {
    while (printed.pop(t)) print_primitive(t);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  control.join();
  while (printed.pop(t)) print_primitive(t);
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

  std::printf("stopped (%s): %llu frames, %llu primitives, %llu deadline misses; commands %llu applied, %llu rejected, %llu dropped; "
              "LCM messages %llu received, %llu bad\n",
              g_stop.load() ? "signal" : player->finished() ? "stop command" : "duration", (unsigned long long)emitted,
              (unsigned long long)last.primitives, (unsigned long long)last.deadline_misses, (unsigned long long)last.commands_applied,
              (unsigned long long)last.commands_rejected, (unsigned long long)last.commands_dropped,
              (unsigned long long)receiver.received(),
              (unsigned long long)(receiver.dropped_total() - receiver.dropped(lcm::CommandDecodeError::queue_full)));
  if (frames.failed() + status.failed() > 0)
    std::fprintf(stderr, "pamor serve: %llu frame and %llu status publishes failed\n", (unsigned long long)frames.failed(),
                 (unsigned long long)status.failed());
  if (printed.lost() > 0) std::fprintf(stderr, "pamor serve: %llu primitive lines not printed (printing fell behind)\n",
                                       (unsigned long long)printed.lost());
  return 0;
}

}  // namespace

int cmd_serve(int argc, char** argv) {
  namespace ld = lcm_defaults;
  static_assert(ld::kRate == 50.0, "docs/lcm.md states a 50 Hz default");
  const Args args(argc, argv, command_spec("serve"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  if (args.str("--transport") != "lcm") throw UsageError("--transport must be lcm, got '" + args.str("--transport") + "'");
  args.str("--prompt");
  ServeSettings s;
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
