// The strict JSON reader: valid documents, each kind of malformed input with the position it is
// reported at, nesting limits, and robustness against arbitrary bytes (run under ASan/UBSan in CI).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "pamor/io/json.hpp"

namespace {

namespace json = pamor::json;
using Type = json::Value::Type;

// The message of the pamor::Error that parsing `text` raises, or "" if it parses.
std::string parse_error(std::string_view text) {
  try {
    json::parse(text, "doc.json");
  } catch (const pamor::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Json, ScalarsAtTopLevel) {
  EXPECT_TRUE(json::parse("null").is_null());
  EXPECT_TRUE(json::parse("true").as_bool());
  EXPECT_FALSE(json::parse(" false ").as_bool());
  EXPECT_EQ(json::parse("\"hi\"").as_string(), "hi");
  EXPECT_EQ(json::parse("\t\r\n 42 \n").as_number(), 42.0);
}

TEST(Json, Numbers) {
  // Expected values are the decimal literals themselves, read by the compiler.
  EXPECT_EQ(json::parse("0").as_number(), 0.0);
  EXPECT_TRUE(std::signbit(json::parse("-0").as_number()));
  EXPECT_EQ(json::parse("-12.25").as_number(), -12.25);
  EXPECT_EQ(json::parse("1.5e3").as_number(), 1500.0);
  EXPECT_EQ(json::parse("1E-2").as_number(), 0.01);
  EXPECT_EQ(json::parse("2e+2").as_number(), 200.0);
  EXPECT_EQ(json::parse("0.1").as_number(), 0.1);
  EXPECT_EQ(json::parse("123456789012345678").as_number(), 123456789012345678.0);
  EXPECT_EQ(json::parse("9007199254740993").as_number(), 9007199254740992.0);  // 2^53 + 1 rounds to even
  EXPECT_EQ(json::parse("1.7976931348623157e308").as_number(), std::numeric_limits<double>::max());
  EXPECT_EQ(json::parse("4.9406564584124654e-324").as_number(), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(json::parse("1e-400").as_number(), 0.0);  // underflow reads as zero, like strtod
}

TEST(Json, StringEscapes) {
  EXPECT_EQ(json::parse(R"("a\"b\\c\/d\b\f\n\r\t")").as_string(), "a\"b\\c/d\b\f\n\r\t");
  EXPECT_EQ(json::parse(R"("\u0041\u00e9\u20AC")").as_string(), "A\xC3\xA9\xE2\x82\xAC");  // A, e-acute, euro
  // U+1F600 as a surrogate pair; its UTF-8 bytes are F0 9F 98 80 (Python: '\U0001F600'.encode()).
  EXPECT_EQ(json::parse(R"("\ud83d\ude00")").as_string(), "\xF0\x9F\x98\x80");
  EXPECT_EQ(json::parse(R"("\uDBFF\uDFFF")").as_string(), "\xF4\x8F\xBF\xBF");  // U+10FFFF, the last one
  const std::string nul = json::parse(R"("x\u0000y")").as_string();
  ASSERT_EQ(nul.size(), 3u);
  EXPECT_EQ(nul[1], '\0');
  // Raw UTF-8 passes through unchanged.
  EXPECT_EQ(json::parse("\"\xE2\x82\xAC \xF0\x9F\x98\x80\"").as_string(), "\xE2\x82\xAC \xF0\x9F\x98\x80");
}

TEST(Json, NestedDocument) {
  const json::Value v = json::parse(R"({
    "__metadata__": {"format": "pamor", "version": 1},
    "w": {"dtype": "F32", "shape": [2, 3], "data_offsets": [0, 24]},
    "empty": {}, "none": [], "flags": [true, false, null]
  })");
  ASSERT_TRUE(v.is_object());
  const auto& members = v.as_object();
  ASSERT_EQ(members.size(), 5u);
  // Insertion order is kept.
  EXPECT_EQ(members[0].first, "__metadata__");
  EXPECT_EQ(members[1].first, "w");
  EXPECT_EQ(members[4].first, "flags");
  EXPECT_EQ(v.at("__metadata__").at("format").as_string(), "pamor");
  const auto& shape = v.at("w").at("shape").as_array();
  ASSERT_EQ(shape.size(), 2u);
  EXPECT_EQ(shape[0].as_number(), 2.0);
  EXPECT_EQ(shape[1].as_number(), 3.0);
  EXPECT_TRUE(v.at("empty").is_object());
  EXPECT_TRUE(v.at("empty").as_object().empty());
  EXPECT_TRUE(v.at("none").as_array().empty());
  EXPECT_EQ(v.at("flags").as_array()[2].type(), Type::Null);
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_EQ(v.at("none").find("x"), nullptr);  // not an object
}

TEST(Json, AccessorsOnTheWrongTypeThrow) {
  const json::Value v = json::parse(R"({"n": 1, "s": "x"})");
  EXPECT_THROW(v.at("n").as_string(), pamor::Error);
  EXPECT_THROW(v.at("s").as_number(), pamor::Error);
  EXPECT_THROW(v.as_array(), pamor::Error);
  EXPECT_THROW(v.at("n").as_bool(), pamor::Error);
  EXPECT_THROW(v.at("n").at("k"), pamor::Error);
  try {
    v.at("mean");
    FAIL() << "no error";
  } catch (const pamor::Error& e) {
    EXPECT_NE(std::string(e.what()).find("\"mean\""), std::string::npos) << e.what();
  }
  try {
    v.at("s").as_number();
    FAIL() << "no error";
  } catch (const pamor::Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected number, got string"), std::string::npos) << e.what();
  }
}

struct Malformed {
  const char* text;
  const char* where;  // "line L, column C" the error must name
  const char* what;   // a phrase the message must contain
};

class JsonMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(JsonMalformed, IsRejectedWithItsPosition) {
  const Malformed& m = GetParam();
  const std::string msg = parse_error(m.text);
  ASSERT_FALSE(msg.empty()) << "accepted: " << m.text;
  EXPECT_EQ(msg.rfind("doc.json: " + std::string(m.where) + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(m.what), std::string::npos) << msg;
}

// Columns count bytes from 1; the position is where the defect starts.
INSTANTIATE_TEST_SUITE_P(Json, JsonMalformed, ::testing::Values(
    Malformed{"", "line 1, column 1", "end of input"},
    Malformed{"   \n  ", "line 2, column 3", "end of input"},
    Malformed{"[1, 2", "line 1, column 6", "expected ',' or ']'"},
    Malformed{"[1 2]", "line 1, column 4", "expected ',' or ']'"},
    Malformed{"[1,]", "line 1, column 4", "expected a value"},
    Malformed{"[,1]", "line 1, column 2", "expected a value"},
    Malformed{"{\"a\":1,}", "line 1, column 8", "expected a key string"},
    Malformed{"{\"a\" 1}", "line 1, column 6", "expected ':'"},
    Malformed{"{a:1}", "line 1, column 2", "expected a key string"},
    Malformed{"{\"a\":1 \"b\":2}", "line 1, column 8", "expected ',' or '}'"},
    Malformed{"{\"a\":1,\n \"a\":2}", "line 2, column 2", "duplicate key \"a\""},
    Malformed{"{\"b\":0,\"a\":1,\"c\":2,\"a\":3}", "line 1, column 20", "duplicate key \"a\""},
    Malformed{"1 2", "line 1, column 3", "after the JSON value"},
    Malformed{"{} x", "line 1, column 4", "after the JSON value"},
    Malformed{"[] ]", "line 1, column 4", "after the JSON value"},
    Malformed{"01", "line 1, column 1", "leading zero"},
    Malformed{"-012", "line 1, column 1", "leading zero"},
    Malformed{"-", "line 1, column 2", "expected a digit"},
    Malformed{"+1", "line 1, column 1", "expected a value"},
    Malformed{".5", "line 1, column 1", "expected a value"},
    Malformed{"1.", "line 1, column 3", "after the decimal point"},
    Malformed{"1.e5", "line 1, column 3", "after the decimal point"},
    Malformed{"1e", "line 1, column 3", "exponent"},
    Malformed{"1e+", "line 1, column 4", "exponent"},
    Malformed{"1e999", "line 1, column 1", "out of range"},
    Malformed{"-1e999", "line 1, column 1", "out of range"},
    Malformed{"NaN", "line 1, column 1", "expected a value"},
    Malformed{"[Infinity]", "line 1, column 2", "expected a value"},
    Malformed{"-Infinity", "line 1, column 2", "expected a digit"},
    Malformed{"tru", "line 1, column 1", "unexpected 't'"},
    Malformed{"nul", "line 1, column 1", "unexpected 'n'"},
    Malformed{"True", "line 1, column 1", "expected a value"},
    Malformed{"\"abc", "line 1, column 1", "unterminated string"},
    Malformed{"\"abc\\", "line 1, column 5", "unterminated string"},
    Malformed{"\"a\tb\"", "line 1, column 3", "control character"},
    Malformed{"\"a\nb\"", "line 1, column 3", "control character"},
    Malformed{"\"\\x41\"", "line 1, column 2", "invalid escape"},
    Malformed{"\"\\'\"", "line 1, column 2", "invalid escape"},
    Malformed{"\"\\u12\" ", "line 1, column 6", "invalid hex digit"},
    Malformed{"\"\\u12", "line 1, column 4", "truncated"},
    Malformed{"\"\\uZZZZ\"", "line 1, column 4", "invalid hex digit"},
    Malformed{"\"\\ud83d\"", "line 1, column 2", "unpaired high surrogate"},
    Malformed{"\"\\ud83dx\"", "line 1, column 2", "unpaired high surrogate"},
    Malformed{"\"\\ud83d\\u0041\"", "line 1, column 2", "unpaired high surrogate"},
    Malformed{"\"\\ude00\"", "line 1, column 2", "unpaired low surrogate"},
    Malformed{"\"\xC3\"", "line 1, column 2", "invalid UTF-8"},          // truncated 2-byte sequence
    Malformed{"\"\xC0\xAF\"", "line 1, column 2", "invalid UTF-8"},      // overlong '/'
    Malformed{"\"\xE0\x80\xAF\"", "line 1, column 2", "invalid UTF-8"},  // overlong, 3 bytes
    Malformed{"\"\xED\xA0\x80\"", "line 1, column 2", "invalid UTF-8"},  // encoded surrogate
    Malformed{"\"\xF4\x90\x80\x80\"", "line 1, column 2", "invalid UTF-8"},  // above U+10FFFF
    Malformed{"\"\xFF\"", "line 1, column 2", "invalid UTF-8"},
    Malformed{"\"\x80\"", "line 1, column 2", "invalid UTF-8"},  // lone continuation byte
    Malformed{"\xEF\xBB\xBF{}", "line 1, column 1", "byte-order mark"},
    Malformed{"[1] // c", "line 1, column 5", "after the JSON value"},
    Malformed{"/* c */ 1", "line 1, column 1", "expected a value"},
    Malformed{"\x01", "line 1, column 1", "byte 0x01"},
    Malformed{"[\"a\",\n\n  @]", "line 3, column 3", "unexpected '@'"}));

TEST(Json, EmbeddedNulByteIsRejected) {
  const std::string text("[1,\0 2]", 7);
  EXPECT_NE(parse_error(text).find("byte 0x00"), std::string::npos) << parse_error(text);
  const std::string in_string("\"a\0b\"", 5);
  EXPECT_NE(parse_error(in_string).find("control character"), std::string::npos);
}

TEST(Json, SourceNameLeadsTheMessage) {
  try {
    json::parse("[", "weights/mvae.safetensors");
    FAIL() << "no error";
  } catch (const pamor::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("weights/mvae.safetensors: line 1, column 2: ", 0), 0u) << e.what();
  }
}

std::string nested_arrays(int depth) { return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']'); }
std::string nested_objects(int depth) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += "{\"k\":";
  s += "0";
  for (int i = 0; i < depth; ++i) s += "}";
  return s;
}

