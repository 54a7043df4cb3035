// What `pamor serve --http` and `pamor study serve` share: the --http [ADDR:]PORT option, and where
// the web plugin's page and the G1's URDF are (beside an installed binary, <prefix>/share/pamor,
// else in the source tree the tool was built from).
#pragma once

#include <unistd.h>

#include <climits>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>

#include "args.hpp"

namespace pamor::cli {

struct HttpSpec {
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;
};

/// "8080" -> 127.0.0.1:8080; "0.0.0.0:8080"; "[::1]:8080".
inline HttpSpec parse_http_spec(const std::string& spec) {
  HttpSpec h;
  const std::size_t colon = spec.rfind(':');
  if (colon != std::string::npos) h.address = spec.substr(0, colon);
  if (h.address.size() > 2 && h.address.front() == '[' && h.address.back() == ']') h.address = h.address.substr(1, h.address.size() - 2);
  const std::string port = colon == std::string::npos ? spec : spec.substr(colon + 1);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p < 1 || p > 65535) throw UsageError("--http: the port must be 1..65535, got '" + port + "'");
  h.port = static_cast<std::uint16_t>(p);
  return h;
}

/// {the folder of the web pages, the folder of the G1 URDF}; `page` is a file the installed copy must hold.
inline std::pair<std::string, std::string> web_dirs(const char* page) {
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string dir(exe, static_cast<std::size_t>(n));
    dir = dir.substr(0, dir.find_last_of('/'));
    const std::string share = dir + "/../share/pamor";
    if (access((share + "/web/" + page).c_str(), R_OK) == 0) return {share + "/web", share + "/assets/g1/urdf"};
  }
  return {std::string(PAMOR_SOURCE_DIR) + "/plugins/web/static", std::string(PAMOR_SOURCE_DIR) + "/assets/g1/urdf"};
}

}  // namespace pamor::cli
