"""CLIP's byte-level BPE tokenizer, read from the vendored vocabulary in assets/text/.

Text clean-up follows CLIP minus ftfy (not available): html.unescape twice, collapse whitespace,
strip, lower-case. Pre-tokenisation follows CLIP's pattern
  <|startoftext|> | <|endoftext|> | 's|'t|'re|'ve|'m|'ll|'d | \\p{L}+ | \\p{N} | [^\\s\\p{L}\\p{N}]+
implemented as a small scanner over Unicode categories (Python's `re` has no \\p{L}).
"""
from __future__ import annotations

import gzip
import html
import os
import re
import unicodedata
from functools import lru_cache
from typing import Dict, List, Sequence, Tuple

import numpy as np

DEFAULT_VOCAB = os.path.normpath(
    os.path.join(os.path.dirname(__file__), "..", "..", "assets", "text", "bpe_simple_vocab_16e6.txt.gz")
)
SOT = "<|startoftext|>"
EOT = "<|endoftext|>"
NUM_MERGES = 49152 - 256 - 2  # CLIP uses the first 48,894 merges of the file
CONTRACTIONS = ("'s", "'t", "'re", "'ve", "'m", "'ll", "'d")  # in CLIP's alternation order


def bytes_to_unicode() -> Dict[int, str]:
    """GPT-2 / CLIP byte -> printable character table (printable bytes map to themselves)."""
    printable = (
        list(range(ord("!"), ord("~") + 1))
        + list(range(ord("\u00a1"), ord("\u00ac") + 1))
        + list(range(ord("\u00ae"), ord("\u00ff") + 1))
    )
    table = {b: chr(b) for b in printable}
    extra = 0
    for b in range(256):
        if b not in table:
            table[b] = chr(256 + extra)
            extra += 1
    # Keep CLIP's order: printable bytes first, then the remapped ones in byte order.
    ordered = printable + [b for b in range(256) if b not in printable]
    return {b: table[b] for b in ordered}


def clean_text(text: str) -> str:
    text = html.unescape(html.unescape(text)).strip()
    return re.sub(r"\s+", " ", text).strip().lower()


def _is_letter(ch: str) -> bool:
    return unicodedata.category(ch).startswith("L")


def _is_number(ch: str) -> bool:
    return unicodedata.category(ch).startswith("N")


CLIP_PATTERN = r"""<\|startoftext\|>|<\|endoftext\|>|'s|'t|'re|'ve|'m|'ll|'d|[\p{L}]+|[\p{N}]|[^\s\p{L}\p{N}]+"""

try:  # the `regex` module has \p{..}; the scanner below is the fallback and is tested against it
    import regex as _regex

    _CLIP_RE = _regex.compile(CLIP_PATTERN, _regex.IGNORECASE)
except ImportError:  # pragma: no cover - depends on the machine
    _CLIP_RE = None


def pre_tokenize(text: str) -> List[str]:
    """Splits cleaned text into CLIP's pre-tokens (what its regex.findall returns)."""
    if _CLIP_RE is not None:
        return _CLIP_RE.findall(text)
    return scan_pre_tokens(text)


def scan_pre_tokens(text: str) -> List[str]:
    """CLIP's pre-tokenisation without the `regex` module: the same alternation, tried in order."""
    out: List[str] = []
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        special = next((s for s in (SOT, EOT) if text.startswith(s, i)), None)
        if special:
            out.append(special)
            i += len(special)
            continue
        contraction = next((c for c in CONTRACTIONS if text.startswith(c, i)), None)
        if contraction:
            out.append(contraction)
            i += len(contraction)
            continue
        if _is_letter(ch):
            j = i + 1
            while j < n and _is_letter(text[j]):
                j += 1
        elif _is_number(ch):
            j = i + 1  # \p{N} matches one character
        elif ch.isspace():
            i += 1
            continue
        else:
            j = i + 1
            while j < n and not (text[j].isspace() or _is_letter(text[j]) or _is_number(text[j])):
                j += 1
        out.append(text[i:j])
        i = j
    return out


