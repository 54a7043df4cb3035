// read_frame_log on logs written here with lcm::LogFile (the format lcm-logger writes): what is
// kept, what is skipped and counted, the gaps; and a clean error for a truncated log, stray bytes
// between events, and a file that is no log at all.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "pamor/lcm/frame_log.hpp"
#include "pamor/util/error.hpp"

namespace {

using namespace pamor;
namespace pl = pamor::lcm;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "pamor_lcm_" + name; }

template <class Msg> void write_event(::lcm::LogFile& log, const std::string& channel, const Msg& m, std::int64_t t) {
  std::vector<std::uint8_t> buf(std::size_t(m.getEncodedSize()));
  ASSERT_EQ(m.encode(buf.data(), 0, int(buf.size())), int(buf.size()));
  ::lcm::LogEvent e{};
  e.timestamp = t;
  e.channel = channel;
  e.datalen = int(buf.size());
  e.data = buf.data();
  ASSERT_EQ(log.writeEvent(&e), 0);
}

pamor::frame_t frame(std::int64_t seq) {
  pamor::frame_t f{};
  f.utime = 1'000'000'000 + seq * 20'000;  // 50 Hz
  f.sequence = seq;
  f.root_pos[2] = 0.75f;
  f.root_quat[3] = 1.0f;
  f.q[3] = 0.01f * float(seq);
  return f;
}

// Frames 0..9 without 4 and 5, then 3 again; a status_t, an event on another channel and a
// command_t on the frame channel.
std::string write_sample(const std::string& name) {
  const std::string path = temp_path(name);
  ::lcm::LogFile log(path, "w");
  EXPECT_TRUE(log.good());
  pamor::status_t s{};
  s.rate_hz = 50.0;
  s.model = "m";
  write_event(log, "PAMOR_STATUS", s, 1);
  for (std::int64_t q : {0, 1, 2, 3, 6, 7, 8, 9, 3}) write_event(log, "PAMOR_FRAME", frame(q), 2 + q);
  write_event(log, "OTHER", frame(10), 20);
  pamor::command_t c{};
  write_event(log, "PAMOR_FRAME", c, 21);
  return path;
}

