#!/usr/bin/python3
"""Writes assets/text/clip_bpe_merges.txt: the plain-text merges the C++ tokenizer reads.

The C++ core must not need zlib, so this unpacks the part of CLIP's vendored, gzip-compressed
vocabulary (assets/text/bpe_simple_vocab_16e6.txt.gz) that CLIP actually uses: the version line,
then exactly the first 48,894 merges (lines [1 : 48895] of the file, as
training/pamor_train/tokenizer.py and CLIP's own simple_tokenizer.py read them). The lines are
copied byte for byte, each ended by "\\n".

Usage: /usr/bin/python3 tools/make_clip_merges.py [--check]
  --check  only verify that the committed file matches the .gz (exit status 1 if not).
"""
import gzip
import hashlib
import os
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SRC = os.path.join(ROOT, "assets", "text", "bpe_simple_vocab_16e6.txt.gz")
DST = os.path.join(ROOT, "assets", "text", "clip_bpe_merges.txt")
NUM_MERGES = 49152 - 256 - 2  # 48,894


def build() -> bytes:
    with gzip.open(SRC, "rt", encoding="utf-8") as f:
        lines = f.read().split("\n")
    kept = lines[: NUM_MERGES + 1]
    if len(kept) != NUM_MERGES + 1 or any(len(line.split()) != 2 for line in kept[1:]):
        raise SystemExit(f"{SRC}: expected a version line and {NUM_MERGES} merge lines")
    return ("\n".join(kept) + "\n").encode("utf-8")


def main() -> int:
    data = build()
    if "--check" in sys.argv[1:]:
        with open(DST, "rb") as f:
            same = f.read() == data
        print(f"{DST}: {'up to date' if same else 'DIFFERS from the .gz'}")
        return 0 if same else 1
    with open(DST, "wb") as f:
        f.write(data)
    print(f"wrote {DST}: {len(data)} bytes, {NUM_MERGES} merges, sha256 {hashlib.sha256(data).hexdigest()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
