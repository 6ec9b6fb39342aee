"""What every claim kind compiles to (:class:`Compiled`) and the small checks they share: no
undefined function left in a side, a refutation's one line, UNDECIDED where no closed form
exists, a declared symbol by name, a long formula shortened whole, an inequality of positive
sides decided between their squares.  The kinds' modules (:mod:`.kinds`, :mod:`.loopkinds`,
:mod:`.hurwitz`, :mod:`.monotone`, ...) import this one; it imports none of them."""

from __future__ import annotations

import sympy as sp

from ...verdicts.registry import UNDECIDED, Outcome
from .loops import NoClosedForm
from .schema import ClaimsFileError, show


class Compiled:
    """What a kind compiles to: the decision and the claim's one-line statement."""

    def __init__(self, decide, statement, derived=None, variable=None):
        self.decide = decide
        self.statement = statement
        self.derived = derived    # thunk of the derived quantity (for ``define``), or None
        self.variable = variable  # the variable of a derived function (a describing function's a)


def no_undefined(e, where, defined=()):
    """``e`` holds no undefined function but those ``defined`` (a claim's ``define``)."""
    fs = sorted({str(f.func) for f in e.atoms(sp.core.function.AppliedUndef)} - set(defined)) \
        if hasattr(e, "atoms") else []
    if fs:
        raise ClaimsFileError(f"{where}: {show(fs[0])}(...) is not defined here; pick the side without "
                              "it (side = ...), or use a kind that derives it (transfer_function, "
                              "describing_function, hb_equation)")
    return e


def explain(out, what):
    """A refutation's one line: the printed and the derived expression."""
    if str(out.verdict) == "REFUTED" and out.paper is not None and out.derived is not None:
        out.why = (f"{what}: printed {brief(out.paper, 70)}, derived {brief(_tidy(out.derived), 70)}")
    return out


def _tidy(e):
    r"""The derived side as a reader writes it: a small rational expression factored
    (``4M(KT_1 + KT_2)/(\pi(T_1/T_2 + 2 + T_2/T_1))`` as ``4KMT_1T_2/(\pi(T_1 + T_2))``); for the
    message only, the decision is made on ``e`` as it is."""
    if not isinstance(e, sp.Expr):
        return e
    if e.atoms(sp.Function) or sp.count_ops(e) > 60:
        from .mathtext import lowest_with_radicals

        low = lowest_with_radicals(e)
        return low if sp.count_ops(low) < sp.count_ops(e) else e
    try:
        return sp.factor(sp.cancel(e))
    except Exception:  # noqa: BLE001 - a form SymPy cannot factor: printed as derived
        return e


#: what stands for a subexpression :func:`brief` leaves out
ELIDED = sp.Symbol("...")


def brief(e, limit=80):
    """``e`` as one whole formula of about ``limit`` characters at most: subexpressions
    replaced by ``...`` (every occurrence at once, the smallest that brings the text within the
    limit, else the one that saves the most), the rest as printed, nothing re-evaluated:
    balanced, never a string cut mid-formula.  A power of one name (``w**2``) is never left out
    alone (``...*T1**2`` says nothing), and a dummy variable prints as its name where no other
    name is spelled so (``Omega``, not ``_Omega``)."""
    if not isinstance(e, sp.Basic):
        return sp.sstr(e)
    names = {x.name for x in e.free_symbols if not isinstance(x, sp.Dummy)}
    e = e.xreplace({d: sp.Symbol(d.name) for d in e.atoms(sp.Dummy) if d.name not in names})
    text = sp.sstr(e)
    for _ in range(40):
        excess = len(text) - limit
        if excess <= 0:
            return text
        counts = {}
        for x in sp.preorder_traversal(e):
            if x is not e and x.args and x != ELIDED and not isinstance(x, (sp.Number, sp.NumberSymbol)) \
                    and not (x.is_Pow and x.base.is_Symbol and x.exp.is_Number):
                counts[x] = counts.get(x, 0) + 1
        if not counts:
            return text
        saved = {x: n * (len(sp.sstr(x)) - 3) for x, n in counts.items()}
        enough = [x for x in saved if saved[x] >= excess]
        pick = min(enough, key=lambda x: len(sp.sstr(x))) if enough else max(saved, key=saved.get)
        e = _elide(e, pick)
        text = sp.sstr(e)
    return text


