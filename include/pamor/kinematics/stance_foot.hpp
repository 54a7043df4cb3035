// Stance-foot pinning: a foot that stands on the floor should not slide over it. The decoder places
// the root from the model's own root velocity, and nothing ties that to the feet, so a planted foot
// drifts over the floor (mean foot slide ~1.2-1.8 x the retargeted corpus's, docs/results.md). This
// moves each emitted pose rigidly in the floor plane (a turn about the vertical and a shift) so that
// the planted sole points return to where they were the frame before: a foot on the floor stays
// where it was put, and the body moves as far as its legs carry it.
//
// Each of a sole's four contact spheres has a contact weight: 1 with its bottom at or below
// kFullContact above the floor, falling linearly to 0 at kNoContact, and the smaller of this frame's
// and the previous frame's (both frames must touch the floor for a drift to be a slide). The motion
// is the weighted least-squares rigid fit (2-D Procrustes) of this frame's touching sphere centres
// onto the previous frame's, so a foot rolling from heel to toe is judged by the points that touch
// and a foot twisting on the floor is turned back; it is applied scaled by the firmest foot's
// largest sphere weight (a firmly planted foot is pinned exactly, a lightly touching pair only in
// part), at most kMaxShift and kMaxTurn a frame (more is a step, not a slide). Only the root's x, y
// and yaw change, never the joints, the height or the tilt (run after lift_onto_ground), so the
// posture and the affect cues measured from it stay as decoded; the motion accumulates, so the
// emitted path is the model's path minus the slides. Two planted feet drifting apart cannot be
// undone by moving the whole body: the fit splits the difference. Allocation-free; reset() at any
// discontinuity.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "pamor/kinematics/ground_contact.hpp"

