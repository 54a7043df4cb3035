// Motion CSV (docs/design.md §2): no header, one frame per row, 36 columns: root x y z (m), root
// quaternion x y z w, 29 joint angles (rad) in Unitree's order. The file carries no rate.
#pragma once

#include <fstream>
#include <istream>
#include <string>

#include "pamor/io/numeric_csv.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace pamor {

inline constexpr std::size_t kMotionCsvColumns = 7 + g1::kNumJoints;

/// Reads a motion CSV; the quaternion of each row is normalised (a zero quaternion is an error).
/// From a stream (`path` names it in errors); the file form below opens `path` and reads it here.
inline Motion read_motion_csv(std::istream& in, const std::string& path, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw Error(path + ": the frame rate must be positive, got " + format_number(fps));
  const NumericTable t = read_numeric_csv(in, path, kMotionCsvColumns, CsvHeader::kNone);
  Motion m;
  m.fps = fps;
  m.frames.resize(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double* v = t.row(r);
    Pose& p = m.frames[r];
    p.root_pos = {v[0], v[1], v[2]};
    const Quat<double> q(v[6], v[3], v[4], v[5]);  // Eigen takes w first
    if (q.norm() < 1e-6) throw Error(path + ": frame " + std::to_string(r + 1) + ": root quaternion is zero");
    p.root_rot = q.normalized();
    for (std::size_t j = 0; j < g1::kNumJoints; ++j) p.q[j] = v[7 + j];
  }
  return m;
}

inline Motion read_motion_csv(const std::string& path, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw Error(path + ": the frame rate must be positive, got " + format_number(fps));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  return read_motion_csv(in, path, fps);
}

inline void write_motion_csv(const std::string& path, const Motion& m) {
  std::vector<double> values;
  values.reserve(m.frames.size() * kMotionCsvColumns);
  for (const Pose& p : m.frames) {
    const Quat<double> q = p.root_rot.normalized();
    values.insert(values.end(), {p.root_pos.x(), p.root_pos.y(), p.root_pos.z(), q.x(), q.y(), q.z(), q.w()});
    values.insert(values.end(), p.q.begin(), p.q.end());
  }
  write_numeric_csv(path, {}, values, kMotionCsvColumns);
}

}  // namespace pamor
