"""What a draft reads from a paper: its math items, names, stated conditions, example values.

Everything is read by ``dsm lint``'s reader (:func:`dsm_symbolic.verdicts.lint.reader.read_paper`: every
display and inline relation, macros expanded, names kept apart) and the document reader
(:class:`dsm_symbolic.reading.latex.LatexDocument`: inline math without a relation, tables); nothing of
the paper is evaluated.  A name here is the reader's name for it (``\\omega_p`` is ``omega_p``,
``\\hat\\sigma_{\\mathrm{ST}}`` is ``sigmahat_ST``), which is also the key under which a claims
file's notation looks a printed name up, so a draft declares each symbol under that name.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import sympy as sp

from ...errors import ParseError
from ..latex.document import LatexDocument
from ..latex.convert import parse_chain
from ..latex import names as N
from ...verdicts.lint import functions as F
from ...verdicts.lint import reader as R

#: the assumption a stated condition gives a name
_SIGN = {(">", 0): "positive", ("<", 0): "negative", ("\\ge", 0): "nonnegative",
         ("\\le", 0): "nonpositive", ("\\neq", 0): "nonzero"}
_NAME_OK = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}\Z")
#: several names sharing one condition: ``M, k_1, k_2 > 0``
_SHARED = re.compile(r"^(?P<names>[^<>=]+?)\s*(?P<rel>>|<|\\geq?|\\leq?)\s*0\s*[.,]?\s*$")
_EXAMPLE_SECTION = re.compile(r"\\section\*?\s*\{[^{}]*(?:Example|Simulation|Numerical)[^{}]*\}", re.I)
_LABEL = re.compile(r"\\label\s*\{[^{}]*\}")


@dataclass
class Value:
    """A number the paper gives a name (``$K = 1$``), where it gives it."""

    name: str
    value: sp.Rational
    printed: str
    offset: int
    paragraph: int
    line: int


@dataclass
class Scan:
    """One paper as a draft sees it."""

    file: str
    doc: LatexDocument
    paper: R.Paper
    names: set = field(default_factory=set)           # every symbol name the math uses
    assume: dict = field(default_factory=dict)        # name -> assumption (from stated conditions)
    why: dict = field(default_factory=dict)           # name -> the condition as printed, with its line
    values: list = field(default_factory=list)        # Value, in file order
    inline_exprs: list = field(default_factory=list)  # (offset, latex, expr) of inline math without a relation
    example_start: int = -1                            # offset of the example section, if any
    notation: object = None                            # the reader's notation, when it knows more functions
    imaginary_unit: str = "i"                          # "j" when the paper says j is the imaginary unit
    laplace: str = "s"                                 # the paper's Laplace letter as printed ("p": read as s)

    def admits(self, name, q):
        """Does the sign condition the paper states for ``name`` admit the number ``q``?"""
        sign = {"positive": lambda q: q > 0, "negative": lambda q: q < 0, "nonnegative": lambda q: q >= 0,
                "nonpositive": lambda q: q <= 0, "nonzero": lambda q: q != 0}.get(self.assume.get(name), lambda q: True)
        return sign(q)

    def example(self, name):
        """The value a name is given in the example section (else the first one), or None."""
        vals = [v for v in self.values if v.name == name and self.admits(name, v.value)]
        if not vals:
            return None
        later = [v for v in vals if self.example_start >= 0 and v.offset >= self.example_start]
        return (later or vals)[0]

    def stated(self, name):
        """Every value the paper gives ``name``."""
        return [v for v in self.values if v.name == name]

    def values_near(self, offset, paragraph):
        """The numbers given in the paragraph of ``offset``, before it (the last one per name)."""
        out = {}
        for v in self.values:
            if v.paragraph == paragraph and v.offset < offset:
                out[v.name] = v
        return out

    def line_of(self, offset):
        return self.doc.where.line_col(offset)[0]


def read(path) -> Scan:
    """Read ``path`` (a one-line :class:`~dsm_symbolic.errors.ParseError` if it is not LaTeX)."""
    paper = R.read_paper(path)
    doc = LatexDocument.from_file(path, anchors={})
    if "\\begin" not in doc.clean and "$" not in doc.text:
        raise ParseError(f"{path}: no LaTeX math in the file")
    sc = Scan(file=str(path), doc=doc, paper=paper)
    _laplace_letter(sc)
    _reread_with_functions(sc)
    _imaginary_unit(sc)
    _in_s(sc, (it.chain for it in paper.items))
    m = _EXAMPLE_SECTION.search(doc.clean)
    sc.example_start = m.start() if m else -1
    for it in paper.items:
        if it.chain is None and it.problem.startswith("unknown notation"):
            # lint refuses a macro the paper does not define (``\\sign``); the reader knows it
            try:
                it.chain, it.problem = parse_chain(it.latex, symbols=R._PlainNames()), ""
            except ParseError:
                pass
    for it in paper.items:
        if it.chain is None:
            continue
        for p in it.chain.parts:
            if isinstance(p, sp.Basic):
                sc.names |= {str(s) for s in p.free_symbols}
    _conditions(sc)
    _values(sc)
    _inline_expressions(sc)
    sc.names = {n for n in sc.names if _NAME_OK.match(n)}
    return sc


#: a display's left side ``P(s) =``, ``W_{\mathrm{a}}(s) =``: a function of the Laplace variable
#: (``{L}`` its letter: ``s``, or the paper's, :func:`_laplace_letter`)
_TF_HEAD = r"^\s*([A-Z])(?:\s*_\s*\{?\s*(?:\\mathrm\s*\{)?[A-Za-z0-9]+\}?\}?)?\s*\(\s*{L}\s*\)\s*="


def _laplace_letter(sc):
    """A paper that writes its Laplace variable as another letter (``G_{\\mathrm{o}}(p) =
    ...``, ``H(\\lambda) = ...``: the letter ``dsm lint`` reads,
    :func:`dsm_symbolic.verdicts.lint.functions.laplace_letter`) and uses no name ``s``: the
    draft reads that letter as ``s`` (:func:`_in_s`), the variable its matchers and the claims
    file's models know, and declares the letter (a ``transfer_function`` claim reads the
    function's argument as ``s``)."""
    letter = F.laplace_letter([it.latex for it in sc.paper.items if it.kind == "display"])
    uses_s = any(sp.Symbol("s") in p.free_symbols for it in sc.paper.items if it.chain is not None
                 for p in it.chain.parts if isinstance(p, sp.Basic))
    if letter in ("p", "\\lambda") and not uses_s:
        sc.laplace = letter


