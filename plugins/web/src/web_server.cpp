// The web view's server on Boost.Beast (HTTP/1.1 and RFC 6455 WebSocket over Boost.Asio), one
// thread. What it promises is in web_server.hpp; the message formats in messages.hpp.
#include "pamor/web/web_server.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <cctype>
#include <sstream>
#include <thread>

#include "pamor/runtime/spsc_queue.hpp"
#include "pamor/util/error.hpp"
#include "pamor/web/command_json.hpp"
#include "pamor/web/messages.hpp"

namespace pamor::web {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

constexpr std::size_t kHeaderLimit = 8192;        ///< bytes of an HTTP request's header
constexpr std::size_t kSendQueueLimit = 64;       ///< messages waiting for a slow browser before frames are skipped
constexpr auto kIdleTimeout = std::chrono::seconds(30);  ///< an HTTP connection that sends nothing

struct StaticFile {
  std::string path, content_type;
};

const char* content_type_of(const std::string& name) {
  const std::string ext = std::filesystem::path(name).extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".urdf") return "application/xml";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".mp4") return "video/mp4";
  if (ext == ".txt" || ext == ".md") return "text/plain; charset=utf-8";
  return "application/octet-stream";  // meshes (.STL)
}

bool safe_name(const std::string& n) {
  if (n.empty() || n[0] == '.') return false;
  for (unsigned char c : n)
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

/// Constant-time comparison, so the token cannot be found a byte at a time by timing.
bool same_token(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

/// The value of `key` in a request target's query ("/ws?token=abc" -> "abc"), or "".
std::string query_value(std::string_view target, std::string_view key) {
  const std::size_t q = target.find('?');
  if (q == std::string_view::npos) return "";
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const std::size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    const std::size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == key) return std::string(pair.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return "";
}

}  // namespace

class WsSession;

struct WebServer::Impl {
  WebOptions opt;
  runtime::CommandPort port;
  std::map<std::string, StaticFile> files;  // exact request path -> file
  std::string hello;

  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  net::steady_timer tick{ioc};
  std::thread thread;
  bool started = false;
  std::vector<std::weak_ptr<WsSession>> sessions;

  runtime::SpscQueue<FrameSnapshot, 64> frames;
  runtime::SpscQueue<runtime::PrimitiveTelemetry, 64> primitives;
  runtime::SpscQueue<runtime::PlayerStatus, 16> statuses;
  std::chrono::steady_clock::time_point last_status{};

  std::atomic<std::uint64_t> http_requests{0}, http_refused{0}, connections{0}, messages{0}, commands{0}, refused_messages{0},
      closed_oversized{0}, frames_lost{0};

  void list_files();
  void accept();
  void on_tick();
  void broadcast(const std::shared_ptr<const std::string>& msg, bool droppable);
  bool token_ok(std::string_view target) const { return opt.token.empty() || same_token(query_value(target, "token"), opt.token); }
  std::size_t live_sessions();
};

/// One WebSocket connection: a read loop (commands) and a send queue (frames, telemetry, errors).
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, WebServer::Impl& server)
      : ws_(std::move(socket)), server_(server), tokens_(server.opt.max_commands_per_second), last_(std::chrono::steady_clock::now()) {}

  void run(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    // Messages up to the hard cap are read whole, so one over max_message_bytes can be answered
    // with a clean close (1009) once it is consumed; closing with unread bytes would reset the TCP
    // connection and the browser would see only 1006. Past the cap Beast fails the connection.
    ws_.read_message_max(hard_cap());
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) {
        self->closed_ = true;
        return;
      }
      self->server_.connections.fetch_add(1, std::memory_order_relaxed);
      self->open_ = true;
      if (self->closed_) {  // closed while accepting (the server is stopping)
        self->ws_.async_close(websocket::close_code::going_away, [self](beast::error_code) {});
        return;
      }
      self->queue_.push_front(std::make_shared<const std::string>(self->server_.hello));  // hello first
      self->write_next();
      self->read();
    });
  }

  /// Queues a message; a droppable one (a frame) is skipped while the browser is behind, or
  /// before the handshake is done. Nothing is written before then: the session is listed for
  /// broadcasts while it accepts, and Beast frames a write issued before the handshake as a
  /// client's (masked), which a browser must refuse.
  void send(const std::shared_ptr<const std::string>& msg, bool droppable) {
    if (closed_) return;
    if (droppable && (!open_ || queue_.size() >= kSendQueueLimit)) return;
    if (queue_.size() >= 4 * kSendQueueLimit) return close(websocket::close_code::policy_error);  // never reading
    queue_.push_back(msg);
    if (open_ && queue_.size() == 1) write_next();
  }

  void close(websocket::close_code code) {
    if (closed_) return;
    closed_ = true;
    if (open_) ws_.async_close(code, [self = shared_from_this()](beast::error_code) {});  // else: once accepted
  }

 private:
  void write_next() {
    ws_.text(true);
    ws_.async_write(net::buffer(*queue_.front()), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->closed_ = true;
        return;
      }
      self->queue_.pop_front();
      if (!self->queue_.empty() && !self->closed_) self->write_next();
    });
  }

  void read() {
    buffer_.clear();
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  std::size_t hard_cap() const { return std::max<std::size_t>(64 * 1024, 4 * server_.opt.max_message_bytes); }

  void on_read(beast::error_code ec) {
    if (ec == websocket::error::message_too_big) {  // past the hard cap: Beast has failed the connection
      server_.closed_oversized.fetch_add(1, std::memory_order_relaxed);
      closed_ = true;
      return;
    }
    if (ec) {
      closed_ = true;
      return;
    }
    if (buffer_.size() > server_.opt.max_message_bytes) {
      server_.closed_oversized.fetch_add(1, std::memory_order_relaxed);
      return close(websocket::close_code::too_big);
    }
    server_.messages.fetch_add(1, std::memory_order_relaxed);
    handle(ws_.got_text(), beast::buffers_to_string(buffer_.data()));
    if (!closed_) read();
  }

  void handle(bool text, const std::string& message) {
    auto refuse = [&](const std::string& why) {
      server_.refused_messages.fetch_add(1, std::memory_order_relaxed);
      send(std::make_shared<const std::string>(error_json(why)), false);
    };
    if (!text) return refuse("messages must be text (JSON)");
    // A token bucket: max_commands_per_second, with a burst of one second's worth.
    const auto now = std::chrono::steady_clock::now();
    const double rate = server_.opt.max_commands_per_second;
    tokens_ = std::min(rate, tokens_ + rate * std::chrono::duration<double>(now - last_).count());
    last_ = now;
    if (tokens_ < 1.0) return refuse("too many commands: at most " + json::number(rate) + " a second");
    tokens_ -= 1.0;
    const CommandParse p = parse_command(message);
    if (!p.ok) return refuse(p.error);
    if (!server_.port.send(p.command)) return refuse("the player's command queue is full; try again");
    server_.commands.fetch_add(1, std::memory_order_relaxed);
  }

  websocket::stream<beast::tcp_stream> ws_;
  WebServer::Impl& server_;
  beast::flat_buffer buffer_;
  std::deque<std::shared_ptr<const std::string>> queue_;
  bool open_ = false;    // the handshake is done: messages may be written
  bool closed_ = false;
  double tokens_;  // commands allowed now: refilled at max_commands_per_second, at most one second's worth
  std::chrono::steady_clock::time_point last_;
};

