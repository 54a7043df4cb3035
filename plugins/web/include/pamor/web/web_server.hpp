// pamor::web: the live web view's server (docs/web.md). One HTTP port serves a fixed set of static
// files (the page, its JavaScript, the G1's URDF and meshes) and a WebSocket at /ws that streams
// the player's frames and telemetry and takes the same commands as the other transports.
//
//   web::WebServer server(options, player.open_port());   // binds now (throws if it cannot)
//   server.start();                                      // its own thread from here on
//   run_control_loop(player, {&server, ...}, {&server, ...}, ...);   // a FrameSink and StatusSink
//   server.stop();
//
// The sinks run on the control thread and only copy into lock-free queues (no allocation, no
// lock, no system call); the server thread turns them into JSON, at most frame_hz frames a second,
// and sends them. Commands are parsed, checked and clamped on the server thread and handed to the
// player through the CommandPort (that thread is the port's one producer).
//
// Safety, by default: it binds 127.0.0.1; binding any other address needs a token, which every
// request must then carry (?token=...). Only the files listed at start-up are served, looked up by
// exact path, so no request reaches another file. WebSocket messages are text of at most
// max_message_bytes (a larger one closes that connection with 1009; one past 64 KiB, or 4 times the
// limit, is not even read: the connection is dropped), at most
// max_commands_per_second per connection (more are refused with an error message), at most
// max_clients connections. A slow browser loses frames, never the server's time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pamor/runtime/command_port.hpp"
#include "pamor/runtime/transport.hpp"

namespace pamor::web {

struct WebOptions {
  std::string address = "127.0.0.1";  ///< where to listen; not a loopback address: token required
  std::uint16_t port = 8080;          ///< 0: any free port (port() says which)
  std::string token;                  ///< required on every request when non-empty
  std::string static_dir;             ///< the page's files (plugins/web/static, installed share/pamor/web)
  std::string robot_dir;              ///< the G1 URDF and its meshes/ (assets/g1/urdf)
  std::string hello_json;             ///< extra members of the hello message (model, kernel, prompts): an object's text
  double frame_hz = 30.0;             ///< frames sent to each browser per second, at most
  std::size_t max_message_bytes = 4096;
  double max_commands_per_second = 20.0;
  std::size_t max_clients = 8;
  /// Served besides the page's own files: {request path, file}, e.g. {"/clips/a.csv", "DIR/clips/a.csv"}.
  std::vector<std::pair<std::string, std::string>> extra_files;
  /// "/" serves this file of static_dir (the live view's index.html by default).
  std::string index = "index.html";
  /// With a handler, POST to post_path (a body of at most max_post_bytes) calls it on the server
  /// thread: it returns the response body, or throws pamor::Error, whose message is sent back with
  /// 400. What the user study's page saves its answers through.
  std::string post_path = "/answers";
  std::size_t max_post_bytes = 1u << 20;
  std::function<std::string(const std::string& body)> on_post;
};

/// Counters, readable from any thread.
struct WebCounters {
  std::uint64_t http_requests = 0, http_refused = 0;       ///< refused: 403, 404, 405, 400
  std::uint64_t connections = 0, messages = 0, commands = 0;  ///< WebSocket
  std::uint64_t refused_messages = 0, closed_oversized = 0;
  std::uint64_t frames_lost = 0;                           ///< the control thread's queue was full
};

class WebServer final : public runtime::FrameSink, public runtime::StatusSink {
 public:
  /// Lists the static files and binds the port; throws pamor::Error when the options are unsafe
  /// (a non-loopback address without a token), the files are missing or the port cannot be bound.
  WebServer(WebOptions options, runtime::CommandPort port);
  ~WebServer() override;
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  void start();  ///< starts the server thread
  void stop();   ///< closes every connection and joins the thread (also done by the destructor)
  std::uint16_t port() const noexcept;
  std::string url() const;  ///< http://ADDRESS:PORT/ (with ?token=... when there is one)
  WebCounters counters() const noexcept;

  // Control thread: copy into queues, nothing else.
  void on_frame(const runtime::StreamFrame& frame) noexcept override;
  void on_primitive(const runtime::PrimitiveTelemetry& t) noexcept override;
  void on_status(const runtime::PlayerStatus& s) noexcept override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pamor::web
