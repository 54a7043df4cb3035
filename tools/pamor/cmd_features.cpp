#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "motion_input.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/motion/features.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"

namespace pamor::cli {

int cmd_features(int argc, char** argv) {
  const Args args(argc, argv, command_spec("features"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const std::string in = args.str("--in"), out = args.str("--out");
  if (args.flag("--decode")) {
    if (args.has("--fps")) throw UsageError("--decode reads 20 Hz features; --fps does not apply");
    const NumericTable t = read_numeric_csv(in, kFeatureDim, CsvHeader::kRequired);
    if (t.rows() == 0) throw Error(in + ": no feature frames");
    std::vector<FeatureFrame<double>> f(t.rows());
    for (std::size_t r = 0; r < t.rows(); ++r) std::copy(t.row(r), t.row(r) + kFeatureDim, f[r].begin());
    write_motion_csv(out, decode_features(f, kFeatureFps));
    return 0;
  }
  const std::string where = in;
  Motion m = resample(read_motion_input(in, args.get_double("--fps", Range::positive(kMaxFps))), kFeatureFps);
  if (m.frames.size() < 2) throw Error(where + ": too short: features need at least 2 frames at 20 Hz");
  const auto f = encode_features(m);
  std::vector<double> values;
  values.reserve(f.size() * kFeatureDim);
  for (const auto& fr : f) values.insert(values.end(), fr.begin(), fr.end());
  write_numeric_csv(out, feature_names(), values, kFeatureDim);
  return 0;
}

}  // namespace pamor::cli
