// The valence-arousal statistics (docs/design.md §5): each cue's mean and standard deviation over all
// training frames, and the 10th/90th percentiles of the raw valence and arousal scores. They belong
// to a model and ship with its weights; this header computes them and reads/writes their JSON form
//   {"mean":{"s":..,"bz":..,"theta":..,"speed":..,"accel":..},"std":{...},"q_v":[q10,q90],"q_a":[q10,q90]}
//
// Decisions (the paper leaves them open):
//  - std is the population standard deviation (ddof 0), floored at kStdFloor, so the z-score of a
//    cue that never varies is 0 rather than NaN; z_score() floors again for stats read from a file.
//  - percentiles interpolate linearly between order statistics (numpy's default, percentile.hpp).
//  - q90 - q10 is floored at kRangeFloor when labelling (va_labeller.hpp), for the same reason.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pamor/affect/cues.hpp"
#include "pamor/affect/percentile.hpp"
#include "pamor/io/json.hpp"
#include "pamor/util/error.hpp"

namespace pamor::affect {

/// Smallest standard deviation a z-score divides by.
inline constexpr double kStdFloor = 1e-8;
/// The percentiles that anchor the rescaling of the raw scores onto [-1, 1].
inline constexpr double kLowPercentile = 10.0, kHighPercentile = 90.0;

struct VaStats {
  Cues mean;                  ///< per-cue mean over training frames
  Cues std;                   ///< per-cue population std, >= kStdFloor when computed here
  std::array<double, 2> q_v{};  ///< {q10, q90} of the raw valence score
  std::array<double, 2> q_a{};  ///< {q10, q90} of the raw arousal score
};

/// Unbounded scores before rescaling (paper eqs. 2 and 3).
struct RawVa {
  double v = 0.0;  ///< z(s) + z(bz) + z(theta)
  double a = 0.0;  ///< z(speed) + z(accel)
};

/// (x - mean) / std with std floored at kStdFloor.
inline double z_score(double x, double mean, double std) noexcept { return (x - mean) / std::max(std, kStdFloor); }

/// The raw valence and arousal scores of one frame's cues.
inline RawVa raw_va(const Cues& c, const Cues& mean, const Cues& std) noexcept {
  RawVa r;
  r.v = z_score(c.s, mean.s, std.s) + z_score(c.bz, mean.bz, std.bz) + z_score(c.theta, mean.theta, std.theta);
  r.a = z_score(c.speed, mean.speed, std.speed) + z_score(c.accel, mean.accel, std.accel);
  return r;
}

/// The statistics of all cue rows together (the rows of many clips, concatenated: every row counts
/// once). Throws pamor::Error if there are no rows or a cue is not finite.
inline VaStats compute_va_stats(const std::vector<Cues>& rows) {
  if (rows.empty()) throw Error("va stats: no cue frames");
  const double n = double(rows.size());
  VaStats st;
  for (std::size_t i = 0; i < kNumCues; ++i) {
    double sum = 0.0;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double x = cue(rows[r], i);
      if (!std::isfinite(x))
        throw Error(std::string("va stats: cue frame ") + std::to_string(r) + ": non-finite " + kCueNames[i]);
      sum += x;
    }
    // A second pass corrects the mean's rounding, so a constant cue's mean is (almost) exactly it.
    double mean = sum / n, correction = 0.0;
    for (const Cues& c : rows) correction += cue(c, i) - mean;
    mean += correction / n;
    double squares = 0.0;
    for (const Cues& c : rows) squares += (cue(c, i) - mean) * (cue(c, i) - mean);
    cue(st.mean, i) = mean;
    cue(st.std, i) = std::max(std::sqrt(squares / n), kStdFloor);
  }
  std::vector<double> v(rows.size()), a(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const RawVa raw = raw_va(rows[r], st.mean, st.std);
    v[r] = raw.v;
    a[r] = raw.a;
  }
  std::sort(v.begin(), v.end());
  std::sort(a.begin(), a.end());
  st.q_v = {percentile_of_sorted(v, kLowPercentile), percentile_of_sorted(v, kHighPercentile)};
  st.q_a = {percentile_of_sorted(a, kLowPercentile), percentile_of_sorted(a, kHighPercentile)};
  return st;
}

