// CLIP's pre-tokenisation: what regex.findall() returns for the reference's pattern
//   <\|startoftext\|>|<\|endoftext\|>|'s|'t|'re|'ve|'m|'ll|'d|[\p{L}]+|[\p{N}]|[^\s\p{L}\p{N}]+
// compiled with regex.IGNORECASE (training/pamor_train/tokenizer.py). At each position the
// alternatives are tried in that order; a character that starts none of them (whitespace, and
// U+0345, which IGNORECASE folds to a letter but `[\p{L}]` does not take) is skipped. Literal
// letters match case-insensitively as the regex module does (so "'ſ" is the contraction "'s").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pamor/text/detail/unicode.hpp"

namespace pamor::text {

namespace detail {

/// Whether `literal` (ASCII) matches `text` at `pos` under IGNORECASE.
inline bool matches_literal_at(std::u32string_view text, std::size_t pos, std::string_view literal) noexcept {
  if (text.size() - pos < literal.size()) return false;
  for (std::size_t k = 0; k < literal.size(); ++k) {
    const char want = literal[k];
    const char32_t got = text[pos + k];
    if (want >= 'a' && want <= 'z') {
      if (regex_ascii_fold(got) != want) return false;
    } else if (got != char32_t(static_cast<unsigned char>(want))) {
      return false;
    }
  }
  return true;
}

}  // namespace detail

/// Calls `emit(std::u32string_view token)` for each pre-token of `text`, in order, until it
/// returns false.
template <class Emit>
void for_each_pre_token(std::u32string_view text, Emit&& emit) {
  static constexpr std::string_view kLiterals[] = {"<|startoftext|>", "<|endoftext|>", "'s", "'t", "'re",
                                                   "'ve", "'m", "'ll", "'d"};
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const char32_t c = text[i];
    std::size_t len = 0;
    if (c == '<' || c == '\'') {
      for (std::string_view lit : kLiterals) {
        if (detail::matches_literal_at(text, i, lit)) {
          len = lit.size();
          break;
        }
      }
    }
    if (len == 0) {
      if (regex_is_letter(c)) {
        std::size_t j = i + 1;
        while (j < n && regex_is_letter(text[j])) ++j;
        len = j - i;
      } else if (regex_is_number(c)) {
        len = 1;
      } else if (regex_is_skipped(c)) {
        ++i;
        continue;
      } else {
        std::size_t j = i + 1;
        while (j < n && regex_is_other(text[j])) ++j;
        len = j - i;
      }
    }
    if (!emit(text.substr(i, len))) return;
    i += len;
  }
}

/// All pre-tokens of `text`.
inline std::vector<std::u32string> pre_tokenize(std::u32string_view text) {
  std::vector<std::u32string> out;
  for_each_pre_token(text, [&](std::u32string_view t) {
    out.emplace_back(t);
    return true;
  });
  return out;
}

}  // namespace pamor::text
