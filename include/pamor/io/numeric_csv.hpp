// Reading and writing numeric CSV tables with errors that name the file and line, and writes that
// never leave a half-written file behind.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "pamor/util/error.hpp"

namespace pamor {

struct NumericTable {
  std::vector<std::string> header;  ///< column names; empty when the file has no header line
  std::vector<double> values;       ///< row-major, rows() x cols
  std::size_t cols = 0;
  std::size_t rows() const { return cols ? values.size() / cols : 0; }
  const double* row(std::size_t r) const { return values.data() + r * cols; }
};

enum class CsvHeader { kNone, kRequired };

namespace detail {

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      out.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  }
  return out;
}

// Strict number parse: the whole field must be a finite decimal number.
inline bool parse_number(std::string_view field, double& out) {
  if (field.empty() || field.size() > 64) return false;
  char buf[65];
  field.copy(buf, field.size());
  buf[field.size()] = '\0';
  for (char c : field)  // strtod also takes "nan", "inf" and hex floats: only plain decimals here
    if (!((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E')) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(buf, &end);
  return end == buf + field.size() && errno != ERANGE && std::isfinite(out);
}

}  // namespace detail

/// Reads a CSV of numbers. `expected_cols` = 0 accepts any (constant) column count. Blank lines
/// are skipped. Errors: "<path>:<line>: <what>".
/// The same from a stream; `path` names it in errors.
inline NumericTable read_numeric_csv(std::istream& in, const std::string& path, std::size_t expected_cols,
                                     CsvHeader header_mode) {
  NumericTable t;
  t.cols = expected_cols;
  std::string line;
  std::size_t line_no = 0;
  bool header_pending = header_mode == CsvHeader::kRequired;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view content = detail::trim(line);
    if (content.empty()) continue;
    const auto fields = detail::split_commas(content);
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    if (header_pending) {
      header_pending = false;
      if (t.cols == 0) t.cols = fields.size();
      if (fields.size() != t.cols)
        throw Error(where + "header has " + std::to_string(fields.size()) + " columns, expected " + std::to_string(t.cols));
      for (auto f : fields) t.header.emplace_back(f);
      continue;
    }
    if (t.cols == 0) t.cols = fields.size();
    if (fields.size() != t.cols)
      throw Error(where + "expected " + std::to_string(t.cols) + " columns, found " + std::to_string(fields.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v;
      if (!detail::parse_number(fields[c], v))
        throw Error(where + "column " + std::to_string(c + 1) + ": '" + std::string(fields[c].substr(0, 32)) +
                    "' is not a finite number");
      t.values.push_back(v);
    }
  }
  if (in.bad()) throw Error(path + ": read error");
  if (header_pending) throw Error(path + ": empty file (expected a header line)");
  return t;
}

inline NumericTable read_numeric_csv(const std::string& path, std::size_t expected_cols, CsvHeader header_mode) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  return read_numeric_csv(in, path, expected_cols, header_mode);
}

/// Writes to a temporary file beside `path` and renames it into place on commit(), so readers
/// never see a partial file and a failed write leaves nothing behind.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path) : path_(std::move(path)), tmp_(path_ + ".partial") {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw Error(path_ + ": cannot open for writing");
  }
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter() {
    if (!committed_) {
      out_.close();
      std::remove(tmp_.c_str());
    }
  }
  std::ostream& stream() { return out_; }
  void commit() {
    out_.flush();
    out_.close();
    if (!out_) throw Error(path_ + ": write failed");
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) throw Error(path_ + ": cannot move the finished file into place");
    committed_ = true;
  }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Shortest text that reads back to the same double.
inline std::string format_number(double v) {
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

/// Writes a numeric table (header optional) atomically.
inline void write_numeric_csv(const std::string& path, const std::vector<std::string>& header,
                              const std::vector<double>& values, std::size_t cols) {
  AtomicFileWriter w(path);
  std::ostream& o = w.stream();
  for (std::size_t c = 0; c < header.size(); ++c) o << (c ? "," : "") << header[c];
  if (!header.empty()) o << '\n';
  for (std::size_t i = 0; i < values.size(); ++i) o << format_number(values[i]) << ((i + 1) % cols ? "," : "\n");
  w.commit();
}

}  // namespace pamor
