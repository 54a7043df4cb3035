// Runs the `pamor` executable the way a script would: one command line, stdout and stderr
// together, the exit status (-1 when it did not exit normally, e.g. a crash).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace pamor::test {

struct CliResult {
  int status;
  std::string output;
};

inline CliResult run_cli(const std::string& exe, const std::string& args) {
  const std::string cmd = exe + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {-1, "popen failed: " + cmd};
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

}  // namespace pamor::test