TEST(Json, NestingUpToTheLimitIsAccepted) {
  const json::Value a = json::parse(nested_arrays(json::kMaxDepth));
  const json::Value* v = &a;
  int depth = 0;
  while (v->is_array() && !v->as_array().empty()) { v = &v->as_array()[0]; ++depth; }
  EXPECT_EQ(depth, json::kMaxDepth - 1);  // the innermost array is empty
  const json::Value o = json::parse(nested_objects(json::kMaxDepth));
  v = &o;
  depth = 0;
  while (v->is_object()) { v = &v->at("k"); ++depth; }
  EXPECT_EQ(depth, json::kMaxDepth);
  EXPECT_EQ(v->as_number(), 0.0);
}

TEST(Json, NestingBeyondTheLimitIsAnError) {
  // The 65th '[' sits at column 65.
  EXPECT_NE(parse_error(nested_arrays(json::kMaxDepth + 1)).find("column 65: nesting deeper than 64"), std::string::npos)
      << parse_error(nested_arrays(json::kMaxDepth + 1));
  EXPECT_NE(parse_error(nested_objects(json::kMaxDepth + 1)).find("nesting deeper"), std::string::npos);
  // A hostile header: far too deep for the stack if the limit were missing.
  EXPECT_NE(parse_error(std::string(1000000, '[')).find("nesting deeper"), std::string::npos);
  EXPECT_NE(parse_error(std::string(200000, '{')).find("expected a key string"), std::string::npos);
}