namespace pamor {

template <typename T> class StanceFootPinning {
 public:
  static constexpr T kFullContact = T(0.02);  ///< m: a sole sphere this close to the floor counts as planted
  static constexpr T kNoContact = T(0.05);    ///< m: a sphere this high is in the air
  static constexpr T kMaxShift = T(0.03);     ///< m: the largest correction of one frame (0.6 m/s at 20 Hz)
  static constexpr T kMaxTurn = T(0.05);      ///< rad: the largest yaw correction of one frame (1 rad/s at 20 Hz)

  /// Forget the previous frame (the next frame is not corrected, and the offset restarts at 0).
  void reset() noexcept {
    have_previous_ = false;
    offset_x_ = offset_y_ = offset_yaw_ = T(0);
  }

  /// Corrects `pose` (already on the floor) and returns this frame's shift of the planted points' centre (m,
  /// at most kMaxShift; the turn about it, at most kMaxTurn, comes on top).
  /// A non-finite pose is left as it is and ends the contact (nothing to measure by).
  T apply(RobotPose<T>& pose, const G1Kinematics<T>& fk) noexcept {
    apply_offset(pose);
    LinkFrames<T> frames;
    fk.links(pose, frames);
    Spheres now;
    bool finite = true;
    for (std::size_t f = 0; f < 2; ++f) {
      const std::array<Vec3<T>, 4> local = sole_points<T>();
      for (std::size_t i = 0; i < 4; ++i) {
        now.at[f][i] = frames.links[kFootJoints[f]].apply(local[i]);
        now.weight[f][i] = contact_weight(now.at[f][i].z() - T(kSoleRadius));
        finite = finite && now.at[f][i].allFinite();
      }
    }
    if (!finite) {
      have_previous_ = false;
      return T(0);
    }
    Correction c;
    if (have_previous_) c = fit(now);
    // Rotate about the planted points' centre, then translate: x' = R (x - centre) + centre + shift.
    const T cs = std::cos(c.yaw), sn = std::sin(c.yaw);
    auto move = [&](T& x, T& y) {
      const T dx = x - c.centre_x, dy = y - c.centre_y;
      x = c.centre_x + cs * dx - sn * dy + c.shift_x;
      y = c.centre_y + sn * dx + cs * dy + c.shift_y;
    };
    move(pose.root_pos.x(), pose.root_pos.y());
    move(offset_x_, offset_y_);
    if (c.yaw != T(0)) {
      const Quat<T> turn(Eigen::AngleAxis<T>(c.yaw, Vec3<T>::UnitZ()));
      pose.root_rot = (turn * pose.root_rot).normalized();
      offset_yaw_ += c.yaw;
    }
    previous_ = now;
    for (auto& foot : previous_.at)
      for (Vec3<T>& p : foot) move(p.x(), p.y());
    have_previous_ = true;
    return std::hypot(c.shift_x, c.shift_y);
  }

  /// The offset accumulated since the last reset: emitted = Rz(offset_yaw) * decoded + (offset_x, offset_y).
  T offset_x() const noexcept { return offset_x_; }
  T offset_y() const noexcept { return offset_y_; }
  T offset_yaw() const noexcept { return offset_yaw_; }

  static T contact_weight(T sole_height) noexcept {
    return std::min(T(1), std::max(T(0), (kNoContact - sole_height) / (kNoContact - kFullContact)));
  }

 private:
  struct Spheres {
    std::array<std::array<Vec3<T>, 4>, 2> at{};  // world positions of the sphere centres, per foot
    std::array<std::array<T, 4>, 2> weight{};
  };
  struct Correction {
    T yaw = T(0), centre_x = T(0), centre_y = T(0), shift_x = T(0), shift_y = T(0);
  };

  void apply_offset(RobotPose<T>& pose) const noexcept {
    if (offset_yaw_ != T(0)) {
      const T cs = std::cos(offset_yaw_), sn = std::sin(offset_yaw_);
      const T x = pose.root_pos.x(), y = pose.root_pos.y();
      pose.root_pos.x() = cs * x - sn * y;
      pose.root_pos.y() = sn * x + cs * y;
      pose.root_rot = (Quat<T>(Eigen::AngleAxis<T>(offset_yaw_, Vec3<T>::UnitZ())) * pose.root_rot).normalized();
    }
    pose.root_pos.x() += offset_x_;
    pose.root_pos.y() += offset_y_;
  }

  /// The rigid horizontal motion (weighted least squares over the touching spheres) that takes
  /// this frame's sole points back to the previous frame's, scaled by the firmest foot's weight.
  Correction fit(const Spheres& now) const noexcept {
    Correction c;
    T sum = T(0), strongest = T(0), cx = T(0), cy = T(0), px = T(0), py = T(0);
    std::array<std::array<T, 4>, 2> w{};
    for (std::size_t f = 0; f < 2; ++f) {
      T foot = T(0);
      for (std::size_t i = 0; i < 4; ++i) {
        w[f][i] = std::min(now.weight[f][i], previous_.weight[f][i]);
        foot = std::max(foot, w[f][i]);
        sum += w[f][i];
        cx += w[f][i] * now.at[f][i].x(), cy += w[f][i] * now.at[f][i].y();
        px += w[f][i] * previous_.at[f][i].x(), py += w[f][i] * previous_.at[f][i].y();
      }
      strongest = std::max(strongest, foot);
    }
    if (!(sum > T(0))) return c;
    cx /= sum, cy /= sum, px /= sum, py /= sum;
    T dot = T(0), cross = T(0);
    for (std::size_t f = 0; f < 2; ++f)
      for (std::size_t i = 0; i < 4; ++i) {
        const T ax = now.at[f][i].x() - cx, ay = now.at[f][i].y() - cy;
        const T bx = previous_.at[f][i].x() - px, by = previous_.at[f][i].y() - py;
        dot += w[f][i] * (ax * bx + ay * by);
        cross += w[f][i] * (ax * by - ay * bx);
      }
    const T yaw = dot > T(0) ? std::atan2(cross, dot) : T(0);
    c.yaw = std::min(std::max(strongest * yaw, -kMaxTurn), kMaxTurn);
    c.centre_x = cx, c.centre_y = cy;
    c.shift_x = strongest * (px - cx), c.shift_y = strongest * (py - cy);
    const T length = std::hypot(c.shift_x, c.shift_y);
    if (length > kMaxShift) c.shift_x *= kMaxShift / length, c.shift_y *= kMaxShift / length;
    return c;
  }

  Spheres previous_;
  bool have_previous_ = false;
  T offset_x_ = T(0), offset_y_ = T(0), offset_yaw_ = T(0);
};

}  // namespace pamor
