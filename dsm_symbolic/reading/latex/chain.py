"""Relation chains: the :class:`Chain` result and the splitting of a text at its relations.

:class:`_ChainSplit` holds the converter's steps for a chain (a leading ``\\lim``, a part, the
split at top-level relations and connectives); :class:`~.convert._Conv` inherits them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ...errors import ParseError
from .tables import _NOISE, _OPENERS, _REL_BUILD, CONNECTIVES, SPLITTERS
from .tokens import Where


@dataclass(eq=False)
class Chain:
    """A relation chain ``p0 r0 p1 r1 p2 ...`` as printed.

    Attributes
    ----------
    parts : list
        SymPy objects, one per side (matrices are ``ImmutableMatrix``).
    relations : list of str
        Normalised relation symbols between consecutive parts: ``=``, ``<``, ``>``, ``\\le``,
        ``\\ge``, ``\\neq``, ``\\equiv``, ``\\in``, ``:=``, ``\\Leftrightarrow``, ``\\Rightarrow``,
        ``\\land``, ``\\lor``.
    limits : list of (Symbol, Expr)
        Every distinct ``\\lim`` (variable, target) of the chain, in order.
    part_limits : dict
        Part index -> tuple of (variable, target) that apply to that part.
    leading : str or None
        The relation a continuation row starts with (``&= ...``), which relates it to the row
        before; not part of :attr:`relations`.
    latex : str
        The text the chain was read from.
    """

    parts: list
    relations: list
    limits: list = field(default_factory=list)
    part_limits: dict = field(default_factory=dict)
    leading: str | None = None
    latex: str = ""
    where: Where | None = field(default=None, repr=False)
    offsets: list = field(default_factory=list, repr=False)

    @property
    def lhs(self):
        return self.parts[0]

    @property
    def rhs(self):
        return self.parts[-1]

    def relation(self, k: int):
        """The binary relation ``parts[k] relations[k] parts[k+1]`` as a SymPy object."""
        rel = self.relations[k]
        a, b = self._side(k), self._side(k + 1)
        if rel in CONNECTIVES:
            raise self._error(f"relation {k} is the connective {rel}, not a relation")
        if rel == "\\approx":
            raise self._error("\\approx states an approximate value, not an equation: check it "
                              "as a value claim (kind = \"value\", to its printed digits)", k)
        if rel == "\\in" and not isinstance(b, sp.Set):
            raise self._error(f"\\in needs a set of numbers on its right, not {sp.sstr(b)[:40]} (the "
                              "reader reads \\mathbb{R} as a name, no set: state the sign as a claim)", k)
        return _REL_BUILD[rel](a, b)

    def statement(self):
        """The whole chain as one SymPy Boolean.

        Consecutive relations are conjoined (``a = b < c`` is ``a = b & b < c``); ``\\land`` binds
        tighter than ``\\lor``, both tighter than ``\\Rightarrow`` / ``\\Leftrightarrow``, which are
        read as chained steps (``A => B <=> C`` is ``(A => B) & (B <=> C)``).  Sides with a
        ``\\lim`` are wrapped in an unevaluated ``Limit``.
        """
        if self.leading is not None:
            raise self._error(f"the row continues the previous one (starts with {self.leading}); "
                              "read the whole display")
        if not self.relations:
            raise self._error("no relation: the chain is a single expression")
        # formulas separated by connectives
        formulas, ops = [], []
        start = 0
        for k, rel in enumerate(self.relations + [None]):
            if rel is None or rel in CONNECTIVES:
                if start == k:
                    raise self._error(f"the side before {rel or 'the end'} has no relation; "
                                      "a logical connective needs relations on both sides", k)
                formulas.append(sp.And(*[self.relation(j) for j in range(start, k)]))
                if rel is not None:
                    ops.append(rel)
                start = k + 1
        for op, build in (("\\land", sp.And), ("\\lor", sp.Or)):
            fs, os_ = [formulas[0]], []
            for o, f in zip(ops, formulas[1:]):
                if o == op:
                    fs[-1] = build(fs[-1], f)
                else:
                    fs.append(f)
                    os_.append(o)
            formulas, ops = fs, os_
        steps = [(sp.Implies if o == "\\Rightarrow" else sp.Equivalent)(a, b)
                 for o, a, b in zip(ops, formulas, formulas[1:])]
        return formulas[0] if not steps else sp.And(*steps)

    def _side(self, k):
        part = self.parts[k]
        for var, target in reversed(self.part_limits.get(k, ())):
            part = sp.Limit(part, var, target, "+-")
        return part

    def _error(self, msg, k=0):
        if self.where is None:
            return ParseError(msg)
        off = self.offsets[k] if 0 <= k < len(self.offsets) else (self.offsets[0] if self.offsets else 0)
        return self.where.error(msg, off)

class _ChainSplit:
    """Converter steps for a relation chain (mixed into :class:`~.convert._Conv`)."""

    # ---------------------------------------------------------------- chains
    def limit_prefix(self, i, j):
        """``\\lim\\limits_{v \\rightarrow a}`` at i: ((v, a), next index)."""
        t = self.t
        i += 1
        while i < j and t[i].text in ("\\limits", "\\nolimits") or (i < j and t[i].text in _NOISE):
            i += 1
        if i >= j or t[i].text != "_":
            raise self.err("\\lim needs a subscript _{variable \\rightarrow target}", i - 1)
        i += 1
        if i >= j or t[i].text != "{":
            raise self.err("\\lim subscript must be braced", i)
        k = self.close_of(i)
        arrow = [p for p in range(i + 1, k) if t[p].text in ("\\to", "\\rightarrow")]
        if len(arrow) != 1:
            raise self.err("\\lim subscript must read {variable \\rightarrow target}", i)
        var = self.sub(i + 1, arrow[0], "limit variable")
        if not isinstance(var, sp.Symbol):
            raise self.err("the limit variable must be a symbol", i + 1)
        target = self.sub(arrow[0] + 1, k, "limit target")
        return (var, target), k + 1

    def part(self, i, j):
        t = self.t
        limits = []
        while True:
            while i < j and t[i].text in _NOISE:
                i += 1
            if i < j and t[i].text == "\\lim":
                lim, i = self.limit_prefix(i, j)
                limits.append(lim)
            else:
                break
        obj = self.sub(i, j, "side")
        if isinstance(obj, sp.Basic) and obj.has(sp.zoo, sp.nan):
            raise self.err("division by zero", i)
        return obj, tuple(limits)

    def split(self, i, j):
        """Top-level relation positions in [i, j): list of (index, width, normalised)."""
        t, out = self.t, []
        while i < j:
            tx = t[i].text
            if tx in _OPENERS:
                i = self.skip(i)
                continue
            if tx == ":" and i + 1 < j and t[i + 1].text == "=":
                out.append((i, 2, ":="))
                i += 2
                continue
            if tx == "=" and i + 1 < j and t[i + 1].text == ":":
                out.append((i, 2, "=:"))
                i += 2
                continue
            if tx in SPLITTERS:
                out.append((i, 1, SPLITTERS[tx]))
            i += 1
        return out
