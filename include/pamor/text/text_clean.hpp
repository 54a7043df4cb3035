// The tokenizer's text clean-up, as training/pamor_train/tokenizer.py's clean_text() does it:
//   html.unescape(html.unescape(text)).strip() -> re.sub(r"\s+", " ", .) -> .strip() -> .lower()
//
// html_unescape() is Python's html.unescape() (HTML5 rules): all 2,231 named references of
// html.entities.html5 (with and without ';' as that table lists them, and the longest-prefix
// rule for names without ';'), decimal and hexadecimal references, html's replacements for
// invalid numbers (0x80..0x9F as windows-1252, 0 and surrogates and > U+10FFFF as U+FFFD, and
// the non-characters and controls that become nothing). One difference: Python 3.11 refuses a
// decimal reference of more than 4,300 digits (int() raises ValueError); here its value is
// above U+10FFFF, so it becomes U+FFFD. Whitespace is str.isspace()'s, lower-casing str.lower()'s.
// Nothing here throws except std::bad_alloc.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "pamor/text/detail/html_entities.hpp"
#include "pamor/text/detail/unicode.hpp"

namespace pamor::text {

namespace detail {

/// The named reference `name` (ASCII, ';' included where present), or nullptr.
inline const tables::HtmlEntity* find_html_entity(std::u32string_view name) noexcept {
  char buf[40];
  if (name.empty() || name.size() >= sizeof(buf)) return nullptr;
  for (std::size_t k = 0; k < name.size(); ++k) {
    if (name[k] >= 0x80) return nullptr;
    buf[k] = static_cast<char>(name[k]);
  }
  const std::string_view key(buf, name.size());
  constexpr std::size_t n = sizeof(tables::kHtmlEntities) / sizeof(tables::kHtmlEntities[0]);
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (std::string_view(tables::kHtmlEntities[mid].name) < key) lo = mid + 1;
    else hi = mid;
  }
  return lo < n && std::string_view(tables::kHtmlEntities[lo].name) == key ? &tables::kHtmlEntities[lo] : nullptr;
}

inline void append_entity(std::u32string& out, const tables::HtmlEntity& e) {
  out.push_back(e.cp0);
  if (e.cp1 != 0) out.push_back(e.cp1);
}

inline int digit_value(char32_t c, bool hex) noexcept {
  if (c >= '0' && c <= '9') return int(c - '0');
  if (hex && c >= 'a' && c <= 'f') return int(c - 'a' + 10);
  if (hex && c >= 'A' && c <= 'F') return int(c - 'A' + 10);
  return -1;
}

/// What html.unescape() puts for the numeric reference `num` (saturated above U+10FFFF).
inline void append_charref(std::u32string& out, std::uint32_t num) {
  for (const tables::HtmlCharref& r : tables::kHtmlInvalidCharrefs) {
    if (r.number == num) {
      out.push_back(r.cp);
      return;
    }
  }
  if ((num >= 0xD800 && num <= 0xDFFF) || num > 0x10FFFF) {
    out.push_back(0xFFFD);
    return;
  }
  for (std::uint32_t bad : tables::kHtmlInvalidCodepoints) {
    if (bad == num) return;
  }
  out.push_back(num);
}

inline bool ends_name(char32_t c) noexcept {
  return c == '\t' || c == '\n' || c == '\f' || c == ' ' || c == '<' || c == '&' || c == '#' || c == ';';
}

}  // namespace detail

/// Python's html.unescape(): one left-to-right pass (replacements are not rescanned).
inline std::u32string html_unescape(std::u32string_view s) {
  std::u32string out;
  out.reserve(s.size());
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    if (s[i] != '&') {
      out.push_back(s[i++]);
      continue;
    }
    // &#digits;?  |  &#[xX]hexdigits;?
    if (i + 2 < n && s[i + 1] == '#') {
      bool hex = false;
      std::size_t j = i + 2;
      if (detail::digit_value(s[j], false) < 0) {
        if ((s[j] == 'x' || s[j] == 'X') && j + 1 < n && detail::digit_value(s[j + 1], true) >= 0) {
          hex = true;
          ++j;
        } else {
          j = 0;  // no numeric reference
        }
      }
      if (j != 0) {
        std::uint32_t num = 0;
        int d = 0;
        while (j < n && (d = detail::digit_value(s[j], hex)) >= 0) {
          const std::uint32_t base = hex ? 16u : 10u;
          num = num > 0x10FFFF ? 0x110000u : num * base + std::uint32_t(d);
          ++j;
        }
        if (j < n && s[j] == ';') ++j;
        detail::append_charref(out, num);
        i = j;
        continue;
      }
    }
    // &name;?  with name = [^\t\n\f <&#;]{1,32}
    std::size_t j = i + 1;
    while (j < n && j - (i + 1) < 32 && !detail::ends_name(s[j])) ++j;
    if (j == i + 1) {
      out.push_back(s[i++]);
      continue;
    }
    if (j < n && s[j] == ';') ++j;
    const std::u32string_view name = s.substr(i + 1, j - (i + 1));
    if (const tables::HtmlEntity* e = detail::find_html_entity(name)) {
      detail::append_entity(out, *e);
    } else {
      bool found = false;
      for (std::size_t x = name.size() - 1; x >= 2 && !found; --x) {  // longest known prefix
        if (const tables::HtmlEntity* p = detail::find_html_entity(name.substr(0, x))) {
          detail::append_entity(out, *p);
          out.append(name.substr(x));
          found = true;
        }
      }
      if (!found) {
        out.push_back('&');
        out.append(name);
      }
    }
    i = j;
  }
  return out;
}

/// Python's str.strip() with no argument (str.isspace() characters).
inline std::u32string_view py_strip(std::u32string_view s) noexcept {
  std::size_t b = 0, e = s.size();
  while (b < e && py_is_space(s[b])) ++b;
  while (e > b && py_is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

/// tokenizer.py's clean_text(): unescape twice, strip, collapse whitespace runs to one space,
/// strip, lower-case.
inline std::u32string clean_text(std::u32string_view text) {
  const std::u32string once = html_unescape(text);
  const std::u32string twice = html_unescape(once);
  const std::u32string_view stripped = py_strip(twice);
  std::u32string collapsed;
  collapsed.reserve(stripped.size());
  for (std::size_t i = 0; i < stripped.size();) {
    if (py_is_space(stripped[i])) {
      collapsed.push_back(' ');
      while (i < stripped.size() && py_is_space(stripped[i])) ++i;
    } else {
      collapsed.push_back(stripped[i++]);
    }
  }
  return py_lower(py_strip(collapsed));
}

}  // namespace pamor::text
