#pragma once

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "../support/compare.hpp"
#include "pamor/robot/robot_pose.hpp"

namespace pamor::test {

/// A fresh scratch folder under /tmp, removed with its files when the test ends.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/pamor_test_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
    return file(name);
  }

 private:
  std::string path_;
};

inline bool exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

inline std::string fixture(const std::string& name) { return std::string(PAMOR_ASSETS_DIR) + "/motions/g1-moves/" + name; }

/// Largest difference between two poses (positions, rotation matrices, joint angles); NaN when
/// either pose holds one, so `distance < tolerance` fails.
inline double pose_distance(const Pose& a, const Pose& b) {
  double d = (a.root_pos - b.root_pos).cwiseAbs().maxCoeff<Eigen::PropagateNaN>();
  d = worse(d, (a.root_rot.toRotationMatrix() - b.root_rot.toRotationMatrix()).cwiseAbs().maxCoeff<Eigen::PropagateNaN>());
  for (std::size_t j = 0; j < a.q.size(); ++j) d = worse(d, std::abs(a.q[j] - b.q[j]));
  return d;
}

}  // namespace pamor::test
