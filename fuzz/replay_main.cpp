// A stand-in for libFuzzer's driver in ordinary builds: feeds every file under the given folders
// (or the given files) to LLVMFuzzerTestOneInput once, in name order, and prints how many. It fails
// only through what the input does to the harness (a crash, an abort, a sanitizer report); an empty
// or missing folder is not an error, so a target without regressions yet replays its corpus alone.
//
//   fuzz_replay_<target> fuzz/corpus/<target> fuzz/regressions/<target>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

int main(int argc, char** argv) {
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  namespace fs = std::filesystem;
  std::size_t total = 0;
  for (int a = 1; a < argc; ++a) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::is_regular_file(argv[a], ec)) {
      files.emplace_back(argv[a]);
    } else if (fs::is_directory(argv[a], ec)) {
      for (fs::recursive_directory_iterator it(argv[a], ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec)) files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      std::ifstream in(f, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (in.bad()) {
        std::fprintf(stderr, "replay: cannot read %s\n", f.c_str());
        return 2;
      }
      // A copy of exactly the input's size, so that ASan sees any read past its end.
      std::vector<std::uint8_t> copy(bytes.begin(), bytes.end());
      LLVMFuzzerTestOneInput(copy.empty() ? nullptr : copy.data(), copy.size());
    }
    std::printf("replay: %s: %zu inputs\n", argv[a], files.size());
    total += files.size();
  }
  std::printf("replay: %zu inputs in all, no crash\n", total);
  return 0;
}
