"""The reduced problem: its factors, atoms, recorded reductions and the judgement of a point
(built by :func:`~dsm_symbolic.decision.prover.frontend.build_problem`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import sympy as sp

from . import logic as L
from .exprs import OP_SIGNS, RELATIONS, GenRing
from .numbers import INF, Bound, estr, simplest_between

_REL_CLASS = {v: k for k, v in RELATIONS.items()}


def make_relation(expr, op):
    return _REL_CLASS[op](expr, 0, evaluate=False)


@dataclass
class Factor:
    """An irreducible factor over the generators (primitive, positive leading coefficient)."""

    fid: int
    poly: object  # fmpq_mpoly over the problem's GenRing
    expr: sp.Expr
    symbols: frozenset
    polynomial: bool  # a polynomial in the variables only (no radicals, Abs, pi)
    sign: int | None  # sign fixed on the domain by the bounds, else None


@dataclass
class Atom:
    """``const * prod f^num / f^den  op  0``; ``const`` is +1, or 0 for an identically zero
    numerator (then only the denominators matter, for definedness)."""

    op: str
    const: int
    factors: tuple  # ((fid, num, den), ...)
    expr: sp.Expr  # the reduced left-hand side, for display
    relation: sp.Basic  # the relation it came from
    is_bound: bool = False


@dataclass
class Reduction:
    kind: str
    source: object
    target: object
    side_conditions: tuple = ()

    def as_dict(self):
        return {
            "kind": self.kind,
            "from": estr(self.source),
            "to": estr(self.target),
            "side_conditions": [estr(c) for c in self.side_conditions],
        }

    def as_tuple(self):
        return (self.kind, self.source, self.target, tuple(self.side_conditions))


@dataclass
class Problem:
    """The reduced problem: for all points of the domain, the statement holds."""

    variables: tuple
    ring: GenRing
    factors: list
    atoms: list
    statement: tuple  # formula over statement/hypothesis atoms
    hypotheses: tuple  # formula: the non-bound assumptions
    bound_formula: tuple  # formula: the one-variable bounds of the remaining variables
    bounds: dict  # variable -> Bound
    nonzero: frozenset
    reductions: list
    original_statement: sp.Basic
    original_assumptions: tuple
    substitutions: dict  # symbol -> expression (in the other symbols)
    eliminated: dict  # symbol -> Bound (parameters dropped by the reductions)
    is_identity: bool = False
    vacuous: bool = False
    clamp: frozenset = field(default_factory=frozenset)  # radicands shown >= 0 on the domain

    def atom_sign(self, atom: Atom, fsign) -> int | None:
        """Sign of an atom's left-hand side from its factors' signs; None if undefined."""
        s = atom.const
        for fid, num, den in atom.factors:
            v = fsign(fid)
            if v is None:
                return None
            if v == 0:
                if den:
                    return None
                s = 0
            elif (num + den) % 2 == 1:
                s = -s if v < 0 else s
        return s

    def atom_truth(self, atom: Atom, fsign):
        s = self.atom_sign(atom, fsign)
        if s is None:
            return None
        return s in OP_SIGNS[atom.op]

    def _judge_plan(self):
        plan = getattr(self, "_plan", None)
        if plan is None:
            dom = L.AND(self.bound_formula, self.hypotheses)
            dom_atoms = sorted({leaf[1] for leaf in L.leaves(dom) if leaf[0] == "atom"})
            st_atoms = sorted({leaf[1] for leaf in L.leaves(self.statement) if leaf[0] == "atom"})
            plan = (dom, dom_atoms, st_atoms)
            self._plan = plan
        return plan

    def judge(self, fsign) -> str:
        """``'out'`` (not in the domain), ``'undefined'``, ``'false'`` or ``'true'`` at a point
        where ``fsign(fid)`` gives each factor's sign (None where undefined).

        A point is in the domain when every assumption is defined and true there; the statement
        must be defined (every relation in it) and true at every point of the domain."""
        dom, dom_atoms, st_atoms = self._judge_plan()
        truth = {}
        for i in dom_atoms:
            t = self.atom_truth(self.atoms[i], fsign)
            if t is None:
                return "out"
            truth[i] = t
        if not L.evaluate(dom, lambda n: truth[n[1]]):
            return "out"
        for i in st_atoms:
            if i not in truth:
                t = self.atom_truth(self.atoms[i], fsign)
                if t is None:
                    return "undefined"
                truth[i] = t
        return "true" if L.evaluate(self.statement, lambda n: truth[n[1]]) else "false"

    def witness_point(self, values: dict) -> dict:
        """A full assignment of the ORIGINAL symbols from values of the remaining variables."""
        point = {v: sp.Rational(values[v]) for v in self.variables if v in values}
        for s, b in self.eliminated.items():
            point[s] = _pick(b, s in self.nonzero)
        free = set().union(*[e.free_symbols for e in self.substitutions.values()]) if self.substitutions else set()
        for s in free:
            if s not in point:
                point[s] = sp.Integer(0)
        for s, e in self.substitutions.items():
            point[s] = e.xreplace(point)
        return point


def _pick(b: Bound, nonzero: bool):
    if b.lo == b.hi and not isinstance(b.lo, float):
        return sp.Rational(b.lo)
    lo = b.lo if not isinstance(b.lo, float) else -INF
    hi = b.hi if not isinstance(b.hi, float) else INF
    q = simplest_between(lo, hi)
    if nonzero and q == 0:
        q = simplest_between(Fraction(0), hi) if (hi == INF or hi > 0) else simplest_between(lo, Fraction(0))
    return sp.Rational(q.numerator, q.denominator)