/// The statistics over the cue rows of several clips (compute_cues() of each).
inline VaStats compute_va_stats(const std::vector<std::vector<Cues>>& clips) {
  std::vector<Cues> all;
  for (const auto& clip : clips) all.insert(all.end(), clip.begin(), clip.end());
  return compute_va_stats(all);
}

/// The JSON form (one line, keys in the order above, numbers that read back exactly).
inline std::string va_stats_to_json(const VaStats& st) {
  auto cues_object = [](const Cues& c) {
    std::string out = "{";
    for (std::size_t i = 0; i < kNumCues; ++i)
      out += (i ? "," : "") + json::quote(kCueNames[i]) + ":" + json::number(cue(c, i));
    return out + "}";
  };
  auto pair = [](const std::array<double, 2>& q) { return "[" + json::number(q[0]) + "," + json::number(q[1]) + "]"; };
  return "{\"mean\":" + cues_object(st.mean) + ",\"std\":" + cues_object(st.std) + ",\"q_v\":" + pair(st.q_v) +
         ",\"q_a\":" + pair(st.q_a) + "}";
}

namespace detail {

inline const json::Value& member(const json::Value& obj, const char* key, const std::string& where,
                                 const std::string& source) {
  const json::Value* v = obj.find(key);
  if (!v) throw Error(source + ": va stats: missing key \"" + where + key + "\"");
  return *v;
}

inline double finite_number(const json::Value& v, const std::string& where, const std::string& source) {
  if (!v.is_number())
    throw Error(source + ": va stats: \"" + where + "\" must be a number, got " + json::Value::type_name(v.type()));
  return v.as_number();  // JSON numbers are finite: parse() rejects overflow
}

inline Cues cues_from_json(const json::Value& v, const std::string& key, const std::string& source) {
  if (!v.is_object())
    throw Error(source + ": va stats: \"" + key + "\" must be an object, got " + json::Value::type_name(v.type()));
  for (const auto& m : v.as_object()) {
    if (std::find_if(kCueNames.begin(), kCueNames.end(), [&](const char* n) { return m.first == n; }) ==
        kCueNames.end())
      throw Error(source + ": va stats: unknown cue \"" + key + "." + m.first + "\"");
  }
  Cues c;
  for (std::size_t i = 0; i < kNumCues; ++i)
    cue(c, i) = finite_number(member(v, kCueNames[i], key + ".", source), key + "." + kCueNames[i], source);
  return c;
}

inline std::array<double, 2> percentiles_from_json(const json::Value& v, const std::string& key,
                                                   const std::string& source) {
  if (!v.is_array() || v.as_array().size() != 2)
    throw Error(source + ": va stats: \"" + key + "\" must be an array [q10, q90]");
  const std::array<double, 2> q{finite_number(v.as_array()[0], key + "[0]", source),
                                finite_number(v.as_array()[1], key + "[1]", source)};
  if (q[0] > q[1]) throw Error(source + ": va stats: \"" + key + "\" has q10 > q90");
  return q;
}

}  // namespace detail

/// Reads the JSON form from a parsed document. Other top-level keys are ignored (room for
/// provenance); unknown cues, missing keys, wrong types, a negative std or q10 > q90 are errors
/// that name `source` and the key.
inline VaStats va_stats_from_json(const json::Value& doc, const std::string& source = "<va stats>") {
  if (!doc.is_object())
    throw Error(source + ": va stats: expected a JSON object, got " + json::Value::type_name(doc.type()));
  VaStats st;
  st.mean = detail::cues_from_json(detail::member(doc, "mean", "", source), "mean", source);
  st.std = detail::cues_from_json(detail::member(doc, "std", "", source), "std", source);
  for (std::size_t i = 0; i < kNumCues; ++i)
    if (cue(st.std, i) < 0.0) throw Error(source + ": va stats: \"std." + kCueNames[i] + "\" is negative");
  st.q_v = detail::percentiles_from_json(detail::member(doc, "q_v", "", source), "q_v", source);
  st.q_a = detail::percentiles_from_json(detail::member(doc, "q_a", "", source), "q_a", source);
  return st;
}

/// Parses JSON text (e.g. a file's contents; `source` names it in errors) into stats.
inline VaStats parse_va_stats(std::string_view text, const std::string& source = "<va stats>") {
  return va_stats_from_json(json::parse(text, source), source);
}

}  // namespace pamor::affect
