// CLIP BPE tokenizer against the Python reference (tests/text/data/token_golden.json, written by
// tests/text/make_token_golden.py from training/pamor_train/tokenizer.py) and CLIP's published ids.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "pamor/io/json.hpp"
#include "pamor/text/bpe_tokenizer.hpp"

namespace {

using pamor::text::BpeAlgorithm;
using pamor::text::BpeTokenizer;
using pamor::text::BpeTokenizerOptions;
using pamor::text::Utf8Errors;

const std::string kMergesPath = std::string(PAMOR_ASSETS_DIR) + "/text/clip_bpe_merges.txt";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const BpeTokenizer& tokenizer() {
  static const BpeTokenizer tok = [] {
    const auto t0 = std::chrono::steady_clock::now();
    BpeTokenizer t = BpeTokenizer::from_file(kMergesPath);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ timing ] loading %s: %.1f ms\n", kMergesPath.c_str(), ms);
    return t;
  }();
  return tok;
}

const pamor::json::Value& golden() {
  static const pamor::json::Value doc = [] {
    const std::string path = std::string(PAMOR_TEXT_TEST_DATA) + "/token_golden.json";
    return pamor::json::parse(read_file(path), path);
  }();
  return doc;
}

std::string from_hex(const std::string& hex) {
  std::string out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out.push_back(static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  return out;
}

std::vector<std::int32_t> ids_of(const pamor::json::Value& v) {
  std::vector<std::int32_t> out;
  for (const auto& x : v.as_array()) out.push_back(static_cast<std::int32_t>(x.as_number()));
  return out;
}

// The expected row padded to `context`, and its argmax (first highest id).
void expect_row(const pamor::text::TokenizedText& got, std::vector<std::int32_t> want, std::size_t context,
                const std::string& what) {
  want.resize(context, 0);
  EXPECT_EQ(got.ids, want) << what;
  std::size_t best = 0;
  for (std::size_t i = 1; i < want.size(); ++i) if (want[i] > want[best]) best = i;
  EXPECT_EQ(got.eot_position, best) << what;
}

TEST(BpeTokenizer, PublishedPhotoOfACat) {
  const auto t = tokenizer().encode("a photo of a cat");
  ASSERT_EQ(t.ids.size(), 77u);
  const std::vector<std::int32_t> clip = {49406, 320, 1125, 539, 320, 2368, 49407};
  EXPECT_EQ(std::vector<std::int32_t>(t.ids.begin(), t.ids.begin() + 7), clip);
  for (std::size_t i = 7; i < 77; ++i) EXPECT_EQ(t.ids[i], 0);
  EXPECT_EQ(t.eot_position, 6u);
  EXPECT_EQ(tokenizer().vocab_size(), 49408u);
  EXPECT_EQ(tokenizer().sot_id(), 49406);
  EXPECT_EQ(tokenizer().eot_id(), 49407);
}

TEST(BpeTokenizer, MatchesPythonReference) {
  const auto& cases = golden().at("cases").as_array();
  ASSERT_GE(cases.size(), 300u);
  for (const auto& c : cases) {
    const std::string text = from_hex(c.at("hex").as_string());
    expect_row(tokenizer().encode(text), ids_of(c.at("ids")), 77, "text hex " + c.at("hex").as_string());
  }
}

TEST(BpeTokenizer, MatchesPythonReferenceAtOtherContexts) {
  for (const auto& c : golden().at("contexts").as_array()) {
    const auto context = static_cast<std::size_t>(c.at("context").as_number());
    const std::string text = from_hex(c.at("hex").as_string());
    expect_row(tokenizer().encode(text, context), ids_of(c.at("ids")), context,
               "context " + std::to_string(context) + " hex " + c.at("hex").as_string());
  }
  EXPECT_THROW(tokenizer().encode("bow", 0), pamor::Error);
}

TEST(BpeTokenizer, InvalidUtf8StrictOrReplacedAsPython) {
  for (const auto& c : golden().at("bytes").as_array()) {
    const std::string bytes = from_hex(c.at("hex").as_string());
    const std::string what = "bytes " + c.at("hex").as_string();
    if (c.at("strict_ok").as_bool()) {
      EXPECT_NO_THROW(tokenizer().encode(bytes)) << what;
    } else {
      try {
        tokenizer().encode(bytes);
        ADD_FAILURE() << what << ": strict decoding accepted invalid UTF-8";
      } catch (const pamor::Error& e) {
        EXPECT_NE(std::string(e.what()).find("prompt: invalid UTF-8 at byte"), std::string::npos) << e.what();
      }
    }
    expect_row(tokenizer().encode(bytes, 77, Utf8Errors::replace), ids_of(c.at("replace_ids")), 77, what);
  }
}

TEST(BpeTokenizer, RandomBytesNeverCrash) {
  std::mt19937 rng(7);
  for (int k = 0; k < 2000; ++k) {
    std::string s(rng() % 64, '\0');
    for (char& ch : s) ch = static_cast<char>(rng() % 256);
    EXPECT_NO_THROW(tokenizer().encode(s, 77, Utf8Errors::replace));
    try {
      tokenizer().encode(s);
    } catch (const pamor::Error&) {
      // strict decoding: the only documented error
    }
  }
}

TEST(BpeTokenizer, RoundsAndReferenceMergingAgree) {
  const BpeTokenizer reference = BpeTokenizer::from_file(kMergesPath, BpeTokenizerOptions{false, 16, BpeAlgorithm::reference});
  for (const auto& c : golden().at("cases").as_array()) {
    const std::string text = from_hex(c.at("hex").as_string());
    EXPECT_EQ(reference.encode_ids(text), tokenizer().encode_ids(text)) << c.at("hex").as_string();
  }
  std::mt19937 rng(11);
  const std::string alphabet = "aabcdeeeefghiijklmnoopqrstuuvwxyz";
  for (int k = 0; k < 300; ++k) {
    std::string word(1 + rng() % 60, 'a');
    for (char& ch : word) ch = alphabet[rng() % alphabet.size()];
    std::vector<std::int32_t> a, b;
    reference.bpe_word(word, a);
    tokenizer().bpe_word(word, b);
    EXPECT_EQ(a, b) << word;
  }
  std::string long_word(3000, 'a');
  for (char& ch : long_word) ch = alphabet[rng() % alphabet.size()];
  EXPECT_EQ(reference.encode_ids(long_word), tokenizer().encode_ids(long_word));
}

std::vector<std::string> real_lines();
std::string join(const std::vector<std::string>& lines, std::size_t count, const std::string& eol = "\n");

// With the merges shuffled, a merge can create a pair that ranks before it: the rounds must still
// follow the reference (which then merges that pair in the next round).
TEST(BpeTokenizer, RoundsFollowTheReferenceForAnyMergeOrder) {
  auto lines = real_lines();
  std::mt19937 rng(5);
  std::shuffle(lines.begin() + 1, lines.end(), rng);
  const std::string shuffled = join(lines, lines.size());
  const BpeTokenizer fast = BpeTokenizer::from_merges(shuffled, "shuffled");
  const BpeTokenizer reference = BpeTokenizer::from_merges(shuffled, "shuffled", BpeTokenizerOptions{false, 16, BpeAlgorithm::reference});
  const std::string alphabet = "aabcdeeeefghiijklmnoopqrstuuvwxyz";
  for (int k = 0; k < 300; ++k) {
    std::string word(1 + rng() % 200, 'a');
    for (char& ch : word) ch = alphabet[rng() % alphabet.size()];
    std::vector<std::int32_t> a, b;
    reference.bpe_word(word, a);
    fast.bpe_word(word, b);
    EXPECT_EQ(a, b) << word;
  }
  for (const auto& c : golden().at("cases").as_array()) {
    const std::string text = from_hex(c.at("hex").as_string());
    EXPECT_EQ(reference.encode_ids(text), fast.encode_ids(text)) << c.at("hex").as_string();
  }
}

TEST(BpeTokenizer, WordCacheGivesTheSameIds) {
  const BpeTokenizer cached = BpeTokenizer::from_file(kMergesPath, BpeTokenizerOptions{true, 64, BpeAlgorithm::automatic});
  for (int round = 0; round < 2; ++round) {
    for (const auto& c : golden().at("cases").as_array()) {
      const std::string text = from_hex(c.at("hex").as_string());
      EXPECT_EQ(cached.encode(text).ids, tokenizer().encode(text).ids);
    }
  }
}

TEST(BpeTokenizer, HugePromptsStayFast) {
  const std::string one_word(1 << 18, 'a');
  std::string mixed;
  std::mt19937 rng(3);
  while (mixed.size() < (1u << 18)) mixed += "wave&amp;hand ΣΑΣ 12 don't 🤖 "[rng() % 20];
  for (const std::string* s : std::initializer_list<const std::string*>{&one_word, &mixed}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto t = tokenizer().encode(*s, 77, Utf8Errors::replace);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ timing ] encode of a %zu-byte prompt: %.1f ms\n", s->size(), ms);
    EXPECT_EQ(t.ids.size(), 77u);
    EXPECT_EQ(t.ids[76], tokenizer().eot_id());
  }
}

