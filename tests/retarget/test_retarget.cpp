// The retargeter: the IK recovers known G1 poses, the targets have the G1's proportions, and the
// vendored Bandai clips retarget within the stated quality thresholds (which a broken solve fails).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "bandai_fixture.hpp"
#include "pamor/retarget/retarget.hpp"

namespace {

using namespace pamor;  // NOLINT: test file
using retarget::FrameTargets;
using retarget::G1Ik;

const char* kFixtures[] = {"dataset-1_bow_normal_001.bvh", "dataset-1_bow_happy_001.bvh", "dataset-1_bow_sad_001.bvh",
                           "dataset-1_walk-back_normal_001.bvh", "dataset-2_wave-right-hand_normal_001.bvh",
                           "dataset-2_wave-right-hand_active_001.bvh", "dataset-2_wave-right-hand_exhausted_001.bvh"};

FrameTargets targets_of(const RobotPose<double>& pose) {
  const G1Kinematics<double> fk;
  LinkFrames<double> f;
  fk.links(pose, f);
  FrameTargets t;
  t.points = G1Kinematics<double>::keypoints(f);
  t.pelvis = f.pelvis.R;
  t.torso = f.links[G1Ik::kTorso].R;
  t.foot = {f.links[G1Ik::kFootL].R, f.links[G1Ik::kFootR].R};
  t.hand_dir = {f.links[G1Ik::kHandL].R.col(0), f.links[G1Ik::kHandR].R.col(0)};
  return t;
}

TEST(Ik, RecoversKnownPoses) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  retarget::IkWeights w;
  w.rest = 0.0;
  w.hand_dir = 0.1;
  w.arm_clear = 0.0;  // random poses may put a hand in the thigh keep-out: recover them as they are
  const G1Ik ik(w);
  const G1Kinematics<double> fk;
  for (int trial = 0; trial < 20; ++trial) {
    RobotPose<double> truth;
    truth.root_pos = Vec3<double>(u(rng) - 0.5, u(rng) - 0.5, 0.6 + 0.2 * u(rng));
    truth.root_rot = Quat<double>(Eigen::AngleAxis<double>(0.6 * (u(rng) - 0.5), Vec3<double>(u(rng), u(rng), u(rng) + 1).normalized()));
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) {  // the middle 40 % of each joint's range
      const double lo = g1::kJoints[j].lower, hi = g1::kJoints[j].upper;
      truth.q[j] = lo + (hi - lo) * (0.3 + 0.4 * u(rng));
    }
    RobotPose<double> start = truth;  // a warm start ~0.1 rad away, as from the previous frame
    start.root_pos += Vec3<double>(0.03, -0.02, 0.02);
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) start.q[j] += 0.2 * (u(rng) - 0.5);
    const FrameTargets t = targets_of(truth);
    ik.solve(start, t, nullptr, {false, false}, 100);
    const Keypoints<double> k = fk.keypoints(start);
    for (std::size_t p = 0; p < kNumKeypoints; ++p) EXPECT_LT((k[p] - t.points[p]).norm(), 1e-4) << "trial " << trial << " " << kKeypointNames[p];
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
      EXPECT_GE(start.q[j], g1::kJoints[j].lower);
      EXPECT_LE(start.q[j], g1::kJoints[j].upper);
    }
  }
}

TEST(Ik, StaysInsideTheJointLimits) {
  // A target the G1 cannot reach without passing its limits: knee bent backwards.
  RobotPose<double> truth;
  truth.root_pos = Vec3<double>(0, 0, 0.75);
  FrameTargets t = targets_of(truth);
  t.points[kLeftAnkle] += Vec3<double>(0.25, 0, 0.05);
  t.points[kLeftKnee] += Vec3<double>(-0.1, 0, 0);
  const G1Ik ik;
  RobotPose<double> p = truth;
  ik.solve(p, t, nullptr, {false, false}, 100);
  for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
    EXPECT_GE(p.q[j], g1::kJoints[j].lower) << g1::kJoints[j].name;
    EXPECT_LE(p.q[j], g1::kJoints[j].upper) << g1::kJoints[j].name;
  }
}

// Hands hanging against the thighs, as humans do: the G1's hips are wider, so the wrist target lies
// inside the hip/thigh collision hulls. The clearance residual must keep the hand out. Checked on
// the FK's link frames with the hull sizes of the collision meshes (hip_roll/hip_pitch hulls within
// 0.055 m of the thigh axis, wrist_yaw hull 0.035 m about (0.012, 0, 0)), not via the IK's helpers.
double hand_thigh_distance(const RobotPose<double>& pose, int side) {
  const G1Kinematics<double> fk;
  LinkFrames<double> f;
  fk.links(pose, f);
  const std::size_t roll = side == 0 ? 1 : 7, knee = side == 0 ? 3 : 9, hand = side == 0 ? 21 : 28;
  const Vec3<double> a = f.links[roll].apply(Vec3<double>(0.02, 0, 0.02)), b = f.links[knee].p;
  const Vec3<double> p = f.links[hand].apply(Vec3<double>(0.012, 0, 0));
  double best = 1e300;
  for (int i = 0; i <= 1000; ++i) best = std::min(best, (p - (a + (b - a) * (i / 1000.0))).norm());  // sampled, not projected
  return best;
}

