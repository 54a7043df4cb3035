// A strict, small JSON (RFC 8259) reader into a DOM, and the two helpers that writers need.
//
// Built for untrusted input (safetensors headers, stats files): every byte is bounds-checked,
// nesting is limited to kMaxDepth so recursion cannot exhaust the stack, and any defect gives a
// pamor::Error "<source>: line L, column C: <what>" (lines and columns count from 1, columns in
// bytes). Strict means: no comments, no trailing commas, no leading zeros, no NaN/Infinity, no
// control characters or invalid UTF-8 inside strings, no unpaired surrogates, no byte-order mark,
// no duplicate keys in an object, nothing but whitespace after the top-level value.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pamor/util/error.hpp"

namespace pamor::json {

/// Deepest nesting of arrays and objects that parse() accepts.
inline constexpr int kMaxDepth = 64;

/// One JSON value. Objects keep their members in document order.
class Value {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };
  using Array = std::vector<Value>;
  using Member = std::pair<std::string, Value>;
  using Object = std::vector<Member>;

  Value() = default;  ///< null
  static Value from_bool(bool b) { Value v; v.type_ = Type::Bool; v.bool_ = b; return v; }
  static Value from_number(double x) { Value v; v.type_ = Type::Number; v.number_ = x; return v; }
  static Value from_string(std::string s) { Value v; v.type_ = Type::String; v.string_ = std::move(s); return v; }
  static Value from_array(Array a) { Value v; v.type_ = Type::Array; v.array_ = std::move(a); return v; }
  /// Members are taken as given; parse() is what rejects duplicate keys.
  static Value from_object(Object o) { Value v; v.type_ = Type::Object; v.object_ = std::move(o); return v; }

  Type type() const noexcept { return type_; }
  bool is_null() const noexcept { return type_ == Type::Null; }
  bool is_bool() const noexcept { return type_ == Type::Bool; }
  bool is_number() const noexcept { return type_ == Type::Number; }
  bool is_string() const noexcept { return type_ == Type::String; }
  bool is_array() const noexcept { return type_ == Type::Array; }
  bool is_object() const noexcept { return type_ == Type::Object; }

  // The as_X() accessors throw pamor::Error when the value holds another type.
  bool as_bool() const { expect(Type::Bool); return bool_; }
  double as_number() const { expect(Type::Number); return number_; }
  const std::string& as_string() const { expect(Type::String); return string_; }
  const Array& as_array() const { expect(Type::Array); return array_; }
  const Object& as_object() const { expect(Type::Object); return object_; }

  /// The member named `key`, or nullptr if absent or if this is not an object.
  const Value* find(std::string_view key) const noexcept {
    if (type_ != Type::Object) return nullptr;
    for (const Member& m : object_)
      if (m.first == key) return &m.second;
    return nullptr;
  }

  /// The member named `key`; throws pamor::Error naming the key if absent or not an object.
  const Value& at(std::string_view key) const {
    expect(Type::Object);
    if (const Value* v = find(key)) return *v;
    throw Error("json: missing key \"" + std::string(key) + "\"");
  }

  /// Lower-case name of a type, for messages ("number", "object", ...).
  static const char* type_name(Type t) noexcept {
    switch (t) {
      case Type::Null: return "null";
      case Type::Bool: return "boolean";
      case Type::Number: return "number";
      case Type::String: return "string";
      case Type::Array: return "array";
      case Type::Object: return "object";
    }
    return "?";
  }

 private:
  void expect(Type want) const {
    if (type_ != want)
      throw Error(std::string("json: expected ") + type_name(want) + ", got " + type_name(type_));
  }

  Type type_ = Type::Null;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  Array array_;
  Object object_;
};

