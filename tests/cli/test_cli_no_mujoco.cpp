// In a build without the MuJoCo plugin (or its renderer), pamor check/render say so and exit 2.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace {

std::pair<int, std::string> run(const std::string& args) {
  FILE* p = popen((std::string(PAMOR_EXE) + " " + args + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

#if !defined(PAMOR_HAVE_MUJOCO)
TEST(CliWithoutMujoco, CheckSaysThereIsNoPlugin) {
  const auto [status, out] = run("check --in m.csv --fps 60");
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("this build has no MuJoCo plugin"), std::string::npos) << out;
}
#endif

#if !defined(PAMOR_HAVE_MUJOCO_RENDER)
TEST(CliWithoutMujoco, RenderSaysThereIsNoRenderer) {
  const auto [status, out] = run("render --in m.csv --fps 60 --out s.png");
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("this build has no MuJoCo renderer"), std::string::npos) << out;
}
#endif

TEST(CliWithoutMujoco, HelpListsTheCommandsEitherWay) {
  const auto [status, out] = run("--help");
  EXPECT_EQ(status, 0);
  EXPECT_NE(out.find("check"), std::string::npos);
  EXPECT_NE(out.find("render"), std::string::npos);
}

}  // namespace
