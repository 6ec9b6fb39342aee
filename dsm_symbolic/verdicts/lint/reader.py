"""What ``dsm lint`` reads from a paper: math items, relation chains, definitions, sign facts.

Every display equation (continuation rows ``&= ...`` joined to the row before, as
:meth:`dsm_symbolic.reading.latex.Display.chains` joins them) and every inline math region is an
*item*.  Items are read in the order of the file, by :func:`dsm_symbolic.reading.latex.parse_chain`
with a symbol table that keeps every name apart and gives it no assumptions (the paper's own
names, not those of any other paper), after the paper's argument-free macros are expanded.

Definitions are what the paper defines, in force from where it defines them:

* ``x := e`` and ``x \\coloneqq e`` anywhere (``\\tilde f := f\\tau``);
* ``x = e`` (the first step of an inline chain) when the sentence before it says ``with``,
  ``where``, ``set``, ``let``, ``define``, ``denote``, ``choose``, ``for``, ``if``, ``when``,
  ``substituting``, ``inserting``, ``assume`` or ``given`` (``we set $f = -40$``), and the left
  side is a plain name (no argument: ``x(t) = ...`` is an equation, not a definition).  A
  condition read as a definition is harmless for refutation: a step true for all values of a
  name is true for the one given.  Not a definition: the equation where the prose says an
  extremum is attained ("is largest when $x = y$", :func:`.roles.extremum`), and a number for
  a name the paper derived before, which the values in force determine (a value to check).

A definition with a symbolic value (``\tilde f := f\tau``) holds from where it is made to
the end of its section; one that gives a name a number holds in its paragraph only.  Macros
hold from where the file defines them to the end of their group or environment (a
``\\renewcommand`` replaces a macro from there on);
text inside ``\\iffalse ... \\fi`` is not read.

Sign facts are inline statements of one name against numbers (``$K > 0$``, ``$\\tilde f < 0$``,
``$0 < \\alpha < 1$``).  A name whose stated facts contradict each other gets none.
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass, field

import sympy as sp

from ...errors import ParseError
from ...reading.latex.document import LatexDocument
from ...reading.latex.convert import parse_chain
from ...reading.latex.tables import CONNECTIVES
from . import euler as EU
from . import functions as F
from . import macros as M
from . import notation as N
from . import roles as RL
from . import scope as S

#: words that make an equation of the sentence's math a definition
DEFINING = re.compile(r"\b(?:with|where|set|setting|let|define[sd]?|denote[sd]?|choose|chosen|for|if|"
                      r"take|taking|put|putting|"
                      r"when|substituting|inserting|assume|assuming|given)\b", re.I)
#: words after the defining one that announce a result ("For $K = 1$ the frequency is $\omega_p
#: = 57.7$"): the math after them is a claim to check, not a definition
RESULT = re.compile(r"\b(?:is|are|has|have|reach(?:es)?|attains?|numerically|equals?|gives?|giving|yields?|reads?|becomes?|oscillates?|"
                    r"obtain|obtains|get|gets|find|finds|hence|thus|therefore|then|so)\b", re.I)
#: a relation anywhere in the text (so that math without one is not an item)
_HAS_RELATION = re.compile(
    r"(?<!\\)[=<>]|\\(?:le|leq|ge|geq|neq|ne|lt|gt|approx|simeq|sim|propto|equiv|coloneqq|"
    r"Leftrightarrow|Rightarrow|Longleftrightarrow|Longrightarrow|iff|implies|in|subset|"
    r"subseteq|to|rightarrow|mapsto)(?![A-Za-z])")
_APPROX = re.compile(r"\\(approx|simeq|sim|propto|cong)(?![A-Za-z])")
_LABEL = re.compile(r"\\label\s*\{([^{}]*)\}")
_SENTENCE_END = re.compile(r"[.!?](?=\s)|\n\s*\n")
_BEFORE_PAREN = re.compile(r"[A-Za-z}]\s*(?:[(\[]|\\left\s*[(\[])")
_TABULAR = re.compile(r"\\begin\s*\{(tabular\*?|tabularx|longtable)\}.*?\\end\s*\{\1\}", re.S)
#: markup between a display and the prose after it, which says nothing ("\end{equation}")
_MARKUP = re.compile(r"\\(?:begin|end|label|nonumber|notag)\s*(?:\{[^{}]*\})?")
_PARAGRAPH = re.compile(r"\n[ \t]*\n")
_DIFFERENTIAL = re.compile(r"\\[dt]?frac\s*\{\s*(?:\\mathrm\s*\{\s*)?d(?![A-Za-z])|\\mathrm\s*\{\s*d\s*\}")
_REL_TOKEN = r"(?:[=<>]|\\[A-Za-z]+)"
_MATRIX = re.compile(r"\\begin\s*\{([pbvBV]?matrix|cases|array)\}(?:(?!\\begin\s*\{).)*?\\end\s*\{\1\}",
                     re.S)


class _PlainNames(dict):
    """Symbol table for the reader: every name is its own symbol, without assumptions.

    The reader's default table folds names of the first paper onto one symbol and gives some
    of them signs; a paper that lint reads has its own names, so none of that applies.
    """

    def __contains__(self, key):
        return True

    def __missing__(self, key):
        sym = sp.Symbol(key)
        self[key] = sym
        return sym

    def __bool__(self):
        return True


@dataclass
class Item:
    """One piece of math: a display equation or an inline region."""

    kind: str                 # "display" or "inline"
    line: int
    offset: int               # position in the file, for the order of definitions
    latex: str                # as read (macros expanded)
    labels: tuple = ()
    defining: bool = False    # the sentence before it defines (inline only)
    chain: object = None      # dsm_symbolic.reading.latex.Chain, or None
    problem: str = ""         # why it could not be read (then chain is None)
    fact: bool = False        # a sign condition the paper states (``$K > 0$``)
    paragraph: int = 0        # index of its paragraph (blank lines separate paragraphs)
    section: int = 0          # index of its section (definitions do not cross sections)
    no_refute: str = ""       # why a refutation of its steps would not stand (a proof by contradiction)
    solving: bool = False     # the sentence before it speaks of solving an equation
    derived: bool = False     # the sentence before it announces a result ("which gives")
    condition: bool = False   # the prose poses it as a condition ("whenever ...")
    table: bool = False       # inside a tabular environment
    posed: bool = False       # the prose poses it as an equation to solve ("requires")
    restated: bool = False    # the prose states a value as a result ("numerically", "is", "gives")
    posing: bool = False      # right after a defining word ("with $a > b$"): a condition posed
    extremum: bool = False    # where the prose says an extremum is attained ("is largest when")
    restating: bool = False   # the prose announces another form of the same ("which, expanded, reads")
    stance: str = ""          # assumed, required, zeroed or chosen by the sentence before it (:func:`.roles.stance`)
    caption: bool = False     # inside a figure's or table's caption


@dataclass
class Definition:
    name: str
    symbol: sp.Symbol
    value: sp.Expr            # with earlier definitions substituted
    line: int
    latex: str
    paragraph: int = 0

    def describe(self):
        return f"{self.name} = {sp.sstr(self.value)} (line {self.line})"


@dataclass
class Paper:
    """Everything read from one file."""

    file: str
    items: list = field(default_factory=list)
    macros: M.Macros = None
    facts: list = field(default_factory=list)         # SymPy relations (plain symbols)
    functions: set = field(default_factory=set)       # atoms printed as f(...) on a left side
    real: set = field(default_factory=set)            # names the paper states are real
    vectors: set = field(default_factory=set)         # names stated in R^n, R^{n x m}, C^n
    function_names: set = field(default_factory=set)  # bases read as functions (``W`` of ``W(s) = ...``)
    imag: str | None = None                           # the letter the paper uses as the imaginary unit
    fact_notes: dict = field(default_factory=dict)    # a fact read from words -> where ("a time constant, line 9")
    delta_quantity: bool = False                      # \Delta stands alone somewhere: a name, no increment
    euler: bool = False                               # e is Euler's number throughout (:mod:`.euler`)


def _strip_error(exc):
    msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
    return re.sub(r"^(?:[^:]*:\d+:\d+: |[^:]*: )?(?:label '[^']*': )?", "", msg, count=1)


def _prose_before(clean, inlines, starts, start):
    """The sentence before offset ``start``, with the math in it blanked (``starts``: the sorted
    starts of ``inlines``, so that only the regions near ``start`` are looked at)."""
    lo = max(0, start - 600)
    text = list(clean[lo:start])
    j = bisect.bisect_left(starts, start) - 1
    while j >= 0 and inlines[j].stop > lo:
        r = inlines[j]
        for k in range(max(r.start, lo), min(r.stop, start)):
            text[k - lo] = " "
        j -= 1
    text = "".join(text)
    ends = list(_SENTENCE_END.finditer(text))
    return text[ends[-1].end():] if ends else text


def _defining(prose):
    """Does the sentence before an inline relation make it a definition?  A defining word
    (``with``, ``for``, ``set``...) with no result announced after it (``is``, ``gives``...)."""
    found = list(DEFINING.finditer(prose))
    return bool(found) and not RESULT.search(prose[found[-1].end():])


_NAME = re.compile(r"^\s*(?:\\(?:hat|tilde|bar)\s*)?\{?\s*(?:" + F.FONT_LETTER + r"|[A-Za-z]|\\[A-Za-z]+)\s*\}?"
                   r"(?:\s*_\s*(?:\{[^{}]*\}|[A-Za-z0-9]))?\s*$")
_LIST_TAIL = re.compile(r"^\s*(?P<name>.*?)\s*(?P<rel>[<>]|\\(?:le|leq|ge|geq|neq|ne|in)(?![A-Za-z]))(?P<rest>.*)$", re.S)


def row_relations(text):
    """The relations of one row of math: several joined by ``,``, ``;``, ``\\quad``,
    ``\\text{and}`` (``a = b ,\\qquad c = d``) are one text each; a list of names sharing one
    condition (``K, \\tau > 0``) is one condition per name; anything else is the row itself."""
    from ...reading.claimsfile.locate import row_pieces

    pieces = row_pieces(text)
    if len(pieces) < 2:
        return [text]
    if all(_HAS_RELATION.search(p) for p in pieces):
        return pieces
    tail = _LIST_TAIL.match(pieces[-1])
    if tail and all(_NAME.match(p) for p in pieces[:-1]) and _NAME.match(tail.group("name")):
        return [f"{p} {tail.group('rel')}{tail.group('rest')}" for p in pieces[:-1]] + [pieces[-1]]
    return [text]


def _notation(function_names, euler=False):
    """The reader's notation for a paper: every name its own symbol, without assumptions, and
    the paper's function names (with the library's ``G``, ``N``) read as functions; with
    ``euler``, ``e`` is Euler's number (:mod:`.euler`)."""
    from ...reading.latex.names import DEFAULT, Notation

    names = _PlainNames({"e": sp.E}) if euler else _PlainNames()
    if not function_names:
        return names
    return Notation(names, {}, DEFAULT.parameters, DEFAULT.function_bases | frozenset(function_names))


