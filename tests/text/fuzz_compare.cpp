// Reads "<utf-8 hex> <id,id,...>" lines (the Python reference's tokenize() rows, written by
// tests/text/fuzz_reference.py) on stdin and checks that the C++ tokenizer gives the same rows.
// Usage: text_fuzz_compare <clip_bpe_merges.txt> < cases.txt   (exit 1 on any mismatch)
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "pamor/text/bpe_tokenizer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: text_fuzz_compare <clip_bpe_merges.txt> < cases\n";
    return 2;
  }
  try {
    const auto tok = pamor::text::BpeTokenizer::from_file(argv[1]);
    std::size_t compared = 0, mismatches = 0;
    for (std::string line; std::getline(std::cin, line);) {
      const std::size_t space = line.find(' ');
      if (space == std::string::npos) continue;
      const std::string hex = line.substr(0, space), want = line.substr(space + 1);
      std::string text;
      for (std::size_t i = 0; i + 1 < hex.size(); i += 2) text.push_back(static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16)));
      const auto row = tok.encode(text, want.empty() ? 77 : std::size_t(1) + std::size_t(std::count(want.begin(), want.end(), ',')));
      std::string got;
      for (std::size_t i = 0; i < row.ids.size(); ++i) got += (i ? "," : "") + std::to_string(row.ids[i]);
      ++compared;
      if (got != want && ++mismatches <= 10) std::cout << "MISMATCH " << hex << "\n  want " << want << "\n  got  " << got << "\n";
    }
    std::cout << compared << " prompts compared with the Python reference, " << mismatches << " mismatches\n";
    return compared > 0 && mismatches == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
