// Strict UTF-8 decoding and encoding for the text tokenizer.
//
// Decoding follows Python's bytes.decode("utf-8"): shortest forms only, no encoded surrogates
// (U+D800..U+DFFF), nothing above U+10FFFF. With Utf8Errors::strict a defect is a pamor::Error
// naming the source and the byte offset (what Python's strict decode raises on); with
// Utf8Errors::replace each maximal invalid subpart becomes one U+FFFD, exactly as
// bytes.decode("utf-8", errors="replace") does (the Unicode "maximal subpart" practice).
// Every read is bounds-checked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "pamor/util/error.hpp"

namespace pamor::text {

/// What decode_utf8 does with bytes that are not UTF-8.
enum class Utf8Errors {
  strict,   ///< throw pamor::Error (Python: UnicodeDecodeError)
  replace,  ///< one U+FFFD per maximal invalid subpart (Python: errors="replace")
};

inline constexpr char32_t kReplacementChar = 0xFFFD;

namespace detail {

/// Length of the valid sequence starting at `pos`, or 0 with `bad_len` set to the length of the
/// maximal subpart (at least 1) that must be replaced.
inline std::size_t utf8_sequence(std::string_view s, std::size_t pos, char32_t& cp, std::size_t& bad_len) noexcept {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(s[i]); };
  const std::uint8_t b0 = byte(pos);
  bad_len = 1;
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  }
  std::size_t len = 0;
  std::uint8_t lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    len = 2;
    cp = char32_t(b0 & 0x1F);
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    len = 3;
    cp = char32_t(b0 & 0x0F);
    if (b0 == 0xE0) lo = 0xA0;  // no overlong forms
    if (b0 == 0xED) hi = 0x9F;  // no surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    len = 4;
    cp = char32_t(b0 & 0x07);
    if (b0 == 0xF0) lo = 0x90;  // no overlong forms
    if (b0 == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;  // continuation byte, C0, C1 or F5..FF: invalid on its own
  }
  for (std::size_t k = 1; k < len; ++k) {
    if (pos + k >= s.size()) return 0;  // truncated: the bytes so far form one subpart
    const std::uint8_t b = byte(pos + k);
    const std::uint8_t want_lo = k == 1 ? lo : std::uint8_t(0x80);
    const std::uint8_t want_hi = k == 1 ? hi : std::uint8_t(0xBF);
    if (b < want_lo || b > want_hi) return 0;
    cp = (cp << 6) | char32_t(b & 0x3F);
    bad_len = k + 1;
  }
  return len;
}

}  // namespace detail

/// Decodes `bytes`; on failure with Utf8Errors::strict throws
/// "<source>: invalid UTF-8 at byte N (0xHH)".
inline std::u32string decode_utf8(std::string_view bytes, Utf8Errors errors = Utf8Errors::strict,
                                  std::string_view source = "text") {
  std::u32string out;
  out.reserve(bytes.size());
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    char32_t cp = 0;
    std::size_t bad_len = 1;
    const std::size_t len = detail::utf8_sequence(bytes, pos, cp, bad_len);
    if (len != 0) {
      out.push_back(cp);
      pos += len;
      continue;
    }
    if (errors == Utf8Errors::strict) {
      static const char* hex = "0123456789ABCDEF";
      const auto b = static_cast<std::uint8_t>(bytes[pos]);
      throw Error(std::string(source) + ": invalid UTF-8 at byte " + std::to_string(pos) + " (0x" +
                  hex[b >> 4] + hex[b & 0xF] + ")");
    }
    out.push_back(kReplacementChar);
    pos += bad_len;
  }
  return out;
}

/// Whether `bytes` is valid UTF-8 (the strict decoder would accept it).
inline bool is_valid_utf8(std::string_view bytes) noexcept {
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    char32_t cp = 0;
    std::size_t bad_len = 1;
    const std::size_t len = detail::utf8_sequence(bytes, pos, cp, bad_len);
    if (len == 0) return false;
    pos += len;
  }
  return true;
}

/// Appends the UTF-8 form of `cp` (a scalar value: callers never pass surrogates or > U+10FFFF;
/// such values are written as U+FFFD).
inline void append_utf8(std::string& out, char32_t cp) {
  if ((cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) cp = kReplacementChar;
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

/// UTF-8 form of a sequence of scalar values.
inline std::string encode_utf8(std::u32string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char32_t cp : text) append_utf8(out, cp);
  return out;
}

}  // namespace pamor::text