namespace detail {

/// Recursive-descent parser over a string_view; `pos_` never passes `text_.size()`.
class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  Value parse_document() {
    if (text_.size() >= 3 && text_.substr(0, 3) == "\xEF\xBB\xBF") fail(0, "byte-order mark is not allowed");
    skip_whitespace();
    Value v = parse_value(0);
    skip_whitespace();
    if (pos_ != text_.size()) fail(pos_, "unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < at && i < text_.size(); ++i) {
      if (text_[i] == '\n') { ++line; column = 1; } else { ++column; }
    }
    throw Error(source_ + ": line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what);
  }

  bool at_end() const noexcept { return pos_ >= text_.size(); }
  char peek() const noexcept { return at_end() ? '\0' : text_[pos_]; }

  void skip_whitespace() noexcept {
    while (!at_end()) {
      const char c = text_[pos_];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
      ++pos_;
    }
  }

  /// Describes the byte at `pos_` for an error message.
  std::string describe_here() const {
    if (at_end()) return "end of input";
    const unsigned char c = static_cast<unsigned char>(text_[pos_]);
    if (c >= 0x20 && c < 0x7F) return std::string("'") + char(c) + "'";
    static const char* hex = "0123456789abcdef";
    return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
  }

  void expect_literal(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) fail(pos_, "unexpected " + describe_here());
    pos_ += word.size();
  }

  Value parse_value(int depth) {
    if (at_end()) fail(pos_, "unexpected end of input, expected a value");
    switch (text_[pos_]) {
      case '{': return parse_object(depth + 1);
      case '[': return parse_array(depth + 1);
      case '"': return Value::from_string(parse_string());
      case 't': expect_literal("true"); return Value::from_bool(true);
      case 'f': expect_literal("false"); return Value::from_bool(false);
      case 'n': expect_literal("null"); return Value();
      default: break;
    }
    const char c = text_[pos_];
    if (c == '-' || (c >= '0' && c <= '9')) return Value::from_number(parse_number());
    fail(pos_, "unexpected " + describe_here() + ", expected a value");
  }

  void check_depth(int depth) const {
    if (depth > kMaxDepth) fail(pos_, "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
  }

  Value parse_array(int depth) {
    check_depth(depth);
    ++pos_;  // '['
    Value::Array items;
    skip_whitespace();
    if (peek() == ']') { ++pos_; return Value::from_array(std::move(items)); }
    for (;;) {
      skip_whitespace();
      items.push_back(parse_value(depth));
      skip_whitespace();
      if (peek() == ',') { ++pos_; continue; }
      if (peek() == ']') { ++pos_; break; }
      fail(pos_, "unexpected " + describe_here() + " in array, expected ',' or ']'");
    }
    return Value::from_array(std::move(items));
  }

  Value parse_object(int depth) {
    check_depth(depth);
    ++pos_;  // '{'
    Value::Object members;
    std::vector<std::size_t> key_offsets;  // where each key starts, for the duplicate message
    skip_whitespace();
    if (peek() == '}') { ++pos_; return Value::from_object(std::move(members)); }
    for (;;) {
      skip_whitespace();
      if (peek() != '"') fail(pos_, "unexpected " + describe_here() + " in object, expected a key string");
      key_offsets.push_back(pos_);
      std::string key = parse_string();
      skip_whitespace();
      if (peek() != ':') fail(pos_, "unexpected " + describe_here() + " after object key, expected ':'");
      ++pos_;
      skip_whitespace();
      Value v = parse_value(depth);
      members.emplace_back(std::move(key), std::move(v));
      skip_whitespace();
      if (peek() == ',') { ++pos_; continue; }
      if (peek() == '}') { ++pos_; break; }
      fail(pos_, "unexpected " + describe_here() + " in object, expected ',' or '}'");
    }
    reject_duplicate_keys(members, key_offsets);
    return Value::from_object(std::move(members));
  }

  // Sorting indices keeps this O(n log n): a hostile header may hold very many keys.
  void reject_duplicate_keys(const Value::Object& members, const std::vector<std::size_t>& key_offsets) const {
    if (members.size() < 2) return;
    std::vector<std::size_t> order(members.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return members[a].first < members[b].first; });
    for (std::size_t i = 1; i < order.size(); ++i) {
      if (members[order[i - 1]].first == members[order[i]].first)
        fail(key_offsets[order[i]], "duplicate key " + quote_for_message(members[order[i]].first));
    }
  }

