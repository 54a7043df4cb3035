// The user study's stimuli (`pamor study make`; docs/study.md): which clips to generate and how they
// are split into balanced sets. No model here, so the plan is tested on its own.
//
//   std::vector<study::Stimulus> s = study::plan_stimuli(actions, 0.8, seed);
//   study::assign_sets(s);   // each clip's set: 0 or 1
//
// Every action is crossed with the eight emotions (study_score.hpp) at `radius` on the circle, plus
// one neutral clip (valence = arousal = 0) per action that the trials show beside it. All clips of
// an action share one seed, so an action's clips differ by their affect, not their noise.
//
// The sets follow the paper's split: each holds half of each method's clips, every action in both
// halves alike, and every emotion as evenly as an odd number of actions allows. Clip (action i,
// emotion e) goes to set (i + e) mod 2, so each set has 4 emotions of every action, alternating
// from one action to the next.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "study_score.hpp"

namespace pamor::cli::study {

inline constexpr const char* kStimuliFormat = "pamor-study-stimuli";
inline constexpr double kDefaultRadius = 0.8;
inline constexpr double kDefaultSeconds = 4.0;

struct Stimulus {
  std::string id;      ///< file stem: <action slug>-<emotion>, or <action slug>-neutral
  std::string action;  ///< the prompt
  int emotion = -1;    ///< index into kEmotionNames; -1: the action's neutral reference
  double valence = 0.0, arousal = 0.0;
  std::uint64_t seed = 0;
  int set = -1;  ///< 0 or 1 once assigned; -1 for neutral references (shown in both)
};

/// "wave both hands" -> "wave-both-hands": lower-case letters and digits, '-' between words.
inline std::string slug(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c)) out += char(std::tolower(c));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

/// The clips for `actions` (distinct, non-empty, distinct slugs), in order: per action its eight
/// emotions in circle order, then its neutral reference. Throws pamor::Error on a bad list.
inline std::vector<Stimulus> plan_stimuli(const std::vector<std::string>& actions, double radius, std::uint64_t seed) {
  if (actions.empty()) throw Error("study make: no actions");
  if (!(radius > 0.0 && radius <= 1.0)) throw Error("study make: the radius must be in (0, 1]");
  std::vector<Stimulus> out;
  std::vector<std::string> slugs;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const std::string s = slug(actions[i]);
    if (s.empty()) throw Error("study make: action " + std::to_string(i + 1) + " ('" + actions[i] + "') has no letters or digits");
    for (const std::string& t : slugs)
      if (t == s) throw Error("study make: two actions have the same name as a file: '" + s + "'");
    slugs.push_back(s);
    for (std::size_t e = 0; e < kEmotions; ++e) {
      const double a = kWedgeCentreDeg[e] * M_PI / 180.0;
      out.push_back({s + "-" + kEmotionNames[e], actions[i], int(e), radius * std::cos(a), radius * std::sin(a), seed + i, -1});
    }
    out.push_back({s + "-neutral", actions[i], -1, 0.0, 0.0, seed + i, -1});
  }
  return out;
}

/// Sets each emotional clip's set to (action index + emotion) mod 2 (see the top of this file).
inline void assign_sets(std::vector<Stimulus>& stimuli) {
  std::size_t action = 0;
  for (std::size_t k = 0; k < stimuli.size(); ++k) {
    if (k > 0 && stimuli[k].action != stimuli[k - 1].action) ++action;
    if (stimuli[k].emotion >= 0) stimuli[k].set = int((action + std::size_t(stimuli[k].emotion)) % 2);
  }
}

}  // namespace pamor::cli::study
