// read_frame_log (docs/lcm.md, "Recording").
#include "pamor/lcm/frame_log.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>
#include <cmath>
#include <algorithm>
#include <memory>

#include "pamor/util/error.hpp"

namespace pamor::lcm {

namespace {

// An event on disk: sync word (4), event number (8), timestamp (8), channel length (4), data
// length (4), then the channel and the data (lcm-logger's format).
constexpr long kEventHeaderBytes = 28;

long file_size(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw Error(path + ": cannot open for reading");
  std::fseek(f, 0, SEEK_END);
  const long n = std::ftell(f);
  std::fclose(f);
  return n;
}

bool starts_with_sync_word(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  unsigned char b[4] = {0, 0, 0, 0};
  const bool ok = std::fread(b, 1, 4, f) == 4 && b[0] == 0xED && b[1] == 0xA1 && b[2] == 0xDA && b[3] == 0x01;
  std::fclose(f);
  return ok;
}

bool has_hash(const ::lcm::LogEvent& e, std::int64_t hash) {
  if (e.datalen < 8) return false;
  const auto* p = static_cast<const unsigned char*>(e.data);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return v == static_cast<std::uint64_t>(hash);
}

// lcm-gen's C++ decoder takes a string's length as given: 0 or less makes it call
// std::string::assign with length - 1 (a std::length_error, or signed overflow at INT32_MIN). The
// two strings end status_t; their lengths are checked here before that decoder runs (each empty
// string costs 4 + 1 bytes, so the fixed fields take the rest of an empty message's size).
bool status_strings_fit(const ::lcm::LogEvent& e) {
  static const long fixed = long(pamor::status_t{}.getEncodedSize()) - 2 * 5;
  const auto* p = static_cast<const unsigned char*>(e.data);
  long pos = fixed;
  for (int i = 0; i < 2; ++i) {
    if (long(e.datalen) - pos < 4) return false;
    const auto len = static_cast<std::int32_t>((std::uint32_t(p[pos]) << 24) | (std::uint32_t(p[pos + 1]) << 16) |
                                               (std::uint32_t(p[pos + 2]) << 8) | std::uint32_t(p[pos + 3]));
    pos += 4;
    if (len < 1 || len > long(e.datalen) - pos) return false;
    pos += len;
  }
  return true;
}

// Walks the event headers before LCM's reader sees the file. That reader allocates whatever data
// length a header declares and, where a file does not start with the sync word, searches forward
// for one: a few hostile bytes could make it allocate gigabytes. Here every event must start where
// the one before ended, with the sync word, and fit in the file; LCM's reader then only ever
// allocates lengths the file holds. The messages are those of the checks in read_frame_log (an
// event not followed by a sync word is not complete, as LCM's reader has it).
void check_event_framing(const std::string& path, long size) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw Error(path + ": cannot open for reading");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> close(f, &std::fclose);
  auto be32 = [](const unsigned char* b) {
    return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
  };
  auto corrupt = [&](long from, std::uint64_t complete) {
    return Error(path + ": truncated or corrupt LCM log: the " + std::to_string(size - from) + " bytes from byte " +
                 std::to_string(from) + " (after " + std::to_string(complete) + " complete events) are not a complete event");
  };
  long pos = 0, previous = 0;
  std::uint64_t events = 0;
  while (pos < size) {
    unsigned char h[kEventHeaderBytes] = {};
    const std::size_t want = std::size_t(std::min<long>(size - pos, kEventHeaderBytes));
    const std::size_t got = std::fseek(f, pos, SEEK_SET) == 0 ? std::fread(h, 1, want, f) : 0;
    if (got < 4 || be32(h) != 0xEDA1DA01u) {
      if (events == 0) throw Error(path + ": not an LCM log (it does not start with LCM's sync word 0xEDA1DA01)");
      throw corrupt(previous, events - 1);  // the event before has no sync word after it
    }
    if (got < sizeof h) throw corrupt(pos, events);
    const std::uint32_t channel = be32(h + 20), data = be32(h + 24);
    if (channel > 0x7fffffffu || data > 0x7fffffffu || std::uint64_t(channel) + data > std::uint64_t(size - pos - kEventHeaderBytes))
      throw corrupt(pos, events);
    previous = pos;
    pos += kEventHeaderBytes + long(channel) + long(data);
    ++events;
  }
}

}  // namespace

