// The executed-affect monitor: the valence-arousal labeller (docs/design.md §5) run online on the
// motion a robot actually executes, as its state reports it, once per 400 ms window.
//
// Each control tick gives it the robot's joint angles and base orientation (the pelvis IMU), and,
// where a simulator knows it, the true pelvis position. It resamples them to the labeller's 20 Hz
// (linear in the joints and the position, slerp in the orientation, at exact multiples of 50 ms), and
// reconstructs the pelvis position when it is not given: the height puts the lower sole on the floor,
// and the horizontal motion is stance-foot odometry (the lower foot is taken not to slide, so the pelvis
// moves by what that foot moves relative to it). Every window of 8 frames gives the mean of their
// labels, with the statistics of the model that generated the motion, and says which root it used.
//
// Real-time: one thread calls on_state(); another (or the same) pops the windows. Nothing allocates.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "pamor/affect/cues.hpp"
#include "pamor/affect/va_labeller.hpp"
#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/kinematics/ground_contact.hpp"
#include "pamor/runtime/joint_command.hpp"
#include "pamor/runtime/spsc_queue.hpp"

namespace pamor::runtime {

enum class RootSource : std::uint8_t {
  estimated = 0,     ///< from the joints and the IMU: lower sole on the floor, stance-foot odometry
  ground_truth = 1,  ///< the simulator's pelvis position
};

/// One window's labels of the executed motion.
struct ExecutedAffect {
  std::uint64_t window = 0;  ///< 0, 1, 2, ... (8 frames of 50 ms each)
  double t_end = 0.0;        ///< the time of its last frame (the caller's clock, s)
  float valence = 0.0f, arousal = 0.0f;
  RootSource root = RootSource::estimated;
};

class AffectMonitor {
 public:
  static constexpr double kFps = 20.0;  ///< the labeller's rate (docs/design.md §5)
  static constexpr std::size_t kWindowFrames = affect::kFutureFrames;

  explicit AffectMonitor(const affect::VaStats& stats) : stats_(stats) {}

  /// The newest robot state at `now` (s, any monotonic clock). root_pos: the true pelvis position
  /// (x, y, z, m), or nullptr to estimate it.
  void on_state(const JointState& s, double now, const double* root_pos = nullptr) noexcept {
    Sample cur;
    cur.t = now;
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) cur.q[i] = double(s.q[i]);
    cur.rot = Quat<double>(double(s.imu_quat_wxyz[0]), double(s.imu_quat_wxyz[1]), double(s.imu_quat_wxyz[2]),
                           double(s.imu_quat_wxyz[3]));
    if (!finite(cur) || cur.rot.norm() < 1e-6) return;  // a bad state never enters the labeller
    cur.rot.normalize();
    cur.has_root = root_pos != nullptr;
    if (cur.has_root) cur.root = Vec3<double>(root_pos[0], root_pos[1], root_pos[2]);
    if (!have_prev_) {
      prev_ = cur;
      have_prev_ = true;
      next_t_ = std::ceil(now * kFps) / kFps;
      return;
    }
    if (!(now > prev_.t)) return;
    // Every 20 Hz instant in (prev, now]: interpolate and label it.
    while (next_t_ <= now) {
      const double a = (next_t_ - prev_.t) / (now - prev_.t);
      frame(interpolate(prev_, cur, std::clamp(a, 0.0, 1.0)), next_t_);
      next_t_ += 1.0 / kFps;
    }
    prev_ = cur;
  }

  /// The next finished window, if any.
  bool pop(ExecutedAffect& out) noexcept { return done_.pop(out); }
  std::uint64_t windows() const noexcept { return windows_; }
  /// Windows lost because nobody popped them in time.
  std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  struct Sample {
    double t = 0.0;
    std::array<double, g1::kNumJoints> q{};
    Quat<double> rot = Quat<double>::Identity();
    Vec3<double> root = Vec3<double>::Zero();
    bool has_root = false;
  };

