// Domain, Writer and Reader on a private DDS domain over lo (ctest runs this binary inside a
// network namespace of its own, scripts/netns.sh): setup errors, matching, take_latest's newest
// sample; then the library against tests/g1_peer.c, an independent C peer playing an ideal G1:
// the state it publishes reads back as --initial, and every command we send arrives with a
// correct CRC and moves its reported joints.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pamor/dds/channel.hpp"
#include "pamor/dds/messages.hpp"
#include "pamor/util/error.hpp"

extern char** environ;

namespace {

using namespace pamor;
using namespace std::chrono_literals;
using pamor::dds::LowCmd;
using pamor::dds::LowState;
using Clock = std::chrono::steady_clock;

constexpr std::uint32_t kDomain = 97;

dds::DomainConfig loopback() { return dds::DomainConfig{kDomain, "lo"}; }

// Polls `done` every millisecond until it holds or `limit` passes.
template <class F>
bool wait_for(F done, std::chrono::milliseconds limit) {
  const auto end = Clock::now() + limit;
  while (Clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(1ms);
  }
  return done();
}

std::string work_dir() {
  const char* d = std::getenv("PAMOR_DDS_TEST_DIR");
  std::string dir = d != nullptr ? d : testing::TempDir() + "pamor_dds_test_channel";
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

LowCmd command_with(float base, std::uint8_t mode_pr) {
  runtime::JointCommand c;
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    c.q[i] = base + 0.01f * float(i);
    c.kp[i] = 40.0f;
    c.kd[i] = 1.0f;
    c.enabled[i] = true;
  }
  c.weight = 0.5f;
  LowCmd m;
  dds::fill_lowcmd(c, runtime::CommandMode::lowcmd, mode_pr, 5, m);
  return m;
}

TEST(DdsChannel, SetupErrorsAreClear) {
  try {
    dds::Domain d(dds::DomainConfig{kDomain, "nosuchif0"});
    FAIL() << "a missing interface must throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nosuchif0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dds::Domain(dds::DomainConfig{233, "lo"}), Error);
  EXPECT_THROW(dds::Domain(dds::DomainConfig{kDomain, "lo\"/><x"}), Error);
  dds::Domain d(loopback());
  try {
    dds::Domain again(loopback());
    FAIL() << "a second Domain on the same id with an interface must throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("already"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dds::Writer<LowCmd>(d, ""), Error);
}

TEST(DdsChannel, WriterAndReaderMatchAndTheNewestIsTaken) {
  dds::Domain d(loopback());
  EXPECT_GT(d.participant(), 0);
  dds::Writer<LowCmd> w(d, dds::kLowCmdTopic);
  dds::Reader<LowCmd> r(d, dds::kLowCmdTopic);
  ASSERT_TRUE(wait_for([&] { return w.matched_readers() == 1 && r.matched_writers() == 1; }, 5000ms));

  LowCmd out;
  std::memset(&out, 0, sizeof out);
  out.mode_pr = 9;
  EXPECT_EQ(r.take_latest(out), 0u);
  EXPECT_EQ(out.mode_pr, 9) << "untouched when nothing is new";

  // Three commands written back to back: only the newest is kept (KEEP_LAST 1) and returned.
  const LowCmd a = command_with(0.1f, 1), b = command_with(0.2f, 2), c = command_with(0.3f, 3);
  ASSERT_TRUE(w.write(a));
  ASSERT_TRUE(w.write(b));
  ASSERT_TRUE(w.write(c));
  std::size_t taken = 0;
  ASSERT_TRUE(wait_for([&] { return (taken = r.take_latest(out)) > 0; }, 2000ms));
  EXPECT_GE(taken, 1u);
  EXPECT_EQ(out.mode_pr, 3);
  EXPECT_EQ(out.motor_cmd[5].q, c.motor_cmd[5].q);
  EXPECT_EQ(std::memcmp(&out.motor_cmd, &c.motor_cmd, sizeof c.motor_cmd), 0);
  EXPECT_EQ(out.crc, c.crc);
  runtime::JointCommand rc;
  EXPECT_EQ(dds::read_lowcmd(out, true, rc), dds::MessageCheck::ok);
  EXPECT_EQ(r.take_latest(out), 0u) << "taken once only";

  // The state topic the same way; a reader on another topic sees nothing of it.
  dds::Writer<LowState> ws(d, dds::kLowStateTopic);
  dds::Reader<LowState> rs(d, dds::kLowStateTopic);
  dds::Reader<LowCmd> other(d, dds::kArmSdkTopic);
  ASSERT_TRUE(wait_for([&] { return ws.matched_readers() == 1; }, 5000ms));
  runtime::JointState s;
  s.q[7] = 0.42f;
  s.tick = 77;
  LowState sm;
  dds::fill_lowstate(s, true, sm);
  ASSERT_TRUE(ws.write(sm));
  LowState got;
  ASSERT_TRUE(wait_for([&] { return rs.take_latest(got) > 0; }, 2000ms));
  runtime::JointState back;
  ASSERT_EQ(dds::read_lowstate(got, back), dds::MessageCheck::ok);
  EXPECT_EQ(back.q[7], 0.42f);
  EXPECT_EQ(back.tick, 77u);
  EXPECT_TRUE(dds::is_simulator(got));
  LowCmd none;
  EXPECT_EQ(other.take_latest(none), 0u);
  EXPECT_EQ(other.matched_writers(), 0u);
}

// No interface named: CycloneDDS picks one itself, which outside the namespace would be a real
// network, so this case runs only inside scripts/netns.sh (where lo is all there is).
TEST(DdsChannel, DefaultInterfaceInsideTheNamespace) {
  const char* inside = std::getenv("PAMOR_NETNS_INSIDE");
  if (inside == nullptr || std::string(inside) != "1") GTEST_SKIP() << "only inside scripts/netns.sh";
  dds::Domain d(dds::DomainConfig{kDomain + 1, ""});
  dds::Domain same(dds::DomainConfig{kDomain + 1, ""});  // implicit domains may be shared
  dds::Writer<LowState> w(d, dds::kLowStateTopic);
  dds::Reader<LowState> r(same, dds::kLowStateTopic);
  ASSERT_TRUE(wait_for([&] { return w.matched_readers() == 1 && r.matched_writers() == 1; }, 5000ms));
  LowState m;
  dds::fill_lowstate(runtime::JointState{}, false, m);
  ASSERT_TRUE(w.write(m));
  LowState out;
  EXPECT_TRUE(wait_for([&] { return r.take_latest(out) > 0; }, 2000ms));
}

// Unitree's peers may be configured either way: our writer must serve reliable and best-effort
// readers, our reader must take from reliable and best-effort writers.
TEST(DdsChannel, MatchesPeersOfEitherReliability) {
  dds::Domain d(loopback());
  dds::Writer<LowCmd> w(d, dds::kLowCmdTopic);
  dds::Reader<LowCmd> r(d, dds::kLowCmdTopic);
  const dds_entity_t topic =
      dds_create_topic(d.participant(), &unitree_hg_msg_dds__LowCmd__desc, dds::kLowCmdTopic, nullptr, nullptr);
  ASSERT_GT(topic, 0);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  const dds_entity_t reliable_reader = dds_create_reader(d.participant(), topic, q, nullptr);
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  const dds_entity_t best_effort_writer = dds_create_writer(d.participant(), topic, q, nullptr);
  dds_delete_qos(q);
  ASSERT_GT(reliable_reader, 0);
  ASSERT_GT(best_effort_writer, 0);
  EXPECT_TRUE(wait_for([&] { return w.matched_readers() == 2 && r.matched_writers() == 2; }, 5000ms))
      << "writer matches " << w.matched_readers() << " readers, reader " << r.matched_writers() << " writers";
  // The DDS rule the choice rests on: a reliable reader ignores a best-effort writer.
  dds_subscription_matched_status_t st{};
  ASSERT_EQ(dds_get_subscription_matched_status(reliable_reader, &st), DDS_RETCODE_OK);
  EXPECT_EQ(st.current_count, 1u);

  const LowCmd m = command_with(0.7f, 4);
  ASSERT_EQ(dds_write(best_effort_writer, &m), DDS_RETCODE_OK);
  LowCmd out;
  ASSERT_TRUE(wait_for([&] { return r.take_latest(out) > 0; }, 2000ms));
  EXPECT_EQ(out.mode_pr, 4);
  dds_delete(best_effort_writer);
  dds_delete(reliable_reader);
  dds_delete(topic);
}

// --- against the independent C peer -------------------------------------------------------------

struct Peer {
  pid_t pid = -1;
  std::string out;

  Peer(const std::vector<std::string>& args, const std::string& stdout_path) : out(stdout_path) {
    std::vector<char*> argv;
    std::vector<std::string> all{PAMOR_DDS_G1_PEER};
    all.insert(all.end(), args.begin(), args.end());
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  bool running() const { return pid > 0 && ::kill(pid, 0) == 0 && !exited_; }
  // Waits for the exit status (SIGKILL after `limit`); -1 where it did not exit normally.
  int wait(std::chrono::milliseconds limit) {
    int status = 0;
    const auto end = Clock::now() + limit;
    while (true) {
      const pid_t r = ::waitpid(pid, &status, WNOHANG);
      if (r == pid) break;
      if (Clock::now() > end) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(5ms);
    }
    exited_ = true;
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string output() const {
    std::ifstream f(out);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  ~Peer() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
  bool exited_ = false;
};

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string initial_list(const float* q) {
  std::string s;
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.9g", i ? "," : "", double(q[i]));
    s += buf;
  }
  return s;
}

TEST(DdsChannel, IdealG1PeerInteroperates) {
  const std::string dir = work_dir();
  const std::string log = dir + "/peer.csv";
  float initial[g1::kNumJoints];
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) initial[i] = 0.1f * float(i) - 1.0f;

  dds::Domain d(loopback());
  dds::Reader<LowState> state(d, dds::kLowStateTopic);
  dds::Writer<LowCmd> lowcmd(d, dds::kLowCmdTopic);
  dds::Writer<LowCmd> arm(d, dds::kArmSdkTopic);

  Peer peer({"--domain", std::to_string(kDomain), "--iface", "lo", "--duration", "20", "--log", log, "--initial",
             initial_list(initial), "--rate", "500"},
            dir + "/peer.out");
  ASSERT_GT(peer.pid, 0) << "cannot start " << PAMOR_DDS_G1_PEER;

  // The published state reads back as --initial, with a valid CRC.
  LowState sm;
  ASSERT_TRUE(wait_for([&] { return state.take_latest(sm) > 0; }, 10000ms)) << peer.output();
  runtime::JointState s;
  ASSERT_EQ(dds::read_lowstate(sm, s), dds::MessageCheck::ok);
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) EXPECT_EQ(s.q[i], initial[i]) << i;
  EXPECT_EQ(s.mode_machine, 5);
  EXPECT_EQ(s.mode_pr, 0);
  EXPECT_FALSE(dds::is_simulator(sm));
  const std::uint32_t tick0 = s.tick;
  ASSERT_TRUE(wait_for([&] { return state.take_latest(sm) > 0 && dds::read_lowstate(sm, s) == dds::MessageCheck::ok && s.tick > tick0 + 20; }, 2000ms))
      << "the tick counts milliseconds";

  // Commands: every one is logged with a correct CRC and the reported joints follow the last.
  ASSERT_TRUE(wait_for([&] { return lowcmd.matched_readers() == 1 && arm.matched_readers() == 1; }, 5000ms));
  constexpr int kCommands = 25;
  std::vector<LowCmd> sent;
  for (int k = 0; k < kCommands; ++k) {
    sent.push_back(command_with(0.02f * float(k), 0));
    ASSERT_TRUE(lowcmd.write(sent.back()));
    std::this_thread::sleep_for(4ms);
  }
  const LowCmd& last = sent.back();
  ASSERT_TRUE(wait_for(
      [&] {
        return state.take_latest(sm) > 0 && dds::read_lowstate(sm, s) == dds::MessageCheck::ok &&
               s.q[0] == last.motor_cmd[0].q && s.q[28] == last.motor_cmd[28].q;
      },
      2000ms))
      << "the ideal robot's q did not jump to the command";

  // The arm SDK: joints 12..28 blended by the weight over --initial; the legs keep the lowcmd's q.
  runtime::JointCommand ac;
  for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
    ac.q[i] = 1.0f;
    ac.kp[i] = 60.0f;
    ac.kd[i] = 1.5f;
    ac.enabled[i] = true;
  }
  ac.weight = 0.5f;
  LowCmd am;
  dds::fill_lowcmd(ac, runtime::CommandMode::arm_sdk, 0, 5, am);
  ASSERT_TRUE(arm.write(am));
  ASSERT_TRUE(wait_for(
      [&] {
        return state.take_latest(sm) > 0 && dds::read_lowstate(sm, s) == dds::MessageCheck::ok &&
               std::abs(s.q[20] - (0.5f * initial[20] + 0.5f)) < 1e-6f;
      },
      2000ms));
  for (std::size_t i = 12; i < g1::kNumJoints; ++i) EXPECT_NEAR(s.q[i], 0.5f * initial[i] + 0.5f, 1e-6f) << i;
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(s.q[i], last.motor_cmd[i].q) << i;

  ::kill(peer.pid, SIGTERM);
  ASSERT_EQ(peer.wait(5000ms), 0) << peer.output();
  const std::string summary = peer.output();
  EXPECT_NE(summary.find("lowcmd 25 (crc failures 0), arm_sdk 1 (crc failures 0)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("stopped by signal"), std::string::npos) << summary;

  const auto rows = read_csv(log);
  ASSERT_EQ(rows.size(), std::size_t(1 + kCommands + 1)) << "a header, then one row per received message";
  ASSERT_EQ(rows[0].size(), 6u + 6u * 29u);
  EXPECT_EQ(rows[0][0], "t_s");
  EXPECT_EQ(rows[0][6], "q_0");
  EXPECT_EQ(rows[0][6 + 6 * 28 + 5], "mode_28");
  for (int k = 0; k < kCommands; ++k) {
    const auto& row = rows[std::size_t(1 + k)];
    ASSERT_EQ(row.size(), rows[0].size());
    EXPECT_EQ(row[1], "lowcmd");
    EXPECT_EQ(row[2], "1") << "crc_ok, row " << k;
    EXPECT_EQ(row[4], "5");
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) {
      EXPECT_EQ(std::strtof(row[6 + 6 * i].c_str(), nullptr), sent[std::size_t(k)].motor_cmd[i].q) << k << " " << i;
      EXPECT_EQ(std::strtof(row[6 + 6 * i + 2].c_str(), nullptr), 40.0f);
      EXPECT_EQ(row[6 + 6 * i + 5], "1");
    }
  }
  const auto& arm_row = rows.back();
  EXPECT_EQ(arm_row[1], "arm_sdk");
  EXPECT_EQ(arm_row[2], "1") << "fill_lowcmd sets the CRC on arm_sdk messages too";
  EXPECT_EQ(std::strtof(arm_row[5].c_str(), nullptr), 0.5f);
  EXPECT_EQ(arm_row[6 + 6 * 0 + 5], "0") << "legs are off in an arm_sdk message";
  EXPECT_EQ(arm_row[6 + 6 * 12 + 5], "1");
  EXPECT_LE(std::strtod(rows[1][0].c_str(), nullptr), std::strtod(arm_row[0].c_str(), nullptr));
}

TEST(DdsChannel, PeerBadCrcSimulatorAndStaleState) {
  const std::string dir = work_dir();
  dds::Domain d(loopback());
  dds::Reader<LowState> state(d, dds::kLowStateTopic);
  const auto started = Clock::now();
  Peer peer({"--domain", std::to_string(kDomain), "--iface", "lo", "--duration", "5", "--log", dir + "/peer_bad.csv",
             "--rate", "200", "--bad-crc-after", "0", "--stale-after", "2.5", "--simulator"},
            dir + "/peer_bad.out");
  ASSERT_GT(peer.pid, 0);
  LowState sm;
  ASSERT_TRUE(wait_for([&] { return state.take_latest(sm) > 0; }, 2400ms)) << peer.output();
  runtime::JointState s;
  s.tick = 12345;
  EXPECT_EQ(dds::read_lowstate(sm, s), dds::MessageCheck::bad_crc);
  EXPECT_EQ(s.tick, 12345u);
  EXPECT_TRUE(dds::is_simulator(sm));
  // Past --stale-after, with the peer still running: nothing new arrives.
  std::this_thread::sleep_until(started + 3200ms);
  state.take_latest(sm);
  std::this_thread::sleep_for(400ms);
  EXPECT_EQ(state.take_latest(sm), 0u) << "the peer went on publishing after --stale-after";
  EXPECT_TRUE(peer.running()) << "the peer should run until --duration";
  EXPECT_EQ(peer.wait(5000ms), 0) << peer.output();
  EXPECT_NE(peer.output().find("lowcmd 0"), std::string::npos) << peer.output();
}

}  // namespace
