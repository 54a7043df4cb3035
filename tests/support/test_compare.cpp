// The parity comparison (compare.hpp) refuses what a running std::max would let through: a NaN or
// an infinity on either side, and tensors of different sizes, all fail the check.
#include "compare.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

using pamor::test::compare;
using pamor::test::relative_error;
using pamor::test::relatively_close;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const std::vector<double> kWant{1.0, -2.0, 4.0, 0.5};

TEST(Compare, RelativeToTheLargestReferenceValue) {
  const std::vector<float> got{1.0f, -2.0f, 4.1f, 0.5f};
  EXPECT_NEAR(relative_error(got.data(), kWant.data(), got.size()), 0.1 / 4.0, 1e-6);
  const auto c = compare(got.data(), got.size(), kWant.data(), kWant.size());
  EXPECT_EQ(c.worst, 2u);
  EXPECT_FALSE(c.non_finite);
  EXPECT_FALSE(c.sizes_differ);
  EXPECT_TRUE(relatively_close(got.data(), kWant.data(), got.size(), 0.03));
  EXPECT_FALSE(relatively_close(got.data(), kWant.data(), got.size(), 0.02));
  // Identical tensors, and an all-zero reference (the plain difference then).
  EXPECT_EQ(relative_error(kWant.data(), kWant.data(), kWant.size()), 0.0);
  const std::vector<double> zeros(3, 0.0), small{0.0, 1e-3, 0.0};
  EXPECT_DOUBLE_EQ(relative_error(small.data(), zeros.data(), 3), 1e-3);
}

TEST(Compare, NaNOutputFails) {
  // All NaN: std::max(diff, NaN) keeps diff, so the old helpers returned 0 here.
  const std::vector<float> all_nan(4, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(relative_error(all_nan.data(), kWant.data(), 4), kInf);
  EXPECT_FALSE(relatively_close(all_nan.data(), kWant.data(), 4, 1e-5));
  // One NaN among good values, and a NaN in the reference.
  std::vector<double> one_nan = kWant;
  one_nan[2] = kNaN;
  EXPECT_EQ(relative_error(one_nan.data(), kWant.data(), 4), kInf);
  EXPECT_EQ(relative_error(kWant.data(), one_nan.data(), 4), kInf);
  const auto c = compare(one_nan.data(), 4, kWant.data(), 4);
  EXPECT_TRUE(c.non_finite);
  EXPECT_EQ(c.worst, 2u);
  // A caller's running maximum keeps the failure.
  EXPECT_EQ(std::max(0.0, relative_error(one_nan.data(), kWant.data(), 4)), kInf);
  // And the assertion says where.
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(relatively_close(one_nan.data(), kWant.data(), 4, 1e-5)),
                          "non-finite value at index 2");
}

TEST(Compare, InfiniteOutputFails) {
  std::vector<double> got = kWant;
  got[1] = -kInf;
  EXPECT_EQ(relative_error(got.data(), kWant.data(), 4), kInf);
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(relatively_close(got.data(), kWant.data(), 4, 1e-5)), "index 1");
  std::vector<double> want = kWant;
  want[3] = kInf;
  EXPECT_EQ(relative_error(kWant.data(), want.data(), 4), kInf);
}

TEST(Compare, SizeMismatchFails) {
  EXPECT_EQ(relative_error(kWant.data(), 3, kWant.data(), 4), kInf);
  EXPECT_TRUE(compare(kWant.data(), 3, kWant.data(), 4).sizes_differ);
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(relatively_close(kWant.data(), 3, kWant.data(), 4, 1.0)),
                          "sizes differ: got 3 values, want 4");
  EXPECT_TRUE(relatively_close(kWant.data(), 4, kWant.data(), 4, 0.0));
}

TEST(Compare, FailureNamesTheWorstIndex) {
  const std::vector<double> got{1.0, -2.0, 4.0, 0.9};
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(relatively_close(got.data(), kWant.data(), 4, 1e-5)),
                          "at index 3: got 0.9, want 0.5");
}

TEST(Compare, WorseKeepsNaN) {
  EXPECT_EQ(pamor::test::worse(1.0, 2.0), 2.0);
  EXPECT_EQ(pamor::test::worse(2.0, 1.0), 2.0);
  EXPECT_TRUE(std::isnan(pamor::test::worse(1.0, kNaN)));
  EXPECT_TRUE(std::isnan(pamor::test::worse(kNaN, 3.0)));
}

}  // namespace
