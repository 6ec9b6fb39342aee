"""What the matchers share: a drafted claim, the matching's state, locations, reading helpers."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import sympy as sp

from ...verdicts.lint import reader as R
from . import scan as SC

S = sp.Symbol("s")


#: a frequency: ``\\omega``, ``\\Omega`` or ``\\varpi`` (the reader's ``omega``, ``Omega``,
#: ``varpi``), with or without a mark
_FREQ = re.compile(r"^(?:[oO]mega|varpi)")
#: the frequency variable itself
_FREQ_VARIABLE = ("omega", "Omega", "varpi")
#: a frequency at one point, not the variable: subscripted (``\\omega_p``) or marked (``\\omega^\\star``)
_FIXED_FREQ = re.compile(r"^(?:[oO]mega|varpi)(?:_|star\Z|0\Z)")


#: a printed number: ``0.1432``, ``1.248\\cdot10^{-2}``, ``1.8408 \\times 10^{-2}`` (``\\num{1.8408e-2}`` as read)
_DECIMAL = re.compile(r"^-?\d+(?:\.\d+)?(?:\s*\\(?:cdot|times)\s*10\s*\^\s*(?:\{\s*-?\d+\s*\}|\d))?$")


@dataclass
class Claim:
    id: str
    kind: str
    at: object
    why: str
    keys: dict = field(default_factory=dict)
    line: int = 0
    names: set = field(default_factory=set)          # the names its math uses (declared in [symbols])
    pending: str = ""                                # a frequency some claim must derive, else it is taken out


@dataclass
class Matched:
    claims: list = field(default_factory=list)
    notes: list = field(default_factory=list)        # (line, latex, reason)
    definitions: list = field(default_factory=list)  # (at, symbol name, value expr)
    defined: dict = field(default_factory=dict)      # symbol name -> claim id (define)
    functions: dict = field(default_factory=dict)    # function name -> claim id
    positive: dict = field(default_factory=dict)     # name -> why it is positive by construction
    variables: set = field(default_factory=set)      # frequency-equation variables
    ids: set = field(default_factory=set)
    names: set = field(default_factory=set)          # names read here that the scan did not see
    forms: dict = field(default_factory=dict)        # function name -> "feedback" | "switch"
    spellings: dict = field(default_factory=dict)    # symbol name -> its printed LaTeX
    switches: dict = field(default_factory=dict)     # describing function's name -> its model's name
    unchecked: list = field(default_factory=list)    # claims a model was read from: its definition, not checked
    restated: dict = field(default_factory=dict)     # function name -> (model, input form, its printed name)

    def add(self, c):
        base, k = c.id, 2
        while c.id in self.ids:
            c.id = f"{base}-{k}"
            k += 1
        self.ids.add(c.id)
        self.claims.append(c)
        return c


#: what a matcher returns for an equation a model was read from: drafted as not checked
#: (:mod:`.circular`), neither a claim nor a note
UNCHECKED = "unchecked: the model's definition"


def _sym(n):
    return sp.Symbol(n)


def _def_names(out):
    return {n for _, n, _ in out.definitions}


# ------------------------------------------------------------------ locations


def _inline_at(sc, it):
    phrase = SC.unique_phrase(sc.doc, it.offset)
    if phrase is None:
        return None
    return {"after": phrase, "math": sc.doc.clean[it.offset:it.offset + _inline_len(sc, it)].strip()}


def _inline_len(sc, it):
    for r in sc.doc._inlines:
        if r.start == it.offset:
            return r.stop - r.start
    return len(it.latex)


def _names_of(ch):
    return {str(x) for p in ch.parts if isinstance(p, sp.Basic) for x in p.free_symbols}


def _lhs_rhs(ch):
    if ch.relations != ["="] or len(ch.parts) != 2:
        return None, None
    return ch.parts


def _plain(parts):
    return all(isinstance(p, sp.Expr) for p in parts)


def _functions_ok(parts, out):
    for p in parts:
        for f in p.atoms(sp.Function):
            if isinstance(f, (sp.re, sp.im, sp.Abs, sp.sign)) or f.func in (sp.sin, sp.cos, sp.gamma):
                continue
            if type(f).__name__ not in out.functions:
                return False
    return True


def _expanded(p, out):
    """``p`` with the paper's definitions substituted (their names as the reader reads them)."""
    return p.subs({sp.Symbol(n): v for _, n, v in out.definitions if isinstance(v, sp.Expr)})


def _exact(q):
    q = sp.Rational(q)
    return str(q.p) if q.q == 1 else f"{q.p}/{q.q}"


def _latex_of(sc, name):
    """A printed spelling of a symbol name, from the paper's text (e.g. ``\\omega_p``)."""
    for it in sc.paper.items:
        if it.chain is None:
            continue
        for k, p in enumerate(it.chain.parts):
            if isinstance(p, sp.Symbol) and str(p) == name:
                return R.part_latex(it.chain, k)
    return name


