// Where the pamor tool finds the G1 MuJoCo scene: beside an installed binary
// (<prefix>/share/pamor/assets), else in the source tree it was built from.
#pragma once

#include <unistd.h>

#include <climits>
#include <string>

namespace pamor::cli {

inline std::string default_g1_scene() {
  const std::string rel = "/g1/mjcf/scene.xml";
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string dir(exe, static_cast<std::size_t>(n));
    dir = dir.substr(0, dir.find_last_of('/'));
    const std::string installed = dir + "/../share/pamor/assets" + rel;
    if (access(installed.c_str(), R_OK) == 0) return installed;
  }
  return std::string(PAMOR_SOURCE_DIR) + "/assets" + rel;
}

}  // namespace pamor::cli
