#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace pamor::test {

inline std::string bandai(const std::string& name) { return std::string(PAMOR_ASSETS_DIR) + "/motions/bandai/" + name; }

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace pamor::test
