// Shared by the fuzz harnesses (fuzz_<target>.cpp): what a harness may accept from the code under
// test, and a scratch file for readers that only take a path.
//
// The rule the harnesses check: bad input gives a pamor::Error (a clear message) and nothing else.
// A harness catches pamor::Error only; any other exception, a crash, a sanitizer report, a leak,
// an allocation over libFuzzer's -malloc_limit_mb or a run over -timeout is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

namespace pamor::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A folder of this process's own under the temporary directory ($TMPDIR; scripts/fuzz.sh points
/// it at /dev/shm), removed at exit.
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    std::error_code ec;
    std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    if (ec) base = "/tmp";
    const std::filesystem::path d = base / ("pamor-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d, ec);
    if (ec) {
      std::fprintf(stderr, "fuzz: cannot create %s: %s\n", d.c_str(), ec.message().c_str());
      std::abort();
    }
    static const std::string keep = d.string();
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(keep, ignored);
    });
    return d.string();
  }();
  return dir;
}

/// Writes `bytes` to `path` (replacing it); aborts if it cannot, which is the harness's fault.
inline void write_file(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

/// A harness's own check failed (e.g. two readers disagree): a finding.
[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

}  // namespace pamor::fuzz
