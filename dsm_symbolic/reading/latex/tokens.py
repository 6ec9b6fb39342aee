"""The math tokenizer and its allow-list.

Every piece of math text is tokenized here before anything else sees it.  The tokenizer is the
safety gate: it accepts printable ASCII from a fixed character set and control sequences from a
fixed list, and rejects everything else (NUL bytes, other control characters, non-ASCII, unknown
control sequences, overlong input, nesting deeper than :data:`MAX_DEPTH`, overlong numbers) with a
:class:`~dsm_symbolic.errors.ParseError` carrying the position.  Nothing the tokenizer accepts can
name a Python object: the only words it passes on are single letters, digit strings and the
control words below.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ...errors import ParseError
from .names import ACCENTS, FONTS, GREEK

#: longest math text accepted by one call
MAX_LENGTH = 20_000
#: deepest nesting of ``{ ( [`` and environments
MAX_DEPTH = 100
#: most digits in a number; in an exponent
MAX_DIGITS = 40
MAX_EXPONENT_DIGITS = 6

#: control words the reader understands; anything else is rejected
KNOWN_COMMANDS = GREEK | frozenset(FONTS) | frozenset("""
pi infty pm mp
tilde widetilde hat widehat dot ddot bar overline check vec
frac dfrac tfrac sqrt left right begin end mathrm mathit rm text
lbrace rbrace lvert rvert vert lbrack rbrack
sin cos tan exp log ln sign sgn Imag Real Im Re imag
lim limits nolimits to rightarrow
cdot times
le leq ge geq neq ne lt gt Leftrightarrow Rightarrow Longleftrightarrow Longrightarrow iff implies
land wedge lor vee neg lnot in equiv
quad qquad displaystyle textstyle nonumber notag label SI top
arctan arcsin arccos cot arg sat min max star ast prime operatorname num approx triangleq coloneqq
eqqcolon dagger ddagger sharp flat
""".split())

#: delimiter sizes (``\\bigl(`` ... ``\\Biggr]``), dropped: the delimiter they size is read
SIZING = frozenset(f"\\{b}{s}" for b in ("big", "Big", "bigg", "Bigg") for s in ("", "l", "r", "m"))

#: control symbols: backslash followed by one non-letter
KNOWN_SYMBOLS = frozenset({"\\\\", "\\,", "\\;", "\\:", "\\!", "\\ ", "\\{", "\\}", "\\|", "\\%"})

_TOKEN = re.compile(r"""
  (?P<cmd>\\[A-Za-z]+)
