// Human BVH -> G1 motion: targets (human_targets.hpp), foot contacts and foot-lock, per-frame IK
// (ik.hpp), ground placement, resampling to the output rate, and the quality report (quality.hpp).
//
// Contacts are detected on the source, per foot, from the human ankle (Foot joint) scaled to the
// G1: in contact when it is less than kContactHeight above its lowest point in the clip and moves
// horizontally slower than kContactSpeed; gaps of up to 2 frames are filled and 1-frame contacts
// dropped. During a contact the ankle target's horizontal position is pinned to its mean over the
// contact, its height to the foot's flat height and the foot levelled (foot-lock), and its weight
// raised, with a 3-frame blend on either side.
//
// Ground: after the IK, each frame's root is moved vertically so that the lowest sole point of the
// contacting feet sits on z = 0; between contacts that shift is interpolated, and it is raised
// wherever a foot would otherwise go below the ground (again after resampling). The sole is the URDF's four collision
// spheres of each *_ankle_roll_link (centres at x in {-0.05, 0.12}, y = +-0.025/0.03, z = -0.03,
// radius 0.005), so a flat foot has its ankle-roll origin 0.035 m above the ground.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "pamor/mocap/bvh.hpp"
#include "pamor/motion/resample.hpp"
#include "pamor/retarget/human_targets.hpp"
#include "pamor/retarget/ik.hpp"
#include "pamor/retarget/quality.hpp"

