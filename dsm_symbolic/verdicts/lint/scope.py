"""Where the prose changes what the math means: found once per paper, looked up per item.

* text between ``\\iffalse`` and its ``\\fi`` is not part of the paper;
* sections (``\\part``, ``\\chapter``, ``\\section``, ``\\appendix``) bound a definition;
* arithmetic announced in prose -- modular, GF(2) and finite fields, Boolean, floating point --
  holds from the sentence that announces it to the end of its section; lint decides over the
  rationals, so there it gives no verdict;
* a proof by contradiction (a ``proof`` environment, or a paragraph, that says
  "contradiction", "contrary", "absurd") derives false steps on purpose: none is refuted;
* ``\\pi`` as a name ("let $\\pi$ denote the policy", ``\\pi := ...``) makes every step that
  prints a bare ``\\pi`` not checkable;
* a paper about non-commuting quantities (Pauli matrices, quaternions, commutators, quantum
  operators) gets no verdict on a step that multiplies two names;
* a name the prose calls what is positive by its nature -- a time constant, a delay, a mass, an
  inertia, a sampling time, a period, a natural or cut-off frequency, a bandwidth ("the time
  constant $\\tau$", "$m$ is the mass") -- is positive (:func:`positive_by_name`), as if the
  paper had written ``\\tau > 0``; the fact's reason names the word and its line.

Each finder is one pass of a regular expression over the text; lookups are by bisection, so a
paper's items are classified in time linear in its length (up to a logarithm).
"""

from __future__ import annotations

import bisect
import re

_IF = re.compile(r"\\(?:iffalse|if0|if[A-Za-z@]*|fi)(?![A-Za-z@])")
_SECTION = re.compile(r"\\(?:part|chapter|section|appendix)(?![A-Za-z])\*?")
_ARITHMETIC = re.compile(
    r"\b(?:modulo|mod\s+\d|finite\s+fields?|Galois\s+fields?|Boolean|XOR|exclusive[- ]or|"
    r"floating[- ]point|machine\s+(?:arithmetic|precision|numbers?)|IEEE|binary(?:32|64)|"
    r"double\s+precision|single\s+precision|characteristic\s+(?:\$?\s*)?\d|"
    r"two's\s+complement|wrap[- ]around|tropical|max-plus|min-plus|machine\s+epsilon|"
    r"fixed[- ]point\s+(?:arithmetic|numbers?|format)|fields?\s+with\s+(?:two|\d+)\s+elements)\b|"
    r"\bGF\s*(?:\(|\\left\s*\()|\\mathbb\s*\{?\s*F\s*\}?|\\mathbb\s*\{?\s*Z\s*\}?\s*(?:/|_\s*\{?\s*[A-Za-z0-9])|"
    r"\\(?:pmod|bmod|mod|oplus|veebar|boxplus)(?![A-Za-z])", re.I)
_CONTRADICTION = re.compile(r"\b(?:contradict\w*|contrary|absurd\w*|reductio|impossible|which\s+is\s+false)\b|"
                            r"\\lightning(?![A-Za-z])", re.I)
_PROOF = re.compile(r"\\begin\s*\{proof\}(.*?)\\end\s*\{proof\}", re.S)
_PARAGRAPH = re.compile(r"\n[ \t]*\n")
_SENTENCE_END = re.compile(r"[.!?](?=\s)|\n[ \t]*\n")
_NONCOMMUTING = re.compile(r"\b(?:Pauli|quaternions?|commutators?|anti-?commut\w*|non-?commut\w*|"
                           r"quantum|Clifford\s+algebras?|Lie\s+(?:algebras?|brackets?)|spinors?)\b",
                           re.I)
_PI_ALONE = re.compile(r"\$\s*\\pi\s*\$")
_PI_NAMED_BEFORE = re.compile(r"\b(?:let|denote[sd]?|by|where|the|policy|permutation|distribution|"
                              r"projection|prior|measure|map|profit|portfolio)\s*$", re.I)
