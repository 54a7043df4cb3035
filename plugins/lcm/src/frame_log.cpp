// read_frame_log (docs/lcm.md, "Recording").
#include "pamor/lcm/frame_log.hpp"

#include <lcm/lcm-cpp.hpp>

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

}  // namespace

FrameLog read_frame_log(const std::string& path, const std::string& channel) {
  const long size = file_size(path);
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
    if (has_hash(*e, pamor::status_t::getHash())) {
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
  const pamor::frame_t& a = log.frames.front();
  const pamor::frame_t& b = log.frames.back();
  if (b.utime > a.utime) {
    const double overall = double(b.sequence - a.sequence) * 1e6 / double(b.utime - a.utime);
    // The sender's wall clock may have been stepped (NTP): then the span misleads. The median
    // interval of consecutive frames does not; where the two disagree by more than 1 %, use it.
    std::vector<double> steps;
    try {
      steps.reserve(log.frames.size() - 1);
    } catch (...) {
      return overall;
    }
    for (std::size_t i = 1; i < log.frames.size(); ++i) {
      const std::int64_t ds = log.frames[i].sequence - log.frames[i - 1].sequence, du = log.frames[i].utime - log.frames[i - 1].utime;
      if (ds == 1 && du > 0) steps.push_back(double(du));
    }
    if (steps.empty()) return overall;
    std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
    const double median = 1e6 / steps[steps.size() / 2];
    return std::abs(median - overall) > 0.01 * median ? median : overall;
  }
  std::vector<double> steps;  // no time passed overall (a clock stepped back): the median interval alone
  for (std::size_t i = 1; i < log.frames.size(); ++i) {
    const std::int64_t ds = log.frames[i].sequence - log.frames[i - 1].sequence, du = log.frames[i].utime - log.frames[i - 1].utime;
    if (ds == 1 && du > 0) steps.push_back(double(du));
  }
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
  return 1e6 / steps[steps.size() / 2];
}

Pose pose_of(const pamor::frame_t& f) {
  Pose p;
  p.root_pos = {double(f.root_pos[0]), double(f.root_pos[1]), double(f.root_pos[2])};
  p.root_rot = Quat<double>(double(f.root_quat[3]), double(f.root_quat[0]), double(f.root_quat[1]), double(f.root_quat[2]));
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) p.q[j] = double(f.q[j]);
  return p;
}

}  // namespace pamor::lcm