/// One HTTP connection: static files, or the upgrade to /ws.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, WebServer::Impl& server) : stream_(std::move(socket)), server_(server) {}
  void run() { read(); }

 private:
  void read() {
    parser_.emplace();
    parser_->header_limit(kHeaderLimit);
    parser_->body_limit(server_.opt.on_post ? server_.opt.max_post_bytes : 0);  // no handler: a body is refused
    stream_.expires_after(kIdleTimeout);
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      if (ec != http::error::end_of_stream && ec != beast::error::timeout && ec != net::error::operation_aborted)
        respond_error(http::status::bad_request, "bad request\n", 11);
      else
        stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    server_.http_requests.fetch_add(1, std::memory_order_relaxed);
    http::request<http::string_body> req = parser_->release();
    const std::string target(req.target());
    const std::string path = target.substr(0, target.find('?'));
    if (!server_.token_ok(target)) return refuse(req, http::status::forbidden, "a valid ?token= is required\n");
    if (websocket::is_upgrade(req)) {
      if (path != "/ws") return refuse(req, http::status::not_found, "the WebSocket is at /ws\n");
      if (server_.live_sessions() >= server_.opt.max_clients) return refuse(req, http::status::service_unavailable, "too many viewers\n");
      auto ws = std::make_shared<WsSession>(stream_.release_socket(), server_);
      server_.sessions.push_back(ws);
      ws->run(std::move(req));
      return;
    }
    if (req.method() == http::verb::post && server_.opt.on_post && path == server_.opt.post_path) return post(req);
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return refuse(req, http::status::method_not_allowed, "only GET and HEAD\n");
    const auto it = server_.files.find(path);
    if (it == server_.files.end()) return refuse(req, http::status::not_found, "not found\n");
    std::ifstream in(it->second.path, std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    if (!in) return refuse(req, http::status::internal_server_error, "cannot read the file\n");
    auto res = std::make_shared<http::response<http::string_body>>(http::status::ok, req.version());
    res->set(http::field::content_type, it->second.content_type);
    res->set(http::field::cache_control, "no-cache");
    res->set("X-Content-Type-Options", "nosniff");
    res->keep_alive(req.keep_alive());
    if (req.method() == http::verb::get) res->body() = body.str();
    res->prepare_payload();
    if (req.method() == http::verb::head) res->content_length(body.str().size());
    write(res);
  }

  void refuse(const http::request<http::string_body>& req, http::status status, const std::string& text) {
    server_.http_refused.fetch_add(1, std::memory_order_relaxed);
    auto res = std::make_shared<http::response<http::string_body>>(status, req.version());
    res->set(http::field::content_type, "text/plain; charset=utf-8");
    res->keep_alive(false);
    res->body() = text;
    res->prepare_payload();
    write(res);
  }

  void post(const http::request<http::string_body>& req) {
    std::string reply;
    try {
      reply = server_.opt.on_post(req.body());
    } catch (const std::exception& e) {
      return refuse(req, http::status::bad_request, std::string(e.what()) + "\n");
    }
    auto res = std::make_shared<http::response<http::string_body>>(http::status::ok, req.version());
    res->set(http::field::content_type, "application/json");
    res->keep_alive(req.keep_alive());
    res->body() = std::move(reply);
    res->prepare_payload();
    write(res);
  }

  void respond_error(http::status status, const char* text, unsigned version) {
    server_.http_refused.fetch_add(1, std::memory_order_relaxed);
    auto res = std::make_shared<http::response<http::string_body>>(status, version);
    res->set(http::field::content_type, "text/plain; charset=utf-8");
    res->keep_alive(false);
    res->body() = text;
    res->prepare_payload();
    write(res);
  }

  void write(const std::shared_ptr<http::response<http::string_body>>& res) {
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec || !res->keep_alive()) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  beast::tcp_stream stream_;
  WebServer::Impl& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

void WebServer::Impl::list_files() {
  namespace fs = std::filesystem;
  auto add = [&](const std::string& url, const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw Error("web view: missing file " + file.string() + " (plugins/web/ui/build.sh makes the page's)");
    files[url] = {file.string(), content_type_of(file.filename().string())};
  };
  const fs::path web(opt.static_dir), robot(opt.robot_dir);
  add("/", web / opt.index);
  for (const char* f : {"index.html", "pamor-view.js", "style.css", "uplot.css", "LICENSES-js.txt", "study.html", "pamor-study.js"})
    add(std::string("/") + f, web / f);
  for (const auto& [url, file] : opt.extra_files) {
    if (url.empty() || url[0] != '/' || url.find("..") != std::string::npos) throw Error("web view: bad request path '" + url + "'");
    add(url, file);
  }
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(robot, ec))
    if (e.is_regular_file() && e.path().extension() == ".urdf" && safe_name(e.path().filename().string()))
      add("/robot/" + e.path().filename().string(), e.path());
  if (ec) throw Error("web view: cannot list " + robot.string() + ": " + ec.message());
  for (const fs::directory_entry& e : fs::directory_iterator(robot / "meshes", ec))
    if (e.is_regular_file() && safe_name(e.path().filename().string()))
      add("/robot/meshes/" + e.path().filename().string(), e.path());
  if (ec) throw Error("web view: cannot list " + (robot / "meshes").string() + ": " + ec.message());
  if (files.count("/robot/" + std::string(g1::kModelName) + ".urdf") == 0)
    throw Error("web view: " + robot.string() + " holds no " + g1::kModelName + ".urdf");
}

