// pamor send and pamor log2csv through the built program (memq:// only: nothing leaves the
// process): the output's shape, the motion CSV from a log written here with lcm::LogFile, and a
// clean failure (exit status, message, no file left behind) for each kind of bad input.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../../tests/support/cli_runner.hpp"
#include "pamor/lcm/messages.hpp"

namespace {

using pamor::test::run_cli;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "pamor_lcm_cli_" + name; }
bool exists(const std::string& path) { return std::ifstream(path).good(); }
std::size_t line_count(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

// 50 frames at 50 Hz, sequence 0..50 without 17; joint 0 moves linearly with the sequence.
std::string write_log(const std::string& name, bool truncate = false) {
  const std::string path = temp_path(name);
  {
    ::lcm::LogFile log(path, "w");
    for (std::int64_t seq = 0; seq <= 50; ++seq) {
      if (seq == 17) continue;
      pamor::frame_t f{};
      f.utime = 5'000'000 + seq * 20'000;
      f.sequence = seq;
      f.root_pos[2] = 0.75f;
      f.root_quat[3] = 1.0f;
      f.q[0] = 0.01f * float(seq);
      std::vector<std::uint8_t> buf(std::size_t(f.getEncodedSize()));
      f.encode(buf.data(), 0, int(buf.size()));
      ::lcm::LogEvent e{};
      e.timestamp = f.utime;
      e.channel = "PAMOR_FRAME";
      e.datalen = int(buf.size());
      e.data = buf.data();
      log.writeEvent(&e);
    }
  }
  if (truncate) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    bytes.resize(bytes.size() - 100);
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  }
  return path;
}

TEST(lcm_cli, send_builds_one_message) {
  const auto r = run_cli(PAMOR_EXE, "send --lcm-url memq:// --prompt 'wave right hand' --valence 0.5 --guidance 5,2,2 --hold");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "sent on PAMOR_COMMAND: prompt \"wave right hand\" valence 0.5 guidance 5,2,2 hold\n");
}

TEST(lcm_cli, send_refuses_bad_arguments) {
  for (const char* args : {"send --lcm-url memq://", "send --lcm-url memq:// --hold --stop", "send --lcm-url memq:// --valence 1.5",
                           "send --lcm-url memq:// --valence nan", "send --lcm-url memq:// --guidance 1,2",
                           "send --lcm-url memq:// --channel '' --stop", "send --lcm-url memq:// --prompt ''"}) {
    const auto r = run_cli(PAMOR_EXE, args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("usage: pamor send"), std::string::npos) << r.output;
  }
  const auto r = run_cli(PAMOR_EXE, "send --lcm-url memq:// --prompt " + std::string(256, 'a'));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--prompt must be 1..255 bytes, got 256"), std::string::npos) << r.output;
  const auto bad_url = run_cli(PAMOR_EXE, "send --lcm-url nonsense:// --stop");
  EXPECT_EQ(bad_url.status, 1) << bad_url.output;
  EXPECT_NE(bad_url.output.find("cannot open provider 'nonsense://'"), std::string::npos) << bad_url.output;
}

TEST(lcm_cli, log2csv_resamples_to_20_hz_and_reports_the_gap) {
  const std::string log = write_log("ok.lcmlog"), out = temp_path("ok.csv"), stream = temp_path("ok_stream.csv");
  const auto r = run_cli(PAMOR_EXE, "log2csv " + log + " --out " + out + " --stream " + stream);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(": 50 frames on PAMOR_FRAME (sequence 0..50), stream rate 50 Hz (utime)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gaps: 1 (1 frames missing, interpolated): 16 -> 18\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("skipped: 0 events on other channels, 0 not frame_t, 0 out of order\n"), std::string::npos) << r.output;
  // 51 sequence steps at 50 Hz span 1.0 s: 21 frames at 20 Hz.
  EXPECT_EQ(line_count(out), 21u);
  EXPECT_EQ(line_count(stream), 51u);  // header + 50 frames received
  std::ifstream in(out);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  // Frame 1 at 20 Hz is sequence 2.5 at 50 Hz: joint 0 = 0.025, column 8.
  EXPECT_EQ(first.substr(0, 22), "0,0,0.75,0,0,0,1,0,0,0");
  std::size_t col = 0, at = 0;
  while (col < 7 && (at = second.find(',', at) + 1) != 0) ++col;
  ASSERT_EQ(col, 7u) << second;
  EXPECT_NEAR(std::stod(second.substr(at)), 0.025, 1e-6) << second;

  const auto keep = run_cli(PAMOR_EXE, "log2csv " + log + " --out " + out + " --fps 50");
  ASSERT_EQ(keep.status, 0) << keep.output;
  EXPECT_EQ(line_count(out), 51u);  // every sequence number, the missing one interpolated
}

TEST(lcm_cli, log2csv_fails_cleanly) {
  const std::string out = temp_path("bad.csv");
  const auto cut = run_cli(PAMOR_EXE, "log2csv " + write_log("cut.lcmlog", true) + " --out " + out);
  EXPECT_EQ(cut.status, 1) << cut.output;
  EXPECT_NE(cut.output.find("truncated or corrupt LCM log"), std::string::npos) << cut.output;
  EXPECT_FALSE(exists(out));
  EXPECT_FALSE(exists(out + ".partial"));

  const auto channel = run_cli(PAMOR_EXE, "log2csv " + write_log("other.lcmlog") + " --out " + out + " --channel ELSEWHERE");
  EXPECT_EQ(channel.status, 1) << channel.output;
  EXPECT_NE(channel.output.find("no pamor.frame_t on channel ELSEWHERE (50 events, 50 on other channels"), std::string::npos)
      << channel.output;
  EXPECT_FALSE(exists(out));

  EXPECT_EQ(run_cli(PAMOR_EXE, "log2csv --out " + out).status, 2);
  EXPECT_EQ(run_cli(PAMOR_EXE, "log2csv " + temp_path("absent.lcmlog") + " --out " + out).status, 1);
  EXPECT_EQ(run_cli(PAMOR_EXE, "log2csv " + write_log("fps.lcmlog") + " --out " + out + " --fps 0").status, 2);
  EXPECT_FALSE(exists(out));
}

TEST(lcm_cli, serve_refuses_bad_arguments_before_loading) {
  const auto r = run_cli(PAMOR_EXE, "serve --model /nonexistent --transport dds --prompt walk");
  if (r.output.find("no runtime player") != std::string::npos) GTEST_SKIP() << r.output;
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--transport must be lcm"), std::string::npos) << r.output;
  EXPECT_EQ(run_cli(PAMOR_EXE, "serve --model /nonexistent --transport lcm --prompt walk --rate 10").status, 2);
}

}  // namespace
