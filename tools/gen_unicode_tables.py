#!/usr/bin/python3
"""Generates the Unicode and HTML tables of the C++ text tokenizer from Python itself.

  include/pamor/text/detail/unicode_tables.hpp  character classes and lower-casing
  include/pamor/text/detail/html_entities.hpp   what html.unescape() knows

The reference is training/pamor_train/tokenizer.py, which cleans text with Python's str methods
and `re`, and pre-tokenises with the third-party `regex` module (flag IGNORECASE). The two carry
different Unicode databases, so each table is taken from the one the reference uses for it:

  * regex (pre-tokenisation): which code points `[\\p{L}]`, `[\\p{N}]` and `[^\\s\\p{L}\\p{N}]`
    match under IGNORECASE, and which non-ASCII code points match an ASCII letter of the
    pattern's literals (`'s`, `<|startoftext|>`, ...) under IGNORECASE;
  * Python's str (clean-up): str.isspace() (= `re`'s `\\s` on str), str.lower() (one-to-one
    mappings, the few one-to-many ones, and the Cased / Case_Ignorable classes that lower() uses
    for the final-sigma rule, measured through lower() itself);
  * html (unescape): html.entities.html5 and html's tables of invalid character references.

Run with Debian's interpreter (it has python3-regex):
  /usr/bin/python3 tools/gen_unicode_tables.py [--check]
  --check  only compare the committed headers with what this Python makes (exit 1 if they differ;
           77 = skipped when this Python or regex is not the one the headers were made with)
"""
import html
import html.entities
import os
import re
import sys
import unicodedata

try:
    import regex
except ImportError:
    print("skipped: the regex module (python3-regex) is missing")
    sys.exit(77)

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
OUT_DIR = os.path.join(ROOT, "include", "pamor", "text", "detail")
MAX_CP = 0x110000
CODE_POINTS = [cp for cp in range(MAX_CP) if not 0xD800 <= cp <= 0xDFFF]


def ranges_of(cps):
    out = []
    for cp in sorted(cps):
        if out and out[-1][1] + 1 == cp:
            out[-1][1] = cp
        else:
            out.append([cp, cp])
    return out


def emit_ranges(name, cps, doc):
    rs = ranges_of(cps)
    items = [f"{{0x{a:X}, 0x{b:X}}}" for a, b in rs]
    lines = []
    for i in range(0, len(items), 6):
        lines.append("    " + ", ".join(items[i : i + 6]) + ",")
    body = "\n".join(lines)
    return (f"/// {doc} ({len(rs)} ranges, {len(cps)} code points).\n"
            f"inline constexpr CodeRange {name}[] = {{\n{body}\n}};\n")


def emit_pairs(name, pairs, doc):
    items = [f"{{0x{a:X}, 0x{b:X}}}" for a, b in pairs]
    lines = []
    for i in range(0, len(items), 6):
        lines.append("    " + ", ".join(items[i : i + 6]) + ",")
    body = "\n".join(lines)
    return f"/// {doc} ({len(pairs)} entries).\ninline constexpr CodeMap {name}[] = {{\n{body}\n}};\n"


