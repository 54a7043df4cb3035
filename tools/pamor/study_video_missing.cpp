// Stand-in for the stimulus videos in a build without the MuJoCo renderer: study make says why.
#include "pamor/util/error.hpp"
#include "study_video.hpp"

namespace pamor::cli::study {

struct VideoRenderer::Impl {};

std::string video_unavailable() {
  return "this build has no MuJoCo renderer (needs the MuJoCo plugin, EGL or OSMesa, and libpng; see docs/mujoco.md)";
}
VideoRenderer::VideoRenderer(const VideoSpec&) { throw Error("study make: " + video_unavailable()); }
VideoRenderer::~VideoRenderer() = default;
void VideoRenderer::write(const Motion&, const std::string&) {}

}  // namespace pamor::cli::study