| (?P<csym>\\[^A-Za-z])
| (?P<num>[0-9]+(?:\.[0-9]+)?)
| (?P<letter>[A-Za-z])
| (?P<ws>[ \t\r\n\f]+)
| (?P<char>[-+*/=<>()\[\]{}|^_&,.;:~'])
""", re.VERBOSE)

_OPEN = {"{": "}", "(": ")", "[": "]"}


@dataclass(frozen=True, slots=True)
class Tok:
    """One token: ``kind`` is cmd, sym (control symbol), num, letter or char; ``pos`` an offset."""

    kind: str
    text: str
    pos: int

    def __repr__(self):  # pragma: no cover - debugging aid
        return f"Tok({self.kind},{self.text!r}@{self.pos})"


class Where:
    """Turns offsets in a math text into ``file:line:column`` for error messages.

    ``text`` is the full source (a file) and ``base`` the offset of the math text in it, so the
    positions reported are those of the file.
    """

    __slots__ = ("file", "label", "text", "base", "_lines")

    def __init__(self, file=None, label=None, text="", base=0):
        self.file = file
        self.label = label
        self.text = text
        self.base = base
        self._lines = None

    def line_col(self, offset):
        """1-based (line, column) of ``offset`` in the math text."""
        import bisect

        if self._lines is None:
            self._lines = [i for i, ch in enumerate(self.text) if ch == "\n"]
        at = self.base + max(offset, 0)
        line = bisect.bisect_left(self._lines, at)
        start = self._lines[line - 1] + 1 if line > 0 else 0
        return line + 1, at - start + 1

    def error(self, message, offset=None, cls=ParseError):
        """A :class:`ParseError` at ``offset`` (None: no position)."""
        if offset is None:
            return cls(message, file=self.file, label=self.label)
        line, col = self.line_col(offset)
        file = self.file if self.file is not None else "<math>"
        return cls(message, file=file, label=self.label, line=line, column=col)


#: what to write instead of a control sequence the reader does not take
_UNKNOWN = "not in the reader's notation, see docs/CLAIMS_FILE.md, 'The notation the reader takes'"
_UNKNOWN_HINTS = {
    "mathtt": "typewriter letters are not read: write the name without \\mathtt",
    **{w: "a quantifier: state it as a claim of kind statement (quantifier = \"forall\" or \"exists\")"
       for w in ("forall", "exists")},
    **{w: "a list or a series is no expression: state each term" for w in ("dots", "ldots", "cdots")},
    **{w: "sums, products and integrals are not read: state the closed form" for w in ("sum", "prod", "int")},
}


def _show(ch):
    return repr(ch) if ch.isprintable() else f"U+{ord(ch):04X}"


def tokenize(text: str, where: Where) -> list[Tok]:
    """Tokens of ``text``, whitespace dropped; raises :class:`ParseError` on anything not allowed."""
    if not isinstance(text, str):
        raise where.error(f"math text must be a string, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise where.error(f"math text is {len(text)} characters long, more than {MAX_LENGTH}", 0)
    nul = text.find("\x00")
    if nul >= 0:
        raise where.error("NUL byte in math text", nul)
    toks: list[Tok] = []
    depth = 0
    stack: list[tuple[str, int]] = []
    pos, n = 0, len(text)
    match = _TOKEN.match
    while pos < n:
        m = match(text, pos)
        if m is None:
            raise where.error(f"character {_show(text[pos])} is not allowed in math", pos)
        kind = m.lastgroup
        tx = m.group()
        if kind == "ws":
            pos = m.end()
            continue
        if kind == "cmd" and tx in SIZING:
            pos = m.end()  # \bigl( is (: a size, not a construct of its own
            continue
        if kind == "cmd" and tx in ("\\SI", "\\qty"):
            unit = _SI_UNIT.match(text, pos)
            if unit is not None:  # \SI{3}{\milli\second}: {3 \cdot 10^{-3}}
                toks.extend(_si_tokens(unit, where))
                pos = unit.end()
                continue
        if kind == "cmd" and tx in ("\\imath", "\\jmath"):
            toks.append(Tok("letter", tx[1], pos))  # a dotless letter is the letter
            pos = m.end()
            continue
        if kind == "cmd":
            if tx[1:] not in KNOWN_COMMANDS:
                raise where.error(f"unknown control sequence {tx} ({_UNKNOWN_HINTS.get(tx[1:], _UNKNOWN)})", pos)
        elif kind == "csym":
            if tx not in KNOWN_SYMBOLS:
                raise where.error(f"unknown control sequence {tx!r}", pos)
        elif kind == "num":
            digits = len(tx) - ("." in tx)
            if digits > MAX_DIGITS:
                raise where.error(f"number with {digits} digits, more than {MAX_DIGITS}", pos)
        elif kind == "char":
            if tx in _OPEN:
                stack.append((tx, pos))
                depth += 1
                if depth > MAX_DEPTH:
                    raise where.error(f"nesting deeper than {MAX_DEPTH}", pos)
            elif tx in ")]}":
                if tx == "}":
                    # braces must balance exactly; ( ) [ ] may be half-open intervals in text,
                    # the converter checks them where they are used
                    while stack and stack[-1][0] != "{":
                        stack.pop()
                        depth -= 1
                    if not stack:
                        raise where.error("unbalanced '}'", pos)
                    stack.pop()
                    depth -= 1
                elif stack and stack[-1][0] == {")": "(", "]": "["}[tx]:
                    stack.pop()
                    depth -= 1
        toks.append(Tok(kind, tx, pos))
        pos = m.end()
    for opener, at in stack:
        if opener == "{":
            raise where.error("unbalanced '{' (no closing '}')", at)
    return _operator_names(toks, where) if any(t.text in ("\\operatorname", "\\mathrm") for t in toks) else toks


#: ``\SI{number}{unit}`` whose unit holds siunitx macros (``\milli\second``)
_SI_UNIT = re.compile(r"\\(?:SI|qty)\s*\{([^{}\\]*)\}\s*\{([^{}]*\\[^{}]*)\}")


def _si_tokens(m, where):
    """The tokens of ``{number \\cdot 10^{scale}}`` for a quantity with siunitx units, the
    value in the unit without its prefixes (:func:`~.printed.read_printed`)."""
    from ...errors import ParseError
    from .printed import read_printed

    try:
        canonical = read_printed(m.group())
    except ParseError as exc:
        why = str(exc).splitlines()[0].split("(", 1)[-1].rstrip(")")
        raise where.error(f"{m.group()[:60]} is no quantity the reader takes ({why})", m.start()) from None
    mant, _, exp = str(canonical).partition("e")
    at = m.start()
    out = [Tok("char", "{", at)] + [Tok(t.kind, t.text, at) for t in tokenize(mant, where)]
    if exp:
        out += [Tok("cmd", "\\cdot", at), Tok("num", "10", at), Tok("char", "^", at), Tok("char", "{", at)]
        out += [Tok("char", "-", at)] if exp.startswith("-") else []
        out += [Tok("num", exp.lstrip("-"), at), Tok("char", "}", at)]
    return out + [Tok("char", "}", at)]


def _operator_names(toks, where):
    """``\\operatorname{Im}`` is ``\\Im``, ``\\operatorname{sgn}`` is ``\\sgn`` ...: one token for
    each of :data:`~.tables.OPERATOR_NAMES`; any other name is refused, naming it."""
    from .tables import OPERATOR_NAMES

    out, i, n = [], 0, len(toks)
    while i < n:
        tk = toks[i]
        end = _upright_function(toks, i) if tk.text == "\\mathrm" else 0
        if end:
            out.append(Tok("cmd", "\\sign", tk.pos))
            i = end
            continue
        if tk.text != "\\operatorname":
            out.append(tk)
            i += 1
            continue
        k = i + 2
        while k < n and toks[k].kind == "letter":
            k += 1
        name = "".join(t.text for t in toks[i + 2:k])
        if i + 1 >= n or toks[i + 1].text != "{" or k >= n or toks[k].text != "}" or not name:
            raise where.error("\\operatorname needs a name in braces, such as \\operatorname{Im}", tk.pos)
        if name not in OPERATOR_NAMES:
            raise where.error(f"\\operatorname{{{name}}} is no function the reader knows (write one of "
                              f"{', '.join(sorted(OPERATOR_NAMES))})", tk.pos)
        out.append(Tok("cmd", OPERATOR_NAMES[name], tk.pos))
        i = k + 1
    return out


#: what may stand between an upright sign and the single name it is applied to
_THIN = frozenset({"\\,", "\\;", "\\:", "\\!", "\\ ", "~"})


def _upright_function(toks, i):
    """The end (past ``}``) of ``\\mathrm{sign}`` (or ``sgn``) at ``i`` followed by its argument,
    a parenthesis or a single name (``\\mathrm{sgn}\\,\\sigma``, as ``\\sgn\\sigma`` is read), the
    sign function as many papers print it, else 0 (``x_{\\mathrm{sign}}`` is a label)."""
    k = i + 2
    while k < len(toks) and toks[k].kind == "letter":
        k += 1
    name = "".join(t.text for t in toks[i + 2:k])
    if not (i + 1 < len(toks) and toks[i + 1].text == "{" and name in ("sign", "sgn")
            and k + 1 < len(toks) and toks[k].text == "}"):
        return 0
    if toks[k + 1].text in ("(", "\\left", "\\bigl", "\\Bigl"):
        return k + 1
    if i and toks[i - 1].text in ("_", "^"):
        return 0
    a = k + 1
    while a < len(toks) and toks[a].text in _THIN:
        a += 1
    word = toks[a].text[1:] if a < len(toks) else ""
    named = a < len(toks) and (toks[a].kind == "letter" or word in GREEK or word in ACCENTS or word in FONTS)
    return k + 1 if named else 0
