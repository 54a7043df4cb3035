// What the bridge puts on the wire when the frames it is given are hostile: the safe control loop
// with a G1Link on rt/lowcmd, fed frames that jump by metres of joint angle, leave every joint's
// range and carry NaN, against g1_peer (an independent fake G1 in C that logs every message it
// receives). Every logged message must be finite, inside the URDF limits minus the margin, within
// the velocity limit of the one before, and carry a CRC the peer's own code accepts. Runs inside a
// private network namespace (scripts/netns.sh).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pamor/dds/g1_link.hpp"
#include "pamor/runtime/safe_control_loop.hpp"

extern char** environ;

namespace {

using namespace pamor;
using namespace pamor::runtime;

class HostileSource {
 public:
  double rate_hz() const { return 500.0; }
  const StreamFrame& step() noexcept {
    const int k = int(f_.sequence++);
    f_.pose.q.fill(k < 500 ? 0.1f : (k / 50) % 2 ? 5.0f : -5.0f);  // ±5 rad every 0.1 s after 1 s
    if (k % 13 == 7) f_.pose.q[18] = std::numeric_limits<float>::quiet_NaN();
    if (k % 17 == 7) f_.pose.q[3] = -std::numeric_limits<float>::infinity();
    return f_;
  }
  bool pop_telemetry(PrimitiveTelemetry&) noexcept { return false; }
  PlayerStatus status() const noexcept { return {}; }
  bool finished() const noexcept { return false; }

 private:
  StreamFrame f_;
};

pid_t spawn_peer(const std::string& log) {
  const std::string init = [] {
    std::string s;
    for (int i = 0; i < 29; ++i) s += (i ? "," : "") + std::string("0.1");
    return s;
  }();
  std::vector<std::string> args = {PAMOR_DDS_G1_PEER, "--domain", "11", "--iface", "lo", "--duration", "20",
                                   "--log", log, "--initial", init, "--simulator"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

TEST(G1Link, HostileFramesReachTheWireOnlyAsSafeCommands) {
  if (!std::getenv("PAMOR_NETNS_INSIDE")) GTEST_SKIP() << "run through scripts/netns.sh";
  const char* dir = std::getenv("PAMOR_DDS_TEST_DIR");
  const std::string log = std::string(dir ? dir : "/tmp") + "/hostile.csv";
  std::system(("mkdir -p '" + std::string(dir ? dir : "/tmp") + "'").c_str());
  const pid_t peer = spawn_peer(log);
  ASSERT_GT(peer, 0);

  SafetyFilter safety(default_safety_config(CommandMode::lowcmd, 500.0));
  {
    dds::G1LinkOptions o;
    o.domain = {11, "lo"};
    o.mode = CommandMode::lowcmd;
    dds::G1Link link(o);
    JointState st;
    ASSERT_TRUE(link.wait_for_state(5.0, st));
    EXPECT_TRUE(link.peer_is_simulator());
    EXPECT_FLOAT_EQ(st.q[18], 0.1f);
    const auto t0 = std::chrono::steady_clock::now();
    while (link.command_subscribers() == 0 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(link.command_subscribers(), 1u);

    HostileSource source;
    std::atomic<bool> stop{false};
    std::thread stopper([&] {
      std::this_thread::sleep_for(std::chrono::seconds(5));
      stop.store(true);
    });
    const SafeLoopResult r = run_safe_control_loop(source, safety, link, stop, SafeLoopOptions{});
    stopper.join();
    EXPECT_GT(r.states_fresh, 0u);
    EXPECT_EQ(link.counters().send_failed, 0u);
    EXPECT_EQ(link.counters().values_replaced, 0u);  // the filter let nothing non-finite through
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last messages arrive
  }
  kill(peer, SIGTERM);
  int status = 0;
  waitpid(peer, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  std::ifstream in(log);
  std::string line;
  std::getline(in, line);  // header
  const auto& cfg = safety.config();
  std::size_t n = 0, at_limit = 0;
  std::vector<double> prev;
  while (std::getline(in, line)) {
    std::vector<std::string> cell;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cell.push_back(c);
    ASSERT_EQ(cell.size(), 6u + 29u * 6u);
    ASSERT_EQ(cell[1], "lowcmd");
    ASSERT_EQ(cell[2], "1") << "the peer's CRC disagrees, message " << n;
    std::vector<double> q(29);
    for (std::size_t i = 0; i < 29; ++i) {
      q[i] = std::stod(cell[6 + 6 * i]);
      const double kp = std::stod(cell[6 + 6 * i + 2]);
      ASSERT_TRUE(std::isfinite(q[i]) && std::isfinite(kp)) << "message " << n << " joint " << i;
      const double lo = g1::kJoints[i].lower + cfg.position_margin, hi = g1::kJoints[i].upper - cfg.position_margin;
      ASSERT_GE(q[i], lo - 1e-5) << "message " << n << " joint " << i;
      ASSERT_LE(q[i], hi + 1e-5) << "message " << n << " joint " << i;
      at_limit += std::fabs(q[i] - lo) < 1e-4 || std::fabs(q[i] - hi) < 1e-4;
      if (!prev.empty()) {
        ASSERT_LE(std::fabs(q[i] - prev[i]) * 500.0, cfg.max_velocity * 1.001) << "message " << n;
      }
    }
    prev = q;
    ++n;
  }
  EXPECT_GT(n, 2000u);  // 500 Hz for ~5.5 s; best effort on loopback loses none in practice
  EXPECT_GT(at_limit, 0u);  // the ±5 rad targets drove joints to their limits, not past them
  EXPECT_GT(safety.counters().non_finite_frames, 0u);
  EXPECT_GT(safety.counters().position_clamps, 0u);
  EXPECT_TRUE(safety.finished());
}

}  // namespace
