// Offscreen rendering of the G1 in MuJoCo without a display: an EGL surfaceless or OSMesa GL
// context (chosen at configure time, docs/mujoco.md), MuJoCo's own renderer into its offscreen
// buffer, the pixels read back as RGB. One renderer holds the process's GL context.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "pamor/mujoco/image.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace pamor::mujoco {

/// A free camera that looks at a point from a fixed direction (MuJoCo's azimuth/elevation, degrees).
struct CameraView {
  double azimuth = 150.0;
  double elevation = -15.0;
  double distance = 3.0;
  std::array<double, 3> lookat{0.0, 0.0, 0.8};
};

/// The 14 keypoints of docs/design.md §3 (x, y, z each, world frame), drawn as spheres joined by capsules.
struct StickFigure {
  std::array<double, 42> points{};
  std::array<double, 3> offset{0.0, 0.0, 0.0};  ///< added to every point
  std::array<float, 4> rgba{1.0f, 0.45f, 0.1f, 1.0f};
};

class OffscreenRenderer {
 public:
  /// Loads the scene and makes a `width` x `height` GL context; throws pamor::Error if either fails.
  OffscreenRenderer(const std::string& scene_xml, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// "egl" or "osmesa": the back end this build uses.
  static const char* backend();

  /// Renders a pose; inline so that Eigen types stay on the caller's side (see KinematicModel).
  Image render(const Pose& pose, const CameraView& cam, const StickFigure* figure = nullptr,
               const std::string& top_left = "", const std::string& bottom_left = "") {
    const double root[3] = {pose.root_pos.x(), pose.root_pos.y(), pose.root_pos.z()};
    const double quat_wxyz[4] = {pose.root_rot.w(), pose.root_rot.x(), pose.root_rot.y(), pose.root_rot.z()};
    return render(root, quat_wxyz, pose.q.data(), cam, figure, top_left, bottom_left);
  }
  /// Root position, unit quaternion (w first), 29 joint angles; text is drawn in the corners.
  Image render(const double root[3], const double quat_wxyz[4], const double* q, const CameraView& cam,
               const StickFigure* figure, const std::string& top_left, const std::string& bottom_left);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace pamor::mujoco
