#!/usr/bin/python3
"""Writes tests/text/data/token_golden.json: token ids from the Python reference tokenizer
(training/pamor_train/tokenizer.py, with the `regex` module) for the C++ tokenizer's tests.

  /usr/bin/python3 tests/text/make_token_golden.py [--check]
  --check  only compare the committed file with what the reference gives now (exit 1 if they
           differ, 77 = skipped if numpy or the regex module is missing)

Sections:
  cases     prompts -> tokenize(text, 77) row (without the trailing 0 padding)
  contexts  a few prompts at other context lengths (truncation)
  bytes     byte strings that may not be UTF-8: whether bytes.decode("utf-8") accepts them, and
            the row of bytes.decode("utf-8", errors="replace")
Texts are stored as hex of their UTF-8 bytes (exact) and, for reading, as JSON strings.
"""
import json
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "training"))

try:
    import numpy  # noqa: F401  (the reference needs it)
    import regex  # noqa: F401
except ImportError as e:
    print(f"skipped: {e}")
    sys.exit(77)

from pamor_train import tokenizer  # noqa: E402

assert tokenizer._CLIP_RE is not None, "the reference must run with the regex module (python3-regex)"
TOK = tokenizer.ClipTokenizer()
CONTEXT = 77
assert TOK.tokenize("a photo of a cat")[0][:7].tolist() == [49406, 320, 1125, 539, 320, 2368, 49407]

ACTIONS = [
    "wave right hand", "wave left hand", "bow", "walk forward", "walk backward slowly", "turn around",
    "jump", "kick with the right foot", "raise both arms", "clap hands", "nod", "shake head",
    "sit down", "stand up", "point at the door", "dance happily", "march in place", "salute",
    "look left then right", "crouch", "stretch", "shrug", "wave goodbye", "hug someone",
    "a person walks happily", "the robot is sad and slumps", "an angry stomp", "a calm, relaxed stroll",
    "excited jumping jacks", "tired shuffle", "nervous fidgeting", "proud chest-out walk",
]
VARIANTS = [
    lambda s: s, lambda s: s.upper(), lambda s: s.title(), lambda s: "  " + s + "  ",
    lambda s: s.replace(" ", "   "), lambda s: s + "!", lambda s: s + "...", lambda s: s.replace(" ", "\t"),
    lambda s: s + " 3 times", lambda s: "please, " + s + "?",
]
HANDWRITTEN = [
    "", " ", "\t\n ", "a photo of a cat", "don't", "it's", "I'm", "we're", "they've", "you'll", "he'd",
    "DON'T STOP", "IT'S", "rock'n'roll", "'s", "''s", "'S", "isn't it?", "o'clock", "'", "''''",
    "wave 2 hands 10 times", "12345", "3.14159", "1,000,000", "x2", "2x", "v1.2.3", "#1", "50%", "$100",
    "hello, world!", "what?!", "(jump)", "[bow]", "{dance}", "a-b_c", "hello...world", "---", "!!!", "@#$%^&*",
    "&amp;", "&lt;wave&gt;", "&amp;lt;", "&quot;bow&quot;", "&#39;s", "&#x27;t", "&#65;&#66;", "&#x41;",
    "&copy 2024", "&notit;", "&notin;", "&ampx", "&amp", "& amp", "&;", "&#;", "&#x;", "&#0;", "&#128;",
    "&#150;", "&#xD800;", "&#1114112;", "&#x10FFFF;", "&#11;", "&#65", "&#x110000;", "&CounterClockwiseContourIntegral;",
    "&fjlig;", "&NotEqualTilde;", "&nbsp;wave&nbsp;", "&AMP;", "&Amp;", "&thinsp;x", "&#32;&#32;x&#9;",
    "&amp;amp;amp;", "&#38;#38;", "&abcdefghijklmnopqrstuvwxyzabcdefghij;", "&&amp;&", "&#0000000065;",
    "&#99999999999999999999;", "&#x0000000000041;", "a&b", "&éclat;",
    "café", "CAFÉ", "naïve façade", "résumé", "Ærøskøbing", "straße", "STRASSE", "İstanbul", "ıi",
    "ΟΔΟΣ", "ΣΟΦΟΣ ΣΑΣ", "Σ", "ΑΣ.", "ΑΣ'Α", "όσος", "Привет мир", "ПРИВЕТ", "مرحبا", "שלום", "हिन्दी",
    "日本語のテキスト", "你好，世界", "机器人挥手", "한국어", "ｆｕｌｌｗｉｄｔｈ", "①②③", "½", "٣٤٥", "Ⅻ", "²³",
    "🤖 waves 👋", "😀😃😄", "👍🏽", "👨‍👩‍👧", "🇯🇵", "❤️", "a😀b", "☃", "→←", "✓ done",
    "\u00a0nbsp\u00a0", "\u3000ideographic\u3000space", "a\u2028b", "a\u0085b", "a\x1cb\x1dc\x1ed\x1ff",
    "a\u200bb", "a\u180eb", "\ufeffbom", "a\u0345b", "ſ", "'ſ", "it'ſ", "<|ſtartoftext|>",
    "<|startoftext|>", "<|endoftext|>", "hi <|endoftext|> there", "<|STARTOFTEXT|>", "<|startoftext|",
    "<|endoftext|><|endoftext|>", "</w>", "a</w>b", "\x00", "a\x00b", "\x7f", "\ufffd", "\U0010ffff",
    "\ue000", "e\u0301", "n\u0303", "ﬁ", "K", "Å", "µ", "ǅ", "ẞ", "ᾼ", "ᾈ",
    "x" * 200, "ab" * 150, "lol" * 100, "wave " * 100, "a " * 80, "a " * 74, "a " * 75, "a " * 76,
    "supercalifragilisticexpialidocious", "antidisestablishmentarianism", "pneumonoultramicroscopic",
    "Walk forward, then turn left and wave with the right hand while smiling; finally bow deeply "
    "to the audience and walk back to the start position, slowly and calmly, like a tired old robot.",
]