_NEAR = re.compile(r"^[\s,~$]*(?:(?:and|the|a|an|all|some|gains?|constants?|parameters?|values?|"
                   r"that|such)[\s,~$]+)*$", re.I)


def _posing(prose):
    """Does the math follow a defining word with nothing but a list between ("for $\\sigma =
    a\\sin\\omega t$ with $a > b$")?"""
    found = list(DEFINING.finditer(prose))
    return bool(found) and bool(_NEAR.match(prose[found[-1].end():]))


def _restated(prose):
    """Does the sentence state the value after it as a result (``numerically``, ``is``,
    ``gives`` after any defining word), so that a name with a value is not given a new one?"""
    found = list(DEFINING.finditer(prose))
    return bool(RESULT.search(prose[found[-1].end():] if found else prose)) or bool(RL.DERIVED.search(prose))


def _read(latex, where_line, notation=None):
    """(chain, problem) for one math text."""
    if _APPROX.search(latex):
        return None, f"an approximation ({_APPROX.search(latex).group(0)}) is not an exact relation"
    text = re.sub(r"\\coloneqq(?![A-Za-z])", ":=", latex)
    try:
        return parse_chain(text, symbols=notation if notation is not None else _PlainNames()), ""
    except ParseError as exc:
        return None, "cannot read: " + _strip_error(exc)