std::size_t WebServer::Impl::live_sessions() {
  sessions.erase(std::remove_if(sessions.begin(), sessions.end(), [](const std::weak_ptr<WsSession>& s) { return s.expired(); }),
                 sessions.end());
  return sessions.size();
}

void WebServer::Impl::accept() {
  acceptor.async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;  // stopping
    if (!ec) std::make_shared<HttpSession>(std::move(socket), *this)->run();
    accept();
  });
}

void WebServer::Impl::broadcast(const std::shared_ptr<const std::string>& msg, bool droppable) {
  for (const std::weak_ptr<WsSession>& w : sessions)
    if (std::shared_ptr<WsSession> s = w.lock()) s->send(msg, droppable);
}

void WebServer::Impl::on_tick() {
  FrameSnapshot f, latest;
  bool have = false;
  while (frames.pop(f)) latest = f, have = true;
  live_sessions();
  if (have && !sessions.empty()) broadcast(std::make_shared<const std::string>(frame_json(latest)), true);
  runtime::PrimitiveTelemetry t;
  while (primitives.pop(t))
    if (!sessions.empty()) broadcast(std::make_shared<const std::string>(primitive_json(t)), false);
  runtime::PlayerStatus s, last;
  bool have_status = false;
  while (statuses.pop(s)) last = s, have_status = true;
  const auto now = std::chrono::steady_clock::now();
  if (have_status && now - last_status >= std::chrono::seconds(1) && !sessions.empty()) {
    last_status = now;
    broadcast(std::make_shared<const std::string>(status_json(last)), false);
  }
  tick.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / opt.frame_hz)));
  tick.async_wait([this](beast::error_code ec) {
    if (!ec) on_tick();
  });
}