def _in_s(sc, chains):
    """The chains with the paper's Laplace letter (``p``) read as ``s``."""
    if sc.laplace == "s":
        return
    rep = {sp.Symbol(sc.laplace.lstrip("\\")): sp.Symbol("s")}
    for ch in chains:
        if ch is not None:
            ch.parts = [p.xreplace(rep) if isinstance(p, sp.Basic) else p for p in ch.parts]


def _reread_with_functions(sc):
    """Read again, as function calls, the names the paper defines as transfer functions
    (``P(s) = ...``): the library's notation knows only ``G`` and ``N`` as functions, so
    ``P(s)`` would read as the product ``P s``, and ``W(j\\omega)`` as ``W j omega``."""
    head = re.compile(_TF_HEAD.replace("{L}", re.escape(sc.laplace)))
    bases = {m.group(1) for it in sc.paper.items if it.kind == "display"
             for m in [head.match(it.latex)] if m} - N.DEFAULT.function_bases
    if not bases:
        return
    notation = N.Notation({}, {}, N.DEFAULT.parameters, N.DEFAULT.function_bases | frozenset(bases))
    sc.notation = notation
    call = re.compile(r"(?<![A-Za-z\\])(?:" + "|".join(sorted(bases)) + r")\s*(?:_\s*\{[^{}]*(?:\{[^{}]*\}[^{}]*)*\}\s*|_\s*[A-Za-z0-9]\s*)?(?:\\left\s*)?\(")
    for it in sc.paper.items:
        if not call.search(it.latex) or R._APPROX.search(it.latex):
            continue
        try:
            it.chain, it.problem = parse_chain(re.sub(r"\\coloneqq(?![A-Za-z])", ":=", it.latex), symbols=notation), ""
        except ParseError:
            pass


_J_UNIT = re.compile(r"\$\s*(?:\\mathrm\s*\{\s*j\s*\}|j)\s*\$,?\s*(?:is\s+|denotes\s+|for\s+)?the\s+imaginary\s+unit"
                     r"|imaginary\s+unit,?\s*\$\s*j\s*\$|\$\s*j\s*=\s*\\sqrt\s*\{\s*-\s*1\s*\}\s*\$")