TEST(Json, ManyKeysAreCheckedForDuplicatesQuickly) {
  std::string s = "{";
  for (int i = 0; i < 100000; ++i) s += (i ? ",\"" : "\"") + std::to_string(i) + "\":" + std::to_string(i);
  s += "}";
  const json::Value v = json::parse(s);
  ASSERT_EQ(v.as_object().size(), 100000u);
  EXPECT_EQ(v.at("99999").as_number(), 99999.0);
  s.insert(s.size() - 1, ",\"4242\":0");
  EXPECT_NE(parse_error(s).find("duplicate key \"4242\""), std::string::npos);
}

// Every prefix and every one-byte mutation of a valid document either parses or raises
// pamor::Error: nothing else escapes, and under ASan nothing reads out of bounds.
TEST(Json, ArbitraryBytesNeverEscapeAsAnythingButError) {
  const std::string doc =
      R"({"a": [1, -2.5e-3, true, false, null, "x\u00e9\ud83d\ude00\n"], "b": {"c": {}}, "d": "é"})";
  ASSERT_NO_THROW(json::parse(doc));
  auto try_parse = [](const std::string& text) {
    try {
      json::parse(text);
    } catch (const pamor::Error&) {
    }
  };
  for (std::size_t n = 0; n < doc.size(); ++n) EXPECT_NO_FATAL_FAILURE(try_parse(doc.substr(0, n)));
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  for (std::size_t i = 0; i < doc.size(); ++i) {
    for (int k = 0; k < 8; ++k) {
      std::string m = doc;
      m[i] = char(byte(rng));
      try_parse(m);
    }
  }
  for (int k = 0; k < 2000; ++k) {
    std::string r(std::size_t(1 + k % 40), ' ');
    for (char& c : r) c = "[]{}\",:0123456789.eE+-tfnul\\ \xC3\xA9"[byte(rng) % 32];
    try_parse(r);
  }
  SUCCEED();
}

