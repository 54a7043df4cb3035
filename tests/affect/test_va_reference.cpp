// The labeller against an independent NumPy implementation of docs/design.md §5 (make_va_reference.py,
// which wrote data/va_reference.json): 203 seeded random cue rows, their statistics, per-frame
// labels and 25 primitive labels.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pamor/affect/va_labeller.hpp"
#include "pamor/io/json.hpp"

namespace {

using pamor::affect::Cues;

const std::string kPath = std::string(PAMOR_AFFECT_DATA_DIR) + "/va_reference.json";

pamor::json::Value load_reference() {
  std::ifstream in(kPath, std::ios::binary);
  if (!in) throw pamor::Error(kPath + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return pamor::json::parse(text.str(), kPath);
}

std::vector<double> numbers(const pamor::json::Value& array) {
  std::vector<double> out;
  for (const auto& x : array.as_array()) out.push_back(x.as_number());
  return out;
}

TEST(VaReference, MatchesNumpy) {
  const pamor::json::Value ref = load_reference();
  std::vector<Cues> rows;
  for (const auto& r : ref.at("rows").as_array()) {
    const std::vector<double> x = numbers(r);
    ASSERT_EQ(x.size(), pamor::affect::kNumCues);
    rows.push_back(Cues{x[0], x[1], x[2], x[3], x[4]});
  }
  ASSERT_EQ(rows.size(), 203u);

  const pamor::affect::VaStats st = pamor::affect::compute_va_stats(rows);
  // The reference file carries the stats in the documented JSON form (plus other keys).
  const pamor::affect::VaStats want = pamor::affect::va_stats_from_json(ref, kPath);
  for (std::size_t i = 0; i < pamor::affect::kNumCues; ++i) {
    EXPECT_NEAR(cue(st.mean, i), cue(want.mean, i), 1e-13) << pamor::affect::kCueNames[i];
    EXPECT_NEAR(cue(st.std, i), cue(want.std, i), 1e-13) << pamor::affect::kCueNames[i];
  }
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(st.q_v[j], want.q_v[j], 1e-12);
    EXPECT_NEAR(st.q_a[j], want.q_a[j], 1e-12);
  }

  const std::vector<double> v = numbers(ref.at("v")), a = numbers(ref.at("a"));
  const std::vector<pamor::affect::VaLabel> frames = pamor::affect::label_frames(rows, st);
  ASSERT_EQ(frames.size(), v.size());
  int clipped = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_NEAR(frames[i].v, v[i], 1e-12) << "frame row " << i;
    EXPECT_NEAR(frames[i].a, a[i], 1e-12) << "frame row " << i;
    clipped += (std::abs(v[i]) == 1.0) + (std::abs(a[i]) == 1.0);
  }
  EXPECT_GT(clipped, 40);  // about 20% of 406 labels sit outside the percentile anchors

  const std::vector<double> pv = numbers(ref.at("primitive_v")), pa = numbers(ref.at("primitive_a"));
  const std::vector<pamor::affect::VaLabel> prims = pamor::affect::label_primitives(rows, st);
  ASSERT_EQ(prims.size(), 25u);
  ASSERT_EQ(pv.size(), 25u);
  for (std::size_t k = 0; k < prims.size(); ++k) {
    EXPECT_NEAR(prims[k].v, pv[k], 1e-12) << "primitive " << k;
    EXPECT_NEAR(prims[k].a, pa[k], 1e-12) << "primitive " << k;
  }
}

}  // namespace
