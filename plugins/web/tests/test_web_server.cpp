// The web view's server (web_server.hpp) on loopback, against a client written here by hand on raw
// sockets: HTTP/1.1 requests as bytes, and RFC 6455 frames built and masked byte by byte, so the
// server is checked against the protocol, not against its own library. Runs inside a private
// network namespace (scripts/netns.sh).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "pamor/io/json.hpp"
#include "pamor/web/web_server.hpp"

namespace {

namespace web = pamor::web;
namespace runtime = pamor::runtime;

web::WebOptions options() {
  web::WebOptions o;
  o.port = 0;
  o.static_dir = PAMOR_WEB_STATIC_DIR;
  o.robot_dir = PAMOR_G1_URDF_DIR;
  o.hello_json = R"({"model":"test"})";
  o.frame_hz = 50;
  return o;
}

/// A TCP connection to 127.0.0.1:port with a receive deadline.
class Client {
 public:
  explicit Client(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~Client() { ::close(fd_); }
  bool connected() const { return connected_; }
  void send(const std::string& bytes) {
    std::size_t off = 0;
    while (off < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL);
      if (n <= 0) return;
      off += std::size_t(n);
    }
  }
  /// Up to n bytes, waiting at most `ms`; empty at the deadline or when the peer closed.
  std::string receive(std::size_t n, int ms = 3000) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, ms) <= 0) return "";
    std::string buf(n, '\0');
    const ssize_t got = ::recv(fd_, buf.data(), n, 0);
    buf.resize(got > 0 ? std::size_t(got) : 0);
    return buf;
  }
  /// Exactly n bytes (or fewer if the peer closes or the deadline passes).
  std::string receive_exactly(std::size_t n, int ms = 3000) {
    std::string out;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (out.size() < n && std::chrono::steady_clock::now() < end) {
      const std::string part = receive(n - out.size(), ms);
      if (part.empty()) break;
      out += part;
    }
    return out;
  }
  /// An HTTP response's head and as much body as arrived within the deadline.
  std::string http(const std::string& request) {
    send(request);
    std::string out, part;
    while (!(part = receive(65536, 1000)).empty()) out += part;
    return out;
  }

  // --- WebSocket (RFC 6455) ---
  bool upgrade(const std::string& target = "/ws") {
    send("GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
         "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
    std::string head;
    while (head.find("\r\n\r\n") == std::string::npos) {
      const std::string c = receive(1);
      if (c.empty()) return false;
      head += c;
    }
    // The RFC's own example key and its accept value (section 1.3).
    return head.rfind("HTTP/1.1 101", 0) == 0 && head.find("s3pPLMBiTxaQ9kYGzzhZRbK+xOo=") != std::string::npos;
  }
  /// A masked client frame: opcode 1 text, 2 binary.
  void send_frame(const std::string& payload, int opcode = 1) {
    std::string f;
    f += char(0x80 | opcode);
    const std::size_t n = payload.size();
    if (n < 126) {
      f += char(0x80 | n);
    } else if (n < 65536) {
      f += char(0x80 | 126);
      f += char(n >> 8);
      f += char(n & 0xff);
    } else {
      f += char(0x80 | 127);
      for (int i = 7; i >= 0; --i) f += char((std::uint64_t(n) >> (8 * i)) & 0xff);
    }
    const unsigned char mask[4] = {0x12, 0x34, 0x56, 0x78};
    for (unsigned char m : mask) f += char(m);
    for (std::size_t i = 0; i < n; ++i) f += char(static_cast<unsigned char>(payload[i]) ^ mask[i % 4]);
    send(f);
  }
  struct Frame {
    int opcode = -1;  ///< -1: nothing arrived
    bool masked = false;  ///< a server must never mask (RFC 6455 5.1); a browser fails the connection
    std::string payload;
  };
  /// One server frame (unmasked, unfragmented, as the server sends them).
  Frame receive_frame(int ms = 3000) {
    Frame f;
    const std::string h = receive_exactly(2, ms);
    if (h.size() < 2) return f;
    f.opcode = static_cast<unsigned char>(h[0]) & 0x0f;
    f.masked = (static_cast<unsigned char>(h[1]) & 0x80) != 0;
    std::uint64_t n = static_cast<unsigned char>(h[1]) & 0x7f;
    if (n == 126) {
      const std::string e = receive_exactly(2, ms);
      n = (std::uint64_t(static_cast<unsigned char>(e[0])) << 8) | static_cast<unsigned char>(e[1]);
    } else if (n == 127) {
      const std::string e = receive_exactly(8, ms);
      n = 0;
      for (char c : e) n = (n << 8) | static_cast<unsigned char>(c);
    }
    if (f.masked) receive_exactly(4, ms);  // the key: read past it (the caller fails on `masked`)
    f.payload = receive_exactly(std::size_t(n), ms);
    return f;
  }
  /// The next text message of the given "type", skipping others (frames arrive all the time).
  std::optional<pamor::json::Value> next(const std::string& type, int tries = 200) {
    for (int i = 0; i < tries; ++i) {
      const Frame f = receive_frame();
      if (f.opcode != 1) return std::nullopt;
      pamor::json::Value v = pamor::json::parse(f.payload, "server message");
      if (v.at("type").as_string() == type) return v;
    }
    return std::nullopt;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
};

struct Fixture {
  runtime::CommandQueue queue;
  std::atomic<std::uint64_t> dropped{0};
  web::WebServer server;
  explicit Fixture(web::WebOptions o = options()) : server(std::move(o), runtime::CommandPort(&queue, &dropped)) { server.start(); }
};

TEST(WebServer, ServesOnlyTheListedFiles) {
  Fixture fx;
  const std::uint16_t port = fx.server.port();
  ASSERT_NE(port, 0);
  auto get = [&](const std::string& target, const std::string& method = "GET") {
    Client c(port);
    return c.http(method + " " + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  };
  std::string r = get("/");
  EXPECT_EQ(r.rfind("HTTP/1.1 200", 0), 0u) << r.substr(0, 200);
  EXPECT_NE(r.find("text/html"), std::string::npos);
  r = get("/robot/g1_29dof_rev_1_0.urdf");
  EXPECT_EQ(r.rfind("HTTP/1.1 200", 0), 0u);
  EXPECT_NE(r.find("<robot"), std::string::npos);
  EXPECT_EQ(get("/robot/meshes/pelvis.STL").rfind("HTTP/1.1 200", 0), 0u);
  for (const char* bad : {"/../CMakeLists.txt", "/robot/../../CMakeLists.txt", "/robot/meshes/../g1_29dof_rev_1_0.urdf",
                          "/%2e%2e/CMakeLists.txt", "/etc/passwd", "//etc/passwd", "/index.html/", "/robot/"})
    EXPECT_EQ(get(bad).rfind("HTTP/1.1 404", 0), 0u) << bad;
  EXPECT_EQ(get("/", "POST").rfind("HTTP/1.1 405", 0), 0u);
  EXPECT_EQ(get("/", "DELETE").rfind("HTTP/1.1 405", 0), 0u);
  {  // A header past the limit, then garbage: refused, and the server answers the next request.
    Client c(port);
    const std::string r2 = c.http("GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(20000, 'a') + "\r\n\r\n");
    EXPECT_EQ(r2.rfind("HTTP/1.1 400", 0), 0u) << r2.substr(0, 100);
    Client g(port);
    EXPECT_EQ(g.http("\x16\x03\x01 not http at all\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);
  }
  EXPECT_EQ(get("/").rfind("HTTP/1.1 200", 0), 0u);
  EXPECT_GE(fx.server.counters().http_refused, 12u);
}

TEST(WebServer, StreamsFramesAndTakesCommandsWithLimits) {
  Fixture fx;
  Client c(fx.server.port());
  ASSERT_TRUE(c.upgrade());
  std::optional<pamor::json::Value> hello = c.next("hello", 1);
  ASSERT_TRUE(hello);
  EXPECT_EQ(hello->at("model").as_string(), "test");
  EXPECT_EQ(hello->at("joints").as_array().size(), 29u);

  // A frame from the "control thread" reaches the browser with its values.
  runtime::StreamFrame f;
  f.sequence = 5;
  f.pose.q[3] = 0.75f;
  fx.server.on_frame(f);
  std::optional<pamor::json::Value> frame = c.next("frame");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->at("seq").as_number(), 5);
  EXPECT_EQ(frame->at("q").as_array()[3].as_number(), 0.75);
  runtime::PrimitiveTelemetry t;
  t.primitive = 9;
  t.generation_ms = 31.5f;
  fx.server.on_primitive(t);
  std::optional<pamor::json::Value> prim = c.next("primitive");
  ASSERT_TRUE(prim);
  EXPECT_EQ(prim->at("primitive").as_number(), 9);

  // A command arrives in the player's queue, clamped.
  c.send_frame(R"({"type":"command","valence":-4,"arousal":0.5,"prompt":"wave right hand"})");
  runtime::Command cmd;
  bool got = false;
  for (int i = 0; i < 200 && !(got = fx.queue.pop(cmd)); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(got);
  EXPECT_FLOAT_EQ(cmd.valence, -1.0f);
  EXPECT_FLOAT_EQ(cmd.arousal, 0.5f);
  EXPECT_STREQ(cmd.prompt.data(), "wave right hand");

  // Malformed and binary messages: an error message each, and the connection stays open.
  c.send_frame("{not json");
  std::optional<pamor::json::Value> err = c.next("error");
  ASSERT_TRUE(err);
  EXPECT_NE(err->at("message").as_string().find("command: line 1"), std::string::npos);
  c.send_frame(std::string("\x01\x02", 2), 2);
  err = c.next("error");
  ASSERT_TRUE(err);
  EXPECT_NE(err->at("message").as_string().find("must be text"), std::string::npos);
  c.send_frame(R"({"type":"command","action":"stop"})");
  err = c.next("error");
  ASSERT_TRUE(err);
  EXPECT_FALSE(fx.queue.pop(cmd));  // nothing reached the player

  // Past the rate limit (20 a second, a burst of 20): refused with a reason.
  for (int i = 0; i < 40; ++i) c.send_frame(R"({"type":"command","arousal":0.1})");
  bool limited = false;
  for (int i = 0; i < 40 && !limited; ++i) {
    err = c.next("error");
    limited = err && err->at("message").as_string().find("too many commands") != std::string::npos;
  }
  EXPECT_TRUE(limited);
  int passed = 0;
  while (fx.queue.pop(cmd)) ++passed;
  EXPECT_GT(passed, 5);
  EXPECT_LT(passed, 40);
}

TEST(WebServer, AnOversizedMessageClosesThatConnectionOnly) {
  Fixture fx;
  Client c(fx.server.port());
  ASSERT_TRUE(c.upgrade());
  ASSERT_TRUE(c.next("hello", 1));
  c.send_frame(std::string(5000, 'x'));  // over max_message_bytes (4096)
  Client::Frame f;
  for (int i = 0; i < 200; ++i) {
    f = c.receive_frame();
    if (f.opcode == 8 || f.opcode == -1) break;
  }
  ASSERT_EQ(f.opcode, 8);  // close
  ASSERT_GE(f.payload.size(), 2u);
  EXPECT_EQ((static_cast<unsigned char>(f.payload[0]) << 8) | static_cast<unsigned char>(f.payload[1]), 1009);
  EXPECT_EQ(fx.server.counters().closed_oversized, 1u);
  // Far past the limit (1 MiB): the connection is dropped without reading it all.
  Client e(fx.server.port());
  ASSERT_TRUE(e.upgrade());
  ASSERT_TRUE(e.next("hello", 1));
  e.send_frame(std::string(1u << 20, 'y'));
  for (int i = 0; i < 200; ++i) {
    f = e.receive_frame();
    if (f.opcode == 8 || f.opcode == -1) break;
  }
  EXPECT_TRUE(f.opcode == 8 || f.opcode == -1);
  EXPECT_EQ(fx.server.counters().closed_oversized, 2u);
  // The server goes on: a new viewer connects and commands.
  Client d(fx.server.port());
  ASSERT_TRUE(d.upgrade());
  ASSERT_TRUE(d.next("hello", 1));
  d.send_frame(R"({"type":"command","action":"hold"})");
  runtime::Command cmd;
  bool got = false;
  for (int i = 0; i < 200 && !(got = fx.queue.pop(cmd)); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(got);
  EXPECT_EQ(cmd.action, runtime::CommandAction::hold);
}

TEST(WebServer, ATokenGuardsEveryRequestAndAnyOtherAddressNeedsOne) {
  web::WebOptions o = options();
  o.address = "0.0.0.0";
  EXPECT_THROW(Fixture{o}, pamor::Error);
  o.token = "bad token!";
  EXPECT_THROW(Fixture{o}, pamor::Error);
  o.address = "127.0.0.1";
  o.token = "s3cret-42";
  Fixture fx(o);
  EXPECT_NE(fx.server.url().find("?token=s3cret-42"), std::string::npos);
  auto status = [&](const std::string& target) {
    Client c(fx.server.port());
    return c.http("GET " + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n").substr(0, 12);
  };
  EXPECT_EQ(status("/"), "HTTP/1.1 403");
  EXPECT_EQ(status("/?token=s3cret-41"), "HTTP/1.1 403");
  EXPECT_EQ(status("/?token=s3cret-42"), "HTTP/1.1 200");
  Client c(fx.server.port());
  EXPECT_FALSE(c.upgrade("/ws"));
  Client d(fx.server.port());
  EXPECT_TRUE(d.upgrade("/ws?token=s3cret-42"));
}

// A viewer is listed for broadcasts as soon as its upgrade request is read, while the handshake
// is still being written. Frames broadcast then must wait: a write issued before the handshake
// completes goes out masked, as a client's, and Chromium fails the connection ("A server must
// not mask any frames"). Seen under load in the Chromium test; here many viewers connect while
// frames and telemetry stream at the highest rate.
TEST(WebServer, NothingIsWrittenBeforeTheHandshakeAndHelloComesFirst) {
  web::WebOptions o = options();
  o.frame_hz = 120;
  Fixture fx(o);
  std::atomic<bool> feeding{true};
  std::thread feeder([&] {
    runtime::StreamFrame f;
    runtime::PrimitiveTelemetry t;
    for (std::uint64_t i = 0; feeding.load(); ++i) {
      f.sequence = i;
      fx.server.on_frame(f);
      if (i % 8 == 0) fx.server.on_primitive(t);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  int bad = 0;
  for (int i = 0; i < 500 && bad == 0; ++i) {
    Client c(fx.server.port());
    if (!c.upgrade()) {  // also fails if a frame came before the 101 response
      ++bad;
      ADD_FAILURE() << "viewer " << i << ": no clean 101 response";
      break;
    }
    for (int k = 0; k < 3; ++k) {
      const Client::Frame f = c.receive_frame();
      if (f.opcode != 1 || f.masked) {
        ++bad;
        ADD_FAILURE() << "viewer " << i << ", message " << k << ": opcode " << f.opcode << (f.masked ? ", masked" : "");
        break;
      }
      if (k == 0 && pamor::json::parse(f.payload, "first message").at("type").as_string() != "hello") {
        ++bad;
        ADD_FAILURE() << "viewer " << i << ": the first message is not the hello: " << f.payload;
      }
    }
  }
  feeding = false;
  feeder.join();
}

TEST(WebServer, RefusesViewersPastTheLimit) {
  web::WebOptions o = options();
  o.max_clients = 2;
  Fixture fx(o);
  Client a(fx.server.port()), b(fx.server.port()), c(fx.server.port());
  ASSERT_TRUE(a.upgrade());
  ASSERT_TRUE(b.upgrade());
  EXPECT_FALSE(c.upgrade());
}

}  // namespace