TEST(Ik, KeepsTheHandsOffTheThighs) {
  RobotPose<double> rest;
  rest.root_pos = Vec3<double>(0, 0, 0.79);
  const G1Kinematics<double> fk;
  LinkFrames<double> f;
  fk.links(rest, f);
  FrameTargets t = targets_of(rest);
  for (int side = 0; side < 2; ++side) {  // wrist 0.04 m outside the thigh axis, a third of the way down
    const std::size_t roll = side == 0 ? 1 : 7, knee = side == 0 ? 3 : 9;
    const Vec3<double> a = f.links[roll].p, b = f.links[knee].p;
    const Vec3<double> out(0, side == 0 ? 1.0 : -1.0, 0);
    // Aim the arm from the shoulder at that spot, at 95 % of the arm's reach, so the target is
    // reachable and only the clearance keeps the hand off it.
    const std::size_t sh = side == 0 ? kLeftShoulder : kRightShoulder, el = side == 0 ? kLeftElbow : kRightElbow;
    const std::size_t wr = side == 0 ? kLeftWrist : kRightWrist;
    const double reach = (t.points[el] - t.points[sh]).norm() + (t.points[wr] - t.points[el]).norm();
    const Vec3<double> aim = a + (b - a) / 3.0 + 0.04 * out;
    t.points[wr] = t.points[sh] + 0.95 * reach * (aim - t.points[sh]).normalized();
    t.points[el] = t.points[sh] + 0.5 * (t.points[wr] - t.points[sh]);
    t.hand_dir[side] = Vec3<double>(0, 0, -1);
  }
  const double contact = 0.055 + 0.035;  // hull radii: below this the hand is inside the hip hull
  for (const bool on : {true, false}) {
    retarget::IkWeights w;
    if (!on) w.arm_clear = 0.0;
    const G1Ik ik(w);
    RobotPose<double> p = rest;
    ik.solve(p, t, nullptr, {false, false}, 100);
    for (int side = 0; side < 2; ++side) {
      const double d = hand_thigh_distance(p, side);
      if (on) {
        EXPECT_GE(d, contact) << "side " << side;
        std::printf("side %d: hand %.4f m from the thigh axis\n", side, d);
        const Keypoints<double> k = fk.keypoints(p);  // and it still follows the rest of the body
        EXPECT_LT((k[kLeftShoulder] - t.points[kLeftShoulder]).norm(), 0.02);
        EXPECT_LT((k[kLeftKnee] - t.points[kLeftKnee]).norm(), 0.02);
      } else {
        EXPECT_LT(d, contact - 0.02) << "side " << side << ": the target must really be inside, or this test proves nothing";
        std::printf("side %d, no clearance term: %.4f m\n", side, d);
      }
    }
  }
}

retarget::RetargetResult retarget_fixture(const char* name, const retarget::RetargetOptions& opt = {}) {
  return retarget::retarget_clip(mocap::read_bvh(test::bandai(name)), name, opt);
}

