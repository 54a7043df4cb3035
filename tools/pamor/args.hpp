// A small, strict argument parser for the pamor commands: every option is declared, unknown or
// repeated options and missing values are usage errors.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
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

class Args {
 public:
  /// `options` take a value; `flags` do not.
  Args(int argc, char** argv, const std::set<std::string>& options, const std::set<std::string>& flags) {
    for (int i = 0; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--help" || a == "-h") {
        help_ = true;
      } else if (options.count(a)) {
        if (i + 1 >= argc) throw UsageError(a + " needs a value");
        if (values_.count(a)) throw UsageError(a + " given twice");
        values_[a] = argv[++i];
      } else if (flags.count(a)) {
        flags_.insert(a);
      } else if (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9')) {
        throw UsageError("unknown option " + a);
      } else {
        positional_.push_back(a);
      }
    }
  }

  bool help() const { return help_; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  const std::vector<std::string>& positional() const { return positional_; }

  std::string str(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) throw UsageError("missing " + name);
    return it->second;
  }

  /// A finite number; `positive` also requires > 0.
  double number(const std::string& name, bool positive) const {
    const std::string s = str(name);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError(name + " must be a number, got '" + s + "'");
    if (positive && !(v > 0)) throw UsageError(name + " must be positive, got " + s);
    return v;
  }

  /// Exactly `count` finite numbers separated by `sep` ("1,2,3", "320x400").
  std::vector<double> numbers(const std::string& name, char sep, std::size_t count) const {
    const std::string s = str(name);
    std::vector<double> out;
    std::size_t start = 0, seps = 0;
    for (char c : s) seps += c == sep;
    while (true) {
      const std::size_t end = s.find(sep, start);
      const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
      char* e = nullptr;
      const double v = std::strtod(part.c_str(), &e);
      if (part.empty() || *e != '\0' || !std::isfinite(v)) break;
      out.push_back(v);
      if (end == std::string::npos) break;
      start = end + 1;
    }
    if (out.size() != count || seps != count - 1)
      throw UsageError(name + " needs " + std::to_string(count) + " numbers separated by '" + sep + "', got '" + s + "'");
    return out;
  }

  /// A whole number in [lo, hi], or `fallback` when the option is absent.
  long long integer(const std::string& name, long long fallback, long long lo, long long hi) const {
    if (!has(name)) return fallback;
    const std::string s = str(name);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE) throw UsageError(name + " must be a whole number, got '" + s + "'");
    if (v < lo || v > hi) throw UsageError(name + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + s);
    return v;
  }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace pamor::cli