def _imaginary_unit(sc):
    """``with $j$ the imaginary unit``, or the paper's own use of ``j`` as ``dsm lint`` reads it
    (``W(j\\Omega)`` of a ``W(s)`` it defines, ``\\alpha + j\\beta`` beside it, ``s = j\\omega``,
    never ``x_j``: :func:`dsm_symbolic.verdicts.lint.functions.imaginary_unit`): ``j`` is read as
    ``i`` (the unit the draft's matchers know), and the draft declares ``imaginary_unit = "j"``
    so that ``dsm check`` reads it so too."""
    if not (_J_UNIT.search(sc.doc.text) or sc.paper.imag == "j"):
        return
    sc.imaginary_unit = "j"
    j, i = sp.Symbol("j"), sp.Symbol("i")
    for it in sc.paper.items:
        if it.chain is not None:
            it.chain.parts = [p.subs(j, i) if isinstance(p, sp.Basic) else p for p in it.chain.parts]


def _conditions(sc):
    """Assumptions from the stated sign conditions (``$\\mu > 0$``, ``$M, k_1, k_2 > 0$``)."""
    for f in sc.paper.facts:
        if isinstance(f, sp.Ne) or len(f.free_symbols) != 1:
            continue
        (sym,) = f.free_symbols
        rel = f.rel_op
        lhs_sym = f.lhs == sym
        other = f.rhs if lhs_sym else f.lhs
        if other != 0:
            continue
        op = {">": ">", "<": "<", ">=": "\\ge", "<=": "\\le"}[rel]
        if not lhs_sym:
            op = {">": "<", "<": ">", "\\ge": "\\le", "\\le": "\\ge"}[op]
        sc.assume.setdefault(str(sym), _SIGN[(op, 0)])
    for f in sc.paper.facts:
        if isinstance(f, sp.Ne) and f.rhs == 0 and isinstance(f.lhs, sp.Symbol):
            sc.assume.setdefault(str(f.lhs), "nonzero")
    for it in sc.paper.items:
        if it.kind != "inline" or it.chain is not None:
            continue
        m = _SHARED.match(it.latex)
        if not m or "," not in m.group("names"):
            continue
        op = {">": ">", "<": "<", "\\ge": "\\ge", "\\geq": "\\ge", "\\le": "\\le", "\\leq": "\\le"}[m.group("rel")]
        for piece in m.group("names").split(","):
            sym = _one_symbol(piece)
            if sym is not None:
                sc.assume.setdefault(str(sym), _SIGN[(op, 0)])
                sc.why.setdefault(str(sym), f"${it.latex}$ (line {it.line})")
    for it in sc.paper.items:
        if it.fact:
            for s in sorted({str(x) for p in it.chain.parts if isinstance(p, sp.Basic) for x in p.free_symbols}):
                sc.why.setdefault(s, f"${it.latex}$ (line {it.line})")


def _one_symbol(text):
    try:
        ch = parse_chain(text, symbols=R._PlainNames())
    except ParseError:
        return None
    if ch.relations or not isinstance(ch.parts[0], sp.Symbol):
        return None
    return ch.parts[0]


def _values(sc):
    """Numbers given to names in inline math: ``$K = 1$``, ``$y = 0.72 x = 21.9$`` (the printed
    number), ``$\\tau \\in \\{0.01, 0.1\\}$`` (each member)."""
    for it in sc.paper.items:
        if it.kind != "inline":
            continue
        ch = it.chain
        if "\\in" in it.latex:
            _set_values(sc, it)
            continue
        if ch is None:
            continue
        if not ch.relations or any(r != "=" for r in ch.relations) or ch.part_limits:
            continue
        head = ch.parts[0]
        last = ch.parts[-1]
        if not isinstance(head, sp.Symbol) or not (isinstance(last, sp.Expr) and last.is_Rational):
            continue
        if len(ch.parts) > 2 and not it.defining:
            continue
        printed = R.part_latex(ch, len(ch.parts) - 1)
        sc.values.append(Value(str(head), last, printed, it.offset, it.paragraph, it.line))


_SET = re.compile(r"^\s*(?P<name>\\?[A-Za-z]+(?:_\{?[A-Za-z0-9]+\}?)?)\s*\\in\s*\\(?:lbrace|\{)(?P<items>[^{}]*?)\\(?:rbrace|\})\s*$")


