// Stance-foot pinning: a foot that stands on the floor should not slide over it. The decoder places
// the root from the model's own root velocity, and nothing ties that to the feet, so a planted foot
// drifts over the floor (mean foot slide ~1.2-1.8 x the retargeted corpus's, docs/results.md). This
// shifts each emitted pose horizontally by the opposite of the planted feet's drift since the last
// frame, so a foot on the floor stays where it was put and the body moves as far as its legs carry it.
//
// Each of a sole's four contact spheres has a contact weight: 1 with its bottom at or below
// kFullContact above the floor, falling linearly to 0 at kNoContact, and the smaller of this frame's
// and the previous frame's (both frames must touch the floor for a drift to be a slide). A foot's
// drift is the weighted mean displacement of its spheres, so a foot rolling from heel to toe is
// judged by the points that touch; its weight is its largest sphere weight. The correction is the two
// feet's weighted mean drift times the larger foot weight (a firmly planted foot is pinned exactly, a
// lightly touching pair only in part), at most kMaxShift a frame (a larger drift is a step or a
// pivot, not a slide). Only x and y of the root change, never the joints, the orientation or the
// height (run after lift_onto_ground), so every body point moves by the same horizontal offset and
// the posture and the affect cues measured from it stay as decoded; the offset accumulates, so the
// emitted path is the model's path minus the slides. A foot turning about a planted point is not
// corrected. Allocation-free; reset() at any discontinuity.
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

  /// Forget the previous frame (the next frame is not corrected, and the offset restarts at 0).
  void reset() noexcept {
    have_previous_ = false;
    offset_x_ = offset_y_ = T(0);
  }

  /// Corrects `pose` (already on the floor) and returns the horizontal shift applied this frame (m).
  /// A non-finite pose is left as it is and ends the contact (nothing to measure by).
  T apply(RobotPose<T>& pose, const G1Kinematics<T>& fk) noexcept {
    pose.root_pos.x() += offset_x_;
    pose.root_pos.y() += offset_y_;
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
    T dx = T(0), dy = T(0);
    if (have_previous_) {
      T sum = T(0), strongest = T(0);
      for (std::size_t f = 0; f < 2; ++f) {
        T wf = T(0), sx = T(0), sy = T(0), foot = T(0);
        for (std::size_t i = 0; i < 4; ++i) {
          const T w = std::min(now.weight[f][i], previous_.weight[f][i]);
          sx += w * (now.at[f][i].x() - previous_.at[f][i].x());
          sy += w * (now.at[f][i].y() - previous_.at[f][i].y());
          wf += w;
          foot = std::max(foot, w);
        }
        if (wf > T(0)) {  // this foot's mean drift, weighted by how firmly it stands
          dx -= foot * sx / wf;
          dy -= foot * sy / wf;
        }
        sum += foot;
        strongest = std::max(strongest, foot);
      }
      const T scale = sum > T(0) ? strongest / sum : T(0);
      dx *= scale;
      dy *= scale;
      const T length = std::hypot(dx, dy);
      if (length > kMaxShift) {
        dx *= kMaxShift / length;
        dy *= kMaxShift / length;
      }
    }
    pose.root_pos.x() += dx;
    pose.root_pos.y() += dy;
    offset_x_ += dx;
    offset_y_ += dy;
    previous_ = now;
    for (auto& foot : previous_.at)
      for (Vec3<T>& p : foot) p += Vec3<T>(dx, dy, T(0));
    have_previous_ = true;
    return std::hypot(dx, dy);
  }

  /// The horizontal offset accumulated since the last reset (m): emitted minus decoded root x, y.
  T offset_x() const noexcept { return offset_x_; }
  T offset_y() const noexcept { return offset_y_; }

  static T contact_weight(T sole_height) noexcept {
    return std::min(T(1), std::max(T(0), (kNoContact - sole_height) / (kNoContact - kFullContact)));
  }

 private:
  struct Spheres {
    std::array<std::array<Vec3<T>, 4>, 2> at{};  // world positions of the sphere centres, per foot
    std::array<std::array<T, 4>, 2> weight{};
  };
  Spheres previous_;
  bool have_previous_ = false;
  T offset_x_ = T(0), offset_y_ = T(0);
};

}  // namespace pamor
