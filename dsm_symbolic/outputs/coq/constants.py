"""Constants Coq has no name for, as variables with the facts that pin them down.

A decision can rest on a real constant that the exported fragment cannot print: a certified
root of a polynomial with transcendental coefficients (:class:`~dsm_symbolic.decision.exact.certroot.CertifiedRoot`,
an HB frequency at a paper's example values) or a value of Euler's Gamma at a rational point (a
describing function's coefficient).  :func:`abstract` replaces each by a fresh variable ``c``
with hypotheses:

* a certified root of ``p``: ``lo <= c <= hi`` and ``p(c) = 0``, with decimal ``lo``, ``hi``
  from the root's arb enclosure; the export adds the lemma ``p(lo) * p(hi) <= 0`` (``interval``),
  so coqc checks that ``[lo, hi]`` holds a root, and the claim is proved for every root there
  (the isolation that there is one only is arb's);
* ``gamma(r)``: ``lo <= c <= hi`` from arb's enclosure of ``Gamma(r)``, a hypothesis coqc does
  not check (Coq's library has no Gamma): the lemma is proved for every ``c`` in the interval,
  and the item's note names the enclosure it rests on.

:class:`CoqEnclosed` is a statement over such constants proved by the Interval library
(``interval`` with the hypotheses' bounds) or by ``lra``/``nra``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import sympy as sp

from .printer import NotExportable

#: digits after the point of the decimal bounds written for an abstracted constant
DIGITS = 24


def _abstractable(e):
    from ...decision.exact.certroot import CertifiedRoot

    if isinstance(e, CertifiedRoot):
        return True
    return isinstance(e, sp.gamma) and e.args[0].is_Rational


def _decimal_bounds(e):
    from ...decision.exact.intervals import enclose

    lo, hi = enclose(e, prec=160)
    k = 10 ** DIGITS
    flo = Fraction(int((lo * k).__floor__()), k)
    fhi = Fraction(int(-((-hi * k).__floor__())), k)
    return sp.Rational(flo.numerator, flo.denominator), sp.Rational(fhi.numerator, fhi.denominator)


@dataclass
class Abstracted:
    """The result of :func:`abstract`: the substitution, hypotheses, root lemmas and notes."""

    subs: dict = field(default_factory=dict)
    hypotheses: list = field(default_factory=list)
    sign_changes: list = field(default_factory=list)   # (name, x, lo, y, hi, p(x) * p(y) <= 0)
    trusted: list = field(default_factory=list)        # enclosures coqc does not check


def abstract(exprs):
    """:class:`Abstracted` for every abstractable constant in ``exprs`` (SymPy objects)."""
    found = []
    for e in exprs:
        if not isinstance(e, sp.Basic):
            continue
        for sub in sp.preorder_traversal(e):
            if _abstractable(sub) and sub not in found:
                found.append(sub)
    out = Abstracted()
    for k, c in enumerate(sorted(found, key=sp.srepr), start=1):
        v = sp.Symbol(f"dsm_c{k}", real=True)
        lo, hi = _decimal_bounds(c)
        out.subs[c] = v
        out.hypotheses += [sp.LessThan(lo, v, evaluate=False), sp.LessThan(v, hi, evaluate=False)]
        if isinstance(c, sp.gamma):
            out.trusted.append(f"{v} = Gamma({c.args[0]}) in [{lo}, {hi}] (arb enclosure)")
            continue
        p = sp.expand(c.poly.xreplace({c.var: v}))
        out.hypotheses.append(sp.Eq(p, 0, evaluate=False))
        # p(x) p(y) <= 0 at x = lo, y = hi: stated over two variables set to the bounds, so
        # that the file prints the polynomial, not the exact rationals of its values there
        x, y = sp.Symbol(f"dsm_lo{k}", real=True), sp.Symbol(f"dsm_hi{k}", real=True)
        prod = sp.Mul(p.xreplace({v: x}), p.xreplace({v: y}), evaluate=False)
        out.sign_changes.append((f"root{k}", x, lo, y, hi, sp.LessThan(prod, 0, evaluate=False)))
    return out


def has_abstractable(exprs):
    return any(isinstance(e, sp.Basic) and any(_abstractable(s) for s in sp.preorder_traversal(e))
               for e in exprs)


@dataclass(frozen=True)
class CoqEnclosed:
    """``statement`` (over abstracted constants, no other free symbols) under ``hypotheses``,
    with the sign-change lemmas of the certified roots; see the module doc."""

    id: str
    statement: object
    hypotheses: tuple = ()
    sign_changes: tuple = ()
    trusted: tuple = ()
    note: str = ""


def enclosed_rounding(cid, value, interval, printed, rounds, note=""):
    """A printed decimal against an exact value (with or without abstractable constants):
    ``lo <= value <= hi`` (``rounds``) or ``value < lo \\/ hi < value``, ``interval = (lo, hi)``
    the exact interval the decision accepted for the printed text (its certificate's)."""
    a = abstract([value])
    v = sp.sympify(value, strict=True).xreplace(a.subs)
    lo, hi = (_exact(x) for x in interval)
    if rounds:
        stmt = sp.And(sp.LessThan(lo, v, evaluate=False), sp.LessThan(v, hi, evaluate=False),
                      evaluate=False)
    else:
        stmt = sp.Or(sp.StrictLessThan(v, lo, evaluate=False), sp.StrictLessThan(hi, v, evaluate=False),
                     evaluate=False)
    what = "rounds" if rounds else "does not round"
    return CoqEnclosed(cid, stmt, tuple(a.hypotheses), tuple(a.sign_changes), tuple(a.trusted),
                       note or f"the exact value {what} to the printed {printed}: accepted [{lo}, {hi}]")


def _exact(x):
    """A bound of an accepted interval: a fraction string read by ``Fraction`` (never as Python)."""
    if isinstance(x, str):
        try:
            f = Fraction(x)
        except (ValueError, ZeroDivisionError):
            raise NotExportable(f"accepted interval bound {x!r} is not a fraction") from None
        return sp.Rational(f.numerator, f.denominator)
    return sp.sympify(x, strict=True)


def enclosed_statement(cid, statement, hypotheses=(), note=""):
    """A relation over symbols and abstractable constants: ``(statement, hypotheses, abstracted)``
    with the constants replaced (for a :class:`~.items.CoqItem`)."""
    a = abstract([statement, *hypotheses])
    stmt = statement.xreplace(a.subs)
    hyps = [h.xreplace(a.subs) for h in hypotheses] + list(a.hypotheses)
    return stmt, hyps, a


def enclosed_text(item: CoqEnclosed, name: str):
    """``(text, main_lemma, lemmas)`` of a :class:`CoqEnclosed`; raises NotExportable."""
    from .numbers import INTERVAL_REQUIRE
    from .prelude import PRELUDE
    from .printer import CoqPrinter, coq_names, exportable

    syms = set(item.statement.free_symbols)
    for h in item.hypotheses:
        syms |= h.free_symbols
    order = sorted(syms, key=lambda s: s.name)
    if any(not s.name.startswith("dsm_c") for s in order):
        raise NotExportable("an enclosed statement has free symbols besides its constants")
    for what in (item.statement, *item.hypotheses, *(sc[-1] for sc in item.sign_changes)):
        ok, why = exportable(what)
        if not ok:
            raise NotExportable(why)
    names = coq_names(order)
    P = CoqPrinter(names)
    first, rest = PRELUDE.split("\n", 1)
    lines = [f"(* dsm-symbolic: Coq export of claim {item.id} (enclosed constants) *)"]
    lines += [f"(* {ln} *)" for ln in item.note.replace("*)", "* )").splitlines()]
    lines += [f"(* rests on: {t} *)" for t in item.trusted]
    lines += ["", first, INTERVAL_REQUIRE, rest, ""]
    lemmas = []
    for tag, x, lo, y, hi, st in item.sign_changes:
        lemmas.append(f"{name}_{tag}")
        nm = coq_names([x, y])
        Q = CoqPrinter(nm)
        lines += ["(* [lo, hi] holds a root: the polynomial changes sign *)",
                  f"Lemma {name}_{tag} : forall {nm[x]} {nm[y]} : R, {nm[x]} = {Q.expr(lo)} ->"
                  f" {nm[y]} = {Q.expr(hi)} -> {Q.boolean(st)}.",
                  f"Proof. intros {nm[x]} {nm[y]} Hlo Hhi. subst {nm[x]} {nm[y]}."
                  " first [interval | interval with (i_prec 200)]. Qed.", ""]
    binders = " ".join(names[s] for s in order)
    hyps = " -> ".join(f"({P.boolean(h)})" for h in item.hypotheses)
    goal = f"forall {binders} : R, {hyps} -> {P.boolean(item.statement)}" if order else P.boolean(item.statement)
    lines += [f"Lemma {name} : {goal}.", "Proof."]
    if order:
        lines.append("  intros " + binders + " " + " ".join(f"H{k}" for k in range(len(item.hypotheses))) + ".")
    lines += ["  first [ (repeat split; first [lra | interval | interval with (i_prec 200)])",
              "        | (left; first [interval | interval with (i_prec 200)])",
              "        | (right; first [interval | interval with (i_prec 200)]) ].", "Qed.", ""]
    lemmas.append(name)
    return "\n".join(lines), name, lemmas
