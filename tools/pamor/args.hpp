// A small, strict argument parser for the pamor commands. Each command declares its options once,
// in a CommandSpec (command_table.hpp): the parser accepts exactly those, and `--help` is printed
// from the same table. Unknown or repeated options and missing values are usage errors, and every
// number goes through one of the typed accessors below (no command parses text itself).
#pragma once

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace pamor::cli {

/// A usage error: printed with the command's usage line, exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One option of a command: its name, the placeholder of its value (empty for a flag) and its help
/// text, which states the default from the constant the command uses.
struct OptionSpec {
  std::string name;   ///< "--threads"
  std::string value;  ///< "N"; empty: a flag, which takes no value
  std::string help;   ///< may span lines ('\n'); printed indented under the option column
  bool is_flag() const { return value.empty(); }
};

/// A command as the parser and `--help` see it.
struct CommandSpec {
  std::string name;     ///< "fk"
  std::string usage;    ///< the synopsis after "usage: "
  std::string summary;  ///< one line, also in `pamor --help`
  std::vector<OptionSpec> options;
  std::string notes;    ///< text after the options (may be empty); lines end in '\n'

  const OptionSpec* find(const std::string& option) const {
    for (const OptionSpec& o : options)
      if (o.name == option) return &o;
    return nullptr;
  }
};

/// `pamor <command> --help`: the usage line, the summary, and every option of the table.
inline std::string help_text(const CommandSpec& c) {
  std::string out = "usage: " + c.usage + "\n\n" + c.summary + "\n\n";
  std::size_t width = 0;
  auto left = [](const OptionSpec& o) { return o.name + (o.is_flag() ? "" : " " + o.value); };
  for (const OptionSpec& o : c.options) width = std::max(width, left(o).size());
  width = std::min<std::size_t>(width, 24);
  const std::string indent(2 + width + 2, ' ');
  for (const OptionSpec& o : c.options) {
    const std::string l = left(o);
    out += "  " + l;
    // A name wider than the column gets its help on the next line.
    if (l.size() > width) out += "\n" + indent;
    else out += std::string(width - l.size() + 2, ' ');
    for (char ch : o.help) {
      out += ch;
      if (ch == '\n') out += indent;
    }
    out += '\n';
  }
  if (!c.notes.empty()) out += "\n" + c.notes;
  return out;
}

/// A number's text for messages and help: "0.4", "20", "1e+09".
inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

/// The values a real-valued option may take.
struct Range {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< lo itself excluded

  static Range any() { return {}; }
  static Range positive(double hi = std::numeric_limits<double>::infinity()) { return {0.0, hi, true}; }
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false}; }

  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  std::string text() const {
    const bool bounded = std::isfinite(hi);
    if (lo_open && lo == 0.0) return bounded ? "positive and at most " + number_text(hi) : "positive";
    if (!bounded) return std::isfinite(lo) ? "at least " + number_text(lo) : "a number";
    return std::string(lo_open ? "in (" : "in [") + number_text(lo) + ", " + number_text(hi) + "]";
  }
};

class Args {
 public:
  /// Parses the arguments after the command name against `spec`'s options.
  Args(int argc, char** argv, const CommandSpec& spec) : spec_(&spec) {
    for (int i = 0; i < argc; ++i) {
      const std::string a = argv[i];
      const OptionSpec* o = spec.find(a);
      if (a == "--help" || a == "-h") {
        help_ = true;
      } else if (o && !o->is_flag()) {
        if (i + 1 >= argc) throw UsageError(a + " needs a value");
        if (values_.count(a)) throw UsageError(a + " given twice");
        values_[a] = argv[++i];
      } else if (o) {
        flags_.insert(a);
      } else if (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9')) {
        throw UsageError("unknown option " + a);
      } else {
        positional_.push_back(a);
      }
    }
  }

  bool help() const { return help_; }
  bool flag(const std::string& name) const { return declared(name, true), flags_.count(name) > 0; }
  bool has(const std::string& name) const { return declared(name, false), values_.count(name) > 0; }
  const std::vector<std::string>& positional() const { return positional_; }

  /// The value of a required option.
  std::string str(const std::string& name) const {
    if (!has(name)) throw UsageError("missing " + name);
    return values_.at(name);
  }
  /// The value, or `fallback` when the option is absent.
  std::string str(const std::string& name, const std::string& fallback) const { return has(name) ? values_.at(name) : fallback; }

