// A low-pass filter on the emitted pose stream. The decoder's frames carry jitter a human motion
// does not have: their joint jerk (third differences at 20 Hz) is 2–4 × that of the retargeted
// corpus, most of it on joints that should be nearly still. The smoother runs a critically damped
// second-order low-pass — two identical exponential-smoothing sections, y = a x + (1 - a) y' —
// over every joint angle, the pelvis position and the pelvis quaternion, frame by frame, with state
// carried across primitives.
//
// Its cutoff adapts per channel, the idea of the "1 euro" filter (Casiez, Roussel and Vogel, CHI
// 2012): the base cutoff plus a gain times that channel's speed. A joint at rest is smoothed hard,
// since jitter is all there is to remove from it; a joint in fast deliberate motion passes with
// little attenuation and lag, and at a cutoff at or above Nyquist not at all (a = 1).
//
// Why this form: every section's output is a weighted mean of its input and its previous output
// (0 < a <= 1), also when a changes from frame to frame, so the filter never overshoots — joint
// angles inside their limits stay inside them. It is causal: a frame needs only earlier frames, so
// nothing waits for the next primitive. The price is lag, 2 (1 - a) / a frames at low
// frequencies: 3.2 frames (160 ms) at a 1 Hz cutoff, 0.7 (37 ms) at 3 Hz, none when passed through.
// The features and the history fed back to the model are untouched: only what is emitted changes.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "pamor/math/rotation.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace pamor {

/// The weight a of the sections whose cascade of two has its -3 dB point at `cutoff_hz` for frames
/// at `fps`; 1 (pass through) at or above Nyquist.
inline double smoothing_weight(double cutoff_hz, double fps) noexcept {
  if (!(cutoff_hz < 0.5 * fps)) return 1.0;
  // One section: |H1|^2 = a^2 / (a^2 + 2 (1 - a)(1 - cos w)). Two meet -3 dB where |H1|^2 = r =
  // 1 / sqrt(2), i.e. (1 - r) a^2 + 2 r c a - 2 r c = 0 with c = 1 - cos w: the positive root.
  const double r = 1.0 / std::sqrt(2.0);
  const double c = 1.0 - std::cos(2.0 * kPi<double> * cutoff_hz / fps);
  return (-r * c + std::sqrt(r * r * c * c + 2.0 * r * (1.0 - r) * c)) / (1.0 - r);
}

/// Smooths a stream of poses. Real-time: fixed state, no allocation, noexcept.
template <typename T> class PoseSmoother {
 public:
  /// The channels filtered: 29 joint angles, the pelvis x, y, z and the quaternion's x, y, z, w.
  static constexpr std::size_t kChannels = g1::kNumJoints + 3 + 4;

  /// `cutoff_hz` 0 (or non-finite) turns the filter off. `speed_gain` > 0 raises each channel's
  /// cutoff by speed_gain × its speed (rad/s, or m/s for the pelvis position; a 1 Hz exponential
  /// average of |x[n] - x[n-1]| × fps). Keeps the state: call reset() to restart from a pose.
  void configure(double cutoff_hz, double fps, double speed_gain = 0.0) noexcept {
    if (!(cutoff_hz > 0.0) || !std::isfinite(cutoff_hz) || !(fps > 0.0) || !std::isfinite(fps)) {
      cutoff_hz_ = 0.0;
      return;
    }
    fps_ = fps;
    cutoff_hz_ = cutoff_hz;
    speed_gain_ = std::isfinite(speed_gain) && speed_gain > 0.0 ? speed_gain : 0.0;
    weight_ = smoothing_weight(cutoff_hz_, fps);
    speed_keep_ = std::exp(-2.0 * kPi<double> * 1.0 / fps);
  }
  double cutoff_hz() const noexcept { return cutoff_hz_; }
  double speed_gain() const noexcept { return speed_gain_; }
  bool enabled() const noexcept { return cutoff_hz_ > 0.0; }

  /// Forgets the stream: the next pose given to apply() starts it, as if it had been held forever.
  void reset() noexcept { started_ = false; }
  /// Starts the stream at rest at `pose` (the robot standing still there).
  void reset(const RobotPose<T>& pose) noexcept {
    pack(pose, x_prev_);
    s1_ = s2_ = x_prev_;
    speed_.fill(0.0);
    started_ = true;
  }

  /// Filters `pose` in place (nothing when off). A non-finite input channel passes through and the
  /// stream restarts from the next pose, so one bad value is not smeared over the frames after it.
  void apply(RobotPose<T>& pose) noexcept {
    if (!enabled()) return;
    if (!started_) {
      reset(pose);
      return;
    }
    std::array<double, kChannels> x;
    pack(pose, x);
    // The quaternion's sign is arbitrary: take the one next to the filtered orientation, so the
    // filter never averages q with -q.
    double dot = 0.0;
    for (std::size_t i = kQuat; i < kQuat + 4; ++i) dot += x[i] * s2_[i];
    if (dot < 0.0)
      for (std::size_t i = kQuat; i < kQuat + 4; ++i) x[i] = -x[i];
    bool finite = true;
    for (double v : x) finite = finite && std::isfinite(v);
    if (!finite) {
      started_ = false;
      return;
    }
    for (std::size_t i = 0; i < kChannels; ++i) {
      double a = weight_;
      if (speed_gain_ > 0.0) {
        speed_[i] = speed_keep_ * speed_[i] + (1.0 - speed_keep_) * std::abs(x[i] - x_prev_[i]) * fps_;
        a = smoothing_weight(cutoff_hz_ + speed_gain_ * speed_[i], fps_);
      }
      s1_[i] = a * x[i] + (1.0 - a) * s1_[i];
      s2_[i] = a * s1_[i] + (1.0 - a) * s2_[i];
      x_prev_[i] = x[i];
    }
    unpack(s2_, pose);
  }

 private:
  static constexpr std::size_t kRoot = g1::kNumJoints, kQuat = g1::kNumJoints + 3;

  static void pack(const RobotPose<T>& p, std::array<double, kChannels>& x) noexcept {
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) x[j] = double(p.q[j]);
    for (int i = 0; i < 3; ++i) x[kRoot + std::size_t(i)] = double(p.root_pos[i]);
    const auto& c = p.root_rot.coeffs();  // x, y, z, w
    for (int i = 0; i < 4; ++i) x[kQuat + std::size_t(i)] = double(c[i]);
  }
  static void unpack(const std::array<double, kChannels>& x, RobotPose<T>& p) noexcept {
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) p.q[j] = T(x[j]);
    for (int i = 0; i < 3; ++i) p.root_pos[i] = T(x[kRoot + std::size_t(i)]);
    const Quat<T> q{T(x[kQuat + 3]), T(x[kQuat]), T(x[kQuat + 1]), T(x[kQuat + 2])};  // w, x, y, z
    const T n = q.norm();
    if (n > T(0)) p.root_rot = Quat<T>(q.coeffs() / n);
  }

  double cutoff_hz_ = 0.0, speed_gain_ = 0.0, fps_ = 20.0, weight_ = 1.0, speed_keep_ = 0.0;
  bool started_ = false;
  std::array<double, kChannels> x_prev_{}, s1_{}, s2_{}, speed_{};
};

}  // namespace pamor
