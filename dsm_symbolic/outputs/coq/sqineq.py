"""Inequalities with square roots and absolute values, proved by squaring both sides.

``lra``, ``nra`` and a certificate treat ``sqrt(x)`` and ``|x|`` as opaque atoms, so
``|(x - 1)/(x - 2)| / |sqrt(1 - x)| < 1`` for ``x < 0`` is beyond them.  Where both
sides are non-negative, ``a < b`` follows from ``a^2 < b^2`` (``Rsqr_incrst_0``; ``<=`` likewise,
``Rsqr_incr_0``), and the squares distribute over products, quotients and inverses down to
``sqrt(r)^2 = r`` (given ``0 <= r``) and ``|x|^2 = x^2``: what is left is an inequality of
rational functions, for the leaf tactics of :mod:`.tactics` (``lra``, ``nra``, a positive form,
a scaled hypothesis, a certificate).

A larger side ``(R + Q) / d`` whose roots sit in ``R`` alone, with ``0 <= Q / d``, is first
weakened to ``R / d`` (``dsm_part_lt``: ``a < R / d`` and ``0 <= Q / d`` give ``a < b``), which
is then squared: ``1 / (sqrt(x) sqrt(y)) < (x + y + sqrt(S)) / (2 x y)`` through
``1 / (x y) < S / (4 x^2 y^2)``.

The statement is never changed: the lemma ``dsm_lt_of_sq`` (``dsm_le_of_sq``) takes the squared
forms as SymPy computes them (:func:`square_form`) and asks coqc to prove, for each side, that
its square equals that form (the rewrites above, then ``field``), that each side is non-negative
(``dsm_nonneg``), and the squared inequality itself.  A false inequality of this shape has a
false squared form, so no branch closes it.
"""

from __future__ import annotations

import sympy as sp

from . import algebra as A
from .emit_common import _seq
from .squared import square_roots

#: the rewrites turning ``Rsqr S`` into a rational function once every root and ``|.|`` of ``S``
#: sits in a product, a quotient or an inverse; each radicand's sign by the sign tactics
SQ_REWRITE = ("repeat first [rewrite Rsqr_div' | rewrite Rsqr_mult | rewrite Rsqr_inv'"
              " | rewrite <- Rsqr_abs];"
              " rewrite ?Rsqr_sqrt by (first [assumption | dsm_nonneg | timeout 10 nra]);"
              " unfold Rsqr; field; dsm_nz")


def has_radical(e):
    """True when ``e`` holds a square root or an absolute value."""
    return e.has(sp.Abs) or any(p.exp == sp.S.Half or p.exp == -sp.S.Half for p in e.atoms(sp.Pow))


def square_form(e):
    """``e^2`` with every ``sqrt(r)^2`` as ``r`` and every ``|x|^2`` as ``x^2``, distributed over
    products and integer powers; None where a root or ``|.|`` sits in a sum (``1 + sqrt(x)``),
    under another power (``x^(3/2)``) or has a radicand with a root of its own."""
    if isinstance(e, sp.Abs):
        return square_form(e.args[0])
    if isinstance(e, sp.Mul):
        parts = [square_form(a) for a in e.args]
        return None if any(p is None for p in parts) else sp.Mul(*parts)
    if isinstance(e, sp.Pow):
        if e.exp in (sp.S.Half, -sp.S.Half):
            return None if has_radical(e.base) else e.base ** (2 * e.exp)
        if e.exp.is_Integer:
            base = square_form(e.base)
            return None if base is None else base ** e.exp
        return None
    if has_radical(e):
        return None
    return e ** 2


