#include <gtest/gtest.h>

#include "pamor/motion/motion_csv.hpp"
#include "test_util.hpp"

namespace {

using pamor::test::TempDir;

std::string error_of(const std::string& path, double fps = 60) {
  try {
    pamor::read_motion_csv(path, fps);
  } catch (const pamor::Error& e) {
    return e.what();
  }
  return "";
}

std::string row(int cols, const char* value = "0.5") {
  std::string s;
  for (int c = 0; c < cols; ++c) s += (c ? "," : "") + std::string(c == 6 ? "1" : value);
  return s + "\n";
}

TEST(MotionCsv, ReadsTheG1MovesFixture) {
  const pamor::Motion m = pamor::read_motion_csv(pamor::test::fixture("B_HandsUp.csv"), 60);
  ASSERT_EQ(m.frames.size(), 442u);
  // First row of the file, by eye: -0.033898,-0.030727,0.813293,-0.061490,-0.001253,-0.687761,0.723328,0.091409,...
  EXPECT_DOUBLE_EQ(m.frames[0].root_pos.x(), -0.033898);
  EXPECT_DOUBLE_EQ(m.frames[0].root_pos.z(), 0.813293);
  EXPECT_NEAR(m.frames[0].root_rot.w(), 0.723328, 1e-5);  // renormalised
  EXPECT_NEAR(m.frames[0].root_rot.z(), -0.687761, 1e-5);
  EXPECT_DOUBLE_EQ(m.frames[0].q[0], 0.091409);
  EXPECT_DOUBLE_EQ(m.frames[0].q[28], 0.005106);
}

TEST(MotionCsv, WriteThenReadIsExact) {
  TempDir dir;
  pamor::Motion m = pamor::read_motion_csv(pamor::test::fixture("M_ShortMove14.csv"), 60);
  pamor::write_motion_csv(dir.file("out.csv"), m);
  const pamor::Motion back = pamor::read_motion_csv(dir.file("out.csv"), 60);
  ASSERT_EQ(back.frames.size(), m.frames.size());
  for (std::size_t t = 0; t < m.frames.size(); ++t) {
    EXPECT_EQ(back.frames[t].root_pos, m.frames[t].root_pos);
    EXPECT_EQ(back.frames[t].q, m.frames[t].q);
  }
  EXPECT_FALSE(pamor::test::exists(dir.file("out.csv.partial")));
}

TEST(MotionCsv, BadInputNamesFileAndLine) {
  TempDir dir;
  EXPECT_NE(error_of(dir.file("missing.csv")).find("cannot open"), std::string::npos);
  const std::string short_row = dir.write("short.csv", row(36) + row(35));
  EXPECT_NE(error_of(short_row).find("short.csv:2: expected 36 columns, found 35"), std::string::npos) << error_of(short_row);
  const std::string word = dir.write("word.csv", row(36) + row(36, "abc"));
  EXPECT_NE(error_of(word).find("word.csv:2: column 1: 'abc' is not a finite number"), std::string::npos);
  for (const char* bad : {"nan", "inf", "-inf", "1e999", "0x10", "1.0.0", ""}) {
    const std::string path = dir.write("bad.csv", row(36, bad));
    EXPECT_NE(error_of(path).find("bad.csv:1:"), std::string::npos) << bad;
  }
  std::string zero_quat;
  for (int c = 0; c < 36; ++c) zero_quat += (c ? ",0" : "0");
  EXPECT_NE(error_of(dir.write("zq.csv", zero_quat + "\n")).find("quaternion is zero"), std::string::npos);
  EXPECT_NE(error_of(pamor::test::fixture("B_HandsUp.csv"), 0.0).find("frame rate must be positive"), std::string::npos);
  EXPECT_NE(error_of(pamor::test::fixture("B_HandsUp.csv"), -5).find("frame rate must be positive"), std::string::npos);
}

TEST(MotionCsv, FailedWriteLeavesNothing) {
  TempDir dir;
  pamor::Motion m;
  m.fps = 20;
  m.frames.resize(3);
  EXPECT_THROW(pamor::write_motion_csv(dir.file("no/such/folder/out.csv"), m), pamor::Error);
  EXPECT_FALSE(pamor::test::exists(dir.file("no/such/folder/out.csv")));
}

TEST(NumericCsv, NumbersRoundTripThroughText) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0, -0.0, 123456789.123456789})
    EXPECT_EQ(std::strtod(pamor::format_number(v).c_str(), nullptr), v);
}

}  // namespace
