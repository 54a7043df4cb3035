// The plausibility filter: real clips pass; constructed implausible motions fail for their own
// reason and no other; thresholds hold on both sides of hand-made boundary cases.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pamor/motion/motion_csv.hpp"
#include "pamor/mujoco/plausibility.hpp"

namespace {

namespace mj = pamor::mujoco;
using mj::Check;
using pamor::Motion;
using pamor::Pose;

const std::string kScene = std::string(PAMOR_ASSETS_DIR) + "/g1/mjcf/scene.xml";
std::string clip(const std::string& name) { return std::string(PAMOR_ASSETS_DIR) + "/motions/g1-moves/" + name; }

int joint_index(const std::string& name) {
  for (std::size_t i = 0; i < pamor::g1::kNumJoints; ++i)
    if (name == pamor::g1::kJoints[i].name) return static_cast<int>(i);
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

// The filter loads MuJoCo once for the whole suite, as pamor check does for a batch.
mj::PlausibilityFilter& filter() {
  static mj::PlausibilityFilter f(kScene);
  return f;
}

std::vector<std::string> failed(const mj::PlausibilityReport& r) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < mj::kNumChecks; ++i)
    if (r.checks[i].failed) out.push_back(mj::check_name(static_cast<Check>(i)));
  return out;
}

// Root height at which the standing pose (q = 0, upright) has its lowest foot sphere on the floor.
double standing_root_height() {
  Pose p;
  p.root_pos = {0, 0, 1.0};
  filter().measure(p);
  const mjModel* m = filter().model().model();
  const mjData* d = filter().model().data();
  double lowest = 1e9;
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_type[g] == mjGEOM_SPHERE && m->geom_contype[g]) lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - m->geom_size[3 * g]);
  return 1.0 - lowest;
}

Motion repeat(const Pose& p, std::size_t n) {
  Motion m;
  m.fps = 30;
  m.frames.assign(n, p);
  return m;
}

TEST(Plausibility, RealClipsPass) {
  for (const char* name : {"B_HandsUp.csv", "M_ShortMove14.csv"}) {
    const Motion m = pamor::read_motion_csv(clip(name), 60);
    const mj::PlausibilityReport r = filter().evaluate(m);
    EXPECT_TRUE(r.pass) << name << ": " << (r.reasons(60).empty() ? "" : r.reasons(60)[0]);
    EXPECT_EQ(r.frames, m.frames.size());
    // The measures are real numbers, not defaults: the clip stands, its feet touch the floor.
    EXPECT_GT(r[Check::kRootHeight].worst, 0.6) << name;
    EXPECT_LT(r[Check::kRootHeight].worst, 0.9) << name;
    EXPECT_GT(r[Check::kLean].worst, 1.0) << name;
    EXPECT_GT(r[Check::kGround].worst, 0.0) << name;
    EXPECT_NE(r[Check::kGround].where.find("ankle_roll_link"), std::string::npos) << name;
  }
}

TEST(Plausibility, LoweredRootPenetratesTheFloor) {
  Motion m = pamor::read_motion_csv(clip("B_HandsUp.csv"), 60);
  for (std::size_t i = 0; i < m.frames.size(); ++i)  // sinks 15 cm over the clip
    m.frames[i].root_pos.z() -= 0.15 * static_cast<double>(i) / static_cast<double>(m.frames.size() - 1);
  const mj::PlausibilityReport r = filter().evaluate(m);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(failed(r), std::vector<std::string>{"ground_penetration"});
  EXPECT_GT(r[Check::kGround].worst, 0.14);
  EXPECT_GT(r[Check::kGround].frame, static_cast<long>(m.frames.size() * 3 / 4));  // deepest near the end
  EXPECT_GT(r[Check::kGround].frames_failed, 0u);
  EXPECT_LT(r[Check::kGround].frames_failed, m.frames.size());  // the first frames are still fine
}