def unicode_tables() -> str:
    flags = regex.IGNORECASE
    everything = "".join(chr(cp) for cp in CODE_POINTS)  # classes are per character: scan once

    def matching(pattern, compiled=None):
        found = []
        for m in (compiled or regex.compile(pattern, flags)).finditer(everything):
            found.extend(CODE_POINTS[m.start() : m.end()])
        return found

    letters = matching(r"[\p{L}]+")
    numbers = matching(r"[\p{N}]+")
    others = matching(r"[^\s\p{L}\p{N}]+")
    if set(letters) & set(numbers) or (set(letters) | set(numbers)) & set(others):
        raise SystemExit("a code point is in two pre-token classes")
    taken = set(letters) | set(numbers) | set(others)
    skipped = [cp for cp in CODE_POINTS if cp not in taken]
    folds = []
    for cp in matching(r"[a-z]+"):
        if cp < 0x80:
            continue
        target = [a for a in "abcdefghijklmnopqrstuvwxyz" if regex.fullmatch(a, chr(cp), flags)]
        if len(target) != 1:
            raise SystemExit(f"U+{cp:04X} folds to {target}")
        folds.append((cp, ord(target[0])))
    for lit in "<|>'":
        extra = [cp for cp in matching(regex.escape(lit) + "+") if cp != ord(lit)]
        if extra:
            raise SystemExit(f"{lit!r} matches {extra} under IGNORECASE; the C++ scanner assumes none")

    spaces = [cp for cp in CODE_POINTS if chr(cp).isspace()]
    re_spaces = []
    for m in re.finditer(r"\s+", everything):
        re_spaces.extend(CODE_POINTS[m.start() : m.end()])
    if re_spaces != spaces:
        raise SystemExit("re's \\s differs from str.isspace(); the C++ clean-up assumes they agree")
    lower_1, lower_n = [], []
    for cp in CODE_POINTS:
        low = chr(cp).lower()
        if len(low) == 1 and ord(low) != cp:
            lower_1.append((cp, ord(low)))
        elif len(low) > 1:
            if len(low) > 3:
                raise SystemExit(f"U+{cp:04X} lower-cases to {len(low)} code points")
            lower_n.append((cp, [ord(x) for x in low]))
    # Final sigma: lower() turns U+03A3 into U+03C2 when a Cased character precedes it (skipping
    # Case_Ignorable ones) and none follows. Measure the classes through lower() itself:
    #   "AΣ" + c + "A" gives ς  <=>  c is neither case-ignorable nor cased;
    #   c + "Σ"        gives ς  <=>  c is cased and not case-ignorable.
    cased, ignorable = [], []
    for cp in CODE_POINTS:
        c = chr(cp)
        neither = ("A\u03a3" + c + "A").lower()[1] == "\u03c2"
        cased_only = (c + "\u03a3").lower()[-1] == "\u03c2"
        if neither and cased_only:
            raise SystemExit(f"U+{cp:04X}: inconsistent final-sigma probes")
        if cased_only:
            cased.append(cp)
        elif not neither:
            ignorable.append(cp)

    multi = ",\n".join(
        f"    {{0x{cp:X}, {len(seq)}, {{{', '.join(f'0x{x:X}' for x in seq + [0] * (3 - len(seq)))}}}}}"
        for cp, seq in lower_n)
    parts = [
        "// GENERATED by tools/gen_unicode_tables.py -- do not edit by hand.\n"
        f"// Python {sys.version.split()[0]}, unicodedata (Unicode) {unicodedata.unidata_version} for the str classes;\n"
        f"// regex module {regex.__version__} (its own Unicode database) for the pre-tokenisation classes.\n"
        "// Ranges are sorted, disjoint and inclusive; maps are sorted by source code point.\n"
        "#pragma once\n\n#include <cstdint>\n\nnamespace pamor::text::tables {\n\n"
        "struct CodeRange {\n  std::uint32_t first, last;\n};\n"
        "struct CodeMap {\n  std::uint32_t from, to;\n};\n"
        "struct MultiLower {\n  std::uint32_t from;\n  std::uint32_t count;\n  std::uint32_t to[3];\n};\n\n"
        f"inline constexpr const char* kPythonVersion = \"{sys.version.split()[0]}\";\n"
        f"inline constexpr const char* kPythonUnicodeVersion = \"{unicodedata.unidata_version}\";\n"
        f"inline constexpr const char* kRegexModuleVersion = \"{regex.__version__}\";\n\n",
        emit_ranges("kRegexLetter", letters, "regex `[\\p{L}]` under IGNORECASE"),
        emit_ranges("kRegexNumber", numbers, "regex `[\\p{N}]` under IGNORECASE"),
        emit_ranges("kRegexSkipped", skipped,
                    "matched by none of `[\\p{L}]`, `[\\p{N}]`, `[^\\s\\p{L}\\p{N}]` under IGNORECASE: regex `\\s`,"
                    " plus U+0345, which folds to a letter"),
        emit_pairs("kRegexAsciiFold", folds,
                   "non-ASCII code points that match an ASCII letter under regex IGNORECASE -> that lower-case letter"),
        emit_ranges("kPySpace", spaces, "Python str.isspace() (also `re`'s `\\s` on str)"),
        emit_pairs("kPyLower", lower_1, "Python str.lower() where it maps one code point to one other"),
        "/// Python str.lower() where it maps one code point to several.\n"
        f"inline constexpr MultiLower kPyLowerMulti[] = {{\n{multi}\n}};\n",
        emit_ranges("kPyCased", cased, "Cased and not Case_Ignorable, as str.lower()'s final-sigma rule sees it"),
        emit_ranges("kPyCaseIgnorable", ignorable, "Case_Ignorable, as str.lower()'s final-sigma rule sees it"),
        "\n}  // namespace pamor::text::tables\n",
    ]
    return "\n".join(parts)


