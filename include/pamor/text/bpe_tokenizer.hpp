// CLIP's byte-level BPE tokenizer (49,408 ids), matching training/pamor_train/tokenizer.py.
//
//   auto tok = pamor::text::BpeTokenizer::from_file(".../assets/text/clip_bpe_merges.txt");
//   pamor::text::TokenizedText t = tok.encode("wave right hand");   // 77 ids
//   // t.ids = [49406, ..., 49407, 0, ...], t.eot_position = where the text encoder reads
//
// The merges come as plain text (tools/make_clip_merges.py unpacks them from CLIP's .gz so the
// core needs no zlib): one version line, then 48,894 lines "left right"; lines after those are
// ignored, as the reference ignores them. from_merges() takes the same text from memory (for an
// embedder that links the file in). Loading checks everything and throws pamor::Error naming the
// source and line: missing file, invalid UTF-8, a line that is not two whitespace-separated
// symbols, fewer than 48,894 merge lines.
//
// Vocabulary, as the reference builds it: ids 0..255 the byte symbols in CLIP's order, 256..511
// the same with "</w>", 512 + r the r-th merge, 49406 <|startoftext|>, 49407 <|endoftext|> (a
// string listed twice keeps its last id, as Python's dict comprehension does).
//
// encode(): clean_text() (text_clean.hpp), pre-tokenise (pre_tokenize.hpp), map each
// pre-token's UTF-8 bytes through the byte table and merge by rank. A pre-token that is exactly
// "<|startoftext|>" or "<|endoftext|>" is that special id (as in the reference). The merging is
// the reference's (repeatedly merge every occurrence of the best-ranked adjacent pair), computed
// for long words without rescanning them each round, so a huge one-word prompt cannot stall.
// encode() throws only for invalid UTF-8 under Utf8Errors::strict and for context == 0 (and
// std::bad_alloc). Loading allocates; encoding allocates too (it runs when a prompt changes). A
// loaded tokenizer is immutable, so encode() may run on several threads at once, unless the
// optional word cache is on.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pamor/text/pre_tokenize.hpp"
#include "pamor/text/text_clean.hpp"
#include "pamor/text/utf8.hpp"
#include "pamor/util/error.hpp"

namespace pamor::text {

/// CLIP's byte -> printable character table, in CLIP's order: `order[i]` is the byte whose
/// symbol has id i; `to_unicode[b]` the character byte b is written as.
struct ClipByteTable {
  std::array<std::uint8_t, 256> order{};
  std::array<char32_t, 256> to_unicode{};
};

inline ClipByteTable clip_byte_table() {
  ClipByteTable t;
  std::array<bool, 256> printable{};
  std::size_t k = 0;
  const auto add_range = [&](int lo, int hi) {
    for (int b = lo; b <= hi; ++b) {
      printable[std::size_t(b)] = true;
      t.order[k++] = static_cast<std::uint8_t>(b);
      t.to_unicode[std::size_t(b)] = char32_t(b);
    }
  };
  add_range('!', '~');
  add_range(0xA1, 0xAC);
  add_range(0xAE, 0xFF);
  char32_t extra = 256;
  for (int b = 0; b < 256; ++b) {
    if (printable[std::size_t(b)]) continue;
    t.order[k++] = static_cast<std::uint8_t>(b);
    t.to_unicode[std::size_t(b)] = extra++;
  }
  return t;
}

/// One prompt as the text encoder takes it.
struct TokenizedText {
  std::vector<std::int32_t> ids;  ///< exactly `context` ids: SOT, tokens, EOT, then 0s
  std::size_t eot_position = 0;   ///< index of the first highest id (= first EOT): where CLIP reads
};

/// How words are merged (both give the reference's result; `reference` is the literal algorithm).
enum class BpeAlgorithm { automatic, reference };

struct BpeTokenizerOptions {
  /// Cache word -> ids (as the reference does). Off by default; when on, encode() is not
  /// safe to call from several threads at once.
  bool cache_words = false;
  std::size_t max_cache_entries = 16384;
  BpeAlgorithm algorithm = BpeAlgorithm::automatic;
};

class BpeTokenizer {
 public:
  static constexpr std::size_t kNumMerges = 48894;  // 49152 - 256 - 2
  static constexpr std::size_t kVocabSize = 512 + kNumMerges + 2;
  static constexpr std::size_t kDefaultContext = 77;
  /// Words of at most this many bytes are merged with the reference's loop (cheapest when short).
  static constexpr std::size_t kShortWord = 24;