std::vector<char> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_all(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}
std::string error_of(const std::string& path) {
  try {
    pl::read_frame_log(path, "PAMOR_FRAME");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(lcm_frame_log, keeps_frames_counts_the_rest_and_finds_gaps) {
  const pl::FrameLog log = pl::read_frame_log(write_sample("sample.lcmlog"), "PAMOR_FRAME");
  EXPECT_EQ(log.events, 12u);
  ASSERT_EQ(log.frames.size(), 8u);
  EXPECT_EQ(log.frames[4].sequence, 6);
  EXPECT_EQ(log.out_of_order, 1u);
  EXPECT_EQ(log.other_channels, 2u);  // the status and OTHER
  EXPECT_EQ(log.not_frames, 1u);
  ASSERT_EQ(log.gaps.size(), 1u);
  EXPECT_EQ(log.gaps[0].after, 3);
  EXPECT_EQ(log.gaps[0].next, 6);
  EXPECT_EQ(log.status_rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(pl::measured_rate(log), 50.0);
  const Pose p = pl::pose_of(log.frames[1]);
  EXPECT_DOUBLE_EQ(p.root_rot.w(), 1.0);
  EXPECT_FLOAT_EQ(float(p.q[3]), 0.01f);
  EXPECT_FLOAT_EQ(float(p.root_pos.z()), 0.75f);
}

TEST(lcm_frame_log, a_truncated_log_is_an_error) {
  const std::string path = write_sample("cut.lcmlog");
  std::vector<char> bytes = read_all(path);
  bytes.resize(bytes.size() - 10);
  write_all(path, bytes);
  const std::string e = error_of(path);
  EXPECT_NE(e.find("truncated or corrupt"), std::string::npos) << e;
  EXPECT_NE(e.find(path), std::string::npos) << e;
}

TEST(lcm_frame_log, stray_bytes_between_events_are_an_error) {
  const std::string path = write_sample("junk.lcmlog");
  std::vector<char> bytes = read_all(path);
  // After the second event (the status_t, then frame 0: 28 header bytes each, the channel, the data).
  pamor::status_t s{};
  s.model = "m";
  const std::size_t first = 28 + 12 + std::size_t(s.getEncodedSize());
  const std::size_t second = first + 28 + 11 + std::size_t(frame(0).getEncodedSize());
  bytes.insert(bytes.begin() + std::ptrdiff_t(second), {'j', 'u', 'n', 'k'});
  write_all(path, bytes);
  // LCM's reader refuses an event not followed by the next sync word: the log is good up to it.
  const std::string e = error_of(path);
  EXPECT_NE(e.find("truncated or corrupt LCM log: the " + std::to_string(bytes.size() - first) + " bytes from byte " +
                   std::to_string(first) + " (after 1 complete events)"),
            std::string::npos)
      << e;
}

TEST(lcm_frame_log, a_file_that_is_no_log_is_an_error) {
  const std::string path = temp_path("text.lcmlog");
  write_all(path, std::vector<char>(100, 'x'));
  EXPECT_NE(error_of(path).find("not an LCM log"), std::string::npos) << error_of(path);
  EXPECT_NE(error_of(temp_path("missing.lcmlog")).find("cannot open"), std::string::npos);
}

TEST(lcm_frame_log, an_empty_log_has_no_frames) {
  const std::string path = temp_path("empty.lcmlog");
  write_all(path, {});
  const pl::FrameLog log = pl::read_frame_log(path, "PAMOR_FRAME");
  EXPECT_EQ(log.events, 0u);
  EXPECT_TRUE(log.frames.empty());
  EXPECT_EQ(pl::measured_rate(log), 0.0);
}

}  // namespace

// Found by fuzzing (fuzz/regressions/lcm_log): LCM's own reader allocates whatever data length an
// event header declares; a 1 KB file declaring 180 MB is refused before that reader runs (the
// allocation itself is what the replay of fuzz/regressions/lcm_log checks, under AddressSanitizer's
// allocation limit; here, the message).
TEST(lcm_frame_log, a_data_length_beyond_the_file_is_refused_before_reading) {
  const std::string path = write_sample("huge.lcmlog");
  std::vector<char> bytes = read_all(path);
  // The first event's data length (bytes 24..27 of its header, big-endian) set to 0x0B000000.
  bytes[24] = 0x0B;
  bytes[25] = bytes[26] = bytes[27] = 0;
  write_all(path, bytes);
  const std::string e = error_of(path);
  EXPECT_NE(e.find("truncated or corrupt LCM log: the " + std::to_string(bytes.size()) + " bytes from byte 0 (after 0 complete events)"),
            std::string::npos)
      << e;
}

// Found by fuzzing: lcm-gen's decoder turns a string length of 0 into std::string::assign(p, -1).
// Such a status_t is not read (the rate stays unknown); the frames around it still are.
TEST(lcm_frame_log, a_status_with_a_zero_string_length_is_skipped) {
  const std::string path = temp_path("status0.lcmlog");
  {
    ::lcm::LogFile log(path, "w");
    pamor::status_t s{};
    s.rate_hz = 50.0;
    s.model = "m";
    write_event(log, "PAMOR_STATUS", s, 1);
    write_event(log, "PAMOR_FRAME", frame(0), 2);
  }
  std::vector<char> bytes = read_all(path);
  // The status event: 28 header bytes, the 12-byte channel, then the message; its model string's
  // length (4 bytes before "m\0") set to 0.
  const std::size_t model_len = 28 + 12 + std::size_t(pamor::status_t{}.getEncodedSize()) - 10;
  ASSERT_EQ(bytes[model_len + 3], 2);  // "m" and its NUL
  bytes[model_len + 3] = 0;
  write_all(path, bytes);
  const pl::FrameLog log = pl::read_frame_log(path, "PAMOR_FRAME");
  EXPECT_EQ(log.events, 2u);
  EXPECT_EQ(log.frames.size(), 1u);
  EXPECT_EQ(log.status_rate_hz, 0.0);
}

// Found by fuzzing: the rate of frames whose time stamps span more than an int64 holds.
TEST(lcm_frame_log, the_rate_of_extreme_time_stamps_does_not_overflow) {
  pl::FrameLog log;
  log.frames = {frame(0), frame(1)};
  log.frames[0].utime = std::numeric_limits<std::int64_t>::min();
  log.frames[1].utime = std::numeric_limits<std::int64_t>::max();
  EXPECT_GT(pl::measured_rate(log), 0.0);
  EXPECT_LT(pl::measured_rate(log), 1e-12);
}