namespace pamor::retarget {

inline constexpr double kContactHeight = 0.04;  ///< m (G1 scale) above the clip's lowest ankle height
inline constexpr double kContactSpeed = 0.30;   ///< m/s (G1 scale), horizontal
inline constexpr double kLimitTolerance = 1e-3; ///< rad: a joint this close to a limit counts as at it

struct RetargetOptions {
  double fps_out = 20.0;
  mocap::BvhImport import;
  IkWeights weights;
  int first_frame_iters = 100;
  int frame_iters = 12;
  bool foot_lock = true;  ///< pin contacting feet (off only to measure what it does)
  QualityThresholds thresholds;
};

struct RetargetResult {
  Motion motion;                            ///< at fps_out
  std::vector<Keypoints<double>> targets;   ///< scaled human keypoint targets at fps_out (same ground shift)
  std::vector<std::array<bool, 2>> contact; ///< per output frame, left/right
  QualityMetrics quality;
};

namespace detail {

inline std::vector<std::array<bool, 2>> detect_contacts(const std::vector<FrameTargets>& t, double scale, double fps) {
  const std::size_t n = t.size();
  std::vector<std::array<bool, 2>> c(n, {false, false});
  for (std::size_t s = 0; s < 2; ++s) {
    double lowest = 1e300;
    for (const FrameTargets& f : t) lowest = std::min(lowest, f.ankle_human[s].z());
    std::vector<bool> on(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i > 0 ? i - 1 : i, b = i + 1 < n ? i + 1 : i;
      const Vec3<double> d = t[b].ankle_human[s] - t[a].ankle_human[s];
      const double speed = b > a ? scale * std::hypot(d.x(), d.y()) * fps / double(b - a) : 0.0;
      on[i] = scale * (t[i].ankle_human[s].z() - lowest) < kContactHeight && speed < kContactSpeed;
    }
    for (std::size_t i = 1; i + 1 < n; ++i)  // fill gaps of 1-2 frames
      if (!on[i] && on[i - 1]) {
        std::size_t e = i;
        while (e < n && !on[e] && e - i < 3) ++e;
        if (e < n && on[e] && e - i <= 2)
          for (std::size_t k = i; k < e; ++k) on[k] = true;
      }
    for (std::size_t i = 0; i < n; ++i)  // drop single-frame contacts
      if (on[i] && (i == 0 || !on[i - 1]) && (i + 1 >= n || !on[i + 1]) && n > 1) on[i] = false;
    for (std::size_t i = 0; i < n; ++i) c[i][s] = on[i];
  }
  return c;
}

/// Foot-lock: during each contact the ankle target's x, y are pinned to their mean over it, its z
/// to the foot's flat height (its lowest ankle target in the clip) and the foot target rotation is
/// levelled (yaw kept): a planted foot stands flat. Blended in and out over 3 frames either side.
inline void foot_lock(std::vector<FrameTargets>& t, const std::vector<std::array<bool, 2>>& c) {
  constexpr int kBlend = 3;
  const std::size_t n = t.size();
  for (std::size_t s = 0; s < 2; ++s) {
    const std::size_t kp = kLeftAnkle + s;
    double flat_z = 1e300;
    for (const FrameTargets& f : t) flat_z = std::min(flat_z, f.points[kp].z());
    std::vector<Vec3<double>> shift(n, Vec3<double>::Zero());
    std::vector<double> weight(n, 0.0);
    for (std::size_t i = 0; i < n;) {
      if (!c[i][s]) { ++i; continue; }
      std::size_t e = i;
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      while (e < n && c[e][s]) mean += t[e].points[kp].head<2>(), ++e;
      mean /= double(e - i);
      const Vec3<double> pin(mean.x(), mean.y(), flat_z);
      for (std::size_t k = i; k < e; ++k) shift[k] = pin - t[k].points[kp], weight[k] = 1.0;
      for (int b = 1; b <= kBlend; ++b) {
        const double w = 1.0 - double(b) / double(kBlend + 1);
        const std::size_t before = i - std::size_t(b), after = e - 1 + std::size_t(b);
        if (i >= std::size_t(b) && weight[before] < w) shift[before] = pin - t[before].points[kp], weight[before] = w;
        if (after < n && weight[after] < w) shift[after] = pin - t[after].points[kp], weight[after] = w;
      }
      i = e;
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (weight[k] <= 0.0) continue;
      t[k].points[kp] += weight[k] * shift[k];
      const Mat3<double>& R = t[k].foot[s];
      const Quat<double> level(rot_z(std::atan2(R(1, 0), R(0, 0))));
      t[k].foot[s] = Quat<double>(R).slerp(weight[k], level).toRotationMatrix();
    }
  }
}

}  // namespace detail

/// Retargets a parsed BVH clip (Bandai joint names). `source` names it in errors and the report.
inline RetargetResult retarget_clip(const mocap::BvhClip& clip, const std::string& source, const RetargetOptions& opt = {}) {
  if (!(opt.fps_out > 0.0) || !std::isfinite(opt.fps_out)) throw Error(source + ": the output rate must be positive");
  const HumanSkeleton skel = HumanSkeleton::resolve(clip, source);
  const std::size_t n = clip.num_frames;
  const double fps_in = clip.fps();
  if (n < 2) throw Error(source + ": at least 2 frames are needed, the file has " + std::to_string(n));

  mocap::BvhPose pose;
  mocap::bvh_pose(clip, 0, opt.import, pose);
  HumanTargetBuilder builder(clip, skel, opt.import, pose);
  {  // Foot calibration frame: where that ankle is lowest and slowest (a flat, planted foot).
    std::vector<std::array<Vec3<double>, 2>> ankle(n);
    for (std::size_t t = 0; t < n; ++t) {
      mocap::bvh_pose(clip, t, opt.import, pose);
      for (std::size_t s = 0; s < 2; ++s) ankle[t][s] = pose.position[skel.index[HumanSkeleton::kFootL + s]];
    }
    for (std::size_t s = 0; s < 2; ++s) {
      double low = 1e300;
      for (const auto& a : ankle) low = std::min(low, a[s].z());
      std::size_t best = 0;
      double best_score = 1e300;
      for (std::size_t t = 0; t < n; ++t) {
        const std::size_t a = t > 0 ? t - 1 : t, b = t + 1 < n ? t + 1 : t;
        const Vec3<double> d = ankle[b][s] - ankle[a][s];
        const double speed = std::hypot(d.x(), d.y()) * fps_in / double(b - a);
        const double score = (ankle[t][s].z() - low) + 0.1 * speed;  // 1 cm ~ 0.1 m/s
        if (score < best_score) best_score = score, best = t;
      }
      mocap::bvh_pose(clip, best, opt.import, pose);
      builder.calibrate_foot(int(s), pose);
    }
  }
  std::vector<FrameTargets> targets(n);
  for (std::size_t t = 0; t < n; ++t) {
    mocap::bvh_pose(clip, t, opt.import, pose);
    builder.build(pose, targets[t]);
  }
  for (const FrameTargets& f : targets)
    for (const Vec3<double>& p : f.points)
      if (!p.allFinite()) throw Error(source + ": the skeleton gives non-finite joint positions");
  const std::vector<std::array<bool, 2>> contact = detail::detect_contacts(targets, builder.scale(), fps_in);
  const std::vector<Keypoints<double>> unlocked = [&] {
    std::vector<Keypoints<double>> k(n);
    for (std::size_t t = 0; t < n; ++t) k[t] = targets[t].points;
    return k;
  }();
  if (opt.foot_lock) detail::foot_lock(targets, contact);
  {  // The ground in the targets' frame: under the lowest ankle target, at a flat foot's 0.035 m.
    double low = 1e300;
    for (const FrameTargets& f : targets) low = std::min({low, f.points[kLeftAnkle].z(), f.points[kRightAnkle].z()});
    for (FrameTargets& f : targets) f.ground_z = low - 0.035;
  }

  // IK, warm-started frame to frame.
  const G1Ik ik(opt.weights);
  const G1Kinematics<double> fk;
  Motion solved;
  solved.fps = fps_in;
  solved.frames.resize(n);
  RobotPose<double> cur;
  double cost_sum = 0;
  {  // First frame: the best of a few seeds (straight limbs; bent knees), as LM finds local minima.
    double best = 1e300;
    for (int seed = 0; seed < 3; ++seed) {
      RobotPose<double> p;
      p.root_pos = targets[0].points[kPelvis];
      p.root_rot = Quat<double>(targets[0].pelvis);
      if (seed >= 1)
        for (std::size_t s = 0; s < 2; ++s) p.q[6 * s + 0] = -0.4, p.q[6 * s + 3] = 0.8, p.q[6 * s + 4] = -0.4;
      if (seed == 2)
        for (std::size_t s = 0; s < 2; ++s) p.q[15 + 7 * s + 3] = 0.0;
      const double c = ik.solve(p, targets[0], nullptr, opt.foot_lock ? contact[0] : std::array<bool, 2>{false, false},
                                opt.first_frame_iters);
      if (c < best) best = c, cur = p;
    }
    cost_sum += best;
    solved.frames[0] = cur;
  }
  for (std::size_t t = 1; t < n; ++t) {
    const std::array<bool, 2> lock = opt.foot_lock ? contact[t] : std::array<bool, 2>{false, false};
    double c = ik.solve(cur, targets[t], &solved.frames[t - 1], lock, opt.frame_iters);
    cost_sum += c;
    solved.frames[t] = cur;
  }

  // Ground: lowest sole of the contacting feet on z = 0, never below it.
  std::vector<double> shift(n, 0.0), lowest(n, 0.0);
  std::vector<bool> anchored(n, false);
  LinkFrames<double> lf;
  for (std::size_t t = 0; t < n; ++t) {
    fk.links(solved.frames[t], lf);
    const double sole[2] = {sole_height(lf.links[G1Ik::kFootL]), sole_height(lf.links[G1Ik::kFootR])};
    lowest[t] = std::min(sole[0], sole[1]);
    double z = 1e300;
    for (int s = 0; s < 2; ++s)
      if (contact[t][std::size_t(s)]) z = std::min(z, sole[s]);
    if (z < 1e299) shift[t] = -z, anchored[t] = true;
  }
  {
    std::size_t last = n;  // previous anchored frame
    for (std::size_t t = 0; t < n; ++t) {
      if (!anchored[t]) continue;
      if (last == n) {
        for (std::size_t k = 0; k < t; ++k) shift[k] = shift[t];
      } else {
        for (std::size_t k = last + 1; k < t; ++k)
          shift[k] = shift[last] + (shift[t] - shift[last]) * double(k - last) / double(t - last);
      }
      last = t;
    }
    if (last == n) {  // no contact at all: stand the lowest sole of the clip on the ground
      const double low = *std::min_element(lowest.begin(), lowest.end());
      std::fill(shift.begin(), shift.end(), -low);
    } else {
      for (std::size_t k = last + 1; k < n; ++k) shift[k] = shift[last];
    }
    for (std::size_t t = 0; t < n; ++t) {
      shift[t] = std::max(shift[t], -lowest[t]);
      solved.frames[t].root_pos.z() += shift[t];
    }
  }

  RetargetResult res;
  res.motion = resample(solved, opt.fps_out);
  const std::size_t m = res.motion.frames.size();
  for (Pose& p : res.motion.frames) {  // interpolated joint angles can dip a sole a few mm: lift it
    fk.links(p, lf);
    const double low = std::min(sole_height(lf.links[G1Ik::kFootL]), sole_height(lf.links[G1Ik::kFootR]));
    if (low < 0.0) p.root_pos.z() -= low;
  }
  // Targets and contacts at the output times (linear interpolation / nearest source frame).
  res.targets.resize(m);
  res.contact.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double src = std::min(double(k) * fps_in / opt.fps_out, double(n - 1));
    const std::size_t i = std::min(std::size_t(src), n - 1), i1 = std::min(i + 1, n - 1);
    const double u = src - double(i);
    for (std::size_t p = 0; p < kNumKeypoints; ++p) {
      const Vec3<double> a = unlocked[i][p] + Vec3<double>(0, 0, shift[i]);
      const Vec3<double> b = unlocked[i1][p] + Vec3<double>(0, 0, shift[i1]);
      res.targets[k][p] = a + u * (b - a);
    }
    res.contact[k] = contact[std::min(std::size_t(std::lround(src)), n - 1)];
  }