  /// Reads the plain merges file at `path`.
  static BpeTokenizer from_file(const std::string& path, BpeTokenizerOptions options = {}) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open the CLIP BPE merges file");
    std::ostringstream buf;
    buf << in.rdbuf();
    if (in.bad()) throw Error(path + ": cannot read the CLIP BPE merges file");
    return from_merges(buf.str(), path, options);
  }

  /// Parses merges text held in memory; `source` names it in errors.
  static BpeTokenizer from_merges(std::string_view contents, const std::string& source,
                                  BpeTokenizerOptions options = {}) {
    BpeTokenizer t;
    t.options_ = options;
    t.load(contents, source);
    return t;
  }

  std::size_t vocab_size() const noexcept { return id_to_string_.size(); }
  std::int32_t sot_id() const noexcept { return sot_; }
  std::int32_t eot_id() const noexcept { return eot_; }
  /// The vocabulary string of `id` (byte-mapped characters, "</w>" ending a word), or "".
  std::string token_string(std::int32_t id) const {
    return id >= 0 && std::size_t(id) < id_to_string_.size() ? id_to_string_[std::size_t(id)] : std::string();
  }

  /// [SOT, ids..., EOT] padded with 0 to `context`; a too-long prompt is cut and still ends in
  /// EOT (the reference's tokenize(); context 1 gives [EOT]).
  TokenizedText encode(std::string_view utf8, std::size_t context = kDefaultContext,
                       Utf8Errors errors = Utf8Errors::strict) const {
    if (context == 0) throw Error("BpeTokenizer::encode: the context must hold at least one token");
    const std::size_t room = context >= 2 ? context - 2 : 0;
    std::vector<std::int32_t> body = token_ids(utf8, errors, room);
    TokenizedText out;
    out.ids.assign(context, 0);
    if (context == 1) {
      out.ids[0] = eot_;
    } else {
      const std::size_t n = std::min(body.size(), room);
      out.ids[0] = sot_;
      std::copy(body.begin(), body.begin() + std::ptrdiff_t(n), out.ids.begin() + 1);
      out.ids[n + 1] = eot_;
    }
    std::size_t best = 0;
    for (std::size_t i = 1; i < out.ids.size(); ++i) {
      if (out.ids[i] > out.ids[best]) best = i;
    }
    out.eot_position = best;
    return out;
  }

  /// The ids of `utf8` without SOT/EOT and without truncation (the reference's encode()).
  std::vector<std::int32_t> encode_ids(std::string_view utf8, Utf8Errors errors = Utf8Errors::strict) const {
    return token_ids(utf8, errors, static_cast<std::size_t>(-1));
  }

  /// BPE of one pre-token given as raw UTF-8 bytes (no clean-up), appended to `out`.
  void bpe_word(std::string_view bytes, std::vector<std::int32_t>& out) const {
    if (bytes.empty()) return;
    if (bytes == "<|startoftext|>") {
      out.push_back(sot_);
      return;
    }
    if (bytes == "<|endoftext|>") {
      out.push_back(eot_);
      return;
    }
    if (options_.cache_words) {
      const auto it = cache_.find(std::string(bytes));
      if (it != cache_.end()) {
        out.insert(out.end(), it->second.begin(), it->second.end());
        return;
      }
    }
    std::vector<std::int32_t> parts(bytes.size());
    for (std::size_t i = 0; i + 1 < bytes.size(); ++i) parts[i] = base_id_[static_cast<std::uint8_t>(bytes[i])];
    parts.back() = base_end_id_[static_cast<std::uint8_t>(bytes.back())];
    if (options_.algorithm == BpeAlgorithm::automatic && parts.size() > kShortWord) merge_by_rounds(parts);
    else merge_reference(parts);
    out.insert(out.end(), parts.begin(), parts.end());
    if (options_.cache_words) {
      if (cache_.size() >= options_.max_cache_entries) cache_.clear();
      cache_.emplace(std::string(bytes), std::move(parts));
    }
  }

