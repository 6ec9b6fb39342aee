"""Deciding one step of a relation chain: VERIFIED, REFUTED or NOT-CHECKABLE.

VERIFIED needs a proof: a rational-function identity (canonical form in the field of rational
functions over Q, :mod:`dsm_symbolic.decision.exact.ratfunc`), an exact comparison of numbers, a rigorous
rounding check of a printed decimal (:func:`dsm_symbolic.decision.exact.decide.rounds_to`), or the prover
(:mod:`dsm_symbolic.decision.prover`, exact and interval methods that must agree).  An identity in the
paper's names holds whatever values they stand for, so VERIFIED does not depend on reading a
name's meaning -- only on reading the structure, and a step whose structure may be misread gets
no verdict at all: an atom printed before ``(`` or ``[`` that does not also stand alone in the
step, or that the paper uses as a function (``\\Gamma(2)``, ``x[i]``); a slash before a product
(``1/2\\pi``); a mixed number; upright text outside subscripts (units); a transpose, a name
stated in ``R^n``, or two capital-letter names (matrices need not commute) that the paper
neither states real nor gives a scalar result (:func:`.results.scalars`).

REFUTED is sound only where a misreading cannot produce it.  A step is refuted only if

* it is a comparison of numbers (after the paper's definitions), exactly false, and not a
  printed decimal that the other side rounds to; or
* it is an equality of two rational functions that is not an identity, both sides in the same
  names, in a derivation (a chain of three or more sides), no side of the formula a bare
  constant (``0 = ... = ...`` is an equation being solved), no name possibly the imaginary unit
  (``i``, ``j``), no name given a value by another equation of the paper (``\\omega_p = 1/\\tau``
  may be used in the step).  A nonzero rational function is nonzero on a dense open set, so no sign condition the paper
  may assume can make such a step true; the refutation names an exact rational point (chosen
  inside the paper's stated sign facts when one is found) where both sides are defined and
  differ, re-checked exactly.

An inequality or implication with names in it is never refuted: it may hold under conditions
lint cannot read.  It is VERIFIED when the prover shows it over the reals, or under the paper's
stated sign facts (named in the reason).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import sympy as sp
from sympy.core.function import AppliedUndef

from ...decision.exact import ratfunc
from ...decision.exact.decide import _differs, rounds_to
from . import notation as N
from .functions import FONT_LETTER, small
from . import reader as R
from . import rounding as RD

VERIFIED, REFUTED, NOT_CHECKABLE = "VERIFIED", "REFUTED", "NOT-CHECKABLE"

#: seconds the prover may spend on one step
PROVER_TIMEOUT = 2.0

_IMAG_NAMES = frozenset({"i", "j"})
_CALL = re.compile(
    r"(?<![A-Za-z\\])((?:\\(?:hat|tilde|bar|dot|ddot|vec|check|widehat|widetilde|overline)\s*\{?\s*)*"
    r"(?:" + FONT_LETTER + r"|[A-Za-z]|\\(?:mathrm|mathit|rm)\s*\{[A-Za-z0-9]+\}|\\[A-Za-z]+)(?:\s*\})?"
    r"(?:\s*_\s*(?:\{[^{}]*(?:\{[^{}]*\}[^{}]*)*\}|\\mathrm\s*\{[^{}]*\}|[A-Za-z0-9]))?)"
    r"\s*(?=[(\[]|\\left\s*[(\[])")


@dataclass
class Verdict:
    verdict: str
    reason: str
    method: str = ""
    counterexample: dict | None = None
    definitions: list = field(default_factory=list)


def nc(reason):
    return Verdict(NOT_CHECKABLE, reason)


# ------------------------------------------------------------------ what kind of object


def kind_problem(obj):
    """Why ``obj`` is not a scalar expression lint can decide, or ''."""
    if isinstance(obj, sp.MatrixBase):
        return "a matrix/vector relation"
    if not isinstance(obj, sp.Expr):
        return f"a relation between different kinds of objects ({type(obj).__name__})"
    funcs = sorted({type(f).__name__ for f in obj.atoms(AppliedUndef)})
    if funcs:
        return f"function {', '.join(funcs)}(...): lint does not read function definitions"
    if obj.has(sp.re, sp.im):
        return "real/imaginary part of an expression"
    if obj.has(sp.Limit):
        return "a limit"
    if obj.has(sp.oo, -sp.oo, sp.zoo, sp.nan):
        return "an infinite value"
    other = [a for a in sp.preorder_traversal(obj)
             if isinstance(a, sp.Function) and not isinstance(a, (sp.Abs, sp.sign))
             and not (isinstance(a, sp.gamma) and a.args[0].is_Rational)]  # Gamma(5/4): a constant
    if other:
        return f"the function {type(other[0]).__name__}"
    return ""


def calls(latex):
    """Printed atoms directly followed by a parenthesis: list of (atom text, normalised)."""
    out = []
    for m in _CALL.finditer(latex):
        text = m.group(1)
        if _UPRIGHT_SIGN.fullmatch(text.strip()):
            continue  # \mathrm{sgn}(x): the sign function, as the reader reads it
        base = re.sub(r"\\(?:hat|tilde|bar|dot|ddot|vec|check|widehat|widetilde|overline)|[{}\s]", "",
                      text)
        if base.startswith("\\") and not re.match(r"\\(?:mathrm|mathit|rm)", base) \
                and not re.match(FONT_LETTER, text.strip()):
            name = re.match(r"\\([A-Za-z]+)", base).group(1)
            from ...reading.latex.names import GREEK
            if name not in GREEK:
                continue  # \left, \frac, \sin ...: not a name
        out.append((text, R.atom_key(text)))
    return out


def paren_problem(latex, functions, applied=frozenset(), scalars=frozenset()):
    """Why an atom printed before ``(`` or ``[`` may not be a factor (then no verdict), or ''.

    ``\\tau(x + 1)`` is a product only if ``\\tau`` also stands alone in the step, is not a
    name the paper uses as a function (``G(s) = ...``) and is not a multi-letter name; otherwise
    ``\\Gamma(2) = 2\\Gamma(1)`` would be an identity.  Returns (reason, "")."""
    hard, soft = "", ""
    for text, key in calls(latex):
        if key in applied:
            continue  # a function the paper defines: read as its application, body substituted
        multi = re.search(r"\\(?:mathrm|mathit|rm)\s*\{[A-Za-z0-9]{2,}\}", text)
        if key in functions or multi:
            hard = hard or f"{text.strip()}(...) may be a function application"
            continue
        plain = re.compile(r"(?<![A-Za-z\\])" + re.escape(text.strip()) +
                           r"(?![A-Za-z0-9_]|\s*[(\[]|\s*\\left\s*[(\[])")
        if not plain.search(latex) and key.lstrip("\\") not in scalars:
            # (a name the paper states a sign condition on, K > 0, is a number: K(x + 1) a product)
            soft = soft or f"{text.strip()}(...) may be a function application or an index, not a product"
    # read as a product only where the name is also used as a value in the step
    return hard or soft, ""


def _scalars(ctx):
    """Names of the symbols the paper states real or gives a sign condition, and its imaginary
    unit (a number: ``\\mathrm{j}(1 - x)`` is a product)."""
    return {s.name for s in ctx.get("real", ())} | ({ctx["imag"]} if ctx.get("imag") else set())


_TRANSPOSE = re.compile(r"\^\s*\{?\s*(?:\\top|T|\\mathsf\s*\{?\s*T|\\intercal)(?![A-Za-z])")
_UPPER = re.compile(r"^(?:[A-Z]|(?:var)?(?:Gamma|Delta|Theta|Lambda|Xi|Pi|Sigma|Upsilon|Phi|Psi|Omega))")


#: ``a / b c``: is it ``(a/b) c`` or ``a/(b c)``?  (``1/2\\pi`` is often meant as 1/(2 pi))
_SLASH = re.compile(
    r"/\s*(?:[0-9.]+(?![0-9.])|[A-Za-z]|(?>\\[A-Za-z]+(?![A-Za-z])(?:\s*\{[^{}]*\})*)|\{[^{}]*\})"
    r"(?:\s*[\^_]\s*(?:\{[^{}]*\}|[A-Za-z0-9]))*"
    r"\s*(?=[A-Za-z0-9({]|\\left|\\(?!right|cdot|times|le|ge|leq|geq|neq|lt|gt|quad|qquad)[A-Za-z])")


def _applied_sign():
    from ...reading.latex.names import ACCENTS, FONTS, GREEK

    name = "|".join(sorted(GREEK | set(ACCENTS) | set(FONTS), key=len, reverse=True))
    # as the reader reads it (reading.latex.tokens): applied to a parenthesis or a single name
    return re.compile(r"(?<![_^])\\mathrm\s*\{\s*(?:sgn|sign)\s*\}(?=\s*(?:\(|\\left|\\[bB]igl|"
                      r"(?:(?:\\[,;:! ]|~)\s*)*(?:[A-Za-z]|\\(?:" + name + r")(?![A-Za-z]))))")


#: ``\mathrm{sgn}`` (or ``sign``) applied: the sign function; a call's atom printed so
_APPLIED_SIGN = _applied_sign()
_UPRIGHT_SIGN = re.compile(r"\\mathrm\s*\{\s*(?:sgn|sign)\s*\}")

_SUBSCRIPT = re.compile(r"_\s*(?:\{(?:[^{}]|\{[^{}]*\})*\}|\\mathrm\s*\{[^{}]*\}|\\?[A-Za-z0-9])")
_UPRIGHT = re.compile(r"\\(?:mathrm|rm|text|textrm|operatorname)(?![A-Za-z])")
_MIXED = re.compile(r"[0-9]\s*\\[dt]?frac\s*\{\s*[0-9]+\s*\}\s*\{\s*[0-9]+\s*\}")


def _known_upright():
    from ...reading.latex.tables import OPERATOR_NAMES

    ops = "|".join(sorted(OPERATOR_NAMES))
    # \operatorname{Re}, \operatorname{sign}: operators the reader knows; \mathrm{j}: the
    # imaginary unit (no unit is spelled i or j); \mathrm{e}^{...}: Euler's number's power;
    # \mathrm{sgn} applied: the sign function
    return re.compile(r"\\operatorname\s*\{\s*(?:" + ops + r")\s*\}|\\mathrm\s*\{\s*[ij]\s*\}|"
                      r"\\mathrm\s*\{\s*e\s*\}(?=\s*\^)|"
                      + _APPLIED_SIGN.pattern)


_KNOWN_UPRIGHT = _known_upright()


def upright_problem(latex):
    """Why upright text outside a subscript may be a unit (``0.01\\,\\mathrm{s}`` reads as the
    name ``s``), or ''."""
    if _UPRIGHT.search(_KNOWN_UPRIGHT.sub(" ", _SUBSCRIPT.sub(" ", latex))):
        return "upright text outside a subscript (a unit such as \\mathrm{s}?) reads as a name"
    return ""


def structure_problem(latex, objs, ctx):
    """Why the step may be about matrices or vectors, or be read in the wrong grouping (then no
    verdict), or ''."""
    if _SLASH.search(latex):
        return "a / followed by a product (a/b c): the grouping is ambiguous"
    if _MIXED.search(latex):
        return "a number before a numeric fraction (1\\frac{1}{2}): a mixed number or a product?"
    why = upright_problem(latex)
    if why:
        return why
    if _TRANSPOSE.search(latex):
        return "a transpose: the step is about vectors or matrices"
    syms = set().union(*[o.free_symbols for o in objs if isinstance(o, sp.Basic)])
    vec = sorted(s.name for s in syms & ctx.get("vectors", set()))
    if vec:
        return f"{vec[0]} is a vector or matrix (the paper says so)"
    bold = {s for s in syms - ctx.get("real", set()) if "bold" in s.name.split("_")[0]}
    if bold and _bold_product(objs, bold):
        return (f"{sorted(s.name for s in bold)[0]} is printed bold (a vector or a matrix): its "
                "products and powers need not be those of numbers")
    caps = sorted(s.name for s in syms - ctx.get("real", set()) - ctx.get("scalars", set()) if _UPPER.match(s.name))
    if len(caps) >= 2:
        return (f"several capital-letter names ({', '.join(caps)}): matrices need not commute, "
                "and the paper does not state them real")
    return ""


def _bold_product(objs, bold):
    """Does a bold name (``\\mathbf{x}``, :data:`~dsm_symbolic.reading.latex.names.FONTS`) stand in a
    product with another name, or under a power?"""
    for o in objs:
        if not isinstance(o, sp.Basic):
            continue
        for m in o.atoms(sp.Mul):
            named = [a for a in m.args if a.free_symbols]
            if len(named) >= 2 and any(a.free_symbols & bold for a in named):
                return True
        if any(p.base.free_symbols & bold for p in o.atoms(sp.Pow)):
            return True
    return False


def reading_problem(la, lb, objs, ctx):
    """Why the sides printed ``la``, ``lb`` (read as ``objs``) may be misread, or '': what keeps
    an identity from being decided, and a step from restating or being restated."""
    latex = la + " ; " + lb
    hard, soft = paren_problem(latex, ctx["functions"], ctx.get("applied", ()), _scalars(ctx))
    return hard or soft or structure_problem(latex, objs, ctx) or N.inner_decimal(la, lb)


# ------------------------------------------------------------------ helpers


def _real(exprs):
    """The same expressions over real symbols (for the prover)."""
    syms = set().union(*[e.free_symbols for e in exprs])
    reps = {s: sp.Symbol(s.name, real=True) for s in syms}
    return [e.xreplace(reps) for e in exprs], reps


def _is_rational_function(e):
    try:
        R_ = e.xreplace({sp.pi: sp.Dummy("pi")})
        ratfunc._symbols(R_)
        return True
    except ratfunc._NotRational:
        return False


def _zero(e):
    """Is ``e`` identically 0 as a rational function (pi an indeterminate)?"""
    return ratfunc.cancel(e.xreplace({sp.pi: sp.Dummy("pi")})) == 0


def _prove(statement, facts, ctx):
    """The prover's verdict on ``statement`` over the reals and under ``facts``: ``(verdict,
    method, counterexample)``.  Within one lint run a statement under the same facts goes to
    the prover once (``ctx["proved"]``, made afresh by each run): two steps of a paper often
    reduce to the same relation."""
    from ...errors import DsmError
    from ...decision.prover.core import prove

    exprs, _ = _real([statement, *facts])
    memo = ctx.get("proved")
    key = (exprs[0], tuple(exprs[1:]))
    if memo is not None and key in memo:
        return memo[key]
    try:
        res = prove(exprs[0], tuple(exprs[1:]), timeout=PROVER_TIMEOUT)
        got = str(res.verdict), res.method, res.counterexample
    except (DsmError, ValueError, TypeError, NotImplementedError, RecursionError) as exc:
        got = "ERROR", str(exc).splitlines()[0] if str(exc) else type(exc).__name__, None
    if memo is not None:
        memo[key] = got
    return got


def _point(a, b, facts):
    """An exact rational point where ``a != b``, both defined, inside ``facts`` if possible.

    Returns (point, inside_facts) or (None, False).  Values are small integers and halves,
    in a fixed order, so runs repeat; every returned point has been re-checked exactly.
    """
    import itertools

    syms = sorted(a.free_symbols | b.free_symbols, key=lambda s: s.name)
    values = [sp.Integer(v) for v in (2, 3, -1, -2, 5, 1, -3, 7)] + \
             [sp.Rational(p, 2) for p in (1, 3, -1, -5)]
    relevant = [f for f in facts if f.free_symbols <= set(syms)]
    for use_facts in ((True, False) if relevant else (False,)):
        count = 0
        for combo in itertools.product(values, repeat=len(syms)):
            count += 1
            if count > 4000:
                break
            point = dict(zip(syms, combo))
            if use_facts and not all(bool(f.subs(point)) for f in relevant):
                continue
            va, vb = a.xreplace(point), b.xreplace(point)
            if any(v.has(sp.zoo, sp.nan, sp.oo, -sp.oo) for v in (va, vb)):
                continue
            if _differs(va - vb):
                return {s.name: str(v) for s, v in point.items()}, use_facts
    return None, False


def _rounds(printed, value):
    """VERIFIED/REFUTED/UNDECIDED: does the exact ``value`` round to the printed decimal?"""
    try:
        verdict, _ = rounds_to(value, printed.replace(" ", ""))
    except (ValueError, TypeError, ArithmeticError):
        return "UNDECIDED"
    return str(verdict)


# ------------------------------------------------------------------ steps


def equality(a_raw, b_raw, a, b, la, lb, ctx):
    """Decide ``a = b`` (sides after the paper's definitions; ``la lb`` their LaTeX)."""
    parts = [_real_parts(x, ctx.get("real", set())) for x in (a, b)]
    if parts == [a, b]:
        return _equality(a_raw, b_raw, a, b, la, lb, ctx)
    names = sorted({s.name for x in (a, b) if isinstance(x, sp.Expr) for r in x.atoms(sp.re, sp.im)
                    for s in r.free_symbols})
    v = _equality(a_raw, b_raw, *parts, la, lb, ctx)
    v.reason += f" (|.|, real and imaginary parts taken with {', '.join(names)} real: the paper's sign facts and values)"
    return v


def _equality(a_raw, b_raw, a, b, la, lb, ctx):
    for obj in (a, b):
        why = kind_problem(obj)
        if why:
            return nc(why)
    hard, soft = paren_problem(la + " ; " + lb, ctx["functions"], ctx.get("applied", ()), _scalars(ctx))
    soft = soft or _rounded_inside(la, lb, ctx)
    hard = hard or structure_problem(la + " ; " + lb, (a_raw, b_raw, a, b), ctx)
    if hard:
        return nc(hard)
    d = a - b
    syms = d.free_symbols | a.free_symbols | b.free_symbols
    if not syms:
        return _numbers(a, b, la, lb, soft)
    if a.has(sp.I) or b.has(sp.I):
        from .functions import complex_zero

        z = complex_zero(d)
        if z:
            return Verdict(VERIFIED, "identical rational functions over Q(i)", "exact: complex rational identity")
        if z is False:
            return _nonidentity(a_raw, b_raw, a, b, ctx, soft)
    if _is_rational_function(a) and _is_rational_function(b):
        if _zero(d):
            return Verdict(VERIFIED, "identical rational functions", "exact: rational-function identity")
        return _nonidentity(a_raw, b_raw, a, b, ctx, soft)
    if _expands_to_zero(d):
        return Verdict(VERIFIED, "the same expression on both sides (expanded)",
                       "exact: identical after expansion, for all complex values")
    signed = _under_signs(d, syms, ctx)
    if signed is not None:
        return signed
    (ra, rb), _ = _real([a, b])
    unreal = sorted(s.name for s in syms - ctx.get("real", set()))
    if unreal:
        why = _why_not_refutable(a_raw, b_raw, a, b, ctx, soft)
        return nc((f"{why}; " if why else "") + "with |.|, sign or radicals its truth depends on "
                  f"whether {', '.join(unreal)} {'is' if len(unreal) == 1 else 'are'} real, which "
                  "the paper does not state")
    if len(syms) <= 2:
        v, method, _ = _prove(sp.Eq(ra, rb), [], ctx)
        if v == VERIFIED:
            return Verdict(VERIFIED, "equal for all real values where defined", f"prover: {method}")
    why = _why_not_refutable(a_raw, b_raw, a, b, ctx, soft)
    return nc((f"{why}; " if why else "") + "with |.|, sign or radicals its truth may depend on "
              "signs lint does not know")


def _real_parts(obj, real):
    """``obj`` with the real and imaginary parts SymPy leaves unevaluated for want of assumptions
    (``|e^{-i x}|`` is ``exp(im(x))``) evaluated, when every name inside them is one the paper
    states real (``real``); ``obj`` as it is otherwise."""
    if not isinstance(obj, sp.Expr) or not obj.has(sp.re, sp.im):
        return obj
    inner = {s for x in obj.atoms(sp.re, sp.im) for s in x.free_symbols}
    if not inner <= set(real):
        return obj
    reps = {s: sp.Symbol(s.name, real=True) for s in inner}
    out = obj.xreplace(reps)
    return obj if out.has(sp.re, sp.im) else out.xreplace({v: k for k, v in reps.items()})


def signed_names(syms, ctx):
    """{name: +1 or -1} for the names of ``syms`` (None: any) the paper states positive or
    negative (a name with both gets neither)."""
    by_name = ctx.get("all_facts", {})
    facts = [f for s in (by_name if syms is None else syms) for f in by_name.get(s, ())] \
        or list(ctx.get("facts", ()))
    out = {}
    for f in facts:
        if isinstance(f, (sp.StrictGreaterThan, sp.StrictLessThan)) and f.rhs == 0 \
                and isinstance(f.lhs, sp.Symbol) and (syms is None or f.lhs in syms):
            sign = 1 if isinstance(f, sp.StrictGreaterThan) else -1
            if out.setdefault(f.lhs, sign) != sign:
                return {}
    return out


def _under_signs(d, syms, ctx):
    """VERIFIED if the difference ``d`` of an equality with radicals, ``|.|`` or sign vanishes
    with each name the paper states positive written ``y**2`` (negative: ``-y**2``), ``y > 0``:
    then ``sqrt``, ``|.|`` and sign of those names evaluate exactly, and what is left must be
    the rational function 0 (so the step holds for every value of the other names); None
    otherwise (never a refutation: a nonzero rest may still vanish where the paper's other
    conditions hold)."""
    signs = signed_names(syms, ctx)
    if not signs or not small(d, 4 * _EXPAND_OPS):
        return None
    reps = {s: sign * sp.Symbol(f"{s.name}_sq", positive=True) ** 2 for s, sign in signs.items()}
    try:
        rest = d.xreplace(reps)
        if not _is_rational_function(rest):
            rest = sp.powsimp(sp.expand(rest), force=False)
        if not (_is_rational_function(rest) and _zero(rest)):
            return None
    except (TypeError, ValueError, ArithmeticError, RecursionError):
        return None
    facts = ", ".join(f"{s.name} {'>' if sign > 0 else '<'} 0" for s, sign in
                      sorted(signs.items(), key=lambda kv: kv[0].name))
    return Verdict(VERIFIED, f"equal under the paper's sign facts {facts} (each such name the square "
                   "of a positive one, radicals and |.| taken exactly)",
                   "exact: rational-function identity after the sign substitution")


#: largest difference (SymPy nodes) that is expanded to look for a 0
_EXPAND_OPS = 60


def _expands_to_zero(d):
    """Is ``d`` 0 after expansion alone (no assumption on any name: sqrt(x**2) stays as it is),
    so that the step holds for every value of its names?"""
    if d == 0:
        return True
    if not small(d, _EXPAND_OPS):  # (expanding a long one is slow and rarely gives 0)
        return False
    try:
        return sp.expand(d) == 0
    except (TypeError, ValueError, RecursionError):
        return False


def _rounded_inside(la, lb, ctx):
    """Why a decimal inside an expression keeps the step from being refuted, or '' (none, or
    the sides differ for every value the printed decimals may have been rounded from)."""
    why = N.inner_decimal(la, lb)
    if why and RD.apart(la, lb, {s: d.value for s, d in ctx.get("defs", {}).items()}):
        return ""
    return why


def _numbers(a, b, la, lb, soft):
    d = a - b
    if (_is_rational_function(d) and _zero(d)) or (d.has(sp.I) and sp.expand(d) == 0):
        # exact: rational arithmetic, or Gaussian-rational arithmetic expanded
        return Verdict(VERIFIED, "equal numbers", "exact arithmetic")
    for printed, other in ((lb, a), (la, b)):
        dec = N.printed_decimal(printed)  # 0.333 or 3.33 \times 10^{-1}: rounded as printed
        if dec is not None:
            r = _rounds(dec[0], other / sp.Integer(10) ** dec[1])
            if r == VERIFIED:
                return Verdict(VERIFIED, f"{sp.sstr(other)} rounds to the printed {printed.strip()}",
                               "exact rounding check (arb enclosure)")
            if r != REFUTED:
                return nc(f"cannot decide whether {sp.sstr(other)} rounds to {printed.strip()}")
    if not _differs(d):
        v, method, _ = _prove(sp.Eq(a, b), [], {})
        if v == VERIFIED:
            return Verdict(VERIFIED, "equal numbers", f"prover: {method}")
        return nc("cannot decide whether these numbers are equal")
    if soft:
        return nc(soft)
    return Verdict(REFUTED, f"{sp.sstr(a)} != {sp.sstr(b)}", "exact arithmetic")


def _why_not_refutable(a_raw, b_raw, a, b, ctx, soft):
    """Why a false-looking equality may be a misreading (then it is not refuted), or ''."""
    for side in (a_raw, b_raw):
        if isinstance(side, sp.Symbol):
            return f"an equation for {side.name}: a definition or a result stated elsewhere"
    if not ctx["derivation"]:
        return "an equation, not a derivation step: it may be a condition to be solved"
    if ctx["constant_side"]:
        return "a step of an equation being solved (a side of the formula is a constant)"
    if ctx.get("known"):
        name, line = next(iter(ctx["known"].items()))
        return f"{name} is given by an equation at line {line}: the step may use it"
    if a.free_symbols != b.free_symbols:
        only = sorted(s.name for s in a.free_symbols ^ b.free_symbols)
        return f"the sides are in different names ({', '.join(only)}): a quantity fixed elsewhere"
    if {s.name for s in a.free_symbols} & _IMAG_NAMES:
        return "i or j may be the imaginary unit"
    return soft


def _nonidentity(a_raw, b_raw, a, b, ctx, soft):
    """A false rational identity: REFUTED only in a derivation that cannot be misread."""
    why = _why_not_refutable(a_raw, b_raw, a, b, ctx, soft)
    if why:
        return nc(why + " (the sides are not identical rational functions)")
    point, inside = _point(a, b, ctx.get("point_facts", ctx["facts"]))
    if point is None:
        return nc("not an identity, but no exact point where both sides are defined was found")
    where = "inside the paper's sign facts" if inside else "(no point inside the paper's sign facts found)"
    diff = ratfunc.factor(a - b) if _is_rational_function(a - b) else a - b
    return Verdict(REFUTED, f"left - right = {sp.sstr(diff)}; differs at "
                   + ", ".join(f"{k} = {v}" for k, v in sorted(point.items())) + f" {where}",
                   "exact: rational functions differ", counterexample=point)


def statement(stmt, parts, la_lb, ctx):
    """Decide an inequality, ``\\neq`` or a connective step (``A \\Leftrightarrow B``)."""
    for obj in parts:
        why = kind_problem(obj)
        if why:
            return nc(why)
    hard, soft = paren_problem(la_lb, ctx["functions"], ctx.get("applied", ()), _scalars(ctx))
    soft = soft or N.inner_decimal(*la_lb.split(" ; "))
    hard = hard or structure_problem(la_lb, parts, ctx)
    if hard:
        return nc(hard)
    syms = stmt.free_symbols
    facts = [f for f in ctx["facts"] if f.free_symbols <= syms]
    if facts:
        # under the paper's sign facts first: what they do not show, no wider domain shows
        v2, method2, cex2 = _prove(stmt, facts, ctx)
        if v2 == VERIFIED:
            return Verdict(VERIFIED, "holds under the paper's sign facts "
                           + ", ".join(sp.sstr(f) for f in facts), f"prover: {method2}")
        if v2 == REFUTED:
            at = ", ".join(f"{k} = {val}" for k, val in sorted((cex2 or {}).items()))
            return nc(f"false for some real values within the paper's sign facts ({at}): it may hold "
                      "under conditions lint cannot read")
    v, method, cex = _prove(stmt, [], ctx)
    if v == VERIFIED:
        return Verdict(VERIFIED, "holds for all real values" if syms else "true", f"prover: {method}")
    if not syms:
        if v == REFUTED and not soft:
            return Verdict(REFUTED, "false", f"prover: {method}")
        return nc(soft or f"the prover does not decide it ({method})")
    if v == REFUTED:
        at = ", ".join(f"{k} = {val}" for k, val in sorted((cex or {}).items()))
        return nc(f"false for some real values ({at}): it may hold under conditions lint cannot read")
    return nc(f"the prover does not decide it ({method})")
