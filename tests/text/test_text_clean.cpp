// UTF-8, clean-up and pre-tokenisation pieces; expected values are what Python 3.11 (html,
// str, the regex module) gives for the same input.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pamor/text/pre_tokenize.hpp"
#include "pamor/text/text_clean.hpp"
#include "pamor/text/utf8.hpp"

namespace {

using namespace pamor::text;

std::u32string U(const char* s) { return decode_utf8(s); }
std::string S(const std::u32string& s) { return encode_utf8(s); }

TEST(Utf8, RoundTripAndStrictErrors) {
  const std::string text = "a\xC3\xA9\xE6\x97\xA5\xF0\x9F\xA4\x96";  // a é 日 🤖
  const std::u32string cps = decode_utf8(text);
  EXPECT_EQ(cps, (std::u32string{U'a', 0xE9, 0x65E5, 0x1F916}));
  EXPECT_EQ(encode_utf8(cps), text);
  try {
    decode_utf8("ab\xED\xA0\x80", Utf8Errors::strict, "prompt");
    FAIL() << "accepted an encoded surrogate";
  } catch (const pamor::Error& e) {
    EXPECT_STREQ(e.what(), "prompt: invalid UTF-8 at byte 2 (0xED)");
  }
  EXPECT_THROW(decode_utf8("\xC0\xAF"), pamor::Error);          // overlong
  EXPECT_THROW(decode_utf8("\xF4\x90\x80\x80"), pamor::Error);  // above U+10FFFF
  EXPECT_THROW(decode_utf8("\xE2\x82"), pamor::Error);          // truncated
  EXPECT_FALSE(is_valid_utf8("\x80"));
  EXPECT_TRUE(is_valid_utf8(std::string("a\0b", 3)));
}

TEST(Utf8, ReplacementIsPerMaximalSubpart) {
  // Python: b"\xe2\x82A\xf0\x80\xff".decode("utf-8", "replace") == "\ufffdA\ufffd\ufffd\ufffd"
  EXPECT_EQ(decode_utf8("\xE2\x82" "A\xF0\x80\xFF", Utf8Errors::replace),
            (std::u32string{0xFFFD, U'A', 0xFFFD, 0xFFFD, 0xFFFD}));
  EXPECT_EQ(decode_utf8("\xF0\x9F\x98", Utf8Errors::replace), std::u32string(1, 0xFFFD));
}

TEST(TextClean, HtmlUnescapeAsPython) {
  EXPECT_EQ(S(html_unescape(U("&amp;lt;"))), "&lt;");
  EXPECT_EQ(S(html_unescape(U("&notit;"))), "\xC2\xACit;");  // longest prefix "not"
  EXPECT_EQ(S(html_unescape(U("&ampx"))), "&x");
  EXPECT_EQ(S(html_unescape(U("&#128;&#0;&#11;&#x110000;"))), "\xE2\x82\xAC\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_EQ(S(html_unescape(U("&#65&#x42;&#X43"))), "ABC");
  EXPECT_EQ(S(html_unescape(U("& &; &# &#x &zzz;"))), "& &; &# &#x &zzz;");
  EXPECT_EQ(S(html_unescape(U("&fjlig;"))), "fj");  // two code points
}

TEST(TextClean, CleanTextAsPython) {
  EXPECT_EQ(S(clean_text(U("&amp;amp;"))), "&");
  EXPECT_EQ(S(clean_text(U("  A\x1c\tB  "))), "a b");
  EXPECT_EQ(S(clean_text(U("\xCE\x9F\xCE\x94\xCE\x9F\xCE\xA3 \xCE\xA3 \xCE\x91\xCE\xA3."))),
            "\xCE\xBF\xCE\xB4\xCE\xBF\xCF\x82 \xCF\x83 \xCE\xB1\xCF\x82.");  // ΟΔΟΣ Σ ΑΣ. -> οδος σ ας.
  EXPECT_EQ(S(clean_text(U("\xC4\xB0"))), "i\xCC\x87");                      // İ -> i + U+0307
  EXPECT_EQ(S(clean_text(U(""))), "");
}

TEST(PreTokenize, AsRegexFindall) {
  // regex.findall(pattern, "it's a'ſ <|endoftext|>x 12ab!?\u0345c", IGNORECASE)
  const auto tokens = pre_tokenize(U("it's a'\xC5\xBF <|endoftext|>x 12ab!?\xCD\x85" "c"));
  std::vector<std::string> got;
  for (const auto& t : tokens) got.push_back(S(t));
  const std::vector<std::string> want = {"it", "'s", "a", "'\xC5\xBF", "<|endoftext|>", "x", "1", "2", "ab", "!?", "c"};
  EXPECT_EQ(got, want);
}

}  // namespace