_ATOM_CALL = re.compile(
    r"^\s*((?:\\(?:hat|tilde|bar|dot|ddot|vec|check|widehat|widetilde|overline)\s*)*"
    r"(?:\{\s*)?(?:" + F.FONT_LETTER + r"|[A-Za-z]|\\[A-Za-z]+)(?:\s*\})?"
    r"(?:\s*_\s*(?:\{[^{}]*(?:\{[^{}]*\}[^{}]*)*\}|\\mathrm\s*\{[^{}]*\}|[A-Za-z0-9]))?)"
    r"\s*(?:\(|\\left\s*\()")


def atom_key(text):
    """A printed atom normalised for comparison (braces, spaces and ``\\mathrm`` dropped)."""
    return re.sub(r"\\mathrm|\\rm|[{}\s]", "", text)


def _raw_items(doc, hidden):
    """(offset, kind, line, text, labels, defining) of every display equation and every inline
    math with a relation, in file order, outside ``\\iffalse``; a row of several relations gives
    one entry for each (:func:`row_relations`)."""
    raw = []
    for d in doc.displays():
        for first, last in d._equations():
            text, base = d._text(first, last)
            labels = tuple(l for k in range(first, last + 1) for l in _LABEL.findall(d.rows[k]))
            raw.append((base, "display", d.positions[first][0], text, labels, False))
    for r in sorted(doc._inlines, key=lambda r: r.start):
        text = doc.clean[r.start:r.stop]
        if not _HAS_RELATION.search(text):
            continue
        line, _ = doc.where.line_col(r.start)
        raw.append((r.start, "inline", line, text, (), False))
    raw = [t for t in sorted(raw, key=lambda t: t[0]) if not hidden.find(t[0])]
    return [(off, kind, line, piece, labels, d) for off, kind, line, text, labels, d in raw
            for piece in row_relations(text)]


