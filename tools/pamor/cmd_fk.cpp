#include "args.hpp"
#include "commands.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/motion/motion_csv.hpp"

namespace pamor::cli {

int cmd_fk(int argc, char** argv) {
  const Args args(argc, argv, {"--in", "--fps", "--out"}, {});
  const Motion m = read_motion_csv(args.str("--in"), args.number("--fps", true));
  std::vector<std::string> header;
  for (const char* name : kKeypointNames)
    for (const char* axis : {"_x", "_y", "_z"}) header.push_back(std::string(name) + axis);
  const G1Kinematics<double> fk;
  std::vector<double> values;
  values.reserve(m.frames.size() * 3 * kNumKeypoints);
  for (const Pose& p : m.frames)
    for (const Vec3<double>& k : fk.keypoints(p)) values.insert(values.end(), {k.x(), k.y(), k.z()});
  write_numeric_csv(args.str("--out"), header, values, 3 * kNumKeypoints);
  return 0;
}

}  // namespace pamor::cli
