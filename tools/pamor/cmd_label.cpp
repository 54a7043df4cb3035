#include <fstream>
#include <sstream>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "pamor/affect/va_labeller.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/motion/features.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"

namespace pamor::cli {
namespace {

// A clip at the labeller's 20 Hz, checked to have enough frames.
std::vector<Pose> frames_at_20hz(const std::string& path, double fps) {
  const Motion m = resample(read_motion_csv(path, fps), kFeatureFps);
  if (m.frames.size() < affect::kFirstCueFrame + 1)
    throw Error(path + ": too short: the labeller needs at least 3 frames at 20 Hz, got " + std::to_string(m.frames.size()));
  return m.frames;
}

affect::VaStats read_stats(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  return affect::parse_va_stats(text.str(), path);
}

}  // namespace

int cmd_label(int argc, char** argv) {
  const Args args(argc, argv, command_spec("label"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const std::string in = args.str("--in"), out = args.str("--out");
  const double fps = args.get_double("--fps", Range::positive(kMaxFps));
  if (args.has("--primitives") && args.str("--primitives") == out) throw UsageError("--primitives and --out name the same file");
  const bool with_va = args.has("--stats");
  const affect::VaStats stats = with_va ? read_stats(args.str("--stats")) : affect::VaStats{};
  const std::vector<affect::Cues> rows = affect::compute_cues(frames_at_20hz(in, fps), kFeatureFps, in);

  std::vector<std::string> header{"frame"};
  for (const char* c : affect::kCueNames) header.emplace_back(c);
  if (with_va) header.insert(header.end(), {"v", "a"});
  const std::size_t cols = header.size();

  std::vector<double> values;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    values.push_back(double(i + affect::kFirstCueFrame));
    for (std::size_t c = 0; c < affect::kNumCues; ++c) values.push_back(affect::cue(rows[i], c));
    if (with_va) {
      const affect::VaLabel l = affect::label_frame(rows[i], stats);
      values.insert(values.end(), {l.v, l.a});
    }
  }

  std::vector<double> prim;
  std::vector<std::string> prim_header{"primitive", "first_frame"};
  const std::size_t n_prim = affect::num_primitives(rows.size());
  if (args.has("--primitives")) {
    for (const char* c : affect::kCueNames) prim_header.emplace_back(c);
    if (with_va) prim_header.insert(prim_header.end(), {"v", "a"});
    const std::vector<affect::VaLabel> labels = with_va ? affect::label_primitives(rows, stats) : std::vector<affect::VaLabel>{};
    for (std::size_t k = 0; k < n_prim; ++k) {
      prim.push_back(double(k));
      prim.push_back(double(k * affect::kPrimitiveStride));
      for (std::size_t c = 0; c < affect::kNumCues; ++c) {
        double sum = 0;
        for (std::size_t j = 0; j < affect::kFutureFrames; ++j) sum += affect::cue(rows[k * affect::kPrimitiveStride + j], c);
        prim.push_back(sum / double(affect::kFutureFrames));
      }
      if (with_va) prim.insert(prim.end(), {labels[k].v, labels[k].a});
    }
  }
  // Both outputs are complete in memory before either file is written.
  write_numeric_csv(out, header, values, cols);
  if (args.has("--primitives")) write_numeric_csv(args.str("--primitives"), prim_header, prim, prim_header.size());
  std::printf("pamor label: %zu frames at 20 Hz, %zu primitives -> %s\n", rows.size(), n_prim, out.c_str());
  return 0;
}

int cmd_stats(int argc, char** argv) {
  const Args args(argc, argv, command_spec("stats"));
  const double fps = args.get_double("--fps", Range::positive(kMaxFps));
  const std::string out = args.str("--out");
  if (args.positional().empty()) throw UsageError("give at least one motion CSV");
  std::vector<std::vector<affect::Cues>> clips;
  std::size_t frames = 0;
  for (const std::string& path : args.positional()) {
    clips.push_back(affect::compute_cues(frames_at_20hz(path, fps), kFeatureFps, path));
    frames += clips.back().size();
  }
  const affect::VaStats stats = affect::compute_va_stats(clips);
  AtomicFileWriter w(out);
  w.stream() << affect::va_stats_to_json(stats) << '\n';
  w.commit();
  std::printf("pamor stats: %zu clips, %zu frames at 20 Hz -> %s\n", clips.size(), frames, out.c_str());
  return 0;
}

}  // namespace pamor::cli