  static std::string quote_for_message(const std::string& key) {
    std::string out = "\"";
    for (char c : key) out += (static_cast<unsigned char>(c) < 0x20) ? '?' : c;
    return out + "\"";
  }

  static int hex_digit(char c) noexcept {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  /// Reads the 4 hex digits after "\u" at `pos_`.
  std::uint32_t parse_hex4() {
    if (text_.size() - pos_ < 4) fail(pos_, "truncated \\u escape");
    std::uint32_t u = 0;
    for (int i = 0; i < 4; ++i) {
      const int d = hex_digit(text_[pos_ + std::size_t(i)]);
      if (d < 0) fail(pos_ + std::size_t(i), "invalid hex digit in \\u escape");
      u = (u << 4) | std::uint32_t(d);
    }
    pos_ += 4;
    return u;
  }

  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }

  /// Length of the well-formed UTF-8 sequence at `pos_` (Unicode table 3-7), or 0 if ill-formed.
  std::size_t utf8_length_here() const noexcept {
    const std::size_t left = text_.size() - pos_;
    auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text_[pos_ + i]); };
    const unsigned char b0 = byte(0);
    auto cont = [&](std::size_t i, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
      return i < left && byte(i) >= lo && byte(i) <= hi;
    };
    if (b0 >= 0xC2 && b0 <= 0xDF) return cont(1) ? 1 + 1 : 0;
    if (b0 == 0xE0) return cont(1, 0xA0) && cont(2) ? 3 : 0;
    if ((b0 >= 0xE1 && b0 <= 0xEC) || b0 == 0xEE || b0 == 0xEF) return cont(1) && cont(2) ? 3 : 0;
    if (b0 == 0xED) return cont(1, 0x80, 0x9F) && cont(2) ? 3 : 0;  // no encoded surrogates
    if (b0 == 0xF0) return cont(1, 0x90) && cont(2) && cont(3) ? 4 : 0;
    if (b0 >= 0xF1 && b0 <= 0xF3) return cont(1) && cont(2) && cont(3) ? 4 : 0;
    if (b0 == 0xF4) return cont(1, 0x80, 0x8F) && cont(2) && cont(3) ? 4 : 0;
    return 0;
  }

  std::string parse_string() {
    const std::size_t start = pos_;
    ++pos_;  // opening quote
    std::string out;
    for (;;) {
      if (at_end()) fail(start, "unterminated string");
      const unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == '"') { ++pos_; return out; }
      if (c < 0x20) fail(pos_, "control character in string (escape it)");
      if (c == '\\') {
        parse_escape(out);
      } else if (c < 0x80) {
        out += char(c);
        ++pos_;
      } else {
        const std::size_t n = utf8_length_here();
        if (n == 0) fail(pos_, "invalid UTF-8 in string");
        out.append(text_.data() + pos_, n);
        pos_ += n;
      }
    }
  }

  void parse_escape(std::string& out) {
    const std::size_t escape_at = pos_;
    ++pos_;  // backslash
    if (at_end()) fail(escape_at, "unterminated string");
    const char e = text_[pos_++];
    switch (e) {
      case '"': out += '"'; return;
      case '\\': out += '\\'; return;
      case '/': out += '/'; return;
      case 'b': out += '\b'; return;
      case 'f': out += '\f'; return;
      case 'n': out += '\n'; return;
      case 'r': out += '\r'; return;
      case 't': out += '\t'; return;
      case 'u': break;
      default: fail(escape_at, "invalid escape in string");
    }
    std::uint32_t cp = parse_hex4();
    if (cp >= 0xDC00 && cp <= 0xDFFF) fail(escape_at, "unpaired low surrogate in \\u escape");
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      if (text_.substr(pos_, 2) != "\\u") fail(escape_at, "unpaired high surrogate in \\u escape");
      pos_ += 2;
      const std::uint32_t low = parse_hex4();
      if (low < 0xDC00 || low > 0xDFFF) fail(escape_at, "unpaired high surrogate in \\u escape");
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(out, cp);
  }

  static bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

  double parse_number() {
    const std::size_t start = pos_;
    if (peek() == '-') ++pos_;
    if (peek() == '0') {
      ++pos_;
      if (is_digit(peek())) fail(start, "leading zero in number");
    } else if (is_digit(peek())) {
      while (is_digit(peek())) ++pos_;
    } else {
      fail(pos_, "expected a digit in number");
    }
    if (peek() == '.') {
      ++pos_;
      if (!is_digit(peek())) fail(pos_, "expected a digit after the decimal point");
      while (is_digit(peek())) ++pos_;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (!is_digit(peek())) fail(pos_, "expected a digit in the exponent");
      while (is_digit(peek())) ++pos_;
    }
    // The grammar is checked above; conversion uses the classic locale so a user's locale with a
    // decimal comma cannot change the result (std::from_chars for double needs gcc 11).
    std::istringstream in{std::string(text_.substr(start, pos_ - start))};
    in.imbue(std::locale::classic());
    double x = 0.0;
    in >> x;
    if (in.fail() || !std::isfinite(x)) fail(start, "number out of range");
    return x;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace detail

/// Parses one JSON document; `source` (a file name) prefixes every error message.
inline Value parse(std::string_view text, const std::string& source = "<json>") {
  return detail::Parser(text, source).parse_document();
}

/// `s` as a JSON string literal: quotes, backslashes and control characters escaped; other bytes
/// (UTF-8) are copied as they are.
inline std::string quote(std::string_view s) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 15];
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

