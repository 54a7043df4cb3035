// BVH text (include/pamor/mocap/bvh.hpp): parse_bvh, then forward kinematics of the first and the
// last frame and every End Site, as `pamor retarget` reads a clip.
#include <cmath>

#include "fuzz_common.hpp"
#include "pamor/mocap/bvh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor::mocap;
  BvhClip clip;
  try {
    clip = parse_bvh(pamor::fuzz::as_text(data, size), "fuzz.bvh");
  } catch (const pamor::Error&) {
    return 0;
  }
  // What the parser promises of an accepted file.
  if (clip.joints.empty() || clip.num_frames == 0 || clip.motion.size() != clip.num_frames * clip.num_channels ||
      !(clip.frame_time > 0.0))
    pamor::fuzz::finding("parse_bvh accepted a clip that breaks its own invariants");
  std::size_t channels = 0;
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    const BvhJoint& j = clip.joints[i];
    if (j.first_channel != channels || (i == 0) != (j.parent < 0) || (j.parent >= int(i)))
      pamor::fuzz::finding("parse_bvh: joint order or channel columns are inconsistent");
    channels += j.channels.size();
  }
  if (channels != clip.num_channels) pamor::fuzz::finding("parse_bvh: channel count mismatch");
  BvhPose pose;
  const BvhImport conv;
  for (std::size_t t : {std::size_t(0), clip.num_frames - 1}) {
    bvh_pose(clip, t, conv, pose);
    for (std::size_t i = 0; i < clip.joints.size(); ++i) (void)bvh_end_site(clip, pose, i, conv);
  }
  return 0;
}
