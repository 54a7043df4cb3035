// The user study's answers and their scores (`pamor study score`; docs/study.md).
//
//   std::vector<study::Trial> t = study::parse_answers(text, "r01.json");   // validated
//   study::Scores s = study::score(trials);     // Top-1, Top-3, weighted kappa, naturalness
//
// The protocol is Fourati and Pelachaud's, as the paper adapts it: every trial shows one clip, the
// rater ranks three of Russell's eight emotions and rates naturalness 1-5. The eight are one per
// 45-degree wedge of the valence-arousal circle, in this order around it, so the number of wedges
// between two of them is the circular distance of their indices:
//
//   happy 22.5, excited 67.5, tense 112.5, distressed 157.5, sad 202.5, bored 247.5, relaxed 292.5,
//   content 337.5 degrees (valence = cos, arousal = sin)
//
// Scores of a set of trials, against the emotion each clip was commanded to convey:
//   Top-1   the first pick is the commanded emotion; Top-3: it is one of the three (chance 1/8, 3/8),
//           each with its 95 % Wilson interval;
//   kappa   weighted by the squared steps d around the circle, on the first pick:
//           kappa = 1 - sum d_ij^2 n_ij / sum d_ij^2 e_ij, n_ij the trials commanded i and answered
//           j, e_ij = (row i total)(column j total) / N what n_ij would be if answers ignored the
//           command. 1 at perfect agreement, about 0 at chance; a one-step miss costs a ninth of a
//           three-step one. Undefined (NaN) when the denominator is 0 (one emotion commanded and
//           answered throughout);
//   misses  the mean steps of the wrong first picks, against 16/7 = 2.29 for a uniformly random one;
//   naturalness  mean and sample standard deviation.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pamor/io/json.hpp"
#include "pamor/util/error.hpp"

namespace pamor::cli::study {

inline constexpr std::size_t kEmotions = 8;
inline constexpr std::array<const char*, kEmotions> kEmotionNames = {"happy", "excited", "tense",   "distressed",
                                                                     "sad",   "bored",   "relaxed", "content"};
/// Each emotion's wedge centre on the circle, degrees from +valence towards +arousal.
inline constexpr std::array<double, kEmotions> kWedgeCentreDeg = {22.5, 67.5, 112.5, 157.5, 202.5, 247.5, 292.5, 337.5};
/// The mean steps of a first pick drawn uniformly from the 7 wrong emotions: (2*1 + 2*2 + 2*3 + 4) / 7.
inline constexpr double kRandomMissSteps = 16.0 / 7.0;
inline constexpr const char* kAnswersFormat = "pamor-study-answers";
inline constexpr std::size_t kMaxNameBytes = 128;

/// The index of an emotion's name, or -1.
inline int emotion_index(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kEmotions; ++i)
    if (name == kEmotionNames[i]) return int(i);
  return -1;
}

/// Wedges between emotions i and j around the circle (0 .. 4).
inline int circumplex_steps(int i, int j) noexcept {
  const int d = i > j ? i - j : j - i;
  return d < int(kEmotions) - d ? d : int(kEmotions) - d;
}

struct Trial {
  std::string rater, clip, method, action;
  int emotion = 0;                 ///< commanded (index into kEmotionNames)
  std::array<int, 3> ranked{};     ///< the rater's three, first pick first
  int naturalness = 0;             ///< 1 .. 5
};