/// The shortest decimal text that reads back as exactly `x` ("0.1", "3", "1e+300", "-0").
/// Throws pamor::Error for NaN and infinities, which JSON cannot hold.
inline std::string number(double x) {
  if (!std::isfinite(x)) throw Error("json: cannot write a non-finite number");
  std::string text;
  for (int precision = 1; precision <= std::numeric_limits<double>::max_digits10; ++precision) {
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(precision);
    out << x;
    text = out.str();
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double back = 0.0;
    in >> back;
    if (!in.fail() && back == x) break;
  }
  return text;
}

/// Serialises a value; `indent` > 0 pretty-prints with that many spaces per level. Object keys keep
/// their order, so parse then dump reproduces a document's structure.
inline std::string dump(const Value& v, int indent = 0, int level = 0) {
  const std::string nl = indent > 0 ? "\n" + std::string(std::size_t(indent * (level + 1)), ' ') : "";
  const std::string close = indent > 0 ? "\n" + std::string(std::size_t(indent * level), ' ') : "";
  switch (v.type()) {
    case Value::Type::Null: return "null";
    case Value::Type::Bool: return v.as_bool() ? "true" : "false";
    case Value::Type::Number: return number(v.as_number());
    case Value::Type::String: return quote(v.as_string());
    case Value::Type::Array: {
      if (v.as_array().empty()) return "[]";
      std::string out = "[";
      for (std::size_t i = 0; i < v.as_array().size(); ++i) out += (i ? "," : "") + nl + dump(v.as_array()[i], indent, level + 1);
      return out + close + "]";
    }
    case Value::Type::Object: {
      if (v.as_object().empty()) return "{}";
      std::string out = "{";
      const char* sep = indent > 0 ? ": " : ":";
      for (std::size_t i = 0; i < v.as_object().size(); ++i)
        out += (i ? "," : "") + nl + quote(v.as_object()[i].first) + sep + dump(v.as_object()[i].second, indent, level + 1);
      return out + close + "}";
    }
  }
  return "null";
}

}  // namespace pamor::json
