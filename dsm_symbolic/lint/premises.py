"""Equations that restate an earlier equation of the paper, or its real or imaginary part.

A paper poses an equation (``1 + N(A)\\,W(j\\omega) = 0``, "a periodic motion requires ...") or
derives one, and then writes it again in another form: "its imaginary part vanishes where
$\\omega^2 T\\mu = 1$", "the real part reads ...", "which is ...".  Such a step is not an
identity of its two sides, so plain algebra leaves it undecided; it is decided against the
equations printed before it in the same section (the last :data:`WINDOW`):

* VERIFIED when, with the functions and definitions applied, the numerator of ``left - right``
  is the numerator of an earlier equation (of its real or imaginary part, the names read as
  real, where it holds the imaginary unit) times a factor that cannot vanish: a nonzero number,
  ``pi`` and powers of names the paper states positive or negative.  The two equations then hold
  at the same points (where both are defined), so the step restates the earlier one; the reason
  names it.  Like a step that follows from a result (:mod:`.results`), the earlier equation is
  judged where it is printed.
* never REFUTED: a step that is no such restatement may be a new condition, a result fixed by
  other equations, or the earlier equation evaluated at other values.

A result ``X = e`` of a decorated name (``\\omega^\\star = 1/\\sqrt{T\\mu}``, ``A_h = ...``) is
the value of the unknown it is named after (``\\omega``, ``A``; an accent, ``\\tilde\\omega``,
makes another quantity): it is VERIFIED when it solves an earlier equation of the section
(:func:`solved`), and likewise never REFUTED.
"""

from __future__ import annotations

import sympy as sp

from . import functions as F

#: earlier equations of the section a step is compared with
WINDOW = 4
#: largest side (SymPy nodes) compared
MAX_OPS = 400

_PI = sp.Dummy("pi")


def difference(a, b):
    """``a - b`` for two scalar expressions, else None (a matrix, a set, a relation)."""
    if not all(isinstance(x, sp.Expr) and not getattr(x, "is_Matrix", False) for x in (a, b)):
        return None
    try:
        return a - b
    except (TypeError, ValueError, NotImplementedError):
        return None


def _numerator(e):
    """The expanded numerator of ``e`` (pi an indeterminate), or None."""
    if not isinstance(e, sp.Expr) or not F.small(e, MAX_OPS) or e.has(sp.re, sp.im):
        return None
    try:
        num = sp.expand(sp.fraction(sp.together(e.xreplace({sp.pi: _PI})))[0])
    except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
        return None
    return num if num.free_symbols - {_PI} else None


def forms(diff):
    """The equations ``diff = 0`` stands for: [(what, numerator)] -- itself when real, its
    real and imaginary parts (names real) when it holds the imaginary unit."""
    if not isinstance(diff, sp.Expr):
        return []
    if not diff.has(sp.I):
        num = _numerator(diff)
        return [("", num)] if num is not None else []
    if not F._rational_in_i(diff) or not F.small(diff, MAX_OPS):
        return []
    out = []
    for what, real in (("the real part of ", True), ("the imaginary part of ", False)):
        try:
            num = _numerator(F._part(diff, real))
        except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
            num = None
        if num is not None:
            out.append((what, num))
    return out


def enter(store, section):
    """Forget the equations of other sections than ``section``."""
    if store.get("section") != section:
        store.clear()
        store["section"] = section


def note(store, line, latex, a, b):
    """Remember the equation ``a = b`` printed at ``line``."""
    diff = difference(a, b)
    if isinstance(a, sp.Symbol) and diff is not None and a not in b.free_symbols:
        store.setdefault("results", {})[a] = b  # a result: used with the next ones of the section
    got = forms(diff)
    if got:
        store.setdefault("equations", []).append((line, latex, got, diff))
        del store["equations"][:-WINDOW]


def _nonvanishing(factor, signs):
    """Is ``factor`` (a polynomial) a nonzero number times pi and powers of signed names?"""
    for f in sp.Mul.make_args(factor):
        base = f.base if f.is_Pow and f.exp.is_Integer else f
        if base.is_Number and base != 0:
            continue
        if base == _PI or base in signs:
            continue
        return False
    return True