_PI_NAMED_AFTER = re.compile(r"^\s*(?:denote|be\b|is\s+(?:a|an|the)\b|stands|represents|:)", re.I)
_PI_DEFINED = re.compile(r"\\pi\s*(?::=|\\coloneqq(?![A-Za-z]))")
BARE_PI = re.compile(r"\\pi(?![A-Za-z])(?!\s*_)")
_WORDS_SOLVING = re.compile(r"\b(?:solv\w*|roots?|zeros?|unknowns?|satisf\w*|find\w*|"
                            r"equations?|sought)\b", re.I)


def hidden(clean):
    """[(start, stop)] of the text inside ``\\iffalse ... \\fi`` (nested conditionals counted)."""
    out, depth, start = [], 0, None
    for m in _IF.finditer(clean):
        word = m.group(0)
        if word in ("\\iff", "\\ifthenelse"):  # a relation and a command, not conditionals
            continue
        if start is None:
            if word in ("\\iffalse", "\\if0"):
                start, depth = m.start(), 1
            continue
        if word == "\\fi":
            depth -= 1
            if depth == 0:
                out.append((start, m.end()))
                start = None
        else:
            depth += 1
    if start is not None:
        out.append((start, len(clean)))
    return out


def blank(clean, ranges):
    """``clean`` with the ranges replaced by spaces (line breaks kept)."""
    if not ranges:
        return clean
    parts, last = [], 0
    for a, b in ranges:
        parts.append(clean[last:a])
        parts.append(re.sub(r"[^\n]", " ", clean[a:b]))
        last = b
    parts.append(clean[last:])
    return "".join(parts)


class Ranges:
    """Disjoint sorted ranges with a reason each; ``find(offset)`` by bisection."""

    def __init__(self, ranges):
        self.ranges = sorted(ranges)
        self.starts = [r[0] for r in self.ranges]

    def find(self, offset):
        """The reason of the range holding ``offset``, or ''."""
        k = bisect.bisect_right(self.starts, offset) - 1
        if k >= 0 and offset < self.ranges[k][1]:
            return self.ranges[k][2]
        return ""


def sections(clean):
    """Sorted offsets where a new section starts."""
    return [m.start() for m in _SECTION.finditer(clean)]


def section_of(starts, offset):
    return bisect.bisect_right(starts, offset)


def _sentence_start(clean, offset):
    lo = max(0, offset - 600)
    ends = list(_SENTENCE_END.finditer(clean, lo, offset))
    return ends[-1].end() if ends else lo


def arithmetic(clean, starts):
    """Ranges (start, stop, reason) where the paper announces arithmetic other than the rationals'."""
    out, newlines = [], None
    for m in _ARITHMETIC.finditer(clean):
        a = _sentence_start(clean, m.start())
        k = bisect.bisect_right(starts, m.start())
        b = starts[k] if k < len(starts) else len(clean)
        if newlines is None:
            newlines = [i for i, ch in enumerate(clean) if ch == "\n"]
        line = bisect.bisect_left(newlines, m.start()) + 1
        out.append((a, b, f"the paper announces other arithmetic ({m.group(0).strip()}, line {line}): "
                    "lint decides over the rationals"))
    return _merge(out)


def _merge(ranges):
    out = []
    for a, b, why in sorted(ranges):
        if out and a < out[-1][1]:
            if b > out[-1][1]:
                out[-1] = (out[-1][0], b, out[-1][2])
            continue
        out.append((a, b, why))
    return Ranges(out)


def contradictions(clean):
    """Ranges of proofs and paragraphs that argue by contradiction."""
    out = []
    for m in _PROOF.finditer(clean):
        if _CONTRADICTION.search(m.group(1)):
            out.append((m.start(), m.end(), "a proof by contradiction: its false steps are the point"))
    breaks = [0] + [m.end() for m in _PARAGRAPH.finditer(clean)] + [len(clean)]
    for m in _CONTRADICTION.finditer(clean):
        k = bisect.bisect_right(breaks, m.start())
        out.append((breaks[k - 1], breaks[k] if k < len(breaks) else len(clean),
                    "an argument by contradiction: its false steps are the point"))
    return _merge(out)