 private:
  struct Merge {
    std::int32_t rank;
    std::int32_t merged;
  };

  static std::uint64_t pair_key(std::int32_t a, std::int32_t b) noexcept {
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint64_t(std::uint32_t(b));
  }

  // Pairs live in an open-addressing table (linear probing, at most half full).
  struct PairSlot {
    std::uint64_t key;
    Merge merge;
  };
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t(0);  // ids are < 2^31: no real key

  static std::size_t mix(std::uint64_t k) noexcept {
    k ^= k >> 33;
    k *= 0xFF51AFD7ED558CCDull;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }

  const Merge* find_pair(std::int32_t a, std::int32_t b) const noexcept {
    if (pair_slots_.empty()) return nullptr;
    const std::uint64_t key = pair_key(a, b);
    for (std::size_t i = mix(key) & pair_mask_;; i = (i + 1) & pair_mask_) {
      const PairSlot& slot = pair_slots_[i];
      if (slot.key == key) return &slot.merge;
      if (slot.key == kEmptyKey) return nullptr;
    }
  }

  void insert_pair(std::int32_t a, std::int32_t b, Merge merge) {
    const std::uint64_t key = pair_key(a, b);
    for (std::size_t i = mix(key) & pair_mask_;; i = (i + 1) & pair_mask_) {
      PairSlot& slot = pair_slots_[i];
      if (slot.key == key || slot.key == kEmptyKey) {  // a repeated pair keeps its last rank
        slot = PairSlot{key, merge};
        return;
      }
    }
  }

  std::vector<std::int32_t> token_ids(std::string_view utf8, Utf8Errors errors, std::size_t enough) const {
    const std::u32string cleaned = clean_text(decode_utf8(utf8, errors, "prompt"));
    std::vector<std::int32_t> ids;
    std::string bytes;
    for_each_pre_token(cleaned, [&](std::u32string_view token) {
      if (ids.size() >= enough) return false;
      bytes.clear();
      for (char32_t cp : token) append_utf8(bytes, cp);
      bpe_word(bytes, ids);
      return ids.size() < enough;
    });
    return ids;
  }