class ClipTokenizer:
    def __init__(self, vocab_path: str = DEFAULT_VOCAB):
        try:
            with gzip.open(vocab_path, "rt", encoding="utf-8") as f:
                lines = f.read().split("\n")
        except OSError as e:
            raise FileNotFoundError(f"{vocab_path}: cannot read the CLIP BPE vocabulary ({e})") from None
        merges = [tuple(line.split()) for line in lines[1 : NUM_MERGES + 1]]
        if len(merges) != NUM_MERGES or any(len(m) != 2 for m in merges):
            raise ValueError(f"{vocab_path}: expected {NUM_MERGES} merge lines of two symbols")
        self.byte_encoder = bytes_to_unicode()
        self.byte_decoder = {c: b for b, c in self.byte_encoder.items()}
        symbols = list(self.byte_encoder.values())
        vocab = symbols + [s + "</w>" for s in symbols] + ["".join(m) for m in merges] + [SOT, EOT]
        self.encoder: Dict[str, int] = {tok: i for i, tok in enumerate(vocab)}
        self.decoder: Dict[int, str] = {i: tok for tok, i in self.encoder.items()}
        self.merge_rank: Dict[Tuple[str, str], int] = {m: r for r, m in enumerate(merges)}
        self.sot = self.encoder[SOT]
        self.eot = self.encoder[EOT]
        self._cache: Dict[str, List[str]] = {SOT: [SOT], EOT: [EOT]}

    @property
    def vocab_size(self) -> int:
        return len(self.encoder)

    def bpe(self, word: str) -> List[str]:
        """Applies the merges to one pre-token (already byte-mapped); returns its symbols."""
        if word in self._cache:
            return self._cache[word]
        parts = list(word[:-1]) + [word[-1] + "</w>"]
        while len(parts) > 1:
            pairs = {(a, b) for a, b in zip(parts, parts[1:])}
            best = min(pairs, key=lambda p: self.merge_rank.get(p, 1 << 30))
            if best not in self.merge_rank:
                break
            merged: List[str] = []
            i = 0
            while i < len(parts):
                if i + 1 < len(parts) and (parts[i], parts[i + 1]) == best:
                    merged.append(parts[i] + parts[i + 1])
                    i += 2
                else:
                    merged.append(parts[i])
                    i += 1
            parts = merged
        self._cache[word] = parts
        return parts

    def encode(self, text: str) -> List[int]:
        """Token ids of `text`, without start/end tokens."""
        ids: List[int] = []
        for token in pre_tokenize(clean_text(text)):
            mapped = "".join(self.byte_encoder[b] for b in token.encode("utf-8"))
            ids.extend(self.encoder[s] for s in self.bpe(mapped))
        return ids

    def decode(self, ids: Sequence[int]) -> str:
        text = "".join(self.decoder[int(i)] for i in ids if int(i) not in (self.sot, self.eot))
        spaced = text.replace("</w>", " ")
        raw = bytearray()
        for c in spaced:
            raw.extend(b" " if c == " " else bytes([self.byte_decoder[c]]))
        return raw.decode("utf-8", errors="replace").strip()

    def tokenize(self, texts: Sequence[str] | str, context: int = 77) -> np.ndarray:
        """[SOT, ids..., EOT] padded with 0 to `context`; too-long text is cut and ends in EOT
        (CLIP's truncate=True)."""
        if isinstance(texts, str):
            texts = [texts]
        out = np.zeros((len(texts), context), dtype=np.int64)
        for row, text in enumerate(texts):
            ids = [self.sot] + self.encode(text) + [self.eot]
            if len(ids) > context:
                ids = ids[:context]
                ids[-1] = self.eot
            out[row, : len(ids)] = ids
        return out


@lru_cache(maxsize=None)
def default_tokenizer() -> ClipTokenizer:
    return ClipTokenizer(DEFAULT_VOCAB)
