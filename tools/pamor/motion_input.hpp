// The motion CSV a command reads: at least one frame, every value finite (read_motion_csv checks
// the values), so that an empty file is an error naming it rather than an empty output.
#pragma once

#include <string>

#include "pamor/motion/motion_csv.hpp"
#include "pamor/util/error.hpp"

namespace pamor::cli {

inline Motion read_motion_input(const std::string& path, double fps) {
  Motion m = read_motion_csv(path, fps);
  if (m.frames.empty()) throw Error(path + ": no frames (the motion CSV is empty)");
  return m;
}

}  // namespace pamor::cli