def _place(prose, off, where, breaks, spans):
    """What the prose and the place of the math at ``off`` say of it (the :class:`Item`
    fields after its text); ``spans``: (tabular environments, captions)."""
    return dict(paragraph=bisect.bisect_left(breaks, off), section=S.section_of(where.sections, off),
                no_refute=where.contradiction.find(off), solving=S.solving(prose),
                derived=bool(RL.DERIVED.search(prose)), condition=bool(RL.CONDITION.search(prose)),
                posed=bool(RL.POSED.search(prose)), restated=_restated(prose),
                posing=_posing(prose), extremum=RL.extremum(prose), restating=bool(RL.RESTATING.search(prose)),
                stance=RL.stance(prose), table=any(a <= off < b for a, b in spans[0]),
                caption=any(a <= off < b for a, b in spans[1]))


def read_paper(path) -> Paper:
    """Read ``path``: its items in file order, macros, sign facts and function names.

    Raises
    ------
    ParseError
        The file is missing, not text, or its braces and environments do not balance.
    """
    doc = LatexDocument.from_file(path, anchors={})
    hidden = S.hidden(doc.clean)
    clean = S.blank(doc.clean, hidden)
    paper = Paper(file=str(path), macros=M.collect(clean))
    hidden = S.Ranges([(a, b, "\\iffalse") for a, b in hidden])
    raw = _raw_items(doc, hidden)
    inlines = sorted(doc._inlines, key=lambda r: r.start)
    starts = [r.start for r in inlines]
    breaks = [m.start() for m in _PARAGRAPH.finditer(doc.clean)]
    spans = ([m.span() for m in _TABULAR.finditer(doc.clean)], S.captions(doc.clean))
    texts = [t[3] for t in raw]
    paper.function_names = F.names(texts)
    paper.imag = F.imaginary_unit(texts)
    # \Delta is a name where the paper uses it alone, or defines a function of it (\Delta(s) = ...:
    # a characteristic polynomial), never then a difference operator
    paper.delta_quantity = N.delta_is_a_quantity(texts) or "Delta" in paper.function_names
    paper.euler = EU.is_euler(texts)
    notation = _notation(paper.function_names, paper.euler)
    euler_notation = notation if paper.euler else _notation(paper.function_names, True)
    where = _Where(clean)
    macros = M.Timeline(clean)  # \renewcommand holds from where it stands, in its group
    for off, kind, line, text, labels, defining in raw:
        state = macros.at(off)
        prose = RL.HEADING.sub(" ", _prose_before(clean, inlines, starts, off))
        prose = re.sub(r"\\begin\s*\{[^{}]*\}\s*$", " ", prose.rstrip())
        prose = _MARKUP.sub(" ", prose)  # (\end{equation} is no prose that speaks of an equation)
        defining = kind == "inline" and _defining(prose)
        place = _place(prose, off, where, breaks, spans)
        try:
            latex = M.expand(text, state)
        except M.NotationError as exc:
            paper.items.append(Item(kind, line, off, " ".join(text.split()), labels, defining,
                                    None, f"unknown notation: {exc}", **place))
            continue
        if kind == "inline":
            _note_stated(paper, latex)
        latex, problem = N.rewrite(latex)
        problem = where.arithmetic.find(off) or problem or (
            where.pi if where.pi and S.BARE_PI.search(latex) else "")
        chain, problem = (None, problem) if problem else _read(
            F.time_signals(latex, paper.function_names), line,
            euler_notation if EU.is_euler_in(latex, paper.imag) else notation)
        if chain is not None and paper.imag:
            chain.parts = [p.xreplace(F.unit_map(paper.imag)) if isinstance(p, sp.Basic) else p
                           for p in chain.parts]
        if chain is not None and N.operators(latex, paper.delta_quantity):
            chain, problem = None, N.operators(latex, paper.delta_quantity)
        near = where.noncommuting or S.noncommuting_near(prose)
        if chain is not None and near and _name_products(chain.parts):
            chain, problem = None, near
        if chain is not None and kind == "inline" and _ELSEWHERE.match(doc.clean[off + len(text):off + len(text) + 40].lstrip("$")):
            chain, problem = None, "the prose after it puts the relation in another structure (in ..., modulo ...)"
        if chain is not None and _DIFFERENTIAL.search(N.outside_subscripts(latex)):
            chain, problem = None, "derivative notation (d/dt): lint reads d as a name"
        if chain is not None and kind == "display" and _columns(latex):
            chain, problem = None, "several alignment columns: the row may hold several equations"
        if chain is not None and not chain.relations:
            continue  # an expression, not a statement
        item = Item(kind, line, off, " ".join(_LABEL.sub(" ", latex).split()), labels, defining,
                    chain, problem, **place)
        paper.items.append(item)
        if chain is not None:
            _note_function(paper, chain)
            facts = _sign_facts(chain) if kind == "inline" and not _weighed(doc.clean, off + len(text)) else []
            paper.facts.extend(facts)
            item.fact = bool(facts)
    paper.facts.extend(_named_facts(paper, clean, doc, notation))
    paper.facts = _consistent(paper.facts)
    paper.real |= {s for f in paper.facts if not isinstance(f, sp.Ne) for s in f.free_symbols}
    paper.real |= _scalars_by_use(paper.items, paper.real)
    return paper


