#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "motion_input.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/motion/motion_csv.hpp"

namespace pamor::cli {

int cmd_fk(int argc, char** argv) {
  const Args args(argc, argv, command_spec("fk"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  const std::string out = args.str("--out");
  const Motion m = read_motion_input(args.str("--in"), args.get_double("--fps", Range::positive(kMaxFps)));
  std::vector<std::string> header;
  for (const char* name : kKeypointNames)
    for (const char* axis : {"_x", "_y", "_z"}) header.push_back(std::string(name) + axis);
  const G1Kinematics<double> fk;
  std::vector<double> values;
  values.reserve(m.frames.size() * 3 * kNumKeypoints);
  for (const Pose& p : m.frames)
    for (const Vec3<double>& k : fk.keypoints(p)) values.insert(values.end(), {k.x(), k.y(), k.z()});
  write_numeric_csv(out, header, values, 3 * kNumKeypoints);
  return 0;
}

}  // namespace pamor::cli