/// The 95 % Wilson score interval of k successes in n trials.
inline std::pair<double, double> wilson_interval(std::size_t k, std::size_t n) noexcept {
  if (n == 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double z = 1.959963984540054, p = double(k) / double(n), nn = double(n);
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z / (1 + z * z / nn) * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  return {centre - half, centre + half};
}

using Confusion = std::array<std::array<double, kEmotions>, kEmotions>;  ///< [commanded][first pick]

/// The squared-step weighted kappa of a confusion matrix (NaN where it is undefined).
inline double weighted_kappa(const Confusion& n) noexcept {
  std::array<double, kEmotions> row{}, col{};
  double total = 0;
  for (std::size_t i = 0; i < kEmotions; ++i)
    for (std::size_t j = 0; j < kEmotions; ++j) {
      row[i] += n[i][j];
      col[j] += n[i][j];
      total += n[i][j];
    }
  double observed = 0, expected = 0;
  for (std::size_t i = 0; i < kEmotions; ++i)
    for (std::size_t j = 0; j < kEmotions; ++j) {
      const double d = circumplex_steps(int(i), int(j));
      observed += d * d * n[i][j];
      if (total > 0) expected += d * d * row[i] * col[j] / total;
    }
  if (!(expected > 0)) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - observed / expected;
}

struct Scores {
  std::size_t trials = 0, top1_hits = 0, top3_hits = 0, misses = 0;
  double top1 = 0, top3 = 0;
  std::pair<double, double> top1_ci, top3_ci;
  double kappa = 0;
  double miss_steps = 0;  ///< mean steps of the wrong first picks (NaN without any)
  double naturalness_mean = 0, naturalness_sd = 0;
  Confusion confusion{};
};

/// Scores a set of trials (see the top of this file). An empty set scores NaN throughout.
inline Scores score(const std::vector<const Trial*>& trials) {
  Scores s;
  s.trials = trials.size();
  double steps = 0, nat = 0, nat2 = 0;
  for (const Trial* t : trials) {
    s.confusion[std::size_t(t->emotion)][std::size_t(t->ranked[0])] += 1;
    if (t->ranked[0] == t->emotion) ++s.top1_hits;
    else {
      ++s.misses;
      steps += circumplex_steps(t->emotion, t->ranked[0]);
    }
    for (int r : t->ranked) s.top3_hits += r == t->emotion;
    nat += t->naturalness;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN(), n = double(s.trials);
  s.top1 = s.trials ? double(s.top1_hits) / n : nan;
  s.top3 = s.trials ? double(s.top3_hits) / n : nan;
  s.top1_ci = wilson_interval(s.top1_hits, s.trials);
  s.top3_ci = wilson_interval(s.top3_hits, s.trials);
  s.kappa = weighted_kappa(s.confusion);
  s.miss_steps = s.misses ? steps / double(s.misses) : nan;
  s.naturalness_mean = s.trials ? nat / n : nan;
  for (const Trial* t : trials) nat2 += (t->naturalness - s.naturalness_mean) * (t->naturalness - s.naturalness_mean);
  s.naturalness_sd = s.trials > 1 ? std::sqrt(nat2 / (n - 1)) : nan;
  return s;
}

namespace detail {
inline std::string checked_name(const json::Value& v, const std::string& where) {
  if (!v.is_string()) throw Error(where + ": expected a string");
  const std::string& s = v.as_string();
  if (s.empty() || s.size() > kMaxNameBytes) throw Error(where + ": must be 1 to " + std::to_string(kMaxNameBytes) + " bytes");
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7f) throw Error(where + ": control character");
  return s;
}
inline int checked_emotion(const json::Value& v, const std::string& where) {
  const int e = v.is_string() ? emotion_index(v.as_string()) : -1;
  if (e < 0) {
    std::string known;
    for (const char* n : kEmotionNames) known += (known.empty() ? "" : ", ") + std::string(n);
    throw Error(where + ": not one of the eight emotions (" + known + ")");
  }
  return e;
}
}  // namespace detail

/// Reads one rater's answers file (format "pamor-study-answers", docs/study.md). Every defect is a
/// pamor::Error naming `source` and the trial.
inline std::vector<Trial> parse_answers(std::string_view text, const std::string& source) {
  const json::Value doc = json::parse(text, source);
  if (!doc.is_object()) throw Error(source + ": expected a JSON object");
  const json::Value* format = doc.find("format");
  if (!format || !format->is_string() || format->as_string() != kAnswersFormat)
    throw Error(source + ": not a study answers file (\"format\" must be \"" + std::string(kAnswersFormat) + "\")");
  const json::Value* version = doc.find("version");
  if (!version || !version->is_number() || version->as_number() != 1.0) throw Error(source + ": unsupported \"version\" (this pamor reads 1)");
  const json::Value* rater = doc.find("rater");
  if (!rater) throw Error(source + ": missing \"rater\"");
  const std::string rater_id = detail::checked_name(*rater, source + ": \"rater\"");
  const json::Value* trials = doc.find("trials");
  if (!trials || !trials->is_array() || trials->as_array().empty()) throw Error(source + ": \"trials\" must be a non-empty array");

  std::vector<Trial> out;
  std::set<std::string> clips;
  for (std::size_t k = 0; k < trials->as_array().size(); ++k) {
    const json::Value& t = trials->as_array()[k];
    const std::string where = source + ": trial " + std::to_string(k + 1);
    if (!t.is_object()) throw Error(where + ": expected an object");
    auto field = [&](const char* key) -> const json::Value& {
      const json::Value* v = t.find(key);
      if (!v) throw Error(where + ": missing \"" + key + "\"");
      return *v;
    };
    Trial tr;
    tr.rater = rater_id;
    tr.clip = detail::checked_name(field("clip"), where + ": \"clip\"");
    tr.method = detail::checked_name(field("method"), where + ": \"method\"");
    tr.action = detail::checked_name(field("action"), where + ": \"action\"");
    tr.emotion = detail::checked_emotion(field("emotion"), where + ": \"emotion\"");
    const json::Value& ranked = field("ranked");
    if (!ranked.is_array() || ranked.as_array().size() != 3) throw Error(where + ": \"ranked\" must be an array of three emotions");
    for (std::size_t r = 0; r < 3; ++r) {
      tr.ranked[r] = detail::checked_emotion(ranked.as_array()[r], where + ": \"ranked\"[" + std::to_string(r) + "]");
      for (std::size_t q = 0; q < r; ++q)
        if (tr.ranked[q] == tr.ranked[r]) throw Error(where + ": \"ranked\" names " + kEmotionNames[std::size_t(tr.ranked[r])] + " twice");
    }
    const json::Value& nat = field("naturalness");
    if (!nat.is_number() || !(nat.as_number() >= 1 && nat.as_number() <= 5) || nat.as_number() != std::floor(nat.as_number()))
      throw Error(where + ": \"naturalness\" must be an integer 1 to 5");
    tr.naturalness = int(nat.as_number());
    if (!clips.insert(tr.clip).second) throw Error(where + ": clip \"" + tr.clip + "\" answered twice by rater " + rater_id);
    out.push_back(std::move(tr));
  }
  return out;
}

/// Trials grouped by a key (method, rater, ...), keys in sorted order.
template <class Key>
std::map<std::string, std::vector<const Trial*>> group_by(const std::vector<Trial>& trials, Key key) {
  std::map<std::string, std::vector<const Trial*>> groups;
  for (const Trial& t : trials) groups[key(t)].push_back(&t);
  return groups;
}

}  // namespace pamor::cli::study