TEST(JsonWrite, QuoteEscapesWhatMustBeEscaped) {
  EXPECT_EQ(json::quote("plain"), "\"plain\"");
  EXPECT_EQ(json::quote("a\"b\\c"), R"("a\"b\\c")");
  EXPECT_EQ(json::quote("\n\t\r\b\f"), R"("\n\t\r\b\f")");
  EXPECT_EQ(json::quote(std::string("\x01\x1f\0", 3)), R"("\u0001\u001f\u0000")");
  EXPECT_EQ(json::quote("/ \xE2\x82\xAC"), "\"/ \xE2\x82\xAC\"");
  // Every byte string of valid UTF-8 reads back as itself.
  std::string all;
  for (int c = 0; c < 128; ++c) all += char(c);
  all += "\xC3\xA9\xF0\x9F\x98\x80";
  EXPECT_EQ(json::parse(json::quote(all)).as_string(), all);
}

TEST(JsonWrite, NumberIsShortestAndRoundTrips) {
  EXPECT_EQ(json::number(0.0), "0");
  EXPECT_EQ(json::number(-0.0), "-0");
  EXPECT_EQ(json::number(3.0), "3");
  EXPECT_EQ(json::number(0.1), "0.1");
  EXPECT_EQ(json::number(-12.25), "-12.25");
  EXPECT_EQ(json::number(1e300), "1e+300");
  EXPECT_EQ(json::number(1.0 / 3.0), "0.3333333333333333");  // 16 digits suffice here
  EXPECT_EQ(json::number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_THROW(json::number(std::nan("")), pamor::Error);
  EXPECT_THROW(json::number(std::numeric_limits<double>::infinity()), pamor::Error);
  EXPECT_THROW(json::number(-std::numeric_limits<double>::infinity()), pamor::Error);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string text = json::number(x);
    const double back = json::parse(text).as_number();
    EXPECT_EQ(std::memcmp(&back, &x, sizeof x), 0) << text;
  }
  EXPECT_EQ(json::parse(json::number(std::numeric_limits<double>::denorm_min())).as_number(),
            std::numeric_limits<double>::denorm_min());
}

}  // namespace