WebServer::WebServer(WebOptions options, runtime::CommandPort port) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.opt = std::move(options);
  s.port = port;
  if (!(s.opt.frame_hz > 0 && s.opt.frame_hz <= 120)) throw Error("web view: frame_hz must be in (0, 120]");
  if (s.opt.max_message_bytes < 64 || s.opt.max_message_bytes > (1u << 20)) throw Error("web view: max_message_bytes must be 64 .. 1 MiB");
  if (!(s.opt.max_commands_per_second >= 1)) throw Error("web view: max_commands_per_second must be at least 1");
  if (s.opt.max_clients == 0) throw Error("web view: max_clients must be at least 1");
  beast::error_code ec;
  const net::ip::address address = net::ip::make_address(s.opt.address, ec);
  if (ec) throw Error("web view: '" + s.opt.address + "' is not an IP address");
  if (!address.is_loopback() && s.opt.token.empty())
    throw Error("web view: binding " + s.opt.address + " (not loopback) needs an access token (--http-token)");
  for (unsigned char c : s.opt.token)
    if (!(std::isalnum(c) || c == '-' || c == '_')) throw Error("web view: the token may hold only letters, digits, '-' and '_'");
  s.list_files();
  s.hello = hello_json(s.opt.hello_json, s.opt.max_message_bytes, s.opt.max_commands_per_second, s.opt.frame_hz);

  const tcp::endpoint endpoint(address, s.opt.port);
  s.acceptor.open(endpoint.protocol(), ec);
  if (!ec) s.acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(endpoint, ec);
  if (!ec) s.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) throw Error("web view: cannot listen on " + s.opt.address + ":" + std::to_string(s.opt.port) + ": " + ec.message());
}

WebServer::~WebServer() { stop(); }

void WebServer::start() {
  Impl& s = *impl_;
  if (s.started) return;
  s.started = true;
  s.accept();
  s.on_tick();
  s.thread = std::thread([&s] { s.ioc.run(); });
}

void WebServer::stop() {
  Impl& s = *impl_;
  if (!s.started) return;
  net::post(s.ioc, [&s] {
    beast::error_code ec;
    s.acceptor.close(ec);
    s.tick.cancel();
    for (const std::weak_ptr<WsSession>& w : s.sessions)
      if (std::shared_ptr<WsSession> ws = w.lock()) ws->close(websocket::close_code::going_away);
  });
  // The close handshakes get a moment; then everything left is cancelled.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  s.ioc.stop();
  if (s.thread.joinable()) s.thread.join();
  s.started = false;
}

std::uint16_t WebServer::port() const noexcept {
  beast::error_code ec;
  const tcp::endpoint e = impl_->acceptor.local_endpoint(ec);
  return ec ? 0 : e.port();
}

std::string WebServer::url() const {
  const std::string host = impl_->opt.address.find(':') != std::string::npos ? "[" + impl_->opt.address + "]" : impl_->opt.address;
  return "http://" + host + ":" + std::to_string(port()) + "/" + (impl_->opt.token.empty() ? "" : "?token=" + impl_->opt.token);
}

WebCounters WebServer::counters() const noexcept {
  const Impl& s = *impl_;
  WebCounters c;
  c.http_requests = s.http_requests.load(std::memory_order_relaxed);
  c.http_refused = s.http_refused.load(std::memory_order_relaxed);
  c.connections = s.connections.load(std::memory_order_relaxed);
  c.messages = s.messages.load(std::memory_order_relaxed);
  c.commands = s.commands.load(std::memory_order_relaxed);
  c.refused_messages = s.refused_messages.load(std::memory_order_relaxed);
  c.closed_oversized = s.closed_oversized.load(std::memory_order_relaxed);
  c.frames_lost = s.frames_lost.load(std::memory_order_relaxed);
  return c;
}

void WebServer::on_frame(const runtime::StreamFrame& frame) noexcept {
  if (!impl_->frames.push(snapshot_of(frame))) impl_->frames_lost.fetch_add(1, std::memory_order_relaxed);
}
void WebServer::on_primitive(const runtime::PrimitiveTelemetry& t) noexcept { (void)impl_->primitives.push(t); }
void WebServer::on_status(const runtime::PlayerStatus& st) noexcept { (void)impl_->statuses.push(st); }

}  // namespace pamor::web
