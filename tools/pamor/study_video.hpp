// The user study's stimulus videos (`pamor study make --video`): each clip rendered offscreen in
// MuJoCo (the MuJoCo plugin's renderer) and encoded by an ffmpeg process as H.264 MP4, so that
// raters and study platforms play the same pictures on any device. Compiled with the renderer in
// study_video.cpp; without it study_video_missing.cpp says why there are no videos.
#pragma once

#include <memory>
#include <string>

#include "pamor/robot/robot_pose.hpp"

namespace pamor::cli::study {

struct VideoSpec {
  int width = 480, height = 600;  ///< even (H.264's 4:2:0 needs it)
  double fps = 30.0;              ///< the clip is resampled to this rate
};

/// Empty if this build and machine can make videos; otherwise why not (no renderer, no ffmpeg).
std::string video_unavailable();

/// Holds the GL context and scene, made once for a whole study.
class VideoRenderer {
 public:
  explicit VideoRenderer(const VideoSpec& spec);  ///< throws pamor::Error
  ~VideoRenderer();
  VideoRenderer(const VideoRenderer&) = delete;
  VideoRenderer& operator=(const VideoRenderer&) = delete;
  /// Renders `clip` and writes `path` (an .mp4); the camera follows the pelvis over the ground, at a
  /// fixed height, from the same side for every clip. Throws pamor::Error if ffmpeg fails; a failed
  /// file is removed.
  void write(const Motion& clip, const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pamor::cli::study
