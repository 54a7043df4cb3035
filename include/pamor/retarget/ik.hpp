// Whole-body inverse kinematics of the G1 on the project's FK: Levenberg-Marquardt over the
// floating root (position, orientation) and the 29 joints, with box constraints from the URDF
// joint limits (each step is projected back into the limits), a temporal term that pulls towards
// the previous frame's solution and a weak one towards q = 0 (it settles the redundant joints,
// e.g. the forearm roll). Residuals: the 14 keypoint positions, the orientations of pelvis, torso
// and both feet (rotation vector of R * R_target^T), the hand directions (wrist_yaw_link +x), a
// one-sided ground clearance of the sole points and a one-sided clearance of each hand and
// forearm from the same side's hip/thigh (a keep-out capsule, see thigh_capsule()).
// The Jacobian is analytic: every joint is revolute, so the column of joint j for a point p on a
// descendant link is a_j x (p - o_j) (a_j its world axis, o_j its origin) and for an orientation a_j.
// A solve allocates nothing: all matrices are fixed-size.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "pamor/kinematics/forward_kinematics.hpp"
#include "pamor/kinematics/ground_contact.hpp"
#include "pamor/retarget/human_targets.hpp"

namespace pamor::retarget {

/// Residual weights (position residuals in m, orientation in rad: 1 rad weighs like `w` metres).
struct IkWeights {
  std::array<double, kNumKeypoints> point{2.0, 1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 1.0, 1.0, 1.0, 1.0, 1.5, 1.5};
  double pelvis_rot = 0.3, torso_rot = 0.3, foot_rot = 0.15;
  double hand_dir = 0.05;  ///< per unit of direction error (~rad)
  double locked_ankle = 4.0;  ///< ankle weight while its foot is locked to the ground
  double temporal = 0.05;     ///< per rad (joints, root orientation) and per m (root position)
  double rest = 0.01;         ///< per rad, towards q = 0
  double ground = 3.0;        ///< per m of a sole point below FrameTargets::ground_z (one-sided)
  double arm_clear = 5.0;     ///< per m of a hand/forearm point inside its thigh keep-out (one-sided)
};

/// Keep-out of the hip and thigh, per leg: a segment from a point on *_hip_roll_link to the
/// *_knee_link origin. Sized from the collision hulls (assets/g1/urdf/meshes, vertex bounds): around
/// the hip_roll_link origin the hip_pitch and hip_roll hulls reach 0.049 m sideways, 0.080 m forward
/// and 0.067 m up, so the segment starts 0.02 m forward and up of it, and 0.055 m covers them and the
/// thigh (hip_yaw_link hull, +-0.045 m). Humans hang their arms against the thighs; the G1's hips
/// stick out further, so without this the hands sink into the hip hulls (MuJoCo `pamor check`).
struct ThighCapsule {
  Vec3<double> a, b;  ///< world segment ends
};
inline constexpr double kThighRadius = 0.055;
/// Clearance from the thigh segment (m) of each arm point: the wrist_yaw_link hull (radius 0.035
/// about (0.012, 0, 0)) and of the forearm midpoint (wrist_roll/pitch hulls, radius 0.03), each
/// plus a 0.01 m margin, as MuJoCo's hull contacts are boxier than the capsule.
inline constexpr double kHandClearance = kThighRadius + 0.035 + 0.01;
inline constexpr double kForearmClearance = kThighRadius + 0.03 + 0.01;
inline Vec3<double> thigh_top_offset() { return Vec3<double>(0.02, 0.0, 0.02); }
inline Vec3<double> hand_centre_offset() { return Vec3<double>(0.012, 0.0, 0.0); }
/// side 0 = left, 1 = right; links are the FK's (hip_roll 1/7, knee 3/9).
inline ThighCapsule thigh_capsule(const LinkFrames<double>& f, int side) {
  const std::size_t roll = side == 0 ? 1 : 7, knee = side == 0 ? 3 : 9;
  return {f.links[roll].apply(thigh_top_offset()), f.links[knee].p};
}
/// Distance of p from segment [a, b]; `s` gets the closest point's parameter.
inline double segment_distance(const Vec3<double>& p, const Vec3<double>& a, const Vec3<double>& b, double* s = nullptr) {
  const Vec3<double> ab = b - a;
  const double t = std::min(std::max((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0), 1.0);
  if (s) *s = t;
  return (p - (a + t * ab)).norm();
}

// The sole of each *_ankle_roll_link (the URDF's four collision spheres): kinematics/ground_contact.hpp.
using pamor::kSoleRadius;
using pamor::sole_height;
using pamor::sole_points;

class G1Ik {
 public:
  static constexpr int kDof = 6 + int(g1::kNumJoints);  // root translation, root rotation, joints
  static constexpr int kRows = 3 * int(kNumKeypoints) + 3 * 4 + 3 * 2 + 8 + 4;  // + 4 sole points per foot, 2 arm points per side
  using Jac = Eigen::Matrix<double, kRows, kDof>;
  using Res = Eigen::Matrix<double, kRows, 1>;
  using Vec = Eigen::Matrix<double, kDof, 1>;
  using Hess = Eigen::Matrix<double, kDof, kDof>;

  static constexpr std::size_t kTorso = 14, kFootL = 5, kFootR = 11, kHandL = 21, kHandR = 28;
  static constexpr std::size_t kElbowL = 18, kElbowR = 25;

  explicit G1Ik(IkWeights w = {}) : w_(w) {
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
      lower_[j] = g1::kJoints[j].lower;
      upper_[j] = g1::kJoints[j].upper;
      axis_local_[j] = Vec3<double>(g1::kJoints[j].axis[0], g1::kJoints[j].axis[1], g1::kJoints[j].axis[2]).normalized();
    }
    // ancestor_[l][j]: joint j moves link l (inclusive).
    for (std::size_t l = 0; l < g1::kNumJoints; ++l) {
      ancestor_[l].fill(false);
      for (int j = int(l); j >= 0; j = g1::kJoints[std::size_t(j)].parent) ancestor_[l][std::size_t(j)] = true;
    }
  }

  const IkWeights& weights() const { return w_; }
  double lower(std::size_t j) const { return lower_[j]; }
  double upper(std::size_t j) const { return upper_[j]; }

  /// Solves for `pose` in place (its value is the starting point). `prev` is the temporal anchor
  /// (nullptr: none); `locked[s]` raises the ankle weight of a foot pinned to the ground.
  /// Returns the final cost.
  double solve(RobotPose<double>& pose, const FrameTargets& t, const RobotPose<double>* prev,
               const std::array<bool, 2>& locked, int max_iters) const {
    clamp(pose);
    double lambda = 1e-3;
    double cost = evaluate(pose, t, prev, locked, nullptr, nullptr);
    for (int it = 0; it < max_iters; ++it) {
      Hess H;
      Vec g;
      evaluate(pose, t, prev, locked, &H, &g);
      bool improved = false;
      for (int tries = 0; tries < 6 && !improved; ++tries) {
        Hess A = H;
        A.diagonal().array() += lambda * (1.0 + H.diagonal().array());
        Vec step;
        if (!cholesky_solve(A, g, step)) {
          lambda *= 10.0;
          continue;
        }
        step = -step;
        RobotPose<double> trial = apply(pose, step);
        const double c = evaluate(trial, t, prev, locked, nullptr, nullptr);
        if (c < cost) {
          const double gain = cost - c;
          pose = trial;
          cost = c;
          improved = true;
          lambda = std::max(lambda * 0.3, 1e-7);
          if (gain < 1e-10 * (1.0 + cost) || step.norm() < 1e-7) return cost;
        } else {
          lambda *= 10.0;
        }
      }
      if (!improved) break;
    }
    return cost;
  }

  void clamp(RobotPose<double>& p) const {
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) p.q[j] = std::min(std::max(p.q[j], lower_[j]), upper_[j]);
  }

