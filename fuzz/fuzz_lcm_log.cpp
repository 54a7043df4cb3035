// An lcm-logger log as `pamor log2csv` reads it (plugins/lcm: read_frame_log, which checks the
// event framing and decodes pamor.frame_t and pamor.status_t with lcm-gen's code), and the
// generated frame_t decoder on the raw bytes. (lcm-gen's decoders of types with strings trust a
// string's length; the project runs them only behind its own checks, so they are not fed raw
// bytes here.)
#include <cmath>

#include "fuzz_common.hpp"
#include "pamor/lcm/frame_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor;
  static const std::string path = fuzz::scratch_dir() + "/fuzz.lcmlog";
  fuzz::write_file(path, fuzz::as_text(data, size));
  try {
    const lcm::FrameLog log = lcm::read_frame_log(path, lcm::kFrameChannel);
    for (const pamor::frame_t& f : log.frames) (void)lcm::pose_of(f);
    (void)lcm::measured_rate(log);
  } catch (const Error&) {
  }
  const int n = size > 0x7fffffff ? 0x7fffffff : int(size);
  pamor::frame_t f;
  (void)f.decode(data, 0, n);
  return 0;
}
