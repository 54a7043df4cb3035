"""CLIP BPE tokenizer against ids worked out from the merges file and CLIP's published ids."""
import gzip
import unittest

from pamor_train.tokenizer import CLIP_PATTERN, DEFAULT_VOCAB, ClipTokenizer, clean_text, pre_tokenize, scan_pre_tokens

try:
    import regex
except ImportError:
    regex = None


def merge_id(symbol: str) -> int:
    """Id of a merged symbol, read straight from the file: 512 byte symbols come first,
    then merge number i (line i + 1 of the file, after the version line) is id 512 + i."""
    with gzip.open(DEFAULT_VOCAB, "rt", encoding="utf-8") as f:
        lines = f.read().split("\n")[1:48895]
    for i, line in enumerate(lines):
        if line.replace(" ", "") == symbol:
            return 512 + i
    raise KeyError(symbol)


class TokenizerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tok = ClipTokenizer()

    def test_published_clip_ids(self):
        # CLIP's own tokenizer gives these for "a photo of a cat".
        self.assertEqual(self.tok.tokenize("a photo of a cat", 77)[0, :8].tolist(),
                         [49406, 320, 1125, 539, 320, 2368, 49407, 0])

    def test_ids_from_the_merges_file(self):
        # Byte symbols: '!'..'~' are the first 94, so 'a' (0x61) is symbol 0x61 - 0x21 = 64, and
        # 'a</w>' is 256 + 64 = 320. Whole words are single merges in the file.
        self.assertEqual(self.tok.encoder["a</w>"], 320)
        self.assertEqual(self.tok.encode("a"), [320])
        for word in ("photo", "of", "cat", "wave", "right", "hand"):
            self.assertEqual(self.tok.encode(word), [merge_id(word + "</w>")], word)
        self.assertEqual(self.tok.sot, 49406)
        self.assertEqual(self.tok.eot, 49407)
        self.assertEqual(self.tok.vocab_size, 49408)

    def test_clean_up_and_splitting(self):
        # Lower-cased, HTML entities resolved, whitespace collapsed.
        self.assertEqual(self.tok.encode("  Wave   RIGHT\thand "), self.tok.encode("wave right hand"))
        self.assertEqual(self.tok.encode("&amp;"), self.tok.encode("&"))
        # Contractions split off, digits one by one, punctuation runs kept together.
        self.assertEqual(pre_tokenize("don't stop!! 42"), ["don", "'t", "stop", "!!", "4", "2"])
        self.assertEqual(pre_tokenize("it's"), ["it", "'s"])
        self.assertEqual(scan_pre_tokens("café x²"), ["café", "x", "²"])  # letters by Unicode category
        self.assertEqual(self.tok.decode(self.tok.encode("walk forward, then turn!")), "walk forward , then turn !")
        # Non-ASCII goes through bytes and comes back.
        self.assertEqual(self.tok.decode(self.tok.encode("naïve café")), "naïve café")

    def test_padding_and_truncation(self):
        ids = self.tok.tokenize(["wave", "walk " * 100], context=16)
        self.assertEqual(ids.shape, (2, 16))
        self.assertEqual(ids[0, :3].tolist(), [49406, merge_id("wave</w>"), 49407])
        self.assertTrue((ids[0, 3:] == 0).all())
        self.assertEqual(ids[1, -1], 49407)  # cut text still ends in EOT, which is the highest id
        self.assertEqual(int(ids[1].argmax()), 15)

    def test_fallback_scanner_matches_clip_regex(self):
        samples = ["a photo of a cat", "don't stop!! 42", "it's", "café x² ⅷ", "<|startoftext|>hi<|endoftext|>",
                   "!<|endoftext|>", "'sam 'lls ''", "wave_right-hand...now", "日本語 テキスト", "mix3d  up\u00a0space",
                   "emoji 🙂👍 ok", "tab\tnew\nline", "x'y'z", "ÄÖÜ straße", "100%-sure?!"]
        for s in samples:
            t = clean_text(s)
            self.assertEqual(scan_pre_tokens(t), pre_tokenize(t), s)
            if regex is not None:
                self.assertEqual(scan_pre_tokens(t), regex.findall(CLIP_PATTERN, t, regex.IGNORECASE), s)

    def test_missing_vocab_names_the_file(self):
        with self.assertRaisesRegex(FileNotFoundError, "no-such-vocab.txt.gz"):
            ClipTokenizer("/nonexistent/no-such-vocab.txt.gz")


if __name__ == "__main__":
    unittest.main()