TEST(BpeTokenizer, EncodeTimePerPrompt) {
  const auto& cases = golden().at("cases").as_array();
  std::vector<std::string> texts;
  for (const auto& c : cases) texts.push_back(from_hex(c.at("hex").as_string()));
  const std::vector<std::string> short_prompts = {"wave right hand", "bow", "a person walks happily",
                                                  "the robot is sad and slumps"};
  for (const auto* set : std::initializer_list<const std::vector<std::string>*>{&texts, &short_prompts}) {
    const int rounds = set == &texts ? 5 : 500;
    std::size_t sink = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < rounds; ++r)
      for (const std::string& s : *set) sink += tokenizer().encode(s).eot_position;
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ timing ] encode: %.1f us per prompt (%s, %zu prompts x %d)\n",
                us / double(rounds * set->size()), set == &texts ? "golden set" : "short action prompts",
                set->size(), rounds);
    EXPECT_GT(sink, 0u);
  }
}

// --- malformed merges --------------------------------------------------------------------------

std::string error_of(const std::string& contents, const std::string& source = "merges.txt") {
  try {
    BpeTokenizer::from_merges(contents, source);
  } catch (const pamor::Error& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> real_lines() {
  std::vector<std::string> lines;
  std::istringstream in(read_file(kMergesPath));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join(const std::vector<std::string>& lines, std::size_t count, const std::string& eol) {
  std::string out;
  for (std::size_t i = 0; i < count && i < lines.size(); ++i) out += lines[i] + eol;
  return out;
}

TEST(BpeMerges, MissingFile) {
  try {
    BpeTokenizer::from_file("/nonexistent/clip_bpe_merges.txt");
    FAIL() << "loaded a missing file";
  } catch (const pamor::Error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/clip_bpe_merges.txt: cannot open the CLIP BPE merges file");
  }
}

TEST(BpeMerges, TruncatedOrEmpty) {
  const auto lines = real_lines();
  ASSERT_EQ(lines.size(), 48895u);
  EXPECT_EQ(error_of(join(lines, 1001)),
            "merges.txt: ends after line 1001; expected a version line and 48894 merge lines, found 1000 merges");
  EXPECT_NE(error_of("").find("merges.txt: ends after line 0"), std::string::npos);
  EXPECT_NE(error_of(join(lines, 1)).find("found 0 merges"), std::string::npos);
  std::string no_final_newline = join(lines, 48895);
  no_final_newline.pop_back();
  EXPECT_EQ(error_of(no_final_newline), "");
  EXPECT_EQ(error_of(no_final_newline.substr(0, no_final_newline.size() - 3)), "");  // last merge shortened
}

TEST(BpeMerges, BadLines) {
  auto lines = real_lines();
  auto with_line = [&](std::size_t file_line, const std::string& text) {
    auto copy = lines;
    copy[file_line - 1] = text;
    return join(copy, copy.size());
  };
  EXPECT_EQ(error_of(with_line(500, "a b c")),
            "merges.txt:500: expected a merge of two symbols separated by whitespace, found 3 field(s)");
  EXPECT_EQ(error_of(with_line(2, "ab")),
            "merges.txt:2: expected a merge of two symbols separated by whitespace, found 1 field(s)");
  EXPECT_EQ(error_of(with_line(48895, "")),
            "merges.txt:48895: expected a merge of two symbols separated by whitespace, found 0 field(s)");
  EXPECT_EQ(error_of(with_line(777, "a \xff")), "merges.txt:777: invalid UTF-8 in the CLIP BPE merges");
  EXPECT_EQ(error_of(with_line(3, "  i\tn  ")), "");  // Python's split(): any whitespace
}

TEST(BpeMerges, LineEndingsExtraLinesAndMemory) {
  const auto lines = real_lines();
  const BpeTokenizer crlf = BpeTokenizer::from_merges(join(lines, lines.size(), "\r\n") + "extra line\n", "crlf");
  const BpeTokenizer cr = BpeTokenizer::from_merges(join(lines, lines.size(), "\r"), "cr");
  for (const char* s : {"a photo of a cat", "wave right hand", "don't stop café 🤖"}) {
    EXPECT_EQ(crlf.encode(s).ids, tokenizer().encode(s).ids);
    EXPECT_EQ(cr.encode(s).ids, tokenizer().encode(s).ids);
  }
}

}  // namespace
