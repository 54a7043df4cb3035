// IK targets for the G1 from a human skeleton (Bandai-Namco joint names): the 14 keypoints of
// docs/design.md §3 at the G1's proportions, and the orientations of pelvis, torso, feet and hands.
//
// Scaling is per segment. The pelvis target is the human Hips position times one overall scale,
// s = G1 leg length / human leg length (hip -> knee -> ankle, both at rest: the G1 at q = 0, the
// human from its bone offsets via frame 0), so strides and root heights shrink with the legs.
// Every other keypoint hangs off its parent target: hips and shoulders at the G1's fixed offsets
// (rotated by the human pelvis/torso frame), knees, ankles, elbows and wrists along the human bone
// direction at the G1's bone length, the chest along the human hips -> chest direction at the
// G1's pelvis -> chest length. So the targets always have the G1's bone lengths and the human's
// bone directions; only the overall placement is scaled.
//
// Segment frames come from joint positions (the Bandai zero pose is no T-pose, so raw Euler angles
// mean nothing): pelvis y = left hip - right hip, z = Hips -> Spine made orthogonal, x = y x z;
// torso likewise from the shoulders (UpperArm joints) and Spine -> shoulder midpoint. Hands: the
// direction Hand -> End Site. Feet: the human Foot joint's orientation times a constant that makes
// the G1 foot flat and aligned with Foot -> Toes in the frame where that human foot is lowest and
// slowest (retarget.hpp picks it).
#pragma once

#include <array>
#include <string>

#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/mocap/bvh.hpp"
#include "pamor/util/error.hpp"

namespace pamor::retarget {

/// Indices of the Bandai joints the retargeter reads.
struct HumanSkeleton {
  enum Joint {
    kHips, kSpine, kChest, kUpperArmL, kUpperArmR, kLowerArmL, kLowerArmR, kHandL, kHandR,
    kUpperLegL, kUpperLegR, kLowerLegL, kLowerLegR, kFootL, kFootR, kToesL, kToesR, kCount
  };
  static constexpr std::array<const char*, kCount> kNames{
      "Hips", "Spine", "Chest", "UpperArm_L", "UpperArm_R", "LowerArm_L", "LowerArm_R", "Hand_L", "Hand_R",
      "UpperLeg_L", "UpperLeg_R", "LowerLeg_L", "LowerLeg_R", "Foot_L", "Foot_R", "Toes_L", "Toes_R"};
  std::array<std::size_t, kCount> index{};

  /// Finds the joints by name; a missing one is an Error naming it and `source`.
  static HumanSkeleton resolve(const mocap::BvhClip& clip, const std::string& source) {
    HumanSkeleton s;
    for (std::size_t i = 0; i < kCount; ++i) {
      const int j = clip.find(kNames[i]);
      if (j < 0) throw Error(source + ": not a Bandai-style skeleton: no joint '" + kNames[i] + "'");
      s.index[i] = std::size_t(j);
    }
    if (!clip.joints[s.index[kHandL]].has_end_site || !clip.joints[s.index[kHandR]].has_end_site)
      throw Error(source + ": the Hand_L/Hand_R joints need an End Site (the hand direction)");
    return s;
  }
};

/// What the IK tracks in one frame (world frame, metres).
struct FrameTargets {
  Keypoints<double> points;
  Mat3<double> pelvis = Mat3<double>::Identity(), torso = Mat3<double>::Identity();
  std::array<Mat3<double>, 2> foot{Mat3<double>::Identity(), Mat3<double>::Identity()};  // left, right
  std::array<Vec3<double>, 2> hand_dir{Vec3<double>::UnitX(), Vec3<double>::UnitX()};   // unit, world
  std::array<Vec3<double>, 2> toes{Vec3<double>::Zero(), Vec3<double>::Zero()};          // human toes (unscaled)
  std::array<Vec3<double>, 2> ankle_human{Vec3<double>::Zero(), Vec3<double>::Zero()};   // human ankles (unscaled)
  double ground_z = -1e300;  ///< no sole point below this (the IK's ground clearance); default: off
};

/// The G1's rest geometry (q = 0) that the targets borrow.
struct G1Proportions {
  Vec3<double> hip_in_pelvis[2];       // hip keypoints in the pelvis frame
  Vec3<double> shoulder_in_torso[2];   // shoulder keypoints relative to the chest point, torso frame
  double thigh = 0, shin = 0, upper_arm = 0, forearm = 0, trunk = 0;  // m
  double leg() const { return thigh + shin; }

