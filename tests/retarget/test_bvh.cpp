// The BVH reader: real Bandai clips, a hand-written file with hand-computed poses, every kind of
// malformed file, and random damage to a real clip (must never crash; CI runs it under ASan/UBSan).
#include <gtest/gtest.h>

#include <random>

#include "bandai_fixture.hpp"
#include "pamor/mocap/bvh.hpp"

namespace {

using pamor::Vec3;
using pamor::mocap::BvhClip;
using pamor::mocap::BvhImport;
using pamor::mocap::BvhPose;
using pamor::mocap::parse_bvh;
using pamor::test::bandai;

std::string error_of(const std::string& text, const std::string& source = "t.bvh") {
  try {
    parse_bvh(text, source);
  } catch (const pamor::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Bvh, ReadsTheBandaiFixtures) {
  struct Case { const char* file; std::size_t frames; };
  for (const Case& c : {Case{"dataset-1_bow_normal_001.bvh", 138}, Case{"dataset-1_bow_happy_001.bvh", 138},
                        Case{"dataset-1_bow_sad_001.bvh", 221}, Case{"dataset-1_walk-back_normal_001.bvh", 31},
                        Case{"dataset-2_wave-right-hand_normal_001.bvh", 187},
                        Case{"dataset-2_wave-right-hand_active_001.bvh", 180},
                        Case{"dataset-2_wave-right-hand_exhausted_001.bvh", 208}}) {
    const BvhClip clip = pamor::mocap::read_bvh(bandai(c.file));
    EXPECT_EQ(clip.num_frames, c.frames) << c.file;
    EXPECT_EQ(clip.joints.size(), 22u) << c.file;
    EXPECT_EQ(clip.num_channels, 132u) << c.file;
    EXPECT_EQ(clip.motion.size(), c.frames * 132u) << c.file;
    EXPECT_NEAR(clip.fps(), 30.0, 1e-3) << c.file;
  }
  const BvhClip clip = pamor::mocap::read_bvh(bandai("dataset-1_bow_normal_001.bvh"));
  const char* names[] = {"joint_Root", "Hips", "Spine", "Chest", "Neck", "Head", "Shoulder_L", "UpperArm_L",
                         "LowerArm_L", "Hand_L", "Shoulder_R", "UpperArm_R", "LowerArm_R", "Hand_R", "UpperLeg_L",
                         "LowerLeg_L", "Foot_L", "Toes_L", "UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"};
  for (std::size_t i = 0; i < 22; ++i) {
    EXPECT_EQ(clip.joints[i].name, names[i]);
    EXPECT_EQ(clip.joints[i].channels.size(), 6u);
    EXPECT_EQ(clip.joints[i].first_channel, 6 * i);
    // Xposition Yposition Zposition Zrotation Xrotation Yrotation
    EXPECT_EQ(clip.joints[i].channels[3], pamor::mocap::BvhChannel::kZrotation);
    EXPECT_EQ(clip.joints[i].channels[5], pamor::mocap::BvhChannel::kYrotation);
  }
  EXPECT_EQ(clip.joints[clip.find("Hand_L")].parent, clip.find("LowerArm_L"));
  EXPECT_TRUE(clip.joints[clip.find("Head")].has_end_site);
  EXPECT_FALSE(clip.joints[clip.find("Hips")].has_end_site);
  EXPECT_DOUBLE_EQ(clip.joints[clip.find("Spine")].offset.x(), 15.7357);
  // First row by eye: 0 0 0 0 0 -0 0.0408292 93.9915 0.0639531 90.2073 -14.3613 0.239477 15.7357 ...
  EXPECT_DOUBLE_EQ(clip.frame(0)[7], 93.9915);
  EXPECT_DOUBLE_EQ(clip.frame(0)[10], -14.3613);
}

TEST(Bvh, ForwardKinematicsOfOneJointByHand) {
  // Spine in frame 0 of bow_normal, by hand (numpy): Hips position channels + Rz(90.2073) Rx(-14.3613)
  // Ry(0.239477) * (15.7357, 5.1072e-06, -5.51765e-07) = (2.05310641e-04, 109.727019, 2.36824235e-04) cm,
  // Y-up cm -> Z-up m: (z, x, y) / 100. joint_Root is all zeros in this file.
  const BvhClip clip = pamor::mocap::read_bvh(bandai("dataset-1_bow_normal_001.bvh"));
  BvhPose pose;
  pamor::mocap::bvh_pose(clip, 0, BvhImport{}, pose);
  const Vec3<double> spine = pose.position[std::size_t(clip.find("Spine"))];
  EXPECT_NEAR(spine.x(), 2.36824235e-06, 1e-11);
  EXPECT_NEAR(spine.y(), 2.05310641e-06, 1e-11);
  EXPECT_NEAR(spine.z(), 1.09727019, 1e-8);
  // The performer faces +x (toes ahead of the ankles) and the left foot is at +y.
  const std::size_t foot_l = std::size_t(clip.find("Foot_L")), toes_l = std::size_t(clip.find("Toes_L"));
  const std::size_t foot_r = std::size_t(clip.find("Foot_R"));
  EXPECT_GT(pose.position[toes_l].x() - pose.position[foot_l].x(), 0.05);
  EXPECT_GT(pose.position[foot_l].y(), pose.position[foot_r].y());
  EXPECT_NEAR((pose.position[foot_l] - pose.position[std::size_t(clip.find("LowerLeg_L"))]).norm(), 0.409854, 1e-5);
}

// A root with a non-default rotation order (X Y Z) and a child with only (Y X) rotation channels.
const char* kTiny =
    "HIERARCHY\n"
    "ROOT Base\n"
    "{\n"
    "  OFFSET 1 2 3\n"
    "  CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n"
    "  JOINT Arm\n"
    "  {\n"
    "    OFFSET 0 10 0\n"
    "    CHANNELS 2 Yrotation Xrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 0 5\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.05\n"
    "100 50 0 90 0 0 90 90\n"
    "0 0 0 0 0 0 0 0\n";

TEST(Bvh, HandWrittenFileWithAnotherRotationOrder) {
  const BvhClip clip = parse_bvh(kTiny, "tiny.bvh");
  ASSERT_EQ(clip.joints.size(), 2u);
  EXPECT_EQ(clip.num_channels, 8u);
  EXPECT_EQ(clip.joints[1].first_channel, 6u);
  EXPECT_DOUBLE_EQ(clip.fps(), 20.0);
  // Frame 0 in file units: root at (100, 50, 0) (position channels replace the offset), R_root = Rx(90).
  // Arm = Rx(90) (0, 10, 0) + root = (100, 50, 10). R_arm = Rx(90) Ry(90) Rx(90): the End Site
  // (0, 0, 5) -> Rx(90): (0, -5, 0) -> Ry(90): (0, -5, 0) -> Rx(90): (0, 0, -5), so it is at (100, 50, 5).
  // (The other order, Rx(90) Ry(90) Rx(90) with X before Y in the child, would put it at (105, 50, 10).)
  BvhImport zup;
  zup.unit_scale = 1.0;
  zup.up = pamor::mocap::UpAxis::kZ;
  BvhPose pose;
  pamor::mocap::bvh_pose(clip, 0, zup, pose);
  EXPECT_LT((pose.position[0] - Vec3<double>(100, 50, 0)).norm(), 1e-12);
  EXPECT_LT((pose.position[1] - Vec3<double>(100, 50, 10)).norm(), 1e-12);
  EXPECT_LT((pamor::mocap::bvh_end_site(clip, pose, 1, zup) - Vec3<double>(100, 50, 5)).norm(), 1e-12);
  // Default import (Y-up, cm): (x, y, z) -> (z, x, y) / 100.
  pamor::mocap::bvh_pose(clip, 0, BvhImport{}, pose);
  EXPECT_LT((pose.position[1] - Vec3<double>(0.10, 1.00, 0.50)).norm(), 1e-12);
  EXPECT_LT((pamor::mocap::bvh_end_site(clip, pose, 1, BvhImport{}) - Vec3<double>(0.05, 1.00, 0.50)).norm(), 1e-12);
  // The converted orientation is a rotation whose columns are the joint's axes in the Z-up world:
  // the file's Y axis of the root, Rx(90) (0,1,0) = (0,0,1) in file axes, is +y' = (1,0,0) -> x.
  EXPECT_LT((pose.rotation[0] * Vec3<double>(0, 1, 0) - Vec3<double>(1, 0, 0)).norm(), 1e-12);
  EXPECT_NEAR(pose.rotation[1].determinant(), 1.0, 1e-12);
  // Frame 1: zero channels, so the root sits at the origin (its position channels say 0) and the arm
  // at its offset.
  pamor::mocap::bvh_pose(clip, 1, zup, pose);
  EXPECT_LT((pose.position[1] - Vec3<double>(0, 10, 0)).norm(), 1e-12);
}

std::string tiny_with(const std::string& from, const std::string& to) {
  std::string s = kTiny;
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Bvh, MalformedFilesSayWhatAndWhere) {
  struct Case { std::string text, expect; };
  const Case cases[] = {
      {"", "t.bvh: empty file"},
      {"  \n\n", "t.bvh: empty file"},
      {tiny_with("HIERARCHY", "HIERARCHIE"), "t.bvh:1: expected 'HIERARCHY'"},
      {tiny_with("CHANNELS 2 Yrotation Xrotation", "CHANNELS 3 Yrotation Xrotation"), "t.bvh:10: joint 'Arm' declares 3 channels but names 2"},
      {tiny_with("CHANNELS 2 Yrotation Xrotation", "CHANNELS 2 Yrotation Wrotation"), "t.bvh:9: unknown channel 'Wrotation'"},
      {tiny_with("CHANNELS 2 Yrotation Xrotation", "CHANNELS 2 Yrotation Yrotation"), "t.bvh:9: channel 'Yrotation' repeated"},
      {tiny_with("CHANNELS 2", "CHANNELS 7"), "t.bvh:9: channel count 7 exceeds the limit 6"},
      {tiny_with("CHANNELS 2", "CHANNELS two"), "t.bvh:9: channel count: 'two' is not a whole number"},
      {tiny_with("OFFSET 0 10 0", "OFFSET 0 ten 0"), "t.bvh:8: OFFSET y: 'ten' is not a finite number"},
      {tiny_with("OFFSET 0 10 0", "OFFSET 0 nan 0"), "t.bvh:8: OFFSET y: 'nan' is not a finite number"},
      {tiny_with("JOINT Arm", "JOINT Base"), "t.bvh:6: duplicate joint name 'Base'"},
      {tiny_with("    }\n  }\n}\n", "    }\n  }\n"), "t.bvh:15: MOTION before the hierarchy is closed: 1 missing '}'"},
      {tiny_with("  JOINT Arm\n  {", "  JOINT Arm\n"), "t.bvh:8: expected '{', found 'OFFSET'"},
      {tiny_with("100 50 0 90 0 0 90 90", "100 50 0 90 0 0 90"), "t.bvh:19: frame 1 has 7 values, expected 8"},
      {tiny_with("100 50 0 90 0 0 90 90", "100 50 0 90 0 0 90 90 1"), "t.bvh:19: frame 1 has more than 8 values"},
      {tiny_with("100 50 0 90 0 0 90 90", "100 50 0 90 x 0 90 90"), "t.bvh:19: frame 1, value 5: 'x' is not a finite number"},
      {tiny_with("100 50 0 90 0 0 90 90", "100 50 0 90 inf 0 90 90"), "t.bvh:19: frame 1, value 5: 'inf' is not a finite number"},
      {tiny_with("100 50 0 90 0 0 90 90", "100 50 0 90 NaN 0 90 90"), "'NaN' is not a finite number"},
      {tiny_with("100 50 0 90 0 0 90 90", "100 50 0 90 1e999 0 90 90"), "'1e999' is not a finite number"},
      {tiny_with("0 0 0 0 0 0 0 0\n", std::string(20, '\n')), "t.bvh: the file declares 2 frames but holds 1"},
      {tiny_with("0 0 0 0 0 0 0 0\n", "0 0 0 0 0 0 0 0\n1 1 1 1 1 1 1 1\n"), "t.bvh:21: more frame rows than the declared 2"},
      {tiny_with("Frames: 2", "Frames: 900000000000"), "t.bvh:17: declares 900000000000 frames of 8 channels, more than the"},
      {tiny_with("Frames: 2", "Frames: 0"), "t.bvh:17: the file declares 0 frames"},
      {tiny_with("Frames: 2", "Frames: -2"), "t.bvh:17: frame count: '-2' is not a whole number"},
      {tiny_with("Frame Time: 0.05", "Frame Time: 0"), "t.bvh:18: frame time must be positive"},
      {tiny_with("Frame Time: 0.05", "Frame Time: 0.05 extra"), "t.bvh:18: unexpected text after the frame time"},
      {tiny_with("MOTION\n", ""), "t.bvh:16: expected 'MOTION', found 'Frames:'"},
      {tiny_with("  JOINT Arm", "  ROOT Arm"), "t.bvh:6: more than one ROOT"},
      {tiny_with("  JOINT Arm", "  Bone Arm"), "t.bvh:6: unexpected 'Bone' in the hierarchy"},
      {std::string(kTiny).substr(0, 34), "t.bvh:4: unexpected end of file, expected OFFSET z"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << "expected: " << c.expect << "\n     got: " << e;
  }
  // Deep nesting is refused, not recursed into.
  std::string deep = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 1; i < 400; ++i) deep += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  EXPECT_NE(error_of(deep).find("nesting deeper than 256"), std::string::npos) << error_of(deep);
  EXPECT_NE(error_of("x").find("expected 'HIERARCHY'"), std::string::npos);
  // A missing file is an error naming it.
  try {
    pamor::mocap::read_bvh("/nonexistent/clip.bvh");
    ADD_FAILURE() << "no error";
  } catch (const pamor::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/clip.bvh: cannot open"), std::string::npos);
  }
}

TEST(Bvh, RandomDamageNeverCrashes) {
  const std::string good = pamor::test::slurp(bandai("dataset-1_walk-back_normal_001.bvh"));
  ASSERT_GT(good.size(), 1000u);
  std::mt19937_64 rng(20261214);
  const char alphabet[] = "0123456789.-+eE \n\t{}:#abcXYZ\r\0";
  std::size_t parsed = 0, refused = 0;
  for (int iter = 0; iter < 600; ++iter) {
    std::string s = good;
    switch (iter % 4) {
      case 0: s.resize(rng() % s.size()); break;  // truncation
      case 1:
        for (int k = 0, n = 1 + int(rng() % 8); k < n; ++k) s[rng() % s.size()] = char(rng() & 0xff);  // byte flips
        break;
      case 2:
        for (int k = 0, n = 1 + int(rng() % 4); k < n; ++k)
          s[rng() % s.size()] = alphabet[rng() % (sizeof alphabet - 1)];  // plausible characters
        break;
      default: {  // a chunk cut out or duplicated
        const std::size_t a = rng() % s.size(), len = rng() % 200;
        if (rng() & 1) s.erase(a, len);
        else s.insert(a, s.substr(a, len));
      }
    }
    try {
      const BvhClip clip = parse_bvh(s, "fuzz.bvh");
      ++parsed;
      ASSERT_EQ(clip.motion.size(), clip.num_frames * clip.num_channels);
      BvhPose pose;
      for (std::size_t t : {std::size_t(0), clip.num_frames - 1}) {
        pamor::mocap::bvh_pose(clip, t, BvhImport{}, pose);
        ASSERT_EQ(pose.position.size(), clip.joints.size());
      }
    } catch (const pamor::Error& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.bvh", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(refused, 100u);  // most damage is noticed
  EXPECT_GT(parsed, 10u);    // and harmless damage (inside a number's digits) is still a file
}

}  // namespace
