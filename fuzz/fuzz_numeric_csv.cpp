// Numeric CSV (include/pamor/io/numeric_csv.hpp) in the modes the tools use: any column count with
// a header (feature and label files), and a fixed count without one.
#include <cmath>
#include <sstream>

#include "fuzz_common.hpp"
#include "pamor/io/numeric_csv.hpp"

namespace {

void read(const std::string& text, std::size_t cols, pamor::CsvHeader header) {
  std::istringstream in(text);
  pamor::NumericTable t;
  try {
    t = pamor::read_numeric_csv(in, "fuzz.csv", cols, header);
  } catch (const pamor::Error&) {
    return;
  }
  if (cols != 0 && t.cols != cols) pamor::fuzz::finding("read_numeric_csv: wrong column count accepted");
  if (t.cols != 0 && t.values.size() % t.cols != 0) pamor::fuzz::finding("read_numeric_csv: ragged table");
  if (header == pamor::CsvHeader::kRequired && t.header.size() != t.cols) pamor::fuzz::finding("read_numeric_csv: header width");
  for (double v : t.values)
    if (!std::isfinite(v)) pamor::fuzz::finding("read_numeric_csv: a non-finite value was accepted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(pamor::fuzz::as_text(data, size));
  read(text, 0, pamor::CsvHeader::kRequired);
  read(text, 0, pamor::CsvHeader::kNone);
  read(text, 3, pamor::CsvHeader::kNone);
  return 0;
}
