// VaStats against statistics worked out by hand (and checked with numpy, quoted in comments),
// and its JSON form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pamor/affect/va_stats.hpp"

namespace {

using pamor::affect::Cues;
using pamor::affect::VaStats;

// Five cue frames, split over two clips:
//   s     = 1, 2, 3, 4, 5   mean 3, population variance (4+1+0+1+4)/5 = 2, std sqrt(2)
//   bz    = 0.75 always     std 0, floored: z(bz) = 0
//   theta = -0.1 always     likewise
//   speed = 1, 1, 1, 1, 6   mean 2, variance (4*1 + 16)/5 = 4, std 2
//   accel = 0, 2, 4, 6, 8   mean 4, variance (16+4+0+4+16)/5 = 8, std 2 sqrt(2)
// numpy: np.std([1,2,3,4,5]) = 1.4142135623730951, np.std([1,1,1,1,6]) = 2.0, np.std([0,2,4,6,8]) = 2.8284271247461903
std::vector<std::vector<Cues>> hand_clips() {
  auto row = [](double s, double speed, double accel) { return Cues{s, 0.75, -0.1, speed, accel}; };
  return {{row(1, 1, 0), row(2, 1, 2)}, {row(3, 1, 4), row(4, 1, 6), row(5, 6, 8)}};
}

TEST(VaStats, MeanAndPopulationStdByHand) {
  const VaStats st = pamor::affect::compute_va_stats(hand_clips());
  EXPECT_NEAR(st.mean.s, 3.0, 1e-15);
  EXPECT_NEAR(st.mean.bz, 0.75, 1e-15);
  EXPECT_NEAR(st.mean.theta, -0.1, 1e-15);
  EXPECT_NEAR(st.mean.speed, 2.0, 1e-15);
  EXPECT_NEAR(st.mean.accel, 4.0, 1e-15);
  EXPECT_NEAR(st.std.s, std::sqrt(2.0), 1e-15);
  EXPECT_EQ(st.std.bz, pamor::affect::kStdFloor);
  EXPECT_EQ(st.std.theta, pamor::affect::kStdFloor);
  EXPECT_NEAR(st.std.speed, 2.0, 1e-15);
  EXPECT_NEAR(st.std.accel, 2.0 * std::sqrt(2.0), 1e-15);
}

// v_raw = z(s) = (s - 3)/sqrt(2) = -sqrt2, -1/sqrt2, 0, 1/sqrt2, sqrt2 (z(bz) = z(theta) = 0).
// Linear percentiles of 5 sorted values: h = 4p/100, so q10 sits at h = 0.4 and q90 at h = 3.6:
//   q10 = -sqrt2 + 0.4 (sqrt2/2) = -0.8 sqrt2,  q90 = +0.8 sqrt2 (symmetric).
// a_raw = z(speed) + z(accel) = (-0.5 - sqrt2, -0.5 - 1/sqrt2, -0.5, -0.5 + 1/sqrt2, 2 + sqrt2), ascending:
//   q10 = a0 + 0.4 (a1 - a0) = -0.5 - sqrt2 + 0.4 (sqrt2/2) = -0.5 - 0.8 sqrt2
//   q90 = a3 + 0.6 (a4 - a3) = -0.5 + 1/sqrt2 + 0.6 (2.5 + sqrt2 - 1/sqrt2) = 1 + 0.8 sqrt2
// numpy: np.percentile(v, [10, 90]) = [-1.13137085, 1.13137085]; for a: [-1.63137085, 2.13137085].
TEST(VaStats, PercentilesOfTheRawScoresByHand) {
  const VaStats st = pamor::affect::compute_va_stats(hand_clips());
  const double r2 = std::sqrt(2.0);
  EXPECT_NEAR(st.q_v[0], -0.8 * r2, 1e-12);
  EXPECT_NEAR(st.q_v[1], 0.8 * r2, 1e-12);
  EXPECT_NEAR(st.q_a[0], -0.5 - 0.8 * r2, 1e-12);
  EXPECT_NEAR(st.q_a[1], 1.0 + 0.8 * r2, 1e-12);
}

TEST(VaStats, ConstantCueHasZeroScoreNotNaN) {
  // 0.1 summed many times is not exactly 0.1 * n; the corrected mean still makes z(0.1) vanish.
  std::vector<Cues> rows(1000, Cues{0.1, 0.7, 0.3, 0.2, 0.9});
  const VaStats st = pamor::affect::compute_va_stats(rows);
  const auto raw = pamor::affect::raw_va(rows[0], st.mean, st.std);
  EXPECT_NEAR(raw.v, 0.0, 1e-6);
  EXPECT_NEAR(raw.a, 0.0, 1e-6);
  EXPECT_EQ(st.q_v[0], st.q_v[1]);
}

TEST(VaStats, RowsAreAllThatCounts) {
  // Concatenated or split into clips, the same rows give the same statistics.
  std::vector<Cues> all;
  for (const auto& clip : hand_clips()) all.insert(all.end(), clip.begin(), clip.end());
  const VaStats a = pamor::affect::compute_va_stats(all), b = pamor::affect::compute_va_stats(hand_clips());
  EXPECT_EQ(pamor::affect::va_stats_to_json(a), pamor::affect::va_stats_to_json(b));
}

TEST(VaStats, NoRowsOrNonFiniteRowsAreErrors) {
  EXPECT_THROW(pamor::affect::compute_va_stats(std::vector<Cues>{}), pamor::Error);
  EXPECT_THROW(pamor::affect::compute_va_stats(std::vector<std::vector<Cues>>{{}, {}}), pamor::Error);
  std::vector<Cues> rows(3, Cues{1, 2, 3, 4, 5});
  rows[1].theta = std::nan("");
  try {
    pamor::affect::compute_va_stats(rows);
    FAIL() << "no error";
  } catch (const pamor::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cue frame 1: non-finite theta"), std::string::npos) << e.what();
  }
}

// Percentiles against numpy.percentile (method "linear") on an uneven set:
//   np.percentile([3, -1, 7, 0.5, 2, 10], [0, 10, 25, 50, 90, 100]) = [-1, -0.25, 0.875, 2.5, 8.5, 10]
// By hand: sorted -1, 0.5, 2, 3, 7, 10; h = 5p/100. p=10: h=0.5 -> -1 + 0.5*1.5 = -0.25;
// p=25: h=1.25 -> 0.5 + 0.25*1.5 = 0.875; p=50: h=2.5 -> 2.5; p=90: h=4.5 -> 7 + 0.5*3 = 8.5.
TEST(VaStats, PercentileMatchesNumpysLinearMethod) {
  const std::vector<double> x{3, -1, 7, 0.5, 2, 10};
  EXPECT_DOUBLE_EQ(pamor::affect::percentile(x, 0), -1.0);
  EXPECT_DOUBLE_EQ(pamor::affect::percentile(x, 10), -0.25);
  EXPECT_DOUBLE_EQ(pamor::affect::percentile(x, 25), 0.875);
  EXPECT_DOUBLE_EQ(pamor::affect::percentile(x, 50), 2.5);
  EXPECT_DOUBLE_EQ(pamor::affect::percentile(x, 90), 8.5);
  EXPECT_DOUBLE_EQ(pamor::affect::percentile(x, 100), 10.0);
  EXPECT_DOUBLE_EQ(pamor::affect::percentile({4.0}, 90), 4.0);
  EXPECT_THROW(pamor::affect::percentile({}, 50), pamor::Error);
  EXPECT_THROW(pamor::affect::percentile(x, 101), pamor::Error);
  EXPECT_THROW(pamor::affect::percentile(x, std::nan("")), pamor::Error);
}

TEST(VaStatsJson, RoundTripIsExact) {
  VaStats st = pamor::affect::compute_va_stats(hand_clips());
  st.mean.theta = 0.1 + 0.2;  // a number with 17 significant digits
  const std::string text = pamor::affect::va_stats_to_json(st);
  const VaStats back = pamor::affect::parse_va_stats(text, "stats.json");
  for (std::size_t i = 0; i < pamor::affect::kNumCues; ++i) {
    EXPECT_EQ(cue(back.mean, i), cue(st.mean, i)) << pamor::affect::kCueNames[i];
    EXPECT_EQ(cue(back.std, i), cue(st.std, i)) << pamor::affect::kCueNames[i];
  }
  EXPECT_EQ(back.q_v, st.q_v);
  EXPECT_EQ(back.q_a, st.q_a);
  EXPECT_EQ(pamor::affect::va_stats_to_json(back), text);
}

TEST(VaStatsJson, ReadsTheDocumentedForm) {
  const VaStats st = pamor::affect::parse_va_stats(R"({
    "mean": {"s": 0.9, "bz": 0.75, "theta": -0.05, "speed": 0.4, "accel": 3},
    "std":  {"accel": 2, "speed": 0.2, "theta": 0.1, "bz": 0.05, "s": 0.15},
    "q_v": [-2.5, 2.25], "q_a": [-1, 3.5], "frames": 12345
  })");
  EXPECT_EQ(st.mean.s, 0.9);
  EXPECT_EQ(st.mean.accel, 3.0);
  EXPECT_EQ(st.std.s, 0.15);  // keys in any order
  EXPECT_EQ(st.std.bz, 0.05);
  EXPECT_EQ(st.q_v[0], -2.5);
  EXPECT_EQ(st.q_v[1], 2.25);
  EXPECT_EQ(st.q_a[1], 3.5);
}

