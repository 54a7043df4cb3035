#include <algorithm>
#include <cmath>
#include <vector>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "motion_input.hpp"
#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/motion/motion_csv.hpp"
#include "pamor/motion/resample.hpp"

namespace pamor::cli {

namespace {

/// Height of the ankle-roll origin above the sole when the foot stands flat (docs/design.md §4).
constexpr double kAnkleHeightFlat = 0.036;

/// The vertical shift that puts the clip's feet on z = 0: the 5th percentile over frames of the
/// lower ankle keypoint goes to its flat-standing height. A percentile, not the minimum, so that one
/// tilted-foot frame does not lift the whole clip; not per frame, so jumps stay jumps.
double ground_shift(const Motion& m) {
  const G1Kinematics<double> fk;
  std::vector<double> lowest;
  lowest.reserve(m.frames.size());
  for (const Pose& p : m.frames) {
    const auto k = fk.keypoints(p);
    lowest.push_back(std::min(k[kLeftAnkle].z(), k[kRightAnkle].z()));
  }
  const std::size_t at = lowest.size() / 20;
  std::nth_element(lowest.begin(), lowest.begin() + std::ptrdiff_t(at), lowest.end());
  return kAnkleHeightFlat - lowest[at];
}

}  // namespace

int cmd_resample(int argc, char** argv) {
  const Args args(argc, argv, command_spec("resample"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const double fps_out = args.get_double("--fps-out", Range::positive(kMaxFps));
  const std::string in = args.str("--in"), out = args.str("--out");
  Motion m = resample(read_motion_input(in, args.get_double("--fps", Range::positive(kMaxFps))), fps_out);
  if (m.frames.empty()) throw Error(in + ": no frames at " + number_text(fps_out) + " fps");
  if (args.flag("--ground")) {
    const double dz = ground_shift(m);
    for (Pose& p : m.frames) p.root_pos.z() += dz;
  }
  write_motion_csv(out, m);
  return 0;
}

}  // namespace pamor::cli