def _amplitude_bases(sc):
    """``\\sigma = A\\sin(\\omega t)``: the names the paper gives the amplitude of the sliding
    variable or of the state (``A``, so that ``A^\\star``, ``A_{\\mathrm{h}}`` are amplitudes too),
    and the argument of a describing function it prints (``N(A) = ...``: the amplitude at the
    switch's input, whatever the paper calls that signal)."""
    out = set()
    for it in sc.paper.items:
        ch = it.chain
        if ch is not None and ch.relations == ["="] and isinstance(ch.parts[0], sp.Function) \
                and type(ch.parts[0]).__name__.startswith("N") and len(ch.parts[0].args) == 1 \
                and isinstance(ch.parts[0].args[0], sp.Symbol):
            out.add(str(ch.parts[0].args[0]))
        if ch is None or ch.relations != ["="] or len(ch.parts) != 2 or not isinstance(ch.parts[0], sp.Symbol):
            continue
        lhs, rhs = ch.parts
        if not (str(lhs).startswith("sigma") or str(lhs) == "x") or not isinstance(rhs, sp.Mul):
            continue
        trig = [f for f in sp.Mul.make_args(rhs) if isinstance(f, (sp.sin, sp.cos))]
        amp = [f for f in sp.Mul.make_args(rhs) if isinstance(f, sp.Symbol)]
        if len(trig) == 1 and len(amp) == 1 and len(sp.Mul.make_args(rhs)) == 2:
            out.add(str(amp[0]))
    return out


def _is_amplitude_name(sc, name):
    if name.startswith(("sigmahat", "xhat")):
        return True
    return any(name != b and name.startswith(b) and re.fullmatch(r"(?:_?[A-Za-z0-9]+)", name[len(b):])
               and (name[len(b):] in ("star", "hat", "bar") or name[len(b)] == "_") for b in _amplitude_bases(sc))


def _balance_form(lhs, rhs):
    """``1 + N(A) G(i\\omega) = 0`` as ``G(i\\omega) = -1/N(A)`` (else the sides unchanged)."""
    if rhs != 0 or not isinstance(lhs, sp.Expr):
        return lhs, rhs
    rest = sp.expand(lhs - 1)
    fs = sp.Mul.make_args(rest)
    if len(fs) != 2 or not all(isinstance(f, sp.Function) for f in fs):
        return lhs, rhs
    ns = [f for f in fs if type(f).__name__.startswith("N")]
    if len(ns) != 1:
        return lhs, rhs
    g = fs[0] if fs[1] is ns[0] else fs[1]
    return g, -1 / ns[0]


def _names_by_first_step(sc, it, ch, out):
    """``V^\\star = \\omega^\\star A^\\star = F``: a new name given by the chain's first step, a
    product of quantities drafted claims derive; the name, or ""."""
    head, first = ch.parts[0], ch.parts[1]
    if not isinstance(head, sp.Symbol) or len(ch.parts) < 3 or ch.relations[0] != "=" or not isinstance(first, sp.Expr):
        return ""
    names = {str(x) for x in first.free_symbols}
    if not names or not names <= set(out.defined) or str(head) in out.defined or str(head) in _def_names(out):
        return ""
    if any(o.offset < it.offset and o.chain is not None and head in set().union(
            *(p.free_symbols for p in o.chain.parts if isinstance(p, sp.Basic))) for o in sc.paper.items):
        return ""  # the name is used before: it is no new name
    return str(head)


#: a sentence's end: a stop before a space, or a blank line
_SENTENCE_END = re.compile(r"[.!?](?=\s)|\n\s*\n")
_AT_LEAST = (">", "\\ge", "\\geq")


def _stated_before(sc, it, a, b):
    """``a > b`` (or ``a \\ge b``) stated inline just before the display ``it``, or after it in
    the display's sentence or the next (``N(A) = ... , for $A \\ge h$``), or beside the formula
    in the same display (``N(A) = ..., \\qquad A \\ge h``); its LaTeX, or None."""
    for other in sc.paper.items:
        if other.chain is None or [str(p) for p in other.chain.parts] != [a, b] \
                or other.chain.relations not in [[r] for r in _AT_LEAST]:
            continue
        if other.kind == "inline" and it.offset - 400 < other.offset < it.offset:
            return other.latex
        if other.kind == "inline" and it.offset < other.offset < it.offset + len(it.latex) + 600 \
                and len(_SENTENCE_END.findall(sc.doc.clean[it.offset:other.offset])) <= 1:
            return other.latex
        if other.kind == "display" and other.line == it.line:
            return other.latex
    return None


def _hysteresis_missing(m, names):
    """A frequency or amplitude of a relay with hysteresis that does not name the hysteresis: the
    HB of that switch depends on it, so the formula is another switch's (the ideal relay's, at
    zero hysteresis); the reason, or None."""
    b = str(m.nonlin.get("hysteresis", ""))
    if m.kind != "relay_hysteresis" or b in names:
        return None
    return f"a formula without the hysteresis {b} of model {m.name}: the ideal relay's (at {b} = 0)?"


def define_name(name, it):
    """What a drafted claim's ``define`` calls the function ``name`` printed at ``it``: the
    printed spelling of a letter in a math alphabet (``\\mathcal{W}``, the reader's ``Wcal``),
    else the reader's name (``W``)."""
    from ...verdicts.lint.functions import font_name

    spelling = it.latex.split("(")[0].strip()
    return spelling if font_name(spelling) == name else name