def _elide(e, part):
    """``e`` with every occurrence of ``part`` made :data:`ELIDED`, rebuilt unevaluated."""
    if e == part:
        return ELIDED
    if not e.args or isinstance(e, (sp.Number, sp.NumberSymbol)):
        return e
    try:
        return e.func(*[_elide(a, part) for a in e.args], evaluate=False)
    except (TypeError, ValueError):
        return ELIDED


def undecided_on_no_closed_form(fn):
    def decide(ctx):
        try:
            return fn(ctx)
        except NoClosedForm as exc:
            return Outcome(UNDECIDED, "no closed form", why=str(exc).splitlines()[0])
    return decide


def not_on_a_free_root(N, out):
    """``out`` UNDECIDED where it rests on a value of a symbol standing for a root of an HB
    equation (:meth:`.mathtext.Notation.implicit_in`): a counterexample (REFUTED) or a witness
    (VERIFIED) that sets it is a point where it is a free number, not the root; what holds
    for every value of the symbol (VERIFIED for all) holds for the root too, and is kept."""
    from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED

    point = out.counterexample if out.verdict is REFUTED else (out.extra or {}).get("witness") \
        if out.verdict is VERIFIED else None
    held = sorted(k.name for k in N.implicit if k.name in (point or {}))
    if not held:
        return out
    k = next(s for s in N.implicit if s.name == held[0])
    what = "counterexample" if out.verdict is REFUTED else "witness"
    return Outcome(UNDECIDED, out.method, out.paper, out.derived, out.assumptions, why=(
        f"the {what} sets {k.name} = {point[k.name]}, but {k.name} stands for {N.implicit[k]}, not a "
        f"free symbol (give it with derive): {out.verdict.value} only there [{out.why}]"[:400]))


def declared_symbol(ctx, name, where):
    sym = ctx.notation.symbols.get(name)
    if sym is None:
        raise ClaimsFileError(f"{where}: {show(name)} is not declared in [symbols]")
    return sym


def _plainly_positive(e):
    """Is ``e`` positive by its form alone: positive symbols and numbers, ``pi`` and ``E``, under
    sums, products and powers (any exponent of a positive base)?  Sound and immediate, where
    SymPy's ``is_positive`` may evaluate nested radicals numerically for minutes; ``False``
    means only "not by its form"."""
    if e.is_Symbol or e.is_Number or e in (sp.pi, sp.E):
        return e.is_positive is True
    if e.is_Add or e.is_Mul:
        return all(_plainly_positive(x) for x in e.args)
    if e.is_Pow:
        return _plainly_positive(e.base) and e.exp.is_real is True
    return False


def squared_sides(st, A, printed=None):
    """An inequality between two sides with radicals that the prover leaves open, decided as
    the same inequality between their squares, or None.

    Sound both ways: when both sides are positive by their form for every value the
    declarations allow (:func:`_plainly_positive`), ``a > b`` and ``a^2 > b^2`` hold at the same points (so do ``>=``,
    ``<``, ``<=``); squaring clears the radicals a side shares with its own square
    (``\\sqrt{T\\varepsilon}``), so fewer variables reach the decision procedures."""
    from ...decision.exact.decide import holds
    from ...errors import ProverError

    rels = (sp.StrictGreaterThan, sp.GreaterThan, sp.StrictLessThan, sp.LessThan)
    if not isinstance(st, rels) or not st.has(sp.Pow):
        return None
    if type(printed) is not type(st):
        printed = None
    a, b = st.lhs, st.rhs
    if not (_plainly_positive(a) and _plainly_positive(b)):
        return None
    if not any(p.exp.is_Rational and not p.exp.is_Integer for p in st.atoms(sp.Pow)):
        return None
    sq = type(st)(a ** 2 - b ** 2, 0, evaluate=False)
    try:
        out = holds(sq, A)
    except ProverError:
        return None
    if out.verdict is UNDECIDED:
        return None
    out.method = f"{out.method}; as the squares of its sides, both positive by the declarations"[:200]
    shown = st if printed is None else printed
    op = {sp.StrictGreaterThan: ">", sp.GreaterThan: ">=", sp.StrictLessThan: "<", sp.LessThan: "<="}[type(st)]
    out.why = (f"both sides are positive by the declarations, so it holds where "
               f"({brief(shown.lhs, 50)})**2 {op} ({brief(shown.rhs, 50)})**2 does: " + (out.why or ""))
    out.derived = st  # what holds: the statement itself (its certificate is the squares')
    return out
