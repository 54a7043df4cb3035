#!/usr/bin/python3
"""Random prompts through the Python reference tokenizer, compared with the C++ one.

  /usr/bin/python3 tests/text/fuzz_reference.py <text_fuzz_compare binary> [count] [seed]

Generates `count` random strings (letters, digits, punctuation, Python's whitespace, HTML named
and numeric references, contractions, special tokens, code points from every plane), tokenizes
each with training/pamor_train/tokenizer.py, and pipes "<utf-8 hex> <ids>" lines into the C++
comparer. Exit code 77 (skipped) when numpy or the regex module is missing.
"""
import os
import random
import subprocess
import sys
from html.entities import html5

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "training"))
try:
    import numpy  # noqa: F401
    import regex  # noqa: F401
except ImportError as e:
    print(f"skipped: {e}")
    sys.exit(77)
from pamor_train import tokenizer  # noqa: E402

POOLS = ["abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ", "0123456789",
         " \t\n\r\x0b\x0c\x1c\x1f\x85\xa0\u2000\u3000", ".,;:!?'\"-_()[]{}<>/\\|@#$%^&*+=~`",
         "&#x;0123456789abcdefABCDEF"]
PIECES = ["'s", "'T", "'re", "'LL", "<|startoftext|>", "<|endoftext|>", "'\u017f", "\u03a3\u0391\u03a3", "\u03a3."]
SPECIAL = [0x345, 0x17F, 0x130, 0x3A3, 0x3C3, 0x212A, 0x2126, 0x1E9E, 0x1F88, 0x300, 0x301]


def random_text(rng: random.Random, names) -> str:
    parts = []
    for _ in range(rng.randint(0, rng.choice([15, 60, 200]))):
        r = rng.random()
        if r < 0.08:
            parts.append("&" + rng.choice(names))
        elif r < 0.12:
            parts.append("&#" + str(rng.randrange(0, 0x120000)) + rng.choice([";", ""]))
        elif r < 0.15:
            parts.append("&#x" + format(rng.randrange(0, 0x120000), "x") + rng.choice([";", ""]))
        elif r < 0.2:
            parts.append(rng.choice(PIECES))
        elif r < 0.45:
            while True:
                cp = rng.choice([rng.randrange(0x80, 0x800), rng.randrange(0x800, 0x10000),
                                 rng.randrange(0x10000, 0x110000), rng.choice(SPECIAL)])
                if not 0xD800 <= cp <= 0xDFFF:
                    break
            parts.append(chr(cp))
        else:
            parts.append(rng.choice(rng.choice(POOLS)))
    return "".join(parts)


def main() -> int:
    binary = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 3000
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    merges = os.path.join(ROOT, "assets", "text", "clip_bpe_merges.txt")
    tok = tokenizer.ClipTokenizer()
    rng = random.Random(seed)
    names = sorted(html5)
    lines = []
    for _ in range(count):
        text = random_text(rng, names)
        ids = tok.tokenize(text)[0].tolist()
        lines.append(text.encode("utf-8").hex() + " " + ",".join(map(str, ids)))
    done = subprocess.run([binary, merges], input="\n".join(lines) + "\n", text=True)
    return done.returncode


if __name__ == "__main__":
    sys.exit(main())