def random_strings(rng: random.Random, count: int):
    pools = [
        "abcdefghijklmnopqrstuvwxyz", "ABCDEFGHIJKLMNOPQRSTUVWXYZ", "0123456789", " \t\n\r", ".,;:!?'\"-_()[]{}<>/\\|@#$%^&*+=~`",
        "éèêëàâäîïôöûüçñÉÀÇÑßæøåÆØÅœŒ", "ΑΒΓΔΣσςαβγ", "日本語中文字한글", "😀👋🤖🎉", "\u00a0\u3000\u2009\u200b\u0345\u0301ſİ",
    ]
    words = ["&amp;", "&lt;", "&#39;", "&#x41;", "&nbsp;", "'s", "'t", "'re", "'ll", "<|endoftext|>", "don't"]
    out = []
    for _ in range(count):
        n = rng.randint(1, 40)
        parts = []
        for _ in range(n):
            if rng.random() < 0.1:
                parts.append(rng.choice(words))
            else:
                parts.append(rng.choice(rng.choice(pools)))
        out.append("".join(parts))
    return out


def row(text: str, context: int = CONTEXT):
    ids = [TOK.sot] + TOK.encode(text) + [TOK.eot]
    n = min(len(ids), context)
    full = TOK.tokenize(text, context)[0].tolist()
    assert all(x == 0 for x in full[n:])
    return full[:n]


def main() -> int:
    rng = random.Random(20261214)
    texts = list(HANDWRITTEN)
    for a in ACTIONS:
        texts.extend(v(a) for v in rng.sample(VARIANTS, 4))
    texts.extend(random_strings(rng, 120))
    seen, cases = set(), []
    for t in texts:
        if t in seen:
            continue
        seen.add(t)
        cases.append({"text": t, "hex": t.encode("utf-8").hex(), "ids": row(t)})
    contexts = []
    for t in ["wave right hand", "a photo of a cat", "", "x" * 200, "don't stop", "wave " * 100]:
        for c in (1, 2, 3, 5, 16):
            contexts.append({"hex": t.encode("utf-8").hex(), "context": c, "ids": row(t, c)})
    raw = [b"ok", b"\xff", b"\xfe\xff", b"\x80", b"abc\x80def", b"\xc0\xaf", b"\xc1\xbf", b"\xc2", b"\xc2A",
           b"\xe2\x82", b"\xe2\x82A", b"\xe2\x82\xac", b"\xe0\x80\x80", b"\xe0\xa0\x80", b"\xed\xa0\x80",
           b"\xed\x9f\xbf", b"\xf0\x80\x80\x80", b"\xf0\x90\x80\x80", b"\xf4\x90\x80\x80", b"\xf4\x8f\xbf\xbf",
           b"\xf5\x80\x80\x80", b"\xf0\x9f\x98", b"\xf0\x9f\x98wave", b"caf\xe9", b"\xef\xbb\xbfbom",
           b"wave \xff\xfe hand", b"\xc3\xa9\xc3", b"\x00\x80\x00"]
    for _ in range(40):
        raw.append(bytes(rng.randrange(256) for _ in range(rng.randint(1, 12))))
    byte_cases = []
    for b in raw:
        try:
            b.decode("utf-8")
            ok = True
        except UnicodeDecodeError:
            ok = False
        byte_cases.append({"hex": b.hex(), "strict_ok": ok, "replace_ids": row(b.decode("utf-8", errors="replace"))})
    doc = {
        "generator": "tests/text/make_token_golden.py",
        "reference": "training/pamor_train/tokenizer.py (regex module)",
        "python": sys.version.split()[0],
        "context": CONTEXT,
        "cases": cases,
        "contexts": contexts,
        "bytes": byte_cases,
    }
    path = os.path.join(HERE, "data", "token_golden.json")
    if "--check" in sys.argv[1:]:
        with open(path, encoding="utf-8") as f:
            committed = json.load(f)
        committed.pop("python", None)
        doc.pop("python", None)
        same = committed == doc
        print(f"{path}: {'matches the reference' if same else 'DIFFERS from the reference'}")
        return 0 if same else 1
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, ensure_ascii=True, separators=(",", ":"))
        f.write("\n")
    print(f"wrote {path}: {len(cases)} cases, {len(contexts)} context cases, {len(byte_cases)} byte cases, "
          f"{os.path.getsize(path)} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
