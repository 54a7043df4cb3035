// The lowest sole point and the lift onto the floor, on hand-made poses against the sole points
// computed here from the link frames, and against the PyTorch reference's lowest_sole_point.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "pamor/kinematics/ground_contact.hpp"
#include "pamor/motion/motion_csv.hpp"

namespace {

using pamor::Pose;
using pamor::Vec3;

const pamor::G1Kinematics<double> kFk;

/// Every sole sphere bottom of both feet, straight from the link frames.
double lowest_by_hand(const Pose& p) {
  pamor::LinkFrames<double> f;
  kFk.links(p, f);
  double z = 1e9;
  for (std::size_t joint : {std::size_t(5), std::size_t(11)})
    for (const auto& c : pamor::kSoleCentres) z = std::min(z, f.links[joint].apply(Vec3<double>(c[0], c[1], c[2])).z() - 0.005);
  return z;
}

Pose standing() {
  Pose p;
  p.root_pos = {0.3, -0.2, 0.793};
  return p;
}

Pose bent_knees() {  // crouched, the right heel off the ground and the torso leaning
  Pose p = standing();
  p.root_rot = pamor::Quat<double>(Eigen::AngleAxisd(0.15, Vec3<double>::UnitY()) * Eigen::AngleAxisd(0.3, Vec3<double>::UnitZ()));
  p.root_pos.z() = 0.70;
  for (std::size_t s : {std::size_t(0), std::size_t(6)}) {
    p.q[s + 0] = -0.6;  // hip pitch
    p.q[s + 3] = 1.1;   // knee
    p.q[s + 4] = -0.45; // ankle pitch
  }
  p.q[6 + 4] = -0.2;
  p.q[5] = 0.1;  // left ankle roll
  return p;
}

TEST(GroundContact, StandingSolesAreOnTheFloor) {
  const double z = pamor::lowest_sole_point(standing(), kFk);
  EXPECT_NEAR(z, lowest_by_hand(standing()), 1e-12);
  EXPECT_NEAR(z, 0.0, 0.002);  // the zero pose at 0.793 m stands flat
}

TEST(GroundContact, SunkPoseIsLiftedByExactlyTheDepth) {
  Pose p = standing();
  p.root_pos.z() -= pamor::lowest_sole_point(p, kFk) + 0.05;  // soles 5 cm below the floor
  ASSERT_NEAR(lowest_by_hand(p), -0.05, 1e-12);
  const Pose before = p;
  const double lift = pamor::lift_onto_ground(p, kFk);
  EXPECT_NEAR(lift, 0.05, 1e-6);
  EXPECT_NEAR(lowest_by_hand(p), 0.0, 1e-12);
  EXPECT_NEAR(p.root_pos.z() - before.root_pos.z(), lift, 1e-15);
  EXPECT_EQ(p.root_pos.x(), before.root_pos.x());
  EXPECT_EQ(p.root_pos.y(), before.root_pos.y());
  EXPECT_EQ(p.root_rot.coeffs(), before.root_rot.coeffs());
  EXPECT_EQ(p.q, before.q);
}

TEST(GroundContact, PoseAboveTheFloorIsUnchanged) {
  for (double up : {1e-9, 0.001, 0.2}) {  // (exactly 0 is at the mercy of the last bit of rounding)
    Pose p = standing();
    p.root_pos.z() += up - pamor::lowest_sole_point(p, kFk);
    const Pose before = p;
    EXPECT_EQ(pamor::lift_onto_ground(p, kFk), 0.0) << up;
    EXPECT_EQ(p.root_pos, before.root_pos) << up;
  }
}

TEST(GroundContact, BentKneesAndLeaningTorso) {
  Pose p = bent_knees();
  const double low = lowest_by_hand(p);
  EXPECT_NEAR(pamor::lowest_sole_point(p, kFk), low, 1e-12);
  ASSERT_LT(low, -0.01);  // this crouch at 0.70 m puts a sole into the floor
  const double lift = pamor::lift_onto_ground(p, kFk);
  EXPECT_NEAR(lift, -low, 1e-12);
  EXPECT_NEAR(lowest_by_hand(p), 0.0, 1e-12);
  // In float, as the generator runs it: the same lift to float precision.
  pamor::RobotPose<float> f;
  f.root_pos = bent_knees().root_pos.cast<float>();
  f.root_rot = bent_knees().root_rot.cast<float>();
  for (std::size_t j = 0; j < pamor::g1::kNumJoints; ++j) f.q[j] = float(bent_knees().q[j]);
  EXPECT_NEAR(double(pamor::lift_onto_ground(f, pamor::G1Kinematics<float>())), lift, 1e-6);
}

// C++ and Python must agree on where the soles are: the evaluation (foot_metrics) and the
// retargeter's checks use the Python and C++ versions respectively.
TEST(GroundContact, MatchesThePythonReference) {
#ifndef PAMOR_PYTHON
  GTEST_SKIP() << PAMOR_PYTHON_MISSING;
#else
  pamor::Motion m;
  m.fps = 20.0;
  m.frames = {standing(), bent_knees()};
  Pose p = bent_knees();
  p.root_rot = pamor::Quat<double>(Eigen::AngleAxisd(-0.5, Vec3<double>(0.3, 1.0, 0.2).normalized()));
  for (std::size_t j = 0; j < pamor::g1::kNumJoints; ++j) p.q[j] = 0.3 * std::sin(double(j) + 1.0);
  m.frames.push_back(p);
  char tmpl[] = "/tmp/pamor-soles-XXXXXX.csv";
  const int fd = mkstemps(tmpl, 4);
  ASSERT_GE(fd, 0);
  close(fd);
  pamor::write_motion_csv(tmpl, m);
  const std::string cmd = std::string("PYTHONPATH='") + PAMOR_TRAINING_DIR + "' OMP_NUM_THREADS=1 PYTHONDONTWRITEBYTECODE=1 " + PAMOR_PYTHON +
                          " '" + PAMOR_KINEMATICS_TEST_DIR + "/lowest_sole_point.py' " + tmpl + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  std::remove(tmpl);
  ASSERT_EQ(status, 0) << cmd << "\n" << out;
  std::istringstream in(out);
  std::vector<double> python;
  for (double z; in >> z;) python.push_back(z);
  ASSERT_EQ(python.size(), m.frames.size()) << out;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    // The CSV holds the quaternion normalised and to 17 digits: agreement to rounding.
    EXPECT_NEAR(pamor::lowest_sole_point(m.frames[i], kFk), python[i], 1e-9) << i;
  }
#endif
}

}  // namespace