class SquaredLeaf:
    """The squared-inequality leaf of :class:`.tactics.LeafTactics` (a mixin on the writer)."""

    def squared_tactic(self, lemma, a, op, b, ctx, fresh):
        """A tactic proving ``a op b`` (``op`` ``<`` or ``<=``, original forms with a root or an
        absolute value) through ``a^2 op b^2``, or None (no such form, a side negative at the
        sample point, or no leaf tactic for the squared inequality)."""
        if getattr(self, "_squaring", False) or not (has_radical(a) or has_radical(b)):
            return None
        a2, b2 = square_form(sp.sympify(a, strict=True)), square_form(sp.sympify(b, strict=True))
        if a2 is not None and b2 is None:
            return self._part_tactic(lemma, a, op, b, ctx, fresh)
        if a2 is None or b2 is None or not self._sides_nonneg_at_point(a, b):
            return None
        rel2 = sp.StrictLessThan(a2, b2, evaluate=False) if op == "<" \
            else sp.LessThan(a2, b2, evaluate=False)
        if rel2 in (sp.true, sp.false):
            return None
        self._squaring = True
        try:
            inner, _ = self.rel_tactic(lemma, rel2, ctx, fresh)
        finally:
            self._squaring = False
        if '"none"; fail)' in inner:
            return None
        lines = self.nz_lines([a, b, a2, b2], ctx, fresh) + self._radicand_lines([a, b], fresh)
        lem = "dsm_lt_of_sq" if op == "<" else "dsm_le_of_sq"
        a2t, b2t = self.pa(self.W(a2)), self.pa(self.W(b2))
        lines.append(f"apply ({lem} _ _ ({a2t}) ({b2t}));"
                     f" [dsm_nonneg | dsm_nonneg | {SQ_REWRITE} | {SQ_REWRITE} | {inner}]")
        return _seq(lines)

    def _part_tactic(self, lemma, a, op, b, ctx, fresh):
        """``a op b`` for a larger side ``b = (R + Q) / d`` whose roots sit in ``R`` alone: from
        ``a op R / d`` (squared) and ``0 <= Q / d`` (``dsm_part_lt``, ``dsm_part_le``); None
        where ``Q / d`` is negative at the sample point or the part has no squared proof."""
        num, den = sp.fraction(sp.together(b))
        terms = sp.Add.make_args(sp.expand(num))
        rad = [x for x in terms if has_radical(x)]
        rest = [x for x in terms if not has_radical(x)]
        if not rad or not rest:
            return None
        part, drop = sp.Add(*rad) / den, sp.Add(*rest) / den
        if not self._sides_nonneg_at_point(drop, 0):
            return None
        tac = self.squared_tactic(lemma, a, op, part, ctx, fresh)
        if tac is None:
            return None
        lem = "dsm_part_lt" if op == "<" else "dsm_part_le"
        nz = self.nz_lines([b, part, drop], ctx, fresh)
        return _seq(nz + [f"apply ({lem} _ _ ({self.pa(self.W(part))}) ({self.pa(self.W(drop))}));"
                          f" [{tac} | dsm_nonneg | field; dsm_nz]"])

    def _sides_nonneg_at_point(self, a, b):
        point = self.point
        if not point:
            return False
        try:
            return all(bool(sp.N(sp.sympify(x, strict=True).xreplace(point)) >= 0) for x in (a, b))
        except TypeError:
            return False

    def _radicand_lines(self, exprs, fresh):
        """``0 <= r`` for each radicand through its positive form (:func:`.algebra.positive_form`,
        equal to it by ``field``): a fact the ``Rsqr_sqrt`` rewrite finds by ``assumption``."""
        lines = []
        for r in dict.fromkeys(p.base for p in square_roots(exprs)):
            try:
                form = A.positive_form(r, self.point) if self.point else None
            except (TypeError, ValueError, sp.PolynomialError):
                form = None
            if form is None or form == r:
                continue
            rt = self.pa(self.W(r))
            lines.append(f"try (assert ({fresh('Hrs')} : 0 <= {rt}) by (replace ({rt}) with"
                         f" ({self.pa(self.W(form))}) by (field; dsm_nz); dsm_nonneg))")
        return lines