def derived(sc):
    """{name: line} of the names the paper derives: an equation ``X = e`` (``\\Omega_0 =
    1/\\sqrt{T\\varepsilon}``) whose right side is in other names, each of which the paper gives
    a number (not where the prose says an extremum is attained: "is largest when $x = y$").  A
    number printed for such a name is a result to check, not an example value."""
    given = {v.name for v in sc.values}
    for it in sc.paper.items:  # a constant in closed form (\\gamma := 2\\Gamma(5/4)/...) is given too
        ch = it.chain
        if ch is not None and ch.relations and ch.relations[0] in ("=", ":=") and not ch.part_limits \
                and isinstance(ch.parts[0], sp.Symbol) and isinstance(ch.parts[1], sp.Expr) and ch.parts[1].is_number:
            given.add(str(ch.parts[0]))
    out = {}
    for it in sc.paper.items:
        ch = it.chain
        if ch is None or it.table or it.extremum or not ch.relations or ch.relations[0] not in ("=", ":=") or ch.part_limits:
            continue
        head, value = ch.parts[0], ch.parts[1]
        if not isinstance(head, sp.Symbol) or not isinstance(value, sp.Expr) or value.is_number:
            continue
        names = {str(x) for x in value.free_symbols}
        if str(head) not in names and names <= given - {str(head)}:
            out.setdefault(str(head), it.line)
    return out


def _set_values(sc, it):
    m = _SET.match(it.latex)
    if not m:
        return
    sym = _one_symbol(m.group("name"))
    if sym is None:
        return
    for piece in m.group("items").replace("\\,", " ").split(","):
        piece = piece.strip()
        if not piece:
            continue
        try:
            num = parse_chain(piece, symbols=R._PlainNames()).parts[0]
        except ParseError:
            return
        if isinstance(num, sp.Expr) and num.is_Rational:
            sc.values.append(Value(str(sym), num, piece, it.offset, it.paragraph, it.line))


def _inline_expressions(sc):
    """Inline math without a relation that reads as an expression (``$1/(\\tau s + 1)^3$``)."""
    for r in sc.doc._inlines:
        text = sc.doc.clean[r.start:r.stop]
        if R._HAS_RELATION.search(text) or len(text) > 200:
            continue
        try:
            ch = parse_chain(text, symbols=R._PlainNames())
        except ParseError:
            continue
        if ch.relations or not isinstance(ch.parts[0], sp.Expr):
            continue
        _in_s(sc, [ch])
        sc.inline_exprs.append((r.start, text, ch.parts[0]))


def prose_before(doc, offset, words=30):
    """The text just before ``offset`` (whitespace runs made single spaces)."""
    lo = max(0, offset - 400)
    return " ".join(doc.clean[lo:offset].split()[-words:])


def unique_phrase(doc, offset):
    """A phrase of the text just before ``offset`` that occurs once in the paper, ending
    right before the math there (for ``at = { after = ..., math = ... }``), or None."""
    toks = doc.clean[max(0, offset - 600):offset].split()
    if toks and toks[-1] in ("$", "\\(", "\\["):
        toks = toks[:-1]
    text = doc.clean
    flat = re.sub(r"\s+", "", text)
    for k in range(1, min(14, len(toks)) + 1):
        cand = toks[-k:]
        phrase = " ".join(cand)
        if "%" in phrase or "\\label" in phrase or "\\begin" in phrase:
            continue
        if flat.count(re.sub(r"\s+", "", phrase)) == 1 and len(phrase) >= 8:
            return phrase
    return None


def label_of(item):
    """The item's one label, or None."""
    return item.labels[0] if len(item.labels) == 1 else None


def display_text(doc, item):
    """The item's math as printed (labels dropped)."""
    return " ".join(_LABEL.sub(" ", item.latex).split())


def piece_index(sc, it):
    """``None`` for an item that is its labelled display's only equation; the 1-based index of
    its text among the display's equations (:func:`~dsm_symbolic.reading.claimsfile.locate.row_pieces`,
    the claims file's ``at.equation``) when the reader split a row of several; ``False`` when
    that index cannot be told (the texts do not match)."""
    label = label_of(it)
    if label is None:
        return None
    same = [d for d in sc.paper.items if d.kind == "display" and label_of(d) == label]
    if len(same) < 2:
        return None
    try:
        from ..claimsfile.locate import row_pieces

        pieces = row_pieces(sc.doc.display(label).latex)
    except Exception:  # noqa: BLE001 - a display the document reader does not address
        return False
    norm = [" ".join(x.split()).rstrip(" .,;") for x in pieces]
    mine = " ".join(it.latex.split()).rstrip(" .,;")
    hits = [k for k, x in enumerate(norm, 1) if x == mine]
    return hits[0] if len(hits) == 1 and len(pieces) == len(same) else False