  G1Proportions() {
    const G1Kinematics<double> fk;
    const RobotPose<double> rest;
    LinkFrames<double> f;
    fk.links(rest, f);
    const Keypoints<double> k = G1Kinematics<double>::keypoints(f);
    for (int s = 0; s < 2; ++s) {
      hip_in_pelvis[s] = k[std::size_t(kLeftHip + s)] - k[kPelvis];
      shoulder_in_torso[s] = f.links[14].R.transpose() * (k[std::size_t(kLeftShoulder + s)] - k[kChest]);
    }
    thigh = (k[kLeftKnee] - k[kLeftHip]).norm();
    shin = (k[kLeftAnkle] - k[kLeftKnee]).norm();
    upper_arm = (k[kLeftElbow] - k[kLeftShoulder]).norm();
    forearm = (k[kLeftWrist] - k[kLeftElbow]).norm();
    trunk = (k[kChest] - k[kPelvis]).norm();
  }
};

namespace detail {

inline Vec3<double> unit_or(const Vec3<double>& v, const Vec3<double>& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Vec3<double>(v / n) : fallback;
}

/// Frame with y along `lateral` and z as close to `up` as allows; x = y x z (forward).
inline Mat3<double> frame_from(const Vec3<double>& lateral, const Vec3<double>& up) {
  const Vec3<double> y = unit_or(lateral, Vec3<double>::UnitY());
  const Vec3<double> z = unit_or(up - up.dot(y) * y, Vec3<double>::UnitZ());
  Mat3<double> R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

}  // namespace detail

/// Builds FrameTargets from human poses; holds the per-clip constants (scale, foot calibration).
class HumanTargetBuilder {
 public:
  HumanTargetBuilder(const mocap::BvhClip& clip, const HumanSkeleton& skel, const mocap::BvhImport& conv,
                     const mocap::BvhPose& first)
      : clip_(clip), skel_(skel), conv_(conv) {
    const auto& p = first.position;
    auto at = [&](HumanSkeleton::Joint j) { return p[skel_.index[j]]; };
    const double human_leg = (at(HumanSkeleton::kLowerLegL) - at(HumanSkeleton::kUpperLegL)).norm() +
                             (at(HumanSkeleton::kFootL) - at(HumanSkeleton::kLowerLegL)).norm();
    if (!(human_leg > 1e-6)) throw Error("the human skeleton has zero-length legs");
    scale_ = g1_.leg() / human_leg;
    for (int side = 0; side < 2; ++side) calibrate_foot(side, first);
  }

  /// Takes `pose` as the one where foot `side` (0 left, 1 right) stands flat: from then on the G1
  /// foot target is the human Foot joint's rotation times the constant that makes it flat there,
  /// heading along the human Foot -> Toes.
  void calibrate_foot(int side, const mocap::BvhPose& pose) {
    const std::size_t foot = skel_.index[std::size_t(HumanSkeleton::kFootL + side)];
    const std::size_t toes = skel_.index[std::size_t(HumanSkeleton::kToesL + side)];
    const Vec3<double> d = pose.position[toes] - pose.position[foot];
    const double yaw = std::atan2(d.y(), d.x());
    foot_calibration_[std::size_t(side)] = pose.rotation[foot].transpose() * rot_z(yaw);
  }

  double scale() const { return scale_; }
  const G1Proportions& proportions() const { return g1_; }

  void build(const mocap::BvhPose& pose, FrameTargets& t) const {
    const auto& p = pose.position;
    auto at = [&](int j) -> const Vec3<double>& { return p[skel_.index[std::size_t(j)]]; };
    using H = HumanSkeleton;
    const Vec3<double> chest_h = 0.5 * (at(H::kUpperArmL) + at(H::kUpperArmR));
    t.pelvis = detail::frame_from(at(H::kUpperLegL) - at(H::kUpperLegR), at(H::kSpine) - at(H::kHips));
    t.torso = detail::frame_from(at(H::kUpperArmL) - at(H::kUpperArmR), chest_h - at(H::kSpine));
    Keypoints<double>& k = t.points;
    k[kPelvis] = scale_ * at(H::kHips);
    k[kChest] = k[kPelvis] + g1_.trunk * detail::unit_or(chest_h - at(H::kHips), t.pelvis.col(2));
    for (int s = 0; s < 2; ++s) {
      const std::size_t ks = std::size_t(s);
      const Vec3<double> down = -t.pelvis.col(2);
      k[kLeftHip + ks] = k[kPelvis] + t.pelvis * g1_.hip_in_pelvis[s];
      k[kLeftKnee + ks] = k[kLeftHip + ks] + g1_.thigh * detail::unit_or(at(H::kLowerLegL + s) - at(H::kUpperLegL + s), down);
      k[kLeftAnkle + ks] = k[kLeftKnee + ks] + g1_.shin * detail::unit_or(at(H::kFootL + s) - at(H::kLowerLegL + s), down);
      k[kLeftShoulder + ks] = k[kChest] + t.torso * g1_.shoulder_in_torso[s];
      k[kLeftElbow + ks] = k[kLeftShoulder + ks] + g1_.upper_arm * detail::unit_or(at(H::kLowerArmL + s) - at(H::kUpperArmL + s), down);
      k[kLeftWrist + ks] = k[kLeftElbow + ks] + g1_.forearm * detail::unit_or(at(H::kHandL + s) - at(H::kLowerArmL + s), down);
      const std::size_t hand = skel_.index[H::kHandL + ks];
      t.hand_dir[ks] = detail::unit_or(mocap::bvh_end_site(clip_, pose, hand, conv_) - p[hand],
                                       detail::unit_or(at(H::kHandL + s) - at(H::kLowerArmL + s), down));
      t.foot[ks] = pose.rotation[skel_.index[H::kFootL + ks]] * foot_calibration_[s];
      t.toes[ks] = at(H::kToesL + s);
      t.ankle_human[ks] = at(H::kFootL + s);
    }
  }

 private:
  const mocap::BvhClip& clip_;
  HumanSkeleton skel_;
  mocap::BvhImport conv_;
  G1Proportions g1_;
  double scale_ = 1.0;
  std::array<Mat3<double>, 2> foot_calibration_;
};

}  // namespace pamor::retarget
