// Comparing a computed tensor with a reference (PyTorch's output, a double-precision kernel), for
// every parity test. The error is max |got - want| / max |want|: relative to the output's scale, so
// near-zero entries do not turn rounding noise into huge element-wise ratios (the plain max
// |got - want| when the reference is all zero).
//
// Never lets a broken output pass: the error is +inf when either side holds a NaN or an infinity,
// or when the sizes differ. (std::max(diff, NaN) returns diff, so a running maximum written with
// it skips NaNs and an all-NaN output would compare as "equal".) +inf rather than NaN so that every
// `error < tolerance` check fails and a caller's own running std::max keeps it.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>

namespace pamor::test {

/// The outcome of comparing `got` with `want`, with what a failure message needs.
struct Comparison {
  double error = 0.0;          ///< relative error as above; +inf for a non-finite value or a size mismatch
  std::size_t got_size = 0, want_size = 0;
  bool sizes_differ = false;
  bool non_finite = false;     ///< got[worst] or want[worst] is NaN or infinite (the first such index)
  std::size_t worst = 0;       ///< index of the largest |got - want| (or of the first non-finite value)
  double got_value = 0.0, want_value = 0.0;  ///< got[worst], want[worst]
  double max_diff = 0.0, scale = 0.0;        ///< max |got - want| and max |want| over the finite part
};

template <class Got, class Want>
Comparison compare(const Got* got, std::size_t got_size, const Want* want, std::size_t want_size) {
  Comparison c;
  c.got_size = got_size;
  c.want_size = want_size;
  if (got_size != want_size) {
    c.sizes_differ = true;
    c.error = std::numeric_limits<double>::infinity();
    return c;
  }
  for (std::size_t i = 0; i < got_size; ++i) {
    const double g = double(got[i]), w = double(want[i]);
    if (!std::isfinite(g) || !std::isfinite(w)) {
      c.non_finite = true;
      c.worst = i;
      c.got_value = g;
      c.want_value = w;
      c.error = std::numeric_limits<double>::infinity();
      return c;
    }
    const double d = std::abs(g - w);
    if (d > c.max_diff || i == 0) {
      c.max_diff = d;
      c.worst = i;
      c.got_value = g;
      c.want_value = w;
    }
    if (std::abs(w) > c.scale) c.scale = std::abs(w);
  }
  c.error = c.scale > 0.0 ? c.max_diff / c.scale : c.max_diff;
  return c;
}

/// The relative error of got[0, n) against want[0, n) (see compare()).
template <class Got, class Want> double relative_error(const Got* got, const Want* want, std::size_t n) {
  return compare(got, n, want, n).error;
}

/// The relative error when the two sides may have different sizes (+inf if they do).
template <class Got, class Want>
double relative_error(const Got* got, std::size_t got_size, const Want* want, std::size_t want_size) {
  return compare(got, got_size, want, want_size).error;
}

/// What went wrong, for a failure message: the error, and where and why.
inline std::string describe(const Comparison& c) {
  std::ostringstream s;
  s.precision(9);
  if (c.sizes_differ) {
    s << "sizes differ: got " << c.got_size << " values, want " << c.want_size;
    return s.str();
  }
  s << "relative error " << c.error;
  if (c.got_size == 0) return s.str() + " (no values)";
  if (c.non_finite)
    s << ": non-finite value at index " << c.worst << " (got " << c.got_value << ", want " << c.want_value << ")";
  else
    s << " (max |got - want| = " << c.max_diff << " at index " << c.worst << ": got " << c.got_value << ", want "
      << c.want_value << "; max |want| = " << c.scale << ")";
  return s.str();
}

/// For EXPECT_TRUE / ASSERT_TRUE: succeeds when the relative error is at most `tolerance`; a
/// failure names the worst (or first non-finite) index and both values there.
template <class Got, class Want>
::testing::AssertionResult relatively_close(const Got* got, std::size_t got_size, const Want* want, std::size_t want_size,
                                            double tolerance) {
  const Comparison c = compare(got, got_size, want, want_size);
  if (c.error <= tolerance) return ::testing::AssertionSuccess() << "relative error " << c.error;
  return ::testing::AssertionFailure() << describe(c) << " > tolerance " << tolerance;
}

template <class Got, class Want>
::testing::AssertionResult relatively_close(const Got* got, const Want* want, std::size_t n, double tolerance) {
  return relatively_close(got, n, want, n, tolerance);
}

/// A running maximum that keeps a NaN once it has seen one (std::max(worst, NaN) would drop it).
inline double worse(double worst, double value) { return std::isnan(value) || value > worst ? value : worst; }

}  // namespace pamor::test
