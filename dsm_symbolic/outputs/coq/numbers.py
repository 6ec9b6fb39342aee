"""Printed decimals as Coq lemmas, proved with the Interval library (``interval`` tactic).

A decimal printed with ``d`` digits after the point stands for the closed interval
``printed +- 5 10^(-d-1)`` (the convention of :func:`dsm_symbolic.decision.exact.decide.rounds_to`).  For an
exact real constant ``v`` (rationals, ``pi``, square roots) the lemma is

* ``lo <= v <= hi``            when the printed digits are the rounded value (``rounds``), or
* ``v < lo \\/ hi < v``         when they are not,

with ``lo``, ``hi`` exact rationals computed from the printed text by :class:`fractions.Fraction`
(never parsed as Python).  ``interval`` encloses ``v`` by outward-rounded floating-point
arithmetic inside Coq; its computations run on Coq's primitive floats, so ``Print Assumptions``
lists the primitive-float specifications (``FloatAxioms.*``, ``Uint63.*``) and
``Classical_Prop.classic`` beside the axioms of ``R``: :data:`INTERVAL_AXIOMS` is what such a
lemma may rest on, and the runner accepts nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy as sp

from .printer import CoqPrinter, NotExportable, exportable

#: the line that loads the Interval library (after the prelude's ``Require``)
INTERVAL_REQUIRE = "From Interval Require Import Tactic."
#: axioms an ``interval`` proof may use: the primitive integers' and floats' specifications
#: (kernel primitives, stated as axioms by Coq's library) and excluded middle
INTERVAL_AXIOM_PREFIXES = ("FloatAxioms.", "Uint63.", "PrimFloat.", "PrimInt63.")
INTERVAL_AXIOMS_EXACT = frozenset({"Classical_Prop.classic"})


def interval_axiom(name):
    """Is ``name`` one of the axioms an ``interval`` proof rests on (see the module doc)?"""
    return name in INTERVAL_AXIOMS_EXACT or name.startswith(INTERVAL_AXIOM_PREFIXES)


def accepted_interval(printed):
    """``(lo, hi)`` as exact :class:`sympy.Rational` for the printed decimal text."""
    t = printed.strip()
    try:
        p = Fraction(t)
    except (ValueError, ZeroDivisionError):
        raise NotExportable(f"printed value {printed!r} is not a decimal") from None
    d = len(t.split(".")[1]) if "." in t else 0
    half = Fraction(5, 10 ** (d + 1))
    lo, hi = p - half, p + half
    return sp.Rational(lo.numerator, lo.denominator), sp.Rational(hi.numerator, hi.denominator)


@dataclass(frozen=True)
class CoqRounding:
    """A printed decimal against an exact constant.

    Parameters
    ----------
    id : str
        The claim id (a table cell, a printed constant).
    value : sympy expression
        The exact value (no free symbols): rationals, ``pi``, half-integer powers.
    printed : str
        The decimal as printed (``"0.0064"``).
    rounds : bool
        True: the lemma states that ``value`` rounds to ``printed``; False: that it does not.
    """

    id: str
    value: object
    printed: str
    rounds: bool = True
    note: str = ""

    @property
    def bounds(self):
        return accepted_interval(self.printed)

    @property
    def statement(self):
        lo, hi = self.bounds
        v = sp.sympify(self.value, strict=True)
        if self.rounds:
            return sp.And(sp.LessThan(lo, v, evaluate=False), sp.LessThan(v, hi, evaluate=False),
                          evaluate=False)
        return sp.Or(sp.StrictLessThan(v, lo, evaluate=False), sp.StrictLessThan(hi, v, evaluate=False),
                     evaluate=False)


def rounding_text(item: CoqRounding, name: str, require_line: str):
    """``(text, main_lemma, lemmas)`` of a rounding item; raises NotExportable."""
    v = sp.sympify(item.value, strict=True)
    if v.free_symbols:
        raise NotExportable(f"value {v} has free symbols {sorted(map(str, v.free_symbols))}")
    ok, why = exportable(item.statement)
    if not ok:
        raise NotExportable(why)
    P = CoqPrinter({})
    lo, hi = item.bounds
    vt, lt, ht = P.expr(v), P.expr(lo), P.expr(hi)
    if item.rounds:
        goal, proof = f"{lt} <= {vt} <= {ht}", "split; interval."
        what = f"rounds to the printed {item.printed}"
    else:
        goal, proof = f"{vt} < {lt} \\/ {ht} < {vt}", "first [left; interval | right; interval]."
        what = f"does not round to the printed {item.printed}"
    lines = [f"(* dsm-symbolic: Coq export of claim {item.id} (rounding) *)",
             f"(* the exact value {sp.sstr(v)} {what}: accepted interval [{lo}, {hi}] *)"]
    if item.note:
        lines += [f"(* {ln} *)" for ln in item.note.replace("*)", "* )").splitlines()]
    lines += ["", require_line, INTERVAL_REQUIRE, "Open Scope R_scope.", "",
              f"Lemma {name} : {goal}.", f"Proof. {proof} Qed.", ""]
    return "\n".join(lines), name, [name]


@dataclass(frozen=True)
class CoqNumeric:
    """A relation (or ``And`` of relations) between exact real constants, proved by
    ``interval`` (or ``lra`` for the rational ones): a witness evaluated at exact values."""

    id: str
    statement: object
    note: str = ""


def numeric_text(item: CoqNumeric, name: str, require_line: str):
    """``(text, main_lemma, lemmas)`` of a numeric item; raises NotExportable."""
    st = item.statement
    if st.free_symbols:
        raise NotExportable(f"numeric statement has free symbols {sorted(map(str, st.free_symbols))}")
    ok, why = exportable(st)
    if not ok:
        raise NotExportable(why)
    P = CoqPrinter({})
    lines = [f"(* dsm-symbolic: Coq export of claim {item.id} (numeric) *)"]
    if item.note:
        lines += [f"(* {ln} *)" for ln in item.note.replace("*)", "* )").splitlines()]
    lines += ["", require_line, INTERVAL_REQUIRE, "Open Scope R_scope.", "",
              f"Lemma {name} : {P.boolean(st)}.",
              "Proof. repeat split; first [lra | interval | interval with (i_prec 100)]. Qed.", ""]
    return "\n".join(lines), name, [name]