TEST(Plausibility, ToppledRobotFailsOnRootHeight) {
  // The whole body tips forward about the toe tips, as in a fall: nothing goes into the floor.
  const double z0 = standing_root_height();
  Pose stand;
  stand.root_pos = {0, 0, z0};
  filter().measure(stand);
  const mjModel* mm = filter().model().model();
  pamor::Vec3<double> toe(-1e9, 0, 0);  // on the floor, at the front of the foremost foot sphere
  for (int g = 0; g < mm->ngeom; ++g)
    if (mm->geom_type[g] == mjGEOM_SPHERE && mm->geom_contype[g])
      toe.x() = std::max(toe.x(), filter().model().data()->geom_xpos[3 * g] + mm->geom_size[3 * g]);
  Motion m;
  m.fps = 30;
  for (int i = 0; i <= 30; ++i) {
    const double a = 75.0 * M_PI / 180.0 * i / 30.0;
    const pamor::Quat<double> q(Eigen::AngleAxisd(a, pamor::Vec3<double>::UnitY()));
    Pose p;
    p.root_rot = q;
    p.root_pos = toe + q * (pamor::Vec3<double>(0, 0, z0) - toe);
    m.frames.push_back(p);
  }
  mj::PlausibilityThresholds t;
  t.max_lean_deg = 90;  // the fall is caught by the height alone
  const mj::PlausibilityReport r = filter().evaluate(m, t);
  EXPECT_EQ(failed(r), std::vector<std::string>{"root_height"})
      << r[Check::kGround].where << " " << r[Check::kGround].worst << " at " << r[Check::kGround].frame;
  EXPECT_EQ(r[Check::kRootHeight].frame, 30);
  EXPECT_NEAR(r[Check::kRootHeight].worst, m.frames.back().root_pos.z(), 1e-12);
  // With the default lean limit the tilt fails as well.
  EXPECT_EQ(failed(filter().evaluate(m)), (std::vector<std::string>{"root_height", "lean"}));
  EXPECT_NEAR(filter().evaluate(m)[Check::kLean].worst, 75.0, 1e-6);
}

TEST(Plausibility, ArmDrivenThroughTheTorsoIsSelfPenetration) {
  // Left shoulder roll swept inwards to just inside its URDF limit: the arm passes through the torso.
  const int roll = joint_index("left_shoulder_roll_joint");
  const double lower = pamor::g1::kJoints[static_cast<std::size_t>(roll)].lower;
  Pose p;
  p.root_pos = {0, 0, standing_root_height()};
  Motion m;
  m.fps = 30;
  std::vector<double> depth;
  for (int i = 0; i <= 20; ++i) {
    p.q[static_cast<std::size_t>(roll)] = (lower + 0.01) * i / 20.0;
    m.frames.push_back(p);
    depth.push_back(filter().measure(p).self_depth);
  }
  const mj::PlausibilityReport r = filter().evaluate(m);
  EXPECT_EQ(failed(r), std::vector<std::string>{"self_penetration"});
  EXPECT_GT(r[Check::kSelf].worst, 0.05);
  EXPECT_NE(r[Check::kSelf].where.find("torso_link"), std::string::npos) << r[Check::kSelf].where;
  EXPECT_NE(r[Check::kSelf].where.find("left_"), std::string::npos) << r[Check::kSelf].where;
  EXPECT_EQ(depth.front(), 0.0);  // arm at the side: no contact
  EXPECT_GT(*std::max_element(depth.begin(), depth.end()), 0.05);
}

TEST(Plausibility, JointBeyondItsLimit) {
  const int yaw = joint_index("left_wrist_yaw_joint");
  Pose p;
  p.root_pos = {0, 0, standing_root_height()};
  Motion m = repeat(p, 10);
  m.frames[6].q[static_cast<std::size_t>(yaw)] = pamor::g1::kJoints[static_cast<std::size_t>(yaw)].upper + 0.1;
  const mj::PlausibilityReport r = filter().evaluate(m);
  EXPECT_EQ(failed(r), std::vector<std::string>{"joint_limit"});
  EXPECT_NEAR(r[Check::kJointLimit].worst, 0.1, 1e-9);
  EXPECT_EQ(r[Check::kJointLimit].frame, 6);
  EXPECT_EQ(r[Check::kJointLimit].where, "left_wrist_yaw_joint");
  EXPECT_EQ(r[Check::kJointLimit].frames_failed, 1u);
  const auto reasons = r.reasons(30);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_NE(reasons[0].find("joint_limit: 0.100 rad at frame 6"), std::string::npos) << reasons[0];
  EXPECT_NE(reasons[0].find("left_wrist_yaw_joint"), std::string::npos) << reasons[0];
}

TEST(Plausibility, NonFiniteFramesFailWithoutReachingMuJoCo) {
  Pose p;
  p.root_pos = {0, 0, standing_root_height()};
  Motion m = repeat(p, 5);
  m.frames[2].q[3] = std::numeric_limits<double>::quiet_NaN();
  m.frames[4].root_pos.x() = std::numeric_limits<double>::infinity();
  const mj::PlausibilityReport r = filter().evaluate(m);
  EXPECT_EQ(failed(r), std::vector<std::string>{"finite"});
  EXPECT_EQ(r[Check::kFinite].frame, 2);
  EXPECT_EQ(r[Check::kFinite].frames_failed, 2u);
  Pose zero_quat = p;
  zero_quat.root_rot = pamor::Quat<double>(0, 0, 0, 0);
  EXPECT_FALSE(filter().measure(zero_quat).finite);
}

