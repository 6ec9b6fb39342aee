"""Where a claim stands in the paper's unmarked LaTeX.

A location (``at`` in the claims file) is one of

* ``{label = "eq:x"}``: the labelled display, or the labelled row of a multi-row display;
  ``row = k`` picks the k-th row (1-based, -1 the last) of the display the label is on;
* ``{after = "a phrase"}``: the first display after the phrase (whitespace-insensitive, it must
  occur exactly once); with ``math = "\\omega_p = ..."`` the snippet inside math after the phrase
  (inline math included);
* ``{before = "eq:x"}``: the display just before the one carrying the label;
* ``{sentence = "...", latex = "..."}``: a prose claim, the statement written in LaTeX, the
  sentence it comes from checked to be in the paper.

The displays are found by :class:`dsm_symbolic.reading.latex.LatexDocument` (labels and its anchors:
``after_text``, ``inline``, ``before_label``); the rows are read with the paper's notation
(:class:`~.mathtext.Notation`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ...errors import LabelNotFound, ParseError
from .schema import ClaimsFileError, show


@dataclass(frozen=True)
class AnchorSpec:
    """An anchor in the form :class:`~dsm_symbolic.reading.latex.LatexDocument` resolves
    (``kind`` is ``after_text``, ``inline`` or ``before_label``)."""

    kind: str
    label: str | None = None
    text: str | None = None
    math: tuple = ()


def anchor_for(at):
    """The document anchor of a location, or None for a label or a sentence."""
    if "after" in at:
        if "math" in at:
            return AnchorSpec("inline", text=at["after"], math=(at["math"],))
        return AnchorSpec("after_text", text=at["after"])
    if "before" in at:
        return AnchorSpec("before_label", label=at["before"])
    return None


@dataclass
class Located:
    """The math at a location: its chains (continuation rows joined), LaTeX and position."""

    chains: list
    latex: str
    where: str
    line: int


def _flex(snippet):
    return re.compile(r"\s*".join(re.escape(c) for c in snippet.split()))


def sentence_line(doc, sentence, where):
    """Line of the unique occurrence of ``sentence`` in the paper (whitespace-insensitive)."""
    hits = list(_flex(sentence).finditer(doc.clean))
    if not hits:
        raise LabelNotFound(f"{where}: sentence {show(sentence)} is not in the paper")
    if len(hits) > 1:
        raise ClaimsFileError(f"{where}: sentence {show(sentence)} occurs {len(hits)} times in the paper")
    return doc.where.line_col(hits[0].start())[0]


#: what joins several relations in one row: ``,``, ``;``, ``\quad``, ``\qquad``, ``\text{and}``
_SEPARATOR = re.compile(r"[,;]|\\q?quad(?![A-Za-z])|\\(?:text|textrm|mathrm|mbox)\s*\{\s*and\s*\}")
_WORD = re.compile(r"\\(?:[A-Za-z]+|.)")
#: a relation or connective at the start or the end of a piece: the piece is part of its
#: neighbour's chain (``x > 0 \quad\Rightarrow\quad y > 0``)
_REL_START = re.compile(r"^(?:=|<|>|:=|\\(?:le|leq|ge|geq|lt|gt|ne|neq|equiv|approx|in|triangleq|coloneqq"
                        r"|Rightarrow|Longrightarrow|Leftrightarrow|Longleftrightarrow|iff|implies|land"
                        r"|wedge|lor|vee)(?![A-Za-z]))")
_REL_END = re.compile(r"(?:=|<|>|\\(?:le|leq|ge|geq|lt|gt|ne|neq|equiv|approx|in|triangleq|coloneqq"
                      r"|Rightarrow|Longrightarrow|Leftrightarrow|Longleftrightarrow|iff|implies|land"
                      r"|wedge|lor|vee))$")
_CLOSING = " \t\n.,;~"


def row_pieces(text):
    """Pieces of ``text`` between separators outside every group (``{}``, ``()``, ``[]``,
    ``\\left..\\right``, ``\\{..\\}``), closing punctuation and spacing stripped, a piece that
    starts or ends with a relation or connective joined to its neighbour."""
    text = re.sub(r"\\label\s*\{[^{}]*\}|\\(?:nonumber|notag)(?![A-Za-z])", " ", text)
    depth, cuts, i = 0, [], 0
    while i < len(text):
        m = _SEPARATOR.match(text, i) if depth == 0 else None
        if m is not None:
            cuts.append((m.start(), m.end()))
            i = m.end()
            continue
        ch = text[i]
        if ch == "\\":
            w = _WORD.match(text, i).group()
            depth += w in ("\\left", "\\lbrace", "\\{")
            depth -= w in ("\\right", "\\rbrace", "\\}")
            i += len(w)
            continue
        depth += ch in "{(["
        depth -= ch in "})]"
        i += 1
    pieces, a = [], 0
    for s0, e0 in cuts + [(len(text), len(text))]:
        piece = re.sub(r"(?<!\\)\\[,;!: ]", " ", text[a:s0]).strip(_CLOSING)  # not the row break \\
        a = e0
        if not piece:
            continue
        if pieces and (_REL_START.match(piece) or _REL_END.search(pieces[-1])):
            pieces[-1] = f"{pieces[-1]} {piece}"
        else:
            pieces.append(piece)
    return pieces


#: a piece that states where the equation before it holds: ``(a > \\Delta)``, ``\\text{for } a > 0``
_CONDITION = re.compile(r"^(?:\\left)?\((?P<inner>.*)(?:\\right)?\)$|^\\(?:text|textrm|mbox)\s*\{\s*(?:for|if|when|where)\b",
                        re.S)
_RELATION_IN = re.compile(r"[<>]|\\(?:le|leq|ge|geq|lt|gt|ne|neq|leqslant|geqslant|in)(?![A-Za-z])")


def _condition(piece):
    """Is ``piece`` a side condition of the equation before it (``(a > \\Delta)``,
    ``\\text{for } a > 0``), not an equation of its own?  A parenthesis around the whole piece
    that holds an inequality, or a piece that starts with "for", "if", "when" or "where"."""
    m = _CONDITION.match(piece.strip())
    if m is None:
        return False
    inner = m.group("inner")
    if inner is None:
        return True
    depth = 0
    for ch in inner:  # the parenthesis opened first must close last
        depth += ch == "("
        depth -= ch == ")"
        if depth < 0:
            return False
    return bool(_RELATION_IN.search(inner)) and "=" not in inner


def _row_chains(notation, text, where):
    """The equations of one row: its pieces between top-level separators when each is a
    relation (``a = b ,\\qquad c = d.``, ``a = b \\quad\\text{and}\\quad c = d``), else the row
    itself read as one chain.  A piece that is a side condition of the equation before it
    (``N(a) = \\frac{4M}{\\pi a} \\quad (a > \\Delta)``, :func:`_condition`) is no equation: it is
    left out (state it as the claim's ``assume``)."""
    from ...errors import ParseError

    pieces = row_pieces(text)
    if len(pieces) > 1:
        kept = [pieces[0]] + [p for p in pieces[1:] if not _condition(p)]
        if len(kept) < len(pieces):
            pieces = kept
            text = " ,\\qquad ".join(pieces)
    first = None
    if len(pieces) > 1:
        try:
            chains = [notation.chain(p, f"{where}, equation {j + 1}") for j, p in enumerate(pieces)]
        except ParseError as exc:
            first = exc
        else:
            if all(ch.relations and ch.leading is None for ch in chains):
                return chains
    try:
        return [notation.chain(text, where)]
    except ParseError:
        if first is not None:
            raise first from None
        raise


def read_rows(notation, rows, where):
    """Chains of the given row texts; a row starting with a relation continues the one before."""
    chains = []
    for k, text in enumerate(rows):
        row = _row_chains(notation, text, f"{where}, row {k + 1}")
        ch = row[0]
        if len(row) > 1:
            chains.extend(row)
            continue
        if ch.leading is not None:
            if not chains:
                raise ClaimsFileError(f"{where}: the first row starts with {ch.leading}")
            prev = chains[-1]
            prev.parts = list(prev.parts) + list(ch.parts)
            prev.relations = list(prev.relations) + [ch.leading] + list(ch.relations)
            continue
        if not ch.relations and chains and chains[-1].relations and _CONTINUED_SUM.match(text):
            # a row ``&\quad + B u`` continues the sum that ends the row before
            prev = chains[-1]
            prev.parts = list(prev.parts[:-1]) + [prev.parts[-1] + ch.parts[0]]
            continue
        chains.append(ch)
    return chains


#: a row that starts with ``+`` or ``-`` (after ``&`` and spacing): the continuation of a sum
_CONTINUED_SUM = re.compile(r"[\s&]*(?:\\(?:q?quad|[,;:! ])\s*)*[+-]")


def _with_continued(notation, env, k, where):
    """Row ``k`` of a display and, if it continues the rows before it (``&= ...``), those rows
    back to the one that starts its equation: the row ``&= X`` of ``a &= b \\ &= X`` is the
    chain ``a = b = X``."""
    first = k
    while first > 0 and _starts_with_relation(notation, env[first], where):
        first -= 1
    return env[first:k + 1]


def _starts_with_relation(notation, text, where):
    from ...errors import ParseError

    try:
        return notation.chain(text, where, check=False).leading is not None
    except ParseError:
        return False


def _not_found(where, at):
    if "label" in at:
        return LabelNotFound(f"{where}: label {show(at['label'])} is not in the paper")
    if "before" in at:
        return LabelNotFound(f"{where}: label {show(at['before'])} (before) is not in the paper")
    what = (f"math {show(at['math'])} after " if "math" in at else "a display after ")
    return LabelNotFound(f"{where}: {what}{show(at['after'])} is not in the paper")


def locate(doc, notation, cid, at, kind=None):
    """Resolve a claim's location into :class:`Located` (errors name the claim and location).
    For an ``extremum`` claim a printed head ``\\min_{x} f =`` (``\\max``, ``\\inf``, ``\\sup``,
    with ``\\limits``) is the claim's ``of`` and ``over``, not an expression: the value after it
    is what the location holds (:func:`_without_extremum_head`)."""
    where = f"claim {cid}"
    if "number" in at:
        return _number_after(doc, notation, at, where)
    if "sentence" in at:
        line = sentence_line(doc, at["sentence"], where)
        ch = notation.chain(at["latex"], f"{where}.at.latex")
        return Located([ch], at["latex"], f"prose, line {line}", line)
    key = at.get("label") or cid
    try:
        disp = doc.display(key)
    except ParseError as exc:
        if isinstance(exc, LabelNotFound):
            raise _not_found(where, at) from None
        if "on a table" in str(exc):
            raise ClaimsFileError(f"{where}: label {show(key)} is on a table: use kind = \"table\"") from None
        raise
    rows = list(disp.rows)
    env = list(disp.environment.rows)
    if kind == "extremum":
        rows, env = [_without_extremum_head(r) for r in rows], [_without_extremum_head(r) for r in env]
    if "row" in at:
        k = at["row"]
        if not (1 <= k <= len(env) or -len(env) <= k <= -1):
            raise ClaimsFileError(f"{where}.at.row: {k} is not a row of {show(key)} "
                                  f"({len(env)} rows)")
        rows = [env[k - 1 if k > 0 else k]]
    if len(rows) == 1 and len(env) > 1 and rows[0] in env:
        rows = _with_continued(notation, env, env.index(rows[0]), where)
    chains = read_rows(notation, rows, where)
    if "equation" in at:
        k = at["equation"]
        if not (1 <= abs(k) <= len(chains)):
            raise ClaimsFileError(f"{where}.at.equation: {k} is not one of the {len(chains)} equations")
        chains = [chains[k - 1 if k > 0 else k]]
    if "label" in at:
        pos = (f"{at['label']}" + (f", row {at['row']}" if "row" in at else "")
               + (f", eq. {at['equation']}" if "equation" in at else ""))
    else:
        pos = f"line {disp.line}"
    return Located(chains, " \\\\\n".join(rows), pos, disp.line)


_EXTREMUM_HEAD = re.compile(r"^\s*(?:&\s*)?\\(?:min|max|inf|sup)(?![A-Za-z])(?:\s*\\limits)?\s*_")


def _without_extremum_head(row):
    """``row`` without a leading ``\\min_{x} f =`` (its first top-level ``=`` and what stands
    before it), or ``row`` itself."""
    if not _EXTREMUM_HEAD.match(row):
        return row
    depth = 0
    for i, ch in enumerate(row):
        depth += ch in "{(["
        depth -= ch in "})]"
        if ch == "=" and depth == 0:
            return row[i + 1:]
    return row


def _number_after(doc, notation, at, where):
    """``{sentence = "...", number = k}``: the k-th printed number after the sentence, in its
    paragraph (prose or math: ``0.012``, ``$1.2\\cdot10^{-2}$``, ``\\num{1.2e-2}``), read from
    the paper itself, so that an edit of the printed digits is seen."""
    hit, end, _ = number_after(doc, at, where)
    text = hit.group()
    line = doc.where.line_col(end + hit.start())[0]
    from ..latex.printed import read_printed

    try:  # the number as printed, read once: 5\,\%, \num{5}\%, \SI{5}{\percent} are 5e-2
        read = str(read_printed(text))
    except ParseError:
        read = text
    return Located([notation.chain(read, f"{where}.at.number")], text, f"prose, line {line}", line)


def number_after(doc, at, where, what=""):
    """``(match, offset, tail)``: the ``at["number"]``-th printed number after the sentence
    ``at["sentence"]`` in its paragraph (``tail``, the paragraph's text after the sentence in
    the unmarked LaTeX, which starts at ``offset``); a one-line error (ending in ``what``) when
    the paragraph prints fewer numbers."""
    from ..latex.printed import NUMBER_IN_TEXT

    sentence_line(doc, at["sentence"], where)  # there, once
    end = _flex(at["sentence"]).search(doc.clean).end()
    stop = re.search(r"\n\s*\n", doc.clean[end:])
    tail = doc.clean[end:end + (stop.start() if stop else len(doc.clean))]
    hits = list(NUMBER_IN_TEXT.finditer(tail))
    k = at["number"]
    if len(hits) < k:
        raise ClaimsFileError(f"{where}.at.number: {len(hits)} printed number(s) after the sentence "
                              f"{show(at['sentence'])} in its paragraph, not {k}{what}")
    return hits[k - 1], end, tail


def side(located, spec, where, default="rhs"):
    """One side of the (single) chain of a location: ``side = "lhs" | "rhs" | "2"``."""
    if len(located.chains) != 1:
        raise ClaimsFileError(f"{where}: the location holds {len(located.chains)} equations; "
                              "pick one with at.row or at.equation")
    parts = located.chains[0].parts
    s = spec.get("side", default)
    if s == "lhs":
        return parts[0]
    if s == "rhs":
        return parts[-1]
    if s.isdigit() and 1 <= int(s) <= len(parts):
        return parts[int(s) - 1]
    raise ClaimsFileError(f"{where}.side: {show(s)} is not lhs, rhs or a part number 1..{len(parts)}")