_ORDER = frozenset({"<", ">", "\\le", "\\ge", "\\leq", "\\geq"})
#: prose right after a sign condition that weighs it rather than states it ("is sufficient",
#: "would", "suffices", "is necessary", "guarantees"): the condition is no fact of the paper
def _weighed(clean, end):
    """Does the prose after inline math ending at ``end`` weigh it (``$c_2 > 0$ is sufficient``)?"""
    return bool(_WEIGHED.match(clean[end:end + 60].lstrip("$")))


_WEIGHED = re.compile(r"\s*(?:(?:is|are|would\s+be|alone\s+is)\s+)?(?:(?:also|not|then)\s+)?"
                      r"(?:sufficient|necessary|enough|suffices?|guarantees?|ensures?|implies|would|"
                      r"could|may|might)\b", re.I)


def _note_stated(paper, latex):
    """Remember the names inline math states real or vectors (``x \\in \\mathbb{R}^n``)."""
    what, names = _stated_kind(latex)
    if what == "real":
        paper.real |= names
    elif what == "vector":
        paper.vectors |= names


def _scalars_by_use(items, real):
    """Names the paper's relations make real numbers: a name given a number other than 0 and 1
    (``\\Delta = 0.02``), a name ordered against real ones (``A > \\sqrt{2}\\Delta`` once ``\\Delta`` is
    real), as a sign condition (``A > 0``) makes it real, and the names of a quotient ordered
    against a number (``b = V_{in}/L > 0``: matrices are not divided so)."""
    chains = [it.chain for it in items if it.chain is not None and it.chain.parts
              and all(isinstance(p, sp.Basic) for p in it.chain.parts)]
    out = set(real)
    for ch in chains:
        if ch.relations == ["="] and isinstance(ch.parts[0], sp.Symbol) and isinstance(ch.parts[1], sp.Expr) \
                and ch.parts[1].is_number and ch.parts[1].is_real and ch.parts[1] not in (0, 1):
            out.add(ch.parts[0])  # (0 and 1 may be a zero or identity matrix)
    for ch in chains:  # a quotient of names ordered against a number (b = V/L > 0): numbers
        for rel, a, b in zip(ch.relations, ch.parts, ch.parts[1:]):
            if rel in _ORDER and (a.is_number or b.is_number):
                q = b if a.is_number else a
                if any(x.is_Pow and x.base.is_Symbol and x.exp.is_negative for x in sp.Mul.make_args(q)):
                    out |= q.free_symbols
    for _ in range(8):
        new = set()
        for ch in (c for c in chains if c.relations and set(c.relations) <= _ORDER):
            free = set().union(*[p.free_symbols for p in ch.parts]) - out
            if len(free) == 1 and any(p in free for p in ch.parts):
                new |= free
        if not new:
            break
        out |= new
    return out - set(real)


