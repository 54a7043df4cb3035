// Character-class and case queries over the generated tables in unicode_tables.hpp.
//
// Two families, because the reference (training/pamor_train/tokenizer.py) uses two Unicode
// databases: the regex_* queries follow the `regex` module's pre-tokenisation classes (flag
// IGNORECASE), the py_* ones follow Python's str methods (isspace, lower).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "pamor/text/detail/unicode_tables.hpp"

namespace pamor::text {

namespace detail {

template <std::size_t N>
constexpr bool in_ranges(const tables::CodeRange (&ranges)[N], char32_t cp) noexcept {
  std::size_t lo = 0, hi = N;  // binary search for the first range with last >= cp
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (ranges[mid].last < cp) lo = mid + 1;
    else hi = mid;
  }
  return lo < N && ranges[lo].first <= cp;
}

template <std::size_t N>
constexpr const tables::CodeMap* find_map(const tables::CodeMap (&map)[N], char32_t cp) noexcept {
  std::size_t lo = 0, hi = N;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (map[mid].from < cp) lo = mid + 1;
    else hi = mid;
  }
  return lo < N && map[lo].from == cp ? &map[lo] : nullptr;
}

}  // namespace detail

/// regex `[\p{L}]` (IGNORECASE).
inline bool regex_is_letter(char32_t cp) noexcept { return detail::in_ranges(tables::kRegexLetter, cp); }
/// regex `[\p{N}]` (IGNORECASE).
inline bool regex_is_number(char32_t cp) noexcept { return detail::in_ranges(tables::kRegexNumber, cp); }
/// In none of the pre-tokeniser's classes (regex `\s`, and U+0345): skipped between pre-tokens.
inline bool regex_is_skipped(char32_t cp) noexcept { return detail::in_ranges(tables::kRegexSkipped, cp); }
/// regex `[^\s\p{L}\p{N}]` (IGNORECASE).
inline bool regex_is_other(char32_t cp) noexcept {
  return cp <= 0x10FFFF && !regex_is_letter(cp) && !regex_is_number(cp) && !regex_is_skipped(cp);
}
/// The lower-case ASCII letter `cp` matches under regex IGNORECASE, or 0 if none.
inline char regex_ascii_fold(char32_t cp) noexcept {
  if (cp >= 'A' && cp <= 'Z') return static_cast<char>(cp - 'A' + 'a');
  if (cp >= 'a' && cp <= 'z') return static_cast<char>(cp);
  if (cp < 0x80) return 0;
  const tables::CodeMap* m = detail::find_map(tables::kRegexAsciiFold, cp);
  return m ? static_cast<char>(m->to) : char(0);
}

/// Python str.isspace() (and `re`'s `\s` on str).
inline bool py_is_space(char32_t cp) noexcept { return detail::in_ranges(tables::kPySpace, cp); }
/// Cased (and not Case_Ignorable), as str.lower()'s final-sigma rule sees it.
inline bool py_is_cased(char32_t cp) noexcept { return detail::in_ranges(tables::kPyCased, cp); }
/// Case_Ignorable, as str.lower()'s final-sigma rule sees it.
inline bool py_is_case_ignorable(char32_t cp) noexcept { return detail::in_ranges(tables::kPyCaseIgnorable, cp); }

/// Python str.lower() of a whole string: full lower-case mappings (U+0130 -> "i\u0307") and the
/// final-sigma rule (U+03A3 -> U+03C2 after a cased letter, when no cased letter follows; both
/// looks skip case-ignorable characters).
inline std::u32string py_lower(std::u32string_view text) {
  std::u32string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char32_t cp = text[i];
    if (cp < 0x80) {
      out.push_back(cp >= U'A' && cp <= U'Z' ? char32_t(cp + 32) : cp);
      continue;
    }
    if (cp == 0x3A3) {
      std::size_t j = i;
      while (j > 0 && py_is_case_ignorable(text[j - 1])) --j;
      bool final_sigma = j > 0 && py_is_cased(text[j - 1]);
      if (final_sigma) {
        std::size_t k = i + 1;
        while (k < text.size() && py_is_case_ignorable(text[k])) ++k;
        final_sigma = k == text.size() || !py_is_cased(text[k]);
      }
      out.push_back(final_sigma ? char32_t(0x3C2) : char32_t(0x3C3));
      continue;
    }
    bool multi = false;
    for (const tables::MultiLower& m : tables::kPyLowerMulti) {
      if (m.from == cp) {
        for (std::uint32_t k = 0; k < m.count && k < 3; ++k) out.push_back(m.to[k]);
        multi = true;
      }
    }
    if (multi) continue;
    const tables::CodeMap* m = detail::find_map(tables::kPyLower, cp);
    out.push_back(m ? char32_t(m->to) : cp);
  }
  return out;
}

}  // namespace pamor::text
