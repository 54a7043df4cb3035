// JSON (include/pamor/io/json.hpp): parse; what parses must write back (dump) to text that parses
// to the same document, compact and indented.
#include "fuzz_common.hpp"
#include "pamor/io/json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace json = pamor::json;
  json::Value v;
  try {
    v = json::parse(pamor::fuzz::as_text(data, size), "fuzz.json");
  } catch (const pamor::Error&) {
    return 0;
  }
  const std::string once = json::dump(v);
  std::string twice, indented;
  try {
    twice = json::dump(json::parse(once, "dump"));
    indented = json::dump(json::parse(json::dump(v, 2), "dump indented"));
  } catch (const pamor::Error&) {
    pamor::fuzz::finding("json: dump wrote text that parse refuses");
  }
  if (once != twice || once != indented) pamor::fuzz::finding("json: parse(dump(x)) differs from x");
  return 0;
}