class _Where:
    """What the prose of the whole paper says about where its math holds (:mod:`.scope`)."""

    def __init__(self, clean):
        self.sections = S.sections(clean)
        self.arithmetic = S.arithmetic(clean, self.sections)
        self.contradiction = S.contradictions(clean)
        self.pi = S.pi_name(clean)
        self.noncommuting = S.noncommuting(clean)


def _name_products(parts):
    """Does a side multiply two different names (``\\sigma_x \\sigma_y``)?"""
    for p in parts:
        if isinstance(p, sp.Expr):
            for m in p.atoms(sp.Mul):
                if sum(1 for a in m.args if a.free_symbols) >= 2:
                    return True
    return False


_IN_REALS = re.compile(r"^(?P<names>.*?)\\in\s*\\mathbb\s*(?:\{\s*(?P<field>[RC])\s*\}|(?P<f2>[RC]))"
                       r"\s*(?P<power>\^.*?)?\s*[.,]?\s*$", re.S)
_IN_NUMBERS = re.compile(r"^(?P<names>[^=<>]*?)\\in\s*(?:\\left\s*)?(?:\\lbrace|\\\{)"
                         r"(?:\s|\\,|,|[0-9.]|-)+(?:\\right\s*)?(?:\\rbrace|\\\})\s*[.,]?\s*$", re.S)
#: what may follow a relation in prose and change its meaning ("$1/3 + 2/3 = 0$ in $\\Q/\\Z$")
_ELSEWHERE = re.compile(r"^[\s~]*(?:\\,)?[\s~]*(?:in|over|modulo|mod)[\s~]*(?:\$|\\\(|[A-Za-z]*[\s~]*\$)|"
                        r"^[\s~]*(?:\(\s*)?(?:mod|modulo)\b", re.I)


def _stated_kind(latex):
    """("real" | "vector" | "", names) of ``$f, g \\in \\mathbb{R}$``, ``$\\xi \\in \\mathbb{R}^2$``,
    ``$\\tau \\in \\lbrace 0.01, 0.1 \\rbrace$`` (a set of numbers: real)."""
    m = _IN_REALS.match(latex)
    if not m:
        n = _IN_NUMBERS.match(latex)
        return ("real", _names(n)) if n else ("", set())
    kind = "vector" if m.group("power") else ("real" if "R" in (m.group("field") or m.group("f2")) else "")
    return kind, _names(m)


def _names(m):
    out = set()
    for name in m.group("names").split(","):
        try:
            obj = parse_chain(name, symbols=_PlainNames())
        except ParseError:
            return set()
        if obj.relations or not isinstance(obj.parts[0], sp.Symbol):
            return set()
        out.add(obj.parts[0])
    return out


def _columns(latex):
    """Does an ``&`` stand where it cannot be the alignment point of one equation?

    In ``a &= b`` or ``&\\Leftrightarrow& c &< d`` every ``&`` is at the start of a row, after
    another ``&`` or next to a relation; ``a = b & c = d`` puts two equations on one row."""
    for _ in range(10):  # matrices (nested ones from the inside out) hold their own '&'
        latex, n = _MATRIX.subn(" M ", latex)
        if not n:
            break
    for row in re.split(r"\\\\", latex):
        for m in re.finditer(r"&", row):
            before = row[:m.start()].rstrip()
            after = row[m.end():].lstrip()
            if not before or before.endswith("&") or re.search(_REL_TOKEN + r"$", before):
                continue
            if after.startswith("&") or re.match(_REL_TOKEN, after) or not after:
                continue
            return True
    return False


#: the arguments of a left side's call: plain names (and numbers), separated by commas
_PLAIN_ARGS = re.compile(r"\s*(?:[A-Za-z0-9]|\\[A-Za-z]+|[_{}\s,])*(?:\)|\\right\s*\))")


