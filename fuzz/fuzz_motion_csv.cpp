// Motion CSV (include/pamor/motion/motion_csv.hpp): 36 numbers a row, quaternions normalised.
#include <cmath>
#include <sstream>

#include "fuzz_common.hpp"
#include "pamor/motion/motion_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(pamor::fuzz::as_text(data, size))};
  pamor::Motion m;
  try {
    m = pamor::read_motion_csv(in, "fuzz.csv", 20.0);
  } catch (const pamor::Error&) {
    return 0;
  }
  for (const pamor::Pose& p : m.frames) {
    if (!(std::abs(p.root_rot.norm() - 1.0) < 1e-9)) pamor::fuzz::finding("read_motion_csv: a quaternion is not unit");
    for (double q : p.q)
      if (!std::isfinite(q)) pamor::fuzz::finding("read_motion_csv: a non-finite joint angle was accepted");
  }
  return 0;
}
