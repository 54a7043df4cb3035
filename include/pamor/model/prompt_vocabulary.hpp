// Which words of a prompt a text encoder has learned. A compact encoder (the shipped small one:
// text_encoder.hpp, token_map) keeps only the token rows its corpus prompts used, and every other
// token shares one row: words made of such tokens all read alike to the model, so a prompt with
// them is not what it says. Words are the tokenizer's pre-tokens (cleaned, lower-cased, punctuation
// apart), so what is reported is what the encoder saw.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "pamor/text/bpe_tokenizer.hpp"

namespace pamor::model {

/// The words of `prompt` with a token that `known(id)` rejects, each once, in order of first
/// appearance. Throws pamor::Error for invalid UTF-8, as encoding the prompt would.
template <class Known>
std::vector<std::string> unknown_words(const text::BpeTokenizer& tokenizer, std::string_view prompt, Known&& known) {
  std::vector<std::string> out;
  const std::u32string cleaned = text::clean_text(text::decode_utf8(prompt, text::Utf8Errors::strict, "prompt"));
  std::vector<std::int32_t> ids;
  std::string word;
  text::for_each_pre_token(cleaned, [&](std::u32string_view token) {
    word.clear();
    for (char32_t cp : token) text::append_utf8(word, cp);
    ids.clear();
    tokenizer.bpe_word(word, ids);
    const bool unknown = std::any_of(ids.begin(), ids.end(), [&](std::int32_t id) { return !known(id); });
    if (unknown && std::find(out.begin(), out.end(), word) == out.end()) out.push_back(word);
    return true;
  });
  return out;
}

/// "juggle, flaming, torches"
inline std::string join_words(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

}  // namespace pamor::model
