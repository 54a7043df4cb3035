// Forward kinematics of the G1: where the 14 keypoints are for a given root pose and 29 joint
// angles. Build the kinematics once; each evaluation is allocation-free and cannot throw.
#include <cstdio>

#include <pamor/kinematics/forward_kinematics.hpp>

int main() {
  const pamor::G1Kinematics<float> fk;

  pamor::RobotPose<float> pose;
  pose.root_pos = {0.0f, 0.0f, 0.793f};  // pelvis height with straight legs, soles on the ground
  pose.q[15] = -1.0f;                     // left shoulder pitch: arm forward and up
  pose.q[18] = 0.3f;                      // left elbow

  const pamor::Keypoints<float> k = fk.keypoints(pose);
  for (std::size_t i = 0; i < pamor::kNumKeypoints; ++i)
    std::printf("%-15s %+.3f %+.3f %+.3f\n", pamor::kKeypointNames[i], double(k[i].x()), double(k[i].y()), double(k[i].z()));
  std::printf("left wrist is %.3f m above the pelvis\n", double(k[pamor::kLeftWrist].z() - k[pamor::kPelvis].z()));
  return 0;
}