def pi_name(clean):
    """Why the paper uses ``\\pi`` as a name (with its line), or ''."""
    for m in _PI_ALONE.finditer(clean):
        before = clean[max(0, m.start() - 40):m.start()]
        after = clean[m.end():m.end() + 40]
        if _PI_NAMED_BEFORE.search(before) or _PI_NAMED_AFTER.match(after):
            return f"\\pi is a name in this paper (line {clean.count(chr(10), 0, m.start()) + 1})"
    m = _PI_DEFINED.search(clean)
    if m:
        return f"\\pi is given a value in this paper (line {clean.count(chr(10), 0, m.start()) + 1})"
    return ""


def noncommuting(clean):
    """Why the paper's names may not commute, or ''."""
    m = _NONCOMMUTING.search(clean)
    if m:
        return (f"the paper speaks of non-commuting quantities ({m.group(0)}): a product of names "
                "is not read as commutative")
    return ""


#: words in the sentence before a relation that make its names matrices, operators or vectors
_NONCOMMUTING_NEAR = re.compile(r"\b(?:matri(?:x|ces)|tensors?|quaternions?|group\s+elements?|"
                                r"permutations?|linear\s+maps?)\b", re.I)


def noncommuting_near(prose):
    """Why the sentence before a relation makes its names possibly non-commuting, or ''."""
    m = _NONCOMMUTING_NEAR.search(prose)
    if m:
        return f"the sentence speaks of {m.group(0)}: a product of names is not read as commutative"
    return ""


def solving(prose):
    """Does the sentence before a relation say it is an equation to solve?"""
    return bool(_WORDS_SOLVING.search(prose))


#: what a paper calls a quantity that is positive by what it is
_POSITIVE_NOUN = (r"(?:time[- ]constants?|(?:time|transport|dead|sensor|input|output|measurement)[- ]delays?|"
                  r"delays?|masse?s?|moments?\s+of\s+inertia|inertias?|sampling\s+(?:times?|periods?|intervals?)|"
                  r"periods?|natural\s+frequenc(?:y|ies)|(?:cut-?off|corner|break)\s+frequenc(?:y|ies)|bandwidths?)")
#: "the time constant $\tau$" (the noun right before the math)
_INLINE = r"(?:\$(?P<math>[^$]{1,40})\$|\\\((?P<math2>.{1,40}?)\\\))"
_NOUN_MATH = re.compile(r"\b(?P<noun>" + _POSITIVE_NOUN + r")[\s~]*(?:\\,)?[\s~]*" + _INLINE, re.I)
#: "$\tau$ is the (actuator's) time constant", "$m$ denotes the mass"
_MATH_NOUN = re.compile(_INLINE + r"[\s~]*(?:is|denotes|being|stands\s+for)\s+(?:the|a|an)\s+"
                        r"(?:[A-Za-z'-]+\s+){0,2}?(?P<noun>" + _POSITIVE_NOUN + r")\b", re.I)


def positive_by_name(clean):
    """``[(math, noun, offset)]``: each single inline math the prose calls by a noun of
    :data:`_POSITIVE_NOUN` (module docstring); the caller reads ``math`` as one name or drops it."""
    out = []
    for rx in (_NOUN_MATH, _MATH_NOUN):
        for m in rx.finditer(clean):
            key = "math" if m.group("math") is not None else "math2"
            out.append((m.group(key), " ".join(m.group("noun").lower().split()), m.start(key)))
    return out


_CAPTION = re.compile(r"\\caption\s*(?:\[[^\]]*\])?\s*\{")


def captions(clean):
    """The spans of the ``\\caption{...}`` arguments (braces matched)."""
    out = []
    for m in _CAPTION.finditer(clean):
        depth, k = 1, m.end()
        while k < len(clean) and depth:
            depth += {"{": 1, "}": -1}.get(clean[k], 0) if clean[k - 1] != "\\" else 0
            k += 1
        out.append((m.end(), k))
    return out
