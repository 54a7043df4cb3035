// The MuJoCo renderer from an installed package: one frame of the installed scene to a PNG.
#include <cstdio>

#include <pamor/mujoco/offscreen_renderer.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  pamor::mujoco::OffscreenRenderer renderer(SCENE, 160, 200);
  pamor::Pose pose;
  pose.root_pos = {0, 0, 0.793};
  pamor::mujoco::write_png(argv[1], renderer.render(pose, pamor::mujoco::CameraView{}));
  const pamor::mujoco::Image img = pamor::mujoco::read_png(argv[1]);
  std::printf("png %dx%d via %s\n", img.width, img.height, pamor::mujoco::OffscreenRenderer::backend());
  return 0;
}
