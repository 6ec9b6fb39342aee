"""Mutation testing: the mutation operators, local changes of a printed side's expression tree."""

from __future__ import annotations

import itertools
import random
from dataclasses import dataclass, field

import sympy as sp

from .targets import Target

# --------------------------------------------------------------------------- mutation operators


@dataclass
class Mutant:
    """One mutant: the target, the mutated printed side and what changed."""

    target: Target
    printed: object
    operator: str
    description: str
    truth: bool | None = None
    truth_method: str = ""
    verdict: str = ""
    checker_method: str = ""
    seconds: float = 0.0
    extra: dict = field(default_factory=dict)

    @property
    def id(self):
        return f"{self.target.claim_id}#{self.operator}:{self.description}"


def _positions(e, path=()):
    """Every subexpression with its path of argument indices (preorder)."""
    yield path, e
    if isinstance(e, (sp.Add, sp.Mul, sp.Pow, sp.Abs)) or (isinstance(e, sp.Function) and e.args):
        for i, a in enumerate(e.args):
            yield from _positions(a, path + (i,))


def _replace(e, path, new):
    if not path:
        return new
    args = list(e.args)
    args[path[0]] = _replace(args[path[0]], path[1:], new)
    return e.func(*args)


def _short(e, n=60):
    t = str(e)
    return t if len(t) <= n else t[: n - 3] + "..."


def expression_mutants(e):
    """``(operator, description, mutated)`` for every local change of the expression ``e``.

    Operators (each at every applicable node):

    * ``sign``: negate one term of a sum; negate the base of a power (equivalent when the
      exponent is even); negate the whole side;
    * ``coefficient``: a number ``c`` (not an exponent) becomes ``c + 1``, ``2 c``;
      the whole side is doubled;
    * ``exponent``: ``b^e`` becomes ``b^(e+1)``, ``b^(e-1)`` (never ``b^0``);
    * ``drop``: one term of a sum removed;
    * ``swap``: two free symbols exchanged;
    * ``abs``: an absolute value dropped (negating its argument is no mutant: SymPy
      writes ``|-a|`` as ``|a|``).
    """
    seen = {e}
    out = []

    def add(op, desc, m):
        if m in seen or m.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            return
        seen.add(m)
        out.append((op, desc, m))

    pos = list(_positions(e))
    exponent_paths = {p + (1,) for p, x in pos if isinstance(x, sp.Pow)}
    add("sign", "negate the whole side", -e)
    add("coefficient", "double the whole side", 2 * e)
    for path, x in pos:
        if isinstance(x, sp.Add):
            for i, a in enumerate(x.args):
                add("sign", f"term {_short(a, 30)} -> {_short(-a, 30)}",
                    _replace(e, path, sp.Add(*[(-b if j == i else b) for j, b in enumerate(x.args)])))
                if len(x.args) >= 2:
                    add("drop", f"drop term {_short(a, 40)}",
                        _replace(e, path, sp.Add(*[b for j, b in enumerate(x.args) if j != i])))
        if isinstance(x, sp.Pow):
            b, ex = x.args
            if not (b.is_Number or b is sp.pi):
                add("sign", f"base of {_short(x, 30)} negated", _replace(e, path, sp.Pow(-b, ex)))
            if ex.is_Rational:
                for new in (ex + 1, ex - 1):
                    if new != 0:
                        add("exponent", f"{_short(x, 30)}: exponent {ex} -> {new}",
                            _replace(e, path, sp.Pow(b, new)))
        if isinstance(x, sp.Abs):
            a = x.args[0]
            add("abs", f"drop |.| of {_short(x, 30)}", _replace(e, path, a))
        if isinstance(x, sp.Rational) and path not in exponent_paths and x not in (0, -1):
            for new in (x + 1, 2 * x):
                add("coefficient", f"{x} -> {new}", _replace(e, path, new))
    syms = sorted(e.free_symbols, key=lambda s: s.name)
    for a, b in itertools.combinations(syms, 2):
        add("swap", f"{a} <-> {b}", e.xreplace({a: b, b: a}))
    return out


_RELFLIP = {sp.StrictLessThan: sp.StrictGreaterThan, sp.StrictGreaterThan: sp.StrictLessThan,
            sp.LessThan: sp.GreaterThan, sp.GreaterThan: sp.LessThan}
_WEAK = {sp.StrictLessThan: sp.LessThan, sp.StrictGreaterThan: sp.GreaterThan,
         sp.LessThan: sp.StrictLessThan, sp.GreaterThan: sp.StrictGreaterThan}


def relation_mutants(rel):
    """Mutants of a printed relation ``lhs op rhs``: the direction swapped, strictness changed,
    and every expression mutant of either side."""
    out = []
    seen = {rel}

    def add(op, desc, m):
        if m in (sp.true, sp.false) or m in seen:
            return
        seen.add(m)
        out.append((op, desc, m))

    f = type(rel)
    for new in (_RELFLIP[f], _WEAK[f]):
        add("relation", f"{rel.rel_op} -> {new.rel_op}", new(rel.lhs, rel.rhs, evaluate=False))
    for side, expr in (("lhs", rel.lhs), ("rhs", rel.rhs)):
        for op, desc, m in expression_mutants(expr):
            new = f(m, rel.rhs, evaluate=False) if side == "lhs" else f(rel.lhs, m, evaluate=False)
            add(op, f"{side}: {desc}", new)
    return out


def mutants_of(target, max_per_target=None):
    """All mutants of one target (deterministic order)."""
    if target.kind == "holds":
        raw = relation_mutants(target.printed)
    elif isinstance(target.printed, sp.MatrixBase):
        raw = []
        P = sp.Matrix(target.printed)
        for idx in range(len(P)):
            i, j = divmod(idx, P.cols)
            for op, desc, m in expression_mutants(P[idx]):
                Q = P.copy()
                Q[idx] = m
                raw.append((op, f"entry ({i + 1},{j + 1}): {desc}", Q))
        if P.rows >= 2:
            for i in range(P.rows - 1):
                Q = P.copy()
                Q.row_swap(i, i + 1)
                if Q != P:
                    raw.append(("swap", f"rows {i + 1} <-> {i + 2}", Q))
    else:
        raw = expression_mutants(target.printed)
    muts = [Mutant(target, m, op, desc) for op, desc, m in raw]
    if max_per_target is not None and len(muts) > max_per_target:
        rng = random.Random(target.claim_id)
        muts = sorted(rng.sample(muts, max_per_target), key=lambda mu: muts.index(mu))
    return muts