def html_tables() -> str:
    entities = sorted(html.entities.html5.items())
    rows = []
    for name, value in entities:
        if not name.isascii() or len(value) > 2 or len(name) > 33:
            raise SystemExit(f"entity {name!r} does not fit the table layout")
        cps = [ord(x) for x in value] + [0] * (2 - len(value))
        rows.append(f"    {{\"{name}\", 0x{cps[0]:X}, 0x{cps[1]:X}}},")
    invalid_refs = sorted(html._invalid_charrefs.items())
    for num, value in invalid_refs:
        if len(value) != 1:
            raise SystemExit(f"invalid charref {num} -> {value!r}")
    refs = ", ".join(f"{{0x{num:X}, 0x{ord(v):X}}}" for num, v in invalid_refs)
    bad_cps = sorted(html._invalid_codepoints)
    bad = ", ".join(f"0x{cp:X}" for cp in bad_cps)
    return (
        "// GENERATED by tools/gen_unicode_tables.py -- do not edit by hand.\n"
        f"// Python {sys.version.split()[0]}: html.entities.html5 ({len(entities)} names) and the tables of\n"
        "// html.unescape() for numeric references.\n"
        "#pragma once\n\n#include <cstdint>\n\nnamespace pamor::text::tables {\n\n"
        "/// One named character reference; `cp1` is 0 when the value is a single code point.\n"
        "struct HtmlEntity {\n  const char* name;\n  std::uint32_t cp0, cp1;\n};\n\n"
        f"/// html.entities.html5, sorted by name (byte order); names keep their ';' where they have one.\n"
        f"inline constexpr HtmlEntity kHtmlEntities[] = {{\n" + "\n".join(rows) + "\n};\n\n"
        "/// html._invalid_charrefs: numeric references replaced by a fixed code point.\n"
        "struct HtmlCharref {\n  std::uint32_t number, cp;\n};\n"
        f"inline constexpr HtmlCharref kHtmlInvalidCharrefs[] = {{{refs}}};\n\n"
        "/// html._invalid_codepoints: numeric references that unescape to nothing (sorted).\n"
        f"inline constexpr std::uint32_t kHtmlInvalidCodepoints[] = {{{bad}}};\n\n"
        "}  // namespace pamor::text::tables\n")


def main() -> int:
    if "--check" in sys.argv[1:]:
        with open(os.path.join(OUT_DIR, "unicode_tables.hpp"), encoding="ascii") as f:
            head = f.read(400)
        made_with = f"// Python {sys.version.split()[0]}, unicodedata (Unicode) {unicodedata.unidata_version}"
        if made_with not in head or f"regex module {regex.__version__} " not in head:
            print("skipped: the headers were made with another Python or regex module")
            return 77
        differ = []
        for name, text in (("unicode_tables.hpp", unicode_tables()), ("html_entities.hpp", html_tables())):
            with open(os.path.join(OUT_DIR, name), encoding="ascii") as f:
                if f.read() != text:
                    differ.append(name)
        print("tables up to date" if not differ else f"DIFFER: {differ}")
        return 1 if differ else 0
    for name, text in (("unicode_tables.hpp", unicode_tables()), ("html_entities.hpp", html_tables())):
        path = os.path.join(OUT_DIR, name)
        with open(path, "w", encoding="ascii") as f:
            f.write(text)
        print(f"wrote {path} ({len(text)} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