  // The reference: while some adjacent pair is a merge, merge every occurrence (left to right) of
  // the best-ranked one.
  void merge_reference(std::vector<std::int32_t>& parts) const {
    std::vector<std::int32_t> next;
    while (parts.size() > 1) {
      const Merge* best = nullptr;
      std::int32_t best_a = 0, best_b = 0;
      for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        const Merge* m = find_pair(parts[i], parts[i + 1]);
        if (m && (!best || m->rank < best->rank)) {
          best = m;
          best_a = parts[i];
          best_b = parts[i + 1];
        }
      }
      if (!best) break;
      next.clear();
      for (std::size_t i = 0; i < parts.size();) {
        if (i + 1 < parts.size() && parts[i] == best_a && parts[i + 1] == best_b) {
          next.push_back(best->merged);
          i += 2;
        } else {
          next.push_back(parts[i++]);
        }
      }
      parts.swap(next);
    }
  }

  // The reference's rounds without rescanning the word: every adjacent pair that is a merge is
  // filed under its rank when it forms; a round takes the lowest rank filed, and visits its
  // positions left to right, skipping any whose pair has changed since. A round never forms a
  // pair of its own rank (the merged symbol is longer than both halves), so the bucket is complete
  // when the round starts; the next lowest filed rank is the reference's next best pair. Cost:
  // O(n log n) per word instead of the reference's O(n) per round.
  void merge_by_rounds(std::vector<std::int32_t>& parts) const {
    const std::size_t n = parts.size();
    if (n < 2) return;
    constexpr std::uint32_t kNone = 0xFFFFFFFFu;
    if (n >= kNone) {
      merge_reference(parts);
      return;
    }
    std::vector<std::uint32_t> prev(n), next(n);
    for (std::size_t i = 0; i < n; ++i) {
      prev[i] = i == 0 ? kNone : std::uint32_t(i - 1);
      next[i] = i + 1 == n ? kNone : std::uint32_t(i + 1);
    }
    std::vector<char> alive(n, 1);
    std::map<std::int32_t, std::vector<std::uint32_t>> filed;  // rank -> left positions
    const auto file = [&](std::uint32_t left) {
      if (left == kNone || next[left] == kNone) return;
      if (const Merge* m = find_pair(parts[left], parts[next[left]])) filed[m->rank].push_back(left);
    };
    for (std::size_t i = 0; i + 1 < n; ++i) file(std::uint32_t(i));
    std::vector<std::uint32_t> round;
    while (!filed.empty()) {
      const auto first = filed.begin();
      const std::int32_t rank = first->first;
      round.swap(first->second);
      filed.erase(first);
      std::sort(round.begin(), round.end());
      round.erase(std::unique(round.begin(), round.end()), round.end());
      for (const std::uint32_t left : round) {
        if (!alive[left]) continue;
        const std::uint32_t right = next[left];
        if (right == kNone) continue;
        const Merge* m = find_pair(parts[left], parts[right]);
        if (!m || m->rank != rank) continue;  // this pair changed since it was filed
        parts[left] = m->merged;
        alive[right] = 0;
        next[left] = next[right];
        if (next[right] != kNone) prev[next[right]] = left;
        file(prev[left]);
        file(left);
      }
      round.clear();
    }
    std::size_t k = 0;
    for (std::uint32_t i = 0; i != kNone; i = next[i]) parts[k++] = parts[i];
    parts.resize(k);
  }

  void load(std::string_view contents, const std::string& source) {
    // The reference decodes the whole file as UTF-8 (strictly) before splitting it.
    if (!is_valid_utf8(contents)) {
      std::size_t pos = 0;
      while (pos < contents.size()) {
        char32_t cp = 0;
        std::size_t bad = 1;
        const std::size_t len = detail::utf8_sequence(contents, pos, cp, bad);
        if (len == 0) break;
        pos += len;
      }
      throw Error(source + ":" + std::to_string(line_of(contents, pos)) + ": invalid UTF-8 in the CLIP BPE merges");
    }
    // Lines as Python's text mode gives them ("\r\n", "\r" and "\n" all end a line), then
    // split("\n"): line 0 is the version, lines 1..48894 the merges, the rest is ignored.
    std::vector<std::pair<std::string_view, std::string_view>> merges;  // views into `contents`
    merges.reserve(kNumMerges);
    std::size_t pos = 0, line = 0;
    while (merges.size() < kNumMerges) {
      if (pos >= contents.size()) {  // no line left, or only the empty piece after a final newline
        throw Error(source + ": ends after line " + std::to_string(line) + "; expected a version line and " +
                    std::to_string(kNumMerges) + " merge lines, found " + std::to_string(merges.size()) + " merges");
      }
      std::size_t end = pos;
      while (end < contents.size() && contents[end] != '\n' && contents[end] != '\r') ++end;
      const std::string_view text = contents.substr(pos, end - pos);
      pos = end + 1;
      if (end + 1 < contents.size() && contents[end] == '\r' && contents[end + 1] == '\n') ++pos;
      ++line;
      if (line == 1) continue;  // version line
      std::string_view fields[2];
      const std::size_t count = split_fields(text, fields);
      if (count != 2) {
        throw Error(source + ":" + std::to_string(line) + ": expected a merge of two symbols separated by " +
                    "whitespace, found " + std::to_string(count) + " field(s)");
      }
      merges.emplace_back(fields[0], fields[1]);
    }
    build(merges);
  }

  static std::size_t line_of(std::string_view contents, std::size_t pos) {
    std::size_t line = 1;
    for (std::size_t i = 0; i < pos && i < contents.size(); ++i) {
      if (contents[i] == '\n') ++line;
      else if (contents[i] == '\r' && !(i + 1 < contents.size() && contents[i + 1] == '\n')) ++line;
    }
    return line;
  }

  // Python's str.split() with no argument, on one valid UTF-8 line: the first two fields go to
  // `fields`; returns how many there are.
  static std::size_t split_fields(std::string_view line, std::string_view (&fields)[2]) noexcept {
    std::size_t count = 0, start = 0, pos = 0;
    bool in_field = false;
    while (pos <= line.size()) {
      bool space = true;  // the end of the line ends a field
      std::size_t len = 1;
      if (pos < line.size()) {
        const auto b = static_cast<std::uint8_t>(line[pos]);
        if (b < 0x80) {
          space = (b >= 0x09 && b <= 0x0D) || (b >= 0x1C && b <= 0x20);
        } else {
          char32_t cp = 0;
          std::size_t bad = 1;
          len = std::max<std::size_t>(1, detail::utf8_sequence(line, pos, cp, bad));
          space = py_is_space(cp);
        }
      }
      if (!space && !in_field) {
        in_field = true;
        start = pos;
      } else if (space && in_field) {
        in_field = false;
        if (count < 2) fields[count] = line.substr(start, pos - start);
        ++count;
      }
      pos += len;
    }
    return count;
  }

  // Strings -> ids while building (open addressing over views of id_to_string_; last id wins).
  class StringIds {
   public:
    explicit StringIds(const std::vector<std::string>& strings) : strings_(strings) {
      std::size_t size = 1;
      while (size < strings.size() * 2) size <<= 1;
      slots_.assign(size, -1);
      mask_ = size - 1;
      for (std::size_t i = 0; i < strings.size(); ++i) {
        std::int32_t& slot = slots_[probe(strings[i])];
        slot = std::int32_t(i);
      }
    }
    std::int32_t find(std::string_view s) const noexcept { return slots_[probe(s)]; }

   private:
    std::size_t probe(std::string_view s) const noexcept {
      std::size_t i = std::hash<std::string_view>{}(s) & mask_;
      while (slots_[i] >= 0 && strings_[std::size_t(slots_[i])] != s) i = (i + 1) & mask_;
      return i;
    }
    const std::vector<std::string>& strings_;
    std::vector<std::int32_t> slots_;
    std::size_t mask_ = 0;
  };

  void build(const std::vector<std::pair<std::string_view, std::string_view>>& merges) {
    const ClipByteTable table = clip_byte_table();
    id_to_string_.clear();
    id_to_string_.reserve(kVocabSize);
    for (std::size_t i = 0; i < 256; ++i) id_to_string_.push_back(encode_utf8(std::u32string(1, table.to_unicode[table.order[i]])));
    for (std::size_t i = 0; i < 256; ++i) id_to_string_.push_back(id_to_string_[i] + "</w>");
    for (const auto& m : merges) {
      std::string joined;
      joined.reserve(m.first.size() + m.second.size());
      joined.append(m.first).append(m.second);
      id_to_string_.push_back(std::move(joined));
    }
    id_to_string_.push_back("<|startoftext|>");
    id_to_string_.push_back("<|endoftext|>");
    const StringIds ids(id_to_string_);
    for (std::size_t i = 0; i < 256; ++i) {
      const std::uint8_t b = table.order[i];
      base_id_[b] = ids.find(id_to_string_[i]);
      base_end_id_[b] = ids.find(id_to_string_[i + 256]);
    }
    sot_ = ids.find("<|startoftext|>");
    eot_ = ids.find("<|endoftext|>");
    std::size_t size = 1;
    while (size < merges.size() * 2 + 2) size <<= 1;
    pair_slots_.assign(size, PairSlot{kEmptyKey, Merge{0, 0}});
    pair_mask_ = size - 1;
    for (std::size_t r = 0; r < merges.size(); ++r) {
      const std::int32_t a = ids.find(merges[r].first), b = ids.find(merges[r].second);
      if (a < 0 || b < 0) continue;  // a symbol no word can hold: the pair never occurs
      insert_pair(a, b, Merge{std::int32_t(r), ids.find(id_to_string_[512 + r])});
    }
    cache_.clear();
  }

  BpeTokenizerOptions options_;
  std::vector<std::string> id_to_string_;
  std::vector<PairSlot> pair_slots_;
  std::size_t pair_mask_ = 0;
  std::array<std::int32_t, 256> base_id_{};
  std::array<std::int32_t, 256> base_end_id_{};
  std::int32_t sot_ = 0, eot_ = 0;
  mutable std::unordered_map<std::string, std::vector<std::int32_t>> cache_;
};

}  // namespace pamor::text