std::string stats_error(const std::string& text) {
  try {
    pamor::affect::parse_va_stats(text, "stats.json");
  } catch (const pamor::Error& e) {
    return e.what();
  }
  return "";
}

TEST(VaStatsJson, MalformedStatsAreClearErrors) {
  const std::string cues = R"({"s":1,"bz":1,"theta":1,"speed":1,"accel":1})";
  const std::string good = R"({"mean":)" + cues + R"(,"std":)" + cues + R"(,"q_v":[0,1],"q_a":[0,1]})";
  ASSERT_EQ(stats_error(good), "");
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases{
      {"[1]", "stats.json: va stats: expected a JSON object, got array"},
      {R"({"std":)" + cues + R"(,"q_v":[0,1],"q_a":[0,1]})", "stats.json: va stats: missing key \"mean\""},
      {R"({"mean":{"s":1,"bz":1,"speed":1,"accel":1},"std":)" + cues + R"(,"q_v":[0,1],"q_a":[0,1]})",
       "missing key \"mean.theta\""},
      {R"({"mean":)" + cues + R"(,"std":)" + cues + R"(,"q_v":[0,1]})", "missing key \"q_a\""},
      {R"({"mean":3,"std":)" + cues + R"(,"q_v":[0,1],"q_a":[0,1]})", "\"mean\" must be an object, got number"},
      {R"({"mean":)" + cues + R"(,"std":{"s":"1","bz":1,"theta":1,"speed":1,"accel":1},"q_v":[0,1],"q_a":[0,1]})",
       "\"std.s\" must be a number, got string"},
      {R"({"mean":)" + cues + R"(,"std":{"s":1,"bz":1,"theta":1,"speed":1,"accel":1,"x":2},"q_v":[0,1],"q_a":[0,1]})",
       "unknown cue \"std.x\""},
      {R"({"mean":)" + cues + R"(,"std":{"s":1,"bz":-1,"theta":1,"speed":1,"accel":1},"q_v":[0,1],"q_a":[0,1]})",
       "\"std.bz\" is negative"},
      {R"({"mean":)" + cues + R"(,"std":)" + cues + R"(,"q_v":[0,1,2],"q_a":[0,1]})", "\"q_v\" must be an array [q10, q90]"},
      {R"({"mean":)" + cues + R"(,"std":)" + cues + R"(,"q_v":{"a":1},"q_a":[0,1]})", "\"q_v\" must be an array"},
      {R"({"mean":)" + cues + R"(,"std":)" + cues + R"(,"q_v":[0,1],"q_a":[null,1]})", "\"q_a[0]\" must be a number, got null"},
      {R"({"mean":)" + cues + R"(,"std":)" + cues + R"(,"q_v":[2,1],"q_a":[0,1]})", "\"q_v\" has q10 > q90"},
      // '{"mean":' is 8 bytes and a cue object 44, so the comma is byte 53 and the second key starts
      // at column 54; the truncated text ends after byte 52.
      {R"({"mean":)" + cues + R"(,"mean":)" + cues + "}", "stats.json: line 1, column 54: duplicate key \"mean\""},
      {R"({"mean":)" + cues, "stats.json: line 1, column 53: unexpected end of input"},
  };
  for (const Case& c : cases) {
    const std::string msg = stats_error(c.text);
    EXPECT_NE(msg.find(c.message), std::string::npos) << "input: " << c.text << "\nerror: " << msg;
  }
}

}  // namespace