def restates(a, b, store, signs):
    """``(line, latex, what)`` of the latest earlier equation that ``a = b`` restates, or
    None."""
    diff = difference(a, b)
    mine = _numerator(diff) if isinstance(diff, sp.Expr) and not diff.has(sp.I) else None
    if mine is None:
        return None
    for line, latex, got, _ in reversed(store.get("equations", [])):
        for what, num in got:
            if not (mine.free_symbols - {_PI}) <= (num.free_symbols | set(signs)):
                continue
            try:
                ratio = sp.cancel(mine / num)
            except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
                continue
            top, bottom = sp.fraction(sp.factor(ratio))
            if ratio != 0 and _nonvanishing(top, signs) and _nonvanishing(bottom, signs):
                return line, latex, what
    return None


def _base(name):
    """The name a result stands for: ``omegastar`` -> ``omega``, ``A_h`` -> ``A`` (a star or a
    subscript marks the value of the quantity; an accent makes another quantity)."""
    base = name.split("_")[0]
    return base[:-4] if base.endswith("star") and len(base) > 4 else base


def solved(values, store, signs):
    """Which results of one item solve an earlier equation of the section.

    ``values``: {result name: value}.  Each result ``X`` stands for the unknown of the earlier
    equation named as its base (``omega^\\star`` for ``omega``); the results stated before in
    the section are substituted with them (``A^\\star`` after ``\\omega^\\star``), each signed
    name is written ``s * y**2`` (``y > 0``, radicals exact).  A form of the equation (itself,
    or its real or imaginary part) in no names but the substituted unknowns and the paper's
    signed parameters that vanishes so, and not without ``X``'s value, credits ``X``.  Returns
    {result name: (line, latex, what)}."""
    got = {}
    together = {**store.get("results", {}), **values}
    for line, latex, _, diff in reversed(store.get("equations", [])):
        for name, hit in _solves(together, line, latex, diff, signs).items():
            if sp.Symbol(name) not in values:
                continue
            got.setdefault(name, hit)
    return got


def _solves(values, line, latex, diff, signs):
    """:func:`solved` for one earlier equation ``diff = 0``: a result is credited by a form
    that vanishes with it and not without it (its value is what makes the form vanish)."""
    by_name = {s.name: s for s in diff.free_symbols}
    unknown = {x: by_name[_base(x.name)] for x in values
               if _base(x.name) != x.name and _base(x.name) in by_name and x not in diff.free_symbols}
    if not unknown:
        return {}
    subs = {u: values[x] for x, u in unknown.items()}
    got = {}
    for what, real in ((("the real part of ", True), ("the imaginary part of ", False))
                       if diff.has(sp.I) else (("", None),)):
        form = _form(diff, real)
        if form is None or not form.free_symbols <= set(subs) | set(signs):
            continue
        if not _vanishes(diff, real, subs, signs):
            continue
        for x, u in unknown.items():
            if u in form.free_symbols and x.name not in got and \
                    _vanishes(diff, real, {k: v for k, v in subs.items() if k != u}, signs) is False:
                got[x.name] = (line, latex, what)
    return got


def _vanishes(diff, real, subs, signs):
    """Does the form of ``diff`` (itself, or its real or imaginary part) vanish identically with
    ``subs`` and each signed name written ``s * y**2``?  True, False, or None (not decided)."""
    from .judge import _is_rational_function, _zero

    reps = {y: sign * sp.Symbol(f"{y.name}_sq", positive=True) ** 2 for y, sign in signs.items()}
    try:
        sub = diff.xreplace({k: v.xreplace(reps) for k, v in subs.items()}).xreplace(reps)
        if not F.small(sub, MAX_OPS):
            return None
        rest = sub if real is None else F._part(sub, real)
    except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
        return None
    if not _is_rational_function(rest):
        return None
    return _zero(rest)


def _form(diff, real):
    """``diff`` itself (``real`` None) or its real or imaginary part (names real), or None."""
    if real is None:
        return diff
    if not F._rational_in_i(diff):
        return None
    try:
        return F._part(diff, real)
    except (TypeError, ValueError, ArithmeticError, RecursionError, NotImplementedError):
        return None