  static bool finite(const Sample& s) noexcept {
    for (double v : s.q)
      if (!std::isfinite(v)) return false;
    return std::isfinite(s.rot.w()) && std::isfinite(s.rot.x()) && std::isfinite(s.rot.y()) && std::isfinite(s.rot.z());
  }

  static Sample interpolate(const Sample& a, const Sample& b, double u) noexcept {
    Sample s;
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) s.q[i] = a.q[i] + u * (b.q[i] - a.q[i]);
    s.rot = a.rot.slerp(u, b.rot);
    s.has_root = a.has_root && b.has_root;
    if (s.has_root) s.root = a.root + u * (b.root - a.root);
    return s;
  }

  // The foot's position relative to the pelvis (world-oriented) and the lowest sole height, for a
  // pose with the pelvis at the origin.
  struct Feet {
    std::array<Vec3<double>, 2> rel;
    std::array<double, 2> low;
  };
  Feet feet(const Pose& p) const noexcept {
    LinkFrames<double> f;
    fk_.links(p, f);
    Feet out;
    for (std::size_t k = 0; k < 2; ++k) {
      out.rel[k] = f.links[kFootJoints[k]].p;
      out.low[k] = sole_height(f.links[kFootJoints[k]]);
    }
    return out;
  }

  void frame(const Sample& s, double t) noexcept {
    Pose p;
    p.root_rot = s.rot;
    for (std::size_t i = 0; i < g1::kNumJoints; ++i) p.q[i] = s.q[i];
    RootSource src = RootSource::ground_truth;
    if (s.has_root) {
      p.root_pos = s.root;
    } else {
      src = RootSource::estimated;
      p.root_pos = Vec3<double>::Zero();
      const Feet now = feet(p);
      const std::size_t stance = now.low[0] <= now.low[1] ? 0 : 1;
      Vec3<double> root = est_root_;
      if (have_feet_) {  // the stance foot stays where it was: the pelvis moves by the opposite of its relative motion
        root.x() += last_feet_.rel[stance].x() - now.rel[stance].x();
        root.y() += last_feet_.rel[stance].y() - now.rel[stance].y();
      }
      root.z() = -std::min(now.low[0], now.low[1]);
      est_root_ = root;
      last_feet_ = now;
      have_feet_ = true;
      p.root_pos = root;
    }
    k2_ = k1_;
    k1_ = k0_;
    k0_ = fk_.keypoints(p);
    ++frames_;
    if (frames_ < affect::kFirstCueFrame + 1) return;  // a cue needs two frames before it
    const affect::VaLabel l = affect::label_frame(affect::cues_of_frame(k2_, k1_, k0_, p.root_rot, kFps), stats_);
    sum_v_ += l.v;
    sum_a_ += l.a;
    mixed_ |= src == RootSource::estimated;
    if (++in_window_ == kWindowFrames) {
      ExecutedAffect e;
      e.window = windows_++;
      e.t_end = t;
      e.valence = float(sum_v_ / double(kWindowFrames));
      e.arousal = float(sum_a_ / double(kWindowFrames));
      e.root = mixed_ ? RootSource::estimated : RootSource::ground_truth;
      if (!done_.push(e)) ++dropped_;
      sum_v_ = sum_a_ = 0.0;
      in_window_ = 0;
      mixed_ = false;
    }
  }

  affect::VaStats stats_;
  G1Kinematics<double> fk_;
  Sample prev_;
  bool have_prev_ = false, have_feet_ = false, mixed_ = false;
  double next_t_ = 0.0;
  Vec3<double> est_root_ = Vec3<double>::Zero();
  Feet last_feet_{};
  Keypoints<double> k0_{}, k1_{}, k2_{};
  std::uint64_t frames_ = 0, windows_ = 0, dropped_ = 0;
  std::size_t in_window_ = 0;
  double sum_v_ = 0.0, sum_a_ = 0.0;
  SpscQueue<ExecutedAffect, 16> done_;
};

}  // namespace pamor::runtime
