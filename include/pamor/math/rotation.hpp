// Rotation conventions of docs/design.md §1: world Z-up, x forward; R = Rz(yaw) * Ry(pitch) * Rx(roll).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace pamor {

template <typename T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T> using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T> using Quat = Eigen::Quaternion<T>;

template <typename T> constexpr T kPi = T(3.14159265358979323846264338327950288);

/// Wraps an angle to (-pi, pi].
template <typename T> T wrap_angle(T a) noexcept {
  using std::floor;
  a = a - T(2) * kPi<T> * floor((a + kPi<T>) / (T(2) * kPi<T>));  // now in [-pi, pi)
  if (a <= -kPi<T>) a += T(2) * kPi<T>;
  return a;
}

template <typename T> Mat3<T> rot_x(T a) noexcept {
  using std::cos; using std::sin;
  Mat3<T> m;
  m << T(1), T(0), T(0), T(0), cos(a), -sin(a), T(0), sin(a), cos(a);
  return m;
}
template <typename T> Mat3<T> rot_y(T a) noexcept {
  using std::cos; using std::sin;
  Mat3<T> m;
  m << cos(a), T(0), sin(a), T(0), T(1), T(0), -sin(a), T(0), cos(a);
  return m;
}
template <typename T> Mat3<T> rot_z(T a) noexcept {
  using std::cos; using std::sin;
  Mat3<T> m;
  m << cos(a), -sin(a), T(0), sin(a), cos(a), T(0), T(0), T(0), T(1);
  return m;
}

/// URDF's rpy: R = Rz(y) * Ry(p) * Rx(r).
template <typename T> Mat3<T> rpy_matrix(T r, T p, T y) noexcept { return rot_z(y) * rot_y(p) * rot_x(r); }

/// Rotation by angle `a` about a unit axis (Rodrigues).
template <typename T> Mat3<T> axis_angle_matrix(const Vec3<T>& axis, T a) noexcept {
  using std::cos; using std::sin;
  const T c = cos(a), s = sin(a), t = T(1) - c;
  const T x = axis.x(), y = axis.y(), z = axis.z();
  Mat3<T> m;
  m << t * x * x + c, t * x * y - s * z, t * x * z + s * y,
       t * x * y + s * z, t * y * y + c, t * y * z - s * x,
       t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return m;
}

/// Root orientation split as R = Rz(yaw) * Ry(pitch) * Rx(roll), pitch in [-pi/2, pi/2].
template <typename T> struct YawPitchRoll {
  T yaw, pitch, roll;
};

template <typename T> YawPitchRoll<T> yaw_pitch_roll(const Mat3<T>& R) noexcept {
  using std::atan2; using std::sqrt;
  YawPitchRoll<T> e;
  // atan2 of (sin, cos) pairs keeps full precision near +-pi/2, unlike asin(-R20).
  e.pitch = atan2(-R(2, 0), sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0)));
  e.yaw = atan2(R(1, 0), R(0, 0));
  e.roll = atan2(R(2, 1), R(2, 2));
  return e;
}

template <typename T> Mat3<T> ypr_matrix(T yaw, T pitch, T roll) noexcept { return rpy_matrix(roll, pitch, yaw); }

}  // namespace pamor
