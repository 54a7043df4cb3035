// pamor log2csv: the frames of an lcm-logger log as a motion CSV (docs/lcm.md, "Recording").
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/lcm/frame_log.hpp"
#include "pamor/motion/features.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"

namespace pamor::cli {

namespace {

bool finite_frame(const pamor::frame_t& f) {
  for (float x : f.q)
    if (!std::isfinite(x)) return false;
  for (float x : f.root_pos)
    if (!std::isfinite(x)) return false;
  for (float x : f.root_quat)
    if (!std::isfinite(x)) return false;
  return true;
}

void write_stream_csv(const std::string& path, const lcm::FrameLog& log) {
  AtomicFileWriter w(path);
  std::ostream& o = w.stream();
  o << "sequence,utime,primitive,state,valence,arousal,valence_measured,arousal_measured,command\n";
  for (const pamor::frame_t& f : log.frames)
    o << f.sequence << ',' << f.utime << ',' << f.primitive << ',' << int(f.state) << ',' << format_number(f.valence) << ','
      << format_number(f.arousal) << ',' << format_number(f.valence_measured) << ',' << format_number(f.arousal_measured) << ','
      << f.command << '\n';
  w.commit();
}

}  // namespace

int cmd_log2csv(int argc, char** argv) {
  namespace ld = lcm_defaults;
  static_assert(ld::kLogFps == kFeatureFps, "log2csv's default rate is the features' rate");
  const Args args(argc, argv, command_spec("log2csv"));
  if (args.positional().size() != 1) throw UsageError(args.positional().empty() ? "which log? (IN.lcmlog)" : "one log at a time");
  const std::string in = args.positional()[0], out = args.str("--out");
  const std::string channel = args.str("--channel", ld::kFrameChannel);
  const double fps = args.get_double("--fps", ld::kLogFps, Range::positive(kMaxFps));
  const std::string stream_csv = args.str("--stream", "");

  const lcm::FrameLog log = lcm::read_frame_log(in, channel);
  if (log.frames.empty())
    throw Error(in + ": no pamor.frame_t on channel " + channel + " (" + std::to_string(log.events) + " events, " +
                std::to_string(log.other_channels) + " on other channels, " + std::to_string(log.not_frames) + " of other types)");
  const double measured = lcm::measured_rate(log);
  const double rate = log.status_rate_hz > 0.0 ? log.status_rate_hz : measured;
  if (!(rate > 0.0)) throw Error(in + ": cannot tell the stream's rate: one frame only, and no status_t");

  // One pose per sequence number from the first to the last frame; the missing ones are
  // interpolated between the frames either side.
  const std::int64_t first = log.frames.front().sequence, last = log.frames.back().sequence;
  Motion m;
  m.fps = rate;
  m.frames.reserve(std::size_t(last - first + 1));
  std::uint64_t missing = 0;
  for (std::size_t i = 0; i < log.frames.size(); ++i) {
    const pamor::frame_t& f = log.frames[i];
    if (!finite_frame(f)) throw Error(in + ": frame " + std::to_string(f.sequence) + ": a pose value is not finite");
    Pose p = lcm::pose_of(f);
    if (p.root_rot.norm() < 1e-6) throw Error(in + ": frame " + std::to_string(f.sequence) + ": root quaternion is zero");
    p.root_rot.normalize();
    if (i > 0) {
      const Pose& prev = m.frames.back();
      const std::int64_t span = f.sequence - log.frames[i - 1].sequence;
      for (std::int64_t k = 1; k < span; ++k) {
        m.frames.push_back(interpolate(prev, p, double(k) / double(span)));
        ++missing;
      }
    }
    m.frames.push_back(p);
  }
  const Motion written = std::fabs(fps - rate) < 1e-9 * rate ? m : resample(m, fps);
  if (written.frames.empty()) throw Error(in + ": the stream is too short for one frame at " + number_text(fps) + " fps");

  std::printf("%s: %zu frames on %s (sequence %lld..%lld), stream rate %s Hz (%s), measured from utime %.4f Hz\n", in.c_str(),
              log.frames.size(), channel.c_str(), (long long)first, (long long)last, number_text(rate).c_str(),
              log.status_rate_hz > 0.0 ? "status_t" : "utime", measured);
  std::printf("gaps: %zu (%llu frames missing, interpolated)", log.gaps.size(), (unsigned long long)missing);
  for (std::size_t g = 0; g < log.gaps.size() && g < 10; ++g)
    std::printf("%s %lld -> %lld", g ? "," : ":", (long long)log.gaps[g].after, (long long)log.gaps[g].next);
  std::printf("%s\n", log.gaps.size() > 10 ? ", ..." : "");
  std::printf("skipped: %llu events on other channels, %llu not frame_t, %llu out of order\n",
              (unsigned long long)log.other_channels, (unsigned long long)log.not_frames, (unsigned long long)log.out_of_order);
  if (!stream_csv.empty()) write_stream_csv(stream_csv, log);
  write_motion_csv(out, written);
  std::printf("wrote %s: %zu frames at %s fps\n", out.c_str(), written.frames.size(), number_text(fps).c_str());
  return 0;
}

}  // namespace pamor::cli