 private:
  RobotPose<double> apply(const RobotPose<double>& p, const Vec& step) const {
    RobotPose<double> out = p;
    out.root_pos += step.segment<3>(0);
    const Vec3<double> w = step.segment<3>(3);
    const double a = w.norm();
    if (a > 1e-12) out.root_rot = (Quat<double>(Eigen::AngleAxis<double>(a, w / a)) * p.root_rot).normalized();
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) out.q[j] = p.q[j] + step(6 + int(j));
    clamp(out);
    return out;
  }

  /// Solves A x = b for a symmetric positive definite A by Cholesky, in plain loops (small and
  /// fixed-size; Eigen's blocked kernels trip GCC 12's -Wmaybe-uninitialized with AVX-512).
  static bool cholesky_solve(Hess& A, const Vec& b, Vec& x) {
    for (int j = 0; j < kDof; ++j) {
      double d = A(j, j);
      for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
      if (!(d > 1e-300)) return false;
      const double l = std::sqrt(d);
      A(j, j) = l;
      for (int i = j + 1; i < kDof; ++i) {
        double v = A(i, j);
        for (int k = 0; k < j; ++k) v -= A(i, k) * A(j, k);
        A(i, j) = v / l;
      }
    }
    for (int i = 0; i < kDof; ++i) {  // L y = b
      double v = b(i);
      for (int k = 0; k < i; ++k) v -= A(i, k) * x(k);
      x(i) = v / A(i, i);
    }
    for (int i = kDof - 1; i >= 0; --i) {  // L^T x = y
      double v = x(i);
      for (int k = i + 1; k < kDof; ++k) v -= A(k, i) * x(k);
      x(i) = v / A(i, i);
    }
    return true;
  }

  static Vec3<double> rotation_error(const Mat3<double>& R, const Mat3<double>& target) {
    const Eigen::AngleAxis<double> aa(R * target.transpose());
    return aa.angle() * aa.axis();
  }

  /// Cost 0.5 |W r|^2 + regularisers; with H, g: also the Gauss-Newton normal equations.
  double evaluate(const RobotPose<double>& pose, const FrameTargets& t, const RobotPose<double>* prev,
                  const std::array<bool, 2>& locked, Hess* H, Vec* g) const {
    LinkFrames<double> f;
    fk_.links(pose, f);
    const Keypoints<double> k = G1Kinematics<double>::keypoints(f);
    Res r;
    Jac J;
    const bool jac = H != nullptr;
    if (jac) J.setZero();
    int row = 0;
    std::array<Vec3<double>, g1::kNumJoints> axis;
    if (jac)
      for (std::size_t j = 0; j < g1::kNumJoints; ++j) axis[j] = f.links[j].R * axis_local_[j];

    auto point_row = [&](const Vec3<double>& p, const Vec3<double>& target, int link, double w) {
      r.segment<3>(row) = w * (p - target);
      if (jac) {
        J.block<3, 3>(row, 0) = w * Mat3<double>::Identity();
        const Vec3<double> d = p - f.pelvis.p;
        for (int c = 0; c < 3; ++c) J.block<3, 1>(row, 3 + c) = w * Vec3<double>::Unit(c).cross(d);
        if (link >= 0)
          for (std::size_t j = 0; j < g1::kNumJoints; ++j)
            if (ancestor_[std::size_t(link)][j]) J.block<3, 1>(row, 6 + int(j)) = w * axis[j].cross(p - f.links[j].p);
      }
      row += 3;
    };
    auto rotation_row = [&](const Mat3<double>& R, const Mat3<double>& target, int link, double w) {
      r.segment<3>(row) = w * rotation_error(R, target);
      if (jac) {
        J.block<3, 3>(row, 3) = w * Mat3<double>::Identity();
        if (link >= 0)
          for (std::size_t j = 0; j < g1::kNumJoints; ++j)
            if (ancestor_[std::size_t(link)][j]) J.block<3, 1>(row, 6 + int(j)) = w * axis[j];
      }
      row += 3;
    };
    auto direction_row = [&](const Vec3<double>& d, const Vec3<double>& target, int link, double w) {
      r.segment<3>(row) = w * (d - target);
      if (jac) {
        for (int c = 0; c < 3; ++c) J.block<3, 1>(row, 3 + c) = w * Vec3<double>::Unit(c).cross(d);
        for (std::size_t j = 0; j < g1::kNumJoints; ++j)
          if (ancestor_[std::size_t(link)][j]) J.block<3, 1>(row, 6 + int(j)) = w * axis[j].cross(d);
      }
      row += 3;
    };

    for (std::size_t i = 0; i < kNumKeypoints; ++i) {
      double w = w_.point[i];
      if ((i == kLeftAnkle && locked[0]) || (i == kRightAnkle && locked[1])) w = w_.locked_ankle;
      point_row(k[i], t.points[i], G1Kinematics<double>::kKeypointJoint[i], w);
    }
    rotation_row(f.pelvis.R, t.pelvis, -1, w_.pelvis_rot);
    rotation_row(f.links[kTorso].R, t.torso, int(kTorso), w_.torso_rot);
    rotation_row(f.links[kFootL].R, t.foot[0], int(kFootL), w_.foot_rot);
    rotation_row(f.links[kFootR].R, t.foot[1], int(kFootR), w_.foot_rot);
    direction_row(f.links[kHandL].R.col(0), t.hand_dir[0], int(kHandL), w_.hand_dir);
    direction_row(f.links[kHandR].R.col(0), t.hand_dir[1], int(kHandR), w_.hand_dir);

    // Ground clearance, one-sided: a sole point below the ground pulls up, one above costs nothing.
    // It keeps a pitched swing foot from poking through the floor (the G1 has no toes), which would
    // otherwise lift the whole body off the planted foot.
    for (std::size_t foot : {kFootL, kFootR}) {
      for (const Vec3<double>& c : sole_points()) {
        const Vec3<double> p = f.links[foot].apply(c);
        const double below = p.z() - kSoleRadius - t.ground_z;
        r(row) = below < 0.0 ? w_.ground * below : 0.0;
        if (jac && below < 0.0) {
          J(row, 2) = w_.ground;
          const Vec3<double> d = p - f.pelvis.p;
          for (int c3 = 0; c3 < 3; ++c3) J(row, 3 + c3) = w_.ground * Vec3<double>::Unit(c3).cross(d).z();
          for (std::size_t j = 0; j < g1::kNumJoints; ++j)
            if (ancestor_[foot][j]) J(row, 6 + int(j)) = w_.ground * axis[j].cross(p - f.links[j].p).z();
        }
        ++row;
      }
    }

    // Arm clearance from the thigh, one-sided like the ground: r = w * min(0, dist - clearance), so
    // the cost is C1 (zero value and slope at the boundary) and a warm-started solve stays smooth.
    // The point and the segment both move: with the closest-point parameter s held (envelope), the
    // column of joint j is n . (a_j x (p - o_j)) [arm] - n . (a_j x (c(s) - o_j)) [leg, split over
    // the ends]; the root columns vanish (a rigid motion of both keeps the distance).
    for (int side = 0; side < 2; ++side) {
      const ThighCapsule cap = thigh_capsule(f, side);
      const std::size_t hand = side == 0 ? kHandL : kHandR, elbow = side == 0 ? kElbowL : kElbowR;
      const std::size_t roll = side == 0 ? 1 : 7, knee = side == 0 ? 3 : 9;
      const Vec3<double> ph = f.links[hand].apply(hand_centre_offset());
      const Vec3<double> pf = 0.5 * (f.links[elbow].p + f.links[hand].p);
      // The forearm midpoint sits on no single link: its motion is the mean of elbow and wrist.
      const std::array<std::pair<Vec3<double>, double>, 2> pts{{{ph, kHandClearance}, {pf, kForearmClearance}}};
      for (int m = 0; m < 2; ++m) {
        const Vec3<double>& p = pts[std::size_t(m)].first;
        double s = 0.0;
        const double dist = segment_distance(p, cap.a, cap.b, &s);
        const double depth = dist - pts[std::size_t(m)].second;
        r(row) = depth < 0.0 && dist > 1e-9 ? w_.arm_clear * depth : 0.0;
        if (jac && depth < 0.0 && dist > 1e-9) {
          const Vec3<double> c = cap.a + s * (cap.b - cap.a);
          const Vec3<double> n = (p - c) / dist;
          for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
            const Vec3<double>& o = f.links[j].p;
            double col = 0.0;
            if (m == 0) {
              if (ancestor_[hand][j]) col += n.dot(axis[j].cross(p - o));
            } else {
              if (ancestor_[elbow][j]) col += 0.5 * n.dot(axis[j].cross(f.links[elbow].p - o));
              if (ancestor_[hand][j]) col += 0.5 * n.dot(axis[j].cross(f.links[hand].p - o));
            }
            if (ancestor_[roll][j]) col -= (1.0 - s) * n.dot(axis[j].cross(cap.a - o));
            if (ancestor_[knee][j]) col -= s * n.dot(axis[j].cross(cap.b - o));
            J(row, 6 + int(j)) = w_.arm_clear * col;
          }
        }
        ++row;
      }
    }

    // A plain loop: Eigen's AVX-512 reduction over 72 rows trips GCC 12's -Wmaybe-uninitialized.
    double cost = 0.0;
    for (int i = 0; i < kRows; ++i) cost += 0.5 * r(i) * r(i);
    // Regularisers, diagonal in the parameters: temporal (towards prev) and rest (q towards 0).
    Vec reg_w = Vec::Zero(), reg_r = Vec::Zero();
    if (prev) {
      reg_w.setConstant(w_.temporal);
      reg_r.segment<3>(0) = pose.root_pos - prev->root_pos;
      const Eigen::AngleAxis<double> aa(pose.root_rot * prev->root_rot.conjugate());
      reg_r.segment<3>(3) = aa.angle() * aa.axis();
      for (std::size_t j = 0; j < g1::kNumJoints; ++j) reg_r(6 + int(j)) = pose.q[j] - prev->q[j];
    }
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) {
      const int c = 6 + int(j);
      cost += 0.5 * (reg_w(c) * reg_w(c) * reg_r(c) * reg_r(c) + w_.rest * w_.rest * pose.q[j] * pose.q[j]);
    }
    for (int c = 0; c < 6; ++c) cost += 0.5 * reg_w(c) * reg_w(c) * reg_r(c) * reg_r(c);
    if (jac) {
      // Plain loops over the symmetric half: no GEMM kernels for 72 x 35, and Eigen's AVX-512
      // reductions (lazyProduct over 72 rows) trip GCC 12's -Wmaybe-uninitialized.
      for (int a = 0; a < kDof; ++a) {
        for (int b = 0; b <= a; ++b) {
          double v = 0.0;
          for (int i = 0; i < kRows; ++i) v += J(i, a) * J(i, b);
          (*H)(a, b) = v;
          (*H)(b, a) = v;
        }
        double v = 0.0;
        for (int i = 0; i < kRows; ++i) v += J(i, a) * r(i);
        (*g)(a) = v;
      }
      for (int c = 0; c < kDof; ++c) {
        const double rest = c >= 6 ? w_.rest * w_.rest : 0.0;
        (*H)(c, c) += reg_w(c) * reg_w(c) + rest;
        (*g)(c) += reg_w(c) * reg_w(c) * reg_r(c) + (c >= 6 ? rest * pose.q[std::size_t(c - 6)] : 0.0);
      }
    }
    return cost;
  }

  IkWeights w_;
  G1Kinematics<double> fk_;
  std::array<double, g1::kNumJoints> lower_{}, upper_{};
  std::array<Vec3<double>, g1::kNumJoints> axis_local_;
  std::array<std::array<bool, g1::kNumJoints>, g1::kNumJoints> ancestor_{};
};

}  // namespace pamor::retarget