TEST(Retarget, FixturesMeetTheQualityThresholds) {
  const retarget::QualityThresholds limit;
  for (const char* name : kFixtures) {
    SCOPED_TRACE(name);
    const mocap::BvhClip clip = mocap::read_bvh(test::bandai(name));
    const retarget::RetargetResult r = retarget::retarget_clip(clip, name);
    const retarget::QualityMetrics& q = r.quality;
    EXPECT_LE(q.keypoint_error_mean, limit.keypoint_error_mean);
    EXPECT_LE(q.keypoint_error_max, limit.keypoint_error_max);
    EXPECT_LE(q.foot_slide_mean, limit.foot_slide_mean);
    EXPECT_LE(q.foot_slide_max, limit.foot_slide_max);
    EXPECT_LE(q.penetration_max, limit.penetration_max);
    EXPECT_LE(q.contact_float_max, limit.contact_float_max);
    EXPECT_LE(q.joint_limit_frame_fraction, limit.joint_limit_frame_fraction);
    EXPECT_LE(q.jitter_ratio, limit.jitter_ratio);
    EXPECT_TRUE(retarget::quality_pass(q));
    EXPECT_GT(q.contact_fraction, 0.2);  // every fixture stands or walks
    EXPECT_GT(q.scale, 0.75);             // the G1 is ~0.78 of a Bandai performer
    EXPECT_LT(q.scale, 0.85);

    // Shape: 30 fps -> 20 fps over the same span; the motion and the targets line up.
    const std::size_t expect_out = std::size_t(std::floor(double(clip.num_frames - 1) * 20.0 / clip.fps() + 1e-9)) + 1;
    ASSERT_EQ(r.motion.frames.size(), expect_out);
    ASSERT_EQ(r.targets.size(), expect_out);
    EXPECT_EQ(r.motion.fps, 20.0);
    EXPECT_EQ(q.frames_in, clip.num_frames);

    const G1Kinematics<double> fk;
    LinkFrames<double> f;
    const retarget::G1Proportions g1p;
    for (std::size_t k = 0; k < r.motion.frames.size(); ++k) {
      const Pose& p = r.motion.frames[k];
      ASSERT_NEAR(p.root_rot.norm(), 1.0, 1e-9);
      for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
        ASSERT_GE(p.q[j], g1::kJoints[j].lower) << g1::kJoints[j].name;
        ASSERT_LE(p.q[j], g1::kJoints[j].upper) << g1::kJoints[j].name;
      }
      EXPECT_GT(p.root_pos.z(), 0.45);  // standing or walking: the pelvis stays up
      EXPECT_LT(p.root_pos.z(), 0.90);
      fk.links(p, f);
      const double sole_l = retarget::sole_height(f.links[G1Ik::kFootL]), sole_r = retarget::sole_height(f.links[G1Ik::kFootR]);
      EXPECT_GT(std::min(sole_l, sole_r), -limit.penetration_max);
      if (r.contact[k][0] || r.contact[k][1]) {  // some contacting foot is on the ground
        const double lowest = std::min(r.contact[k][0] ? sole_l : 1.0, r.contact[k][1] ? sole_r : 1.0);
        EXPECT_LE(lowest, limit.contact_float_max) << "frame " << k;
      }
      // Targets keep the G1's bone lengths (to 2 mm: between source frames they are interpolated).
      const Keypoints<double>& t = r.targets[k];
      EXPECT_NEAR((t[kLeftKnee] - t[kLeftHip]).norm(), g1p.thigh, 2e-3);
      EXPECT_NEAR((t[kRightAnkle] - t[kRightKnee]).norm(), g1p.shin, 2e-3);
      EXPECT_NEAR((t[kLeftWrist] - t[kLeftElbow]).norm(), g1p.forearm, 2e-3);
    }
  }
}

TEST(Retarget, TheChecksCatchABrokenSolve) {
  retarget::RetargetOptions opt;
  opt.first_frame_iters = 0;  // no IK at all: the robot stays in its start pose
  opt.frame_iters = 0;
  const retarget::RetargetResult r = retarget_fixture("dataset-1_bow_normal_001.bvh", opt);
  EXPECT_FALSE(retarget::quality_pass(r.quality));
  EXPECT_GT(r.quality.keypoint_error_max, retarget::QualityThresholds{}.keypoint_error_max);
}

TEST(Retarget, FootLockReducesSliding) {
  retarget::RetargetOptions off;
  off.foot_lock = false;
  const auto locked = retarget_fixture("dataset-1_walk-back_normal_001.bvh");
  const auto unlocked = retarget_fixture("dataset-1_walk-back_normal_001.bvh", off);
  EXPECT_LT(locked.quality.foot_slide_mean, unlocked.quality.foot_slide_mean);
  EXPECT_GT(locked.quality.contact_fraction, 0.1);
  EXPECT_LT(locked.quality.contact_fraction, 0.9);  // walking: feet lift
}

TEST(Retarget, IsDeterministicAndReportsJson) {
  const auto a = retarget_fixture("dataset-2_wave-right-hand_active_001.bvh");
  const auto b = retarget_fixture("dataset-2_wave-right-hand_active_001.bvh");
  ASSERT_EQ(a.motion.frames.size(), b.motion.frames.size());
  for (std::size_t k = 0; k < a.motion.frames.size(); ++k) EXPECT_EQ(a.motion.frames[k].q, b.motion.frames[k].q);
  const json::Value v = json::parse(json::dump(retarget::quality_to_json(a.quality, "x.bvh")));
  EXPECT_EQ(v.at("source").as_string(), "x.bvh");
  EXPECT_EQ(v.at("frames_in").as_number(), 180.0);
  EXPECT_TRUE(v.at("pass").as_bool());
  EXPECT_TRUE(v.at("failed").as_array().empty());
  EXPECT_EQ(v.at("thresholds").at("penetration_max").as_number(), 0.005);
}

TEST(Retarget, RefusesOtherSkeletons) {
  const mocap::BvhClip clip = mocap::parse_bvh(
      "HIERARCHY\nROOT Pelvis\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0\n0 0 0\n",
      "other.bvh");
  try {
    retarget::retarget_clip(clip, "other.bvh");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("other.bvh: not a Bandai-style skeleton: no joint 'Hips'"), std::string::npos) << e.what();
  }
}

}  // namespace
