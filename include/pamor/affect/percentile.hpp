// Percentiles by linear interpolation between order statistics: numpy's default,
// numpy.percentile(x, p) with method="linear" (Hyndman & Fan's definition 7).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "pamor/util/error.hpp"

namespace pamor::affect {

/// The p-th percentile (0 <= p <= 100) of ascending `sorted` values: with h = (n - 1) p / 100,
/// x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). Throws pamor::Error if empty or p
/// is outside [0, 100].
inline double percentile_of_sorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw Error("percentile of no values");
  if (!(p >= 0.0 && p <= 100.0)) throw Error("percentile must lie in [0, 100]");
  const double h = double(sorted.size() - 1) * p / 100.0;
  const std::size_t lo = std::min(std::size_t(std::floor(h)), sorted.size() - 1);
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = h - double(lo);
  return sorted[lo] + frac * (sorted[hi] - sorted[lo]);
}

/// The p-th percentile of `values` in any order (sorts a copy).
inline double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return percentile_of_sorted(values, p);
}

}  // namespace pamor::affect