  /// A finite number in `range` (required option). Rejects empty text, leading blanks, trailing
  /// characters ("20fps"), "nan" and "inf".
  double get_double(const std::string& name, const Range& range) const {
    const std::string s = str(name);
    char* end = nullptr;
    const double v = blank_start(s) ? NAN : std::strtod(s.c_str(), &end);
    if (s.empty() || blank_start(s) || *end != '\0' || !std::isfinite(v)) throw UsageError(name + " must be a number, got '" + s + "'");
    if (!range.contains(v)) throw UsageError(name + " must be " + range.text() + ", got " + s);
    return v;
  }
  /// The same, or `fallback` when the option is absent.
  double get_double(const std::string& name, double fallback, const Range& range) const {
    return has(name) ? get_double(name, range) : fallback;
  }

  /// A whole number in [lo, hi] (required option): "0.5", "1e3", "3x", " 2" and numbers beyond
  /// the range of long long are refused, not truncated.
  long long get_int(const std::string& name, long long lo, long long hi) const {
    const std::string s = str(name);
    long long v = 0;
    if (!parse_int(s, v)) throw UsageError(name + " must be a whole number, got '" + s + "'");
    if (v < lo || v > hi) throw UsageError(name + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + s);
    return v;
  }
  /// The same, or `fallback` when the option is absent.
  long long get_int(const std::string& name, long long fallback, long long lo, long long hi) const {
    return has(name) ? get_int(name, lo, hi) : fallback;
  }
  /// get_int for counts (threads, primitives, frames).
  std::size_t get_size(const std::string& name, std::size_t fallback, std::size_t lo, std::size_t hi) const {
    return static_cast<std::size_t>(get_int(name, static_cast<long long>(fallback), static_cast<long long>(lo), static_cast<long long>(hi)));
  }

  /// Exactly `count` finite numbers in `range` separated by `sep` ("1,2,3").
  std::vector<double> get_doubles(const std::string& name, char sep, std::size_t count, const Range& range) const {
    const std::string s = str(name);
    std::vector<double> out;
    for (const std::string& part : split(s, sep)) {
      char* e = nullptr;
      const double v = part.empty() || blank_start(part) ? NAN : std::strtod(part.c_str(), &e);
      if (!std::isfinite(v) || *e != '\0') break;
      out.push_back(v);
    }
    if (out.size() != count || split(s, sep).size() != count)
      throw UsageError(name + " needs " + std::to_string(count) + " numbers separated by '" + sep + "', got '" + s + "'");
    for (double v : out)
      if (!range.contains(v)) throw UsageError(name + ": each number must be " + range.text() + ", got '" + s + "'");
    return out;
  }

  /// Exactly `count` whole numbers in [lo, hi] separated by `sep` ("320x400").
  std::vector<long long> get_ints(const std::string& name, char sep, std::size_t count, long long lo, long long hi) const {
    const std::string s = str(name);
    const std::vector<std::string> parts = split(s, sep);
    std::vector<long long> out;
    for (const std::string& part : parts) {
      long long v = 0;
      if (!parse_int(part, v)) break;
      out.push_back(v);
    }
    if (out.size() != count || parts.size() != count)
      throw UsageError(name + " needs " + std::to_string(count) + " whole numbers separated by '" + sep + "', got '" + s + "'");
    for (long long v : out)
      if (v < lo || v > hi)
        throw UsageError(name + ": each number must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + s + "'");
    return out;
  }

 private:
  // Asking for an option the table does not declare is a bug in the command, not a usage error.
  void declared(const std::string& name, bool as_flag) const {
    const OptionSpec* o = spec_->find(name);
    if (!o || o->is_flag() != as_flag)
      throw std::logic_error("pamor " + spec_->name + ": " + name + " is not a declared " + (as_flag ? "flag" : "option"));
  }
  static bool blank_start(const std::string& s) { return !s.empty() && std::isspace(static_cast<unsigned char>(s[0])); }
  static bool parse_int(const std::string& s, long long& v) {
    if (s.empty() || blank_start(s)) return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtoll(s.c_str(), &end, 10);
    return *end == '\0' && errno != ERANGE;
  }
  static std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
      const std::size_t end = s.find(sep, start);
      parts.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
      if (end == std::string::npos) return parts;
      start = end + 1;
    }
  }

  const CommandSpec* spec_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace pamor::cli
