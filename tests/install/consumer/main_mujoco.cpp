// The MuJoCo plugin from an installed package, on the installed robot model.
#include <cstdio>

#include <pamor/mujoco/kinematic_model.hpp>

int main() {
  pamor::mujoco::KinematicModel model(URDF);
  pamor::Pose pose;
  pose.root_pos = {0, 0, 0.793};
  model.set_pose(pose);
  std::printf("mujoco pelvis z %.3f\n", model.body_position("pelvis").z());
  return 0;
}
