// CLIP's tokenizer (include/pamor/text/bpe_tokenizer.hpp) with the vendored merges
// (assets/text/clip_bpe_merges.txt, loaded once): any bytes as a prompt, strict and lenient UTF-8,
// the fast merge and the reference's literal loop, which must give the same ids.
//
// An input whose first line holds "#version" (as the merges file's does) is instead a merges file
// for from_merges (the loader's checks: UTF-8, line splitting, field counts, the count of merge
// lines; a fuzzed file never holds the 48,894 lines a vocabulary needs, so none is built).
#include "fuzz_common.hpp"
#include "pamor/text/bpe_tokenizer.hpp"

#ifndef PAMOR_CLIP_MERGES
#error "PAMOR_CLIP_MERGES must name the vendored merges file"
#endif

namespace {

struct Tokenizers {
  pamor::text::BpeTokenizer fast, reference;
};

const Tokenizers& tokenizers() {
  static const Tokenizers t = [] {
    pamor::text::BpeTokenizerOptions ref;
    ref.algorithm = pamor::text::BpeAlgorithm::reference;
    return Tokenizers{pamor::text::BpeTokenizer::from_file(PAMOR_CLIP_MERGES),
                      pamor::text::BpeTokenizer::from_file(PAMOR_CLIP_MERGES, ref)};
  }();
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)tokenizers();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor::text;
  const std::string_view text = pamor::fuzz::as_text(data, size);
  if (text.substr(0, text.find_first_of("\r\n")).find("#version") != std::string_view::npos) {
    try {
      (void)BpeTokenizer::from_merges(text, "fuzz merges");
    } catch (const pamor::Error&) {
    }
    return 0;
  }
  const Tokenizers& t = tokenizers();
  for (Utf8Errors mode : {Utf8Errors::strict, Utf8Errors::replace}) {
    std::vector<std::int32_t> a, b;
    try {
      a = t.fast.encode_ids(text, mode);
    } catch (const pamor::Error&) {
      if (mode != Utf8Errors::strict) pamor::fuzz::finding("tokenizer: lenient encoding threw");
      continue;
    }
    // The reference's loop is quadratic in a word's length: compared on shorter inputs only.
    if (size <= 1024) {
      b = t.reference.encode_ids(text, mode);
      if (a != b) pamor::fuzz::finding("tokenizer: the fast and the reference merge give different ids");
    }
    for (std::int32_t id : a)
      if (id < 0 || std::size_t(id) >= t.fast.vocab_size()) pamor::fuzz::finding("tokenizer: id outside the vocabulary");
    const TokenizedText tt = t.fast.encode(text, 77, mode);
    if (tt.ids.size() != 77 || tt.ids[tt.eot_position] != t.fast.eot_id()) pamor::fuzz::finding("tokenizer: bad context");
  }
  return 0;
}
