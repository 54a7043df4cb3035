// A robot stack's first contact with PAMoR: include the core, run forward kinematics.
#include <cstdio>

#include <pamor/kinematics/forward_kinematics.hpp>

int main() {
  pamor::Pose pose;
  pose.root_pos = {0, 0, 0.793};
  const auto k = pamor::G1Kinematics<double>().keypoints(pose);
  std::printf("pelvis z %.3f, left ankle z %.4f\n", k[pamor::kPelvis].z(), k[pamor::kLeftAnkle].z());
  return 0;
}