def _note_function(paper, chain):
    """Record the atom of a left side printed as ``name(...)`` of plain names (``G(s) = ...``,
    ``x(t_0) = ...``, ``N(A, \\omega) = ...``).  An atom before a compound argument
    (``\\omega(1 - \\mu^2\\omega^2) = ...``) is not taken for a function here: such a step is
    judged by the rules for a call where it is printed (:func:`~dsm_symbolic.verdicts.lint.judge.paren_problem`)."""
    text = part_latex(chain, 0)
    m = _ATOM_CALL.match(text)
    if m and _PLAIN_ARGS.match(text, m.end()):
        paper.functions.add(atom_key(m.group(1)))


def _sign_facts(chain):
    """Relations of one name against numbers, e.g. ``0 < alpha < 1`` -> [0 < alpha, alpha < 1].

    Nothing printed before a parenthesis may take part (``\\sigma(0)`` would read as
    ``sigma*0``, a number)."""
    if _BEFORE_PAREN.search(chain.latex):
        return []
    if any(r not in ("<", ">", "\\le", "\\ge", "\\neq") for r in chain.relations) or chain.part_limits:
        return []
    parts = chain.parts
    syms = [p for p in parts if isinstance(p, sp.Symbol)]
    if len(syms) != 1 or not all(isinstance(p, sp.Symbol) or (isinstance(p, sp.Expr) and p.is_Rational)
                                 for p in parts):
        return []
    build = {"<": sp.Lt, ">": sp.Gt, "\\le": sp.Le, "\\ge": sp.Ge, "\\neq": sp.Ne}
    return [build[r](a, b) for r, a, b in zip(chain.relations, parts, parts[1:])]


def _named_facts(paper, clean, doc, notation):
    """``name > 0`` for each name the prose calls a time constant, a delay, a mass ...
    (:func:`~dsm_symbolic.verdicts.lint.scope.positive_by_name`), noted in ``paper.fact_notes``."""
    out = []
    for math, noun, off in S.positive_by_name(clean):
        try:
            ch = parse_chain(math, symbols=notation)
        except ParseError:
            continue
        if ch.relations or len(ch.parts) != 1 or not isinstance(ch.parts[0], sp.Symbol):
            continue
        fact = sp.Gt(ch.parts[0], 0)
        if fact not in paper.fact_notes:
            paper.fact_notes[fact] = f"a {noun}, line {doc.where.line_col(off)[0]}"
            out.append(fact)
    return out


def _consistent(facts):
    """Facts without the names whose facts contradict each other (``f > 0`` and ``f < 0``)."""
    by_name = {}
    for f in facts:
        (sym,) = f.free_symbols
        by_name.setdefault(sym, []).append(f)
    out = []
    for sym, fs in sorted(by_name.items(), key=lambda kv: kv[0].name):
        bounds = sorted({b for f in fs for b in (f.lhs, f.rhs) if b != sym})
        probes = set(bounds)
        for b in bounds:
            probes |= {b - sp.Rational(1, 2), b + sp.Rational(1, 2)}
        for a, b in zip(bounds, bounds[1:]):
            probes.add((a + b) / 2)
        if any(all(bool(f.subs(sym, p)) for f in fs) for p in probes):
            out.extend(dict.fromkeys(fs))
    return out


def part_latex(chain, k):
    """The printed text of side ``k`` of a chain (up to the next relation)."""
    text = chain.latex
    start = chain.offsets[k]
    stop = chain.offsets[k + 1] if k + 1 < len(chain.offsets) else len(text)
    piece = text[start:stop]
    if k + 1 < len(chain.offsets):
        piece = re.sub(r"(?:\s|&|\\quad|\\qquad|\\[,;:!])*(?::=|[=<>]|\\[A-Za-z]+)\s*(?:&|\\quad|\\qquad|\s)*$",
                       "", piece)
    piece = re.sub(r"\\(?:nonumber|notag)(?![A-Za-z])", " ", piece)
    piece = re.sub(r"(?:\s|&)+", " ", piece).strip().rstrip(".,").strip()
    return piece


def segments(chain):
    """The formulas of a chain between connectives: list of (first part, last part)."""
    out, start = [], 0
    for k, rel in enumerate(chain.relations + [None]):
        if rel is None or rel in CONNECTIVES:
            out.append((start, k))
            start = k + 1
    return out