// --- thresholds on both sides of a known value ---------------------------------------------------

bool passes(const Motion& m, void (*set)(mj::PlausibilityThresholds&, double), double v) {
  mj::PlausibilityThresholds t;
  set(t, v);
  return filter().evaluate(m, t).pass;
}

TEST(PlausibilityThresholds, RootHeight) {
  Pose p;
  p.root_pos = {0, 0, 2.5};  // floating: only the height is in question
  const Motion m = repeat(p, 3);
  const auto set = [](mj::PlausibilityThresholds& t, double v) { t.min_root_height = v; };
  EXPECT_TRUE(passes(m, set, 2.5 - 1e-9));
  EXPECT_FALSE(passes(m, set, 2.5 + 1e-9));
}

TEST(PlausibilityThresholds, Lean) {
  Pose p;
  p.root_pos = {0, 0, 2.5};
  p.root_rot = pamor::Quat<double>(Eigen::AngleAxisd(35.0 * M_PI / 180.0, pamor::Vec3<double>(1, 1, 0).normalized()));
  const Motion m = repeat(p, 3);
  EXPECT_NEAR(filter().evaluate(m)[Check::kLean].worst, 35.0, 1e-9);
  const auto set = [](mj::PlausibilityThresholds& t, double v) { t.max_lean_deg = v; };
  EXPECT_TRUE(passes(m, set, 35.0 + 1e-6));
  EXPECT_FALSE(passes(m, set, 35.0 - 1e-6));
  // The torso counts too: an upright pelvis with the waist pitched to 0.5 rad leans 28.6 degrees.
  Pose w;
  w.root_pos = {0, 0, 2.5};
  w.q[static_cast<std::size_t>(joint_index("waist_pitch_joint"))] = 0.5;
  const mj::FrameMeasures fm = filter().measure(w);
  EXPECT_NEAR(fm.lean_deg, 0.5 * 180.0 / M_PI, 1e-6);
  EXPECT_EQ(fm.lean_body, "torso_link");
}

TEST(PlausibilityThresholds, GroundPenetrationDepthIsExact) {
  // Foot spheres against the floor plane: MuJoCo's depth is the distance the robot was lowered.
  const double z0 = standing_root_height();
  for (const double d : {0.0, 0.004, 0.03}) {
    Pose p;
    p.root_pos = {0.3, -0.2, z0 - d};
    const mj::FrameMeasures fm = filter().measure(p);
    EXPECT_NEAR(fm.ground_depth, d, 1e-9) << d;
    if (d > 0) {
      EXPECT_NE(fm.ground_geom.find("ankle_roll_link"), std::string::npos);
    }
  }
  Pose p;
  p.root_pos = {0, 0, z0 - 0.025};
  const Motion m = repeat(p, 3);
  const auto set = [](mj::PlausibilityThresholds& t, double v) { t.ground_tol = v; };
  EXPECT_TRUE(passes(m, set, 0.025 + 1e-6));
  EXPECT_FALSE(passes(m, set, 0.025 - 1e-6));
}

TEST(PlausibilityThresholds, SelfPenetration) {
  Pose p;
  p.root_pos = {0, 0, 2.5};
  p.q[static_cast<std::size_t>(joint_index("left_shoulder_roll_joint"))] = -0.9;
  const Motion m = repeat(p, 3);
  const double depth = filter().measure(p).self_depth;
  ASSERT_GT(depth, 0.005);
  const auto set = [](mj::PlausibilityThresholds& t, double v) { t.self_tol = v; };
  EXPECT_TRUE(passes(m, set, depth + 1e-6));
  EXPECT_FALSE(passes(m, set, depth - 1e-6));
}

TEST(PlausibilityThresholds, JointLimit) {
  Pose p;
  p.root_pos = {0, 0, 2.5};
  const int knee = joint_index("right_knee_joint");
  p.q[static_cast<std::size_t>(knee)] = pamor::g1::kJoints[static_cast<std::size_t>(knee)].lower - 0.05;
  const Motion m = repeat(p, 3);
  const auto set = [](mj::PlausibilityThresholds& t, double v) { t.limit_tol = v; };
  EXPECT_TRUE(passes(m, set, 0.05 + 1e-9));
  EXPECT_FALSE(passes(m, set, 0.05 - 1e-9));
  // Exactly at the limit is inside.
  p.q[static_cast<std::size_t>(knee)] = pamor::g1::kJoints[static_cast<std::size_t>(knee)].lower;
  EXPECT_EQ(filter().measure(p).limit_excess, 0.0);
}

TEST(Plausibility, BadSceneIsAnError) {
  EXPECT_THROW(mj::PlausibilityFilter("/nonexistent/scene.xml"), pamor::Error);
}

}  // namespace