FrameLog read_frame_log(const std::string& path, const std::string& channel) {
  const long size = file_size(path);
  check_event_framing(path, size);
  ::lcm::LogFile file(path, "r");
  if (!file.good()) throw Error(path + ": cannot open as an LCM log");
  FrameLog log;
  long end_of_last = 0;  // where the last complete event ended
  bool have_sequence = false;
  std::int64_t last_sequence = 0;
  for (;;) {
    const ::lcm::LogEvent* e = file.readNextEvent();
    if (e == nullptr) break;
    const long pos = std::ftell(file.getFilePtr());
    // The reader skips bytes until the next sync word: an event that does not start where the
    // one before ended means bytes in between, which a log written by lcm-logger never has.
    if (pos != end_of_last + kEventHeaderBytes + long(e->channel.size()) + long(e->datalen))
      throw Error(path + ": corrupt LCM log: " +
                  std::to_string(pos - end_of_last - kEventHeaderBytes - long(e->channel.size()) - long(e->datalen)) +
                  " stray bytes before the event ending at byte " + std::to_string(pos));
    end_of_last = pos;
    ++log.events;
    if (has_hash(*e, pamor::status_t::getHash()) && status_strings_fit(*e)) {
      pamor::status_t s;
      if (s.decode(e->data, 0, e->datalen) == e->datalen) log.status_rate_hz = s.rate_hz;
    }
    if (e->channel != channel) {
      ++log.other_channels;
      continue;
    }
    pamor::frame_t f;
    if (!has_hash(*e, pamor::frame_t::getHash()) || f.decode(e->data, 0, e->datalen) != e->datalen) {
      ++log.not_frames;
      continue;
    }
    if (have_sequence && f.sequence <= last_sequence) {
      ++log.out_of_order;
      continue;
    }
    if (have_sequence && f.sequence > last_sequence + 1) log.gaps.push_back({last_sequence, f.sequence});
    have_sequence = true;
    last_sequence = f.sequence;
    log.frames.push_back(f);
  }
  if (end_of_last != size) {
    if (log.events == 0 && !starts_with_sync_word(path))
      throw Error(path + ": not an LCM log (it does not start with LCM's sync word 0xEDA1DA01)");
    throw Error(path + ": truncated or corrupt LCM log: the " + std::to_string(size - end_of_last) + " bytes from byte " +
                std::to_string(end_of_last) + " (after " + std::to_string(log.events) + " complete events) are not a complete event");
  }
  return log;
}

double measured_rate(const FrameLog& log) noexcept {
  if (log.frames.size() < 2) return 0.0;
  // In double throughout: the spans of arbitrary int64 stamps in a log need not fit in an int64.
  auto span = [](std::int64_t to, std::int64_t from) { return double(to) - double(from); };
  // The median interval of consecutive frames: it does not mind a stepped wall clock.
  auto median_rate = [&]() {
    std::vector<double> steps;
    try {
      steps.reserve(log.frames.size() - 1);
    } catch (...) {
      return 0.0;
    }
    for (std::size_t i = 1; i < log.frames.size(); ++i) {
      const double ds = span(log.frames[i].sequence, log.frames[i - 1].sequence), du = span(log.frames[i].utime, log.frames[i - 1].utime);
      if (ds == 1.0 && du > 0.0) steps.push_back(du);
    }
    if (steps.empty()) return 0.0;
    std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
    return 1e6 / steps[steps.size() / 2];
  };
  const pamor::frame_t& a = log.frames.front();
  const pamor::frame_t& b = log.frames.back();
  const double du = span(b.utime, a.utime);
  if (!(du > 0.0)) return median_rate();  // no time passed overall (a clock stepped back)
  const double overall = span(b.sequence, a.sequence) * 1e6 / du;
  // The sender's wall clock may have been stepped (NTP) during the log: then the span misleads.
  // Where the two disagree by more than 1 %, the median is the rate.
  const double median = median_rate();
  return median > 0.0 && std::abs(median - overall) > 0.01 * median ? median : overall;
}

Pose pose_of(const pamor::frame_t& f) {
  Pose p;
  p.root_pos = {double(f.root_pos[0]), double(f.root_pos[1]), double(f.root_pos[2])};
  p.root_rot = Quat<double>(double(f.root_quat[3]), double(f.root_quat[0]), double(f.root_quat[1]), double(f.root_quat[2]));
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) p.q[j] = double(f.q[j]);
  return p;
}

}  // namespace pamor::lcm