  // Quality.
  QualityMetrics& q = res.quality;
  q.frames_in = n;
  q.frames_out = m;
  q.fps_in = fps_in;
  q.fps_out = opt.fps_out;
  q.scale = builder.scale();
  q.solve_cost_mean = cost_sum / double(n);
  double err_sum = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const Keypoints<double> k = fk.keypoints(solved.frames[t]);
    for (std::size_t p = 0; p < kNumKeypoints; ++p) {
      const double e = (k[p] - unlocked[t][p] - Vec3<double>(0, 0, shift[t])).norm();
      err_sum += e;
      q.keypoint_error_max = std::max(q.keypoint_error_max, e);
    }
  }
  q.keypoint_error_mean = err_sum / double(n * kNumKeypoints);

  std::vector<Keypoints<double>> kp(m);
  std::vector<std::array<double, 2>> sole(m);
  for (std::size_t k = 0; k < m; ++k) {
    fk.links(res.motion.frames[k], lf);
    kp[k] = G1Kinematics<double>::keypoints(lf);
    sole[k] = {sole_height(lf.links[G1Ik::kFootL]), sole_height(lf.links[G1Ik::kFootR])};
  }
  double slide_sum = 0, float_sum = 0;
  std::size_t slide_n = 0, float_n = 0, contact_n = 0, limit_frames = 0;
  for (std::size_t k = 0; k < m; ++k) {
    for (std::size_t s = 0; s < 2; ++s) {
      q.penetration_max = std::max(q.penetration_max, -sole[k][s]);
      if (!res.contact[k][s]) continue;
      ++contact_n;
      const double h = std::max(sole[k][s], 0.0);
      float_sum += h;
      ++float_n;
      q.contact_float_max = std::max(q.contact_float_max, h);
      if (k > 0 && res.contact[k - 1][s]) {
        const Vec3<double> d = kp[k][kLeftAnkle + s] - kp[k - 1][kLeftAnkle + s];
        const double v = std::hypot(d.x(), d.y()) * opt.fps_out;
        slide_sum += v;
        ++slide_n;
        q.foot_slide_max = std::max(q.foot_slide_max, v);
      }
    }
    bool any = false;
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
      const double v = res.motion.frames[k].q[j];
      if (v - ik.lower(j) < kLimitTolerance || ik.upper(j) - v < kLimitTolerance) ++q.joint_limit_hits, any = true;
    }
    limit_frames += any ? 1 : 0;
  }
  q.penetration_max = std::max(q.penetration_max, 0.0);
  q.contact_fraction = m ? double(contact_n) / double(2 * m) : 0.0;
  q.foot_slide_mean = slide_n ? slide_sum / double(slide_n) : 0.0;
  q.contact_float_mean = float_n ? float_sum / double(float_n) : 0.0;
  q.joint_limit_frame_fraction = m ? double(limit_frames) / double(m) : 0.0;
  double jit_sum = 0;
  std::size_t jit_n = 0;
  for (std::size_t k = 1; k + 1 < m; ++k)
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
      const auto& f = res.motion.frames;
      const double a = std::abs(f[k + 1].q[j] - 2 * f[k].q[j] + f[k - 1].q[j]) * opt.fps_out * opt.fps_out;
      jit_sum += a;
      ++jit_n;
      q.jitter_max = std::max(q.jitter_max, a);
    }
  q.jitter_mean = jit_n ? jit_sum / double(jit_n) : 0.0;
  // Accelerations the IK adds beyond the source's: robot keypoints vs the targets they track.
  double acc_robot = 0, acc_target = 0;
  for (std::size_t k = 1; k + 1 < m; ++k)
    for (std::size_t p = 0; p < kNumKeypoints; ++p) {
      acc_robot += (kp[k + 1][p] - 2 * kp[k][p] + kp[k - 1][p]).norm();
      acc_target += (res.targets[k + 1][p] - 2 * res.targets[k][p] + res.targets[k - 1][p]).norm();
    }
  q.jitter_ratio = acc_target > 1e-12 ? acc_robot / acc_target : (acc_robot > 1e-12 ? 1e9 : 1.0);
  return res;
}

}  // namespace pamor::retarget
