"""Relations with ``pi`` whose proof needs a bound on ``pi`` (``9/(2 pi) < 2`` is ``pi > 9/4``).

The leaf tactics (``lra``, ``nra``, positivity, certificates) know only ``0 < PI``.
:class:`CoqPiBounded` exports the relation as two lemmas and a corollary in one file:

* ``<name>`` -- the relation under its hypotheses and ``lo < PI < hi`` (decimal bounds), proved
  by the item's own tactics (:class:`~.emit.ItemWriter`);
* ``<name>_pi`` -- ``lo < PI < hi``, proved by the Interval library;
* ``<name>_closed`` -- the relation under its hypotheses alone, from the two: the main lemma,
  whose axioms the runner audits.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import sympy as sp

from .emit_common import quantified
from .items import CoqItem
from .numbers import INTERVAL_REQUIRE

#: the bounds written for pi
PI_LO, PI_HI = sp.Rational(314159, 100000), sp.Rational(314160, 100000)


@dataclass(frozen=True)
class CoqPiBounded:
    """``item`` (a :class:`CoqItem` whose statement has ``pi``) proved with a bound on ``pi``."""

    id: str
    item: CoqItem

    @property
    def statement(self):
        return self.item.statement


def pi_bounded(item):
    """``item`` as a :class:`CoqPiBounded` when it is a relation with ``pi`` (not an identity,
    which ``field`` proves without bounds), else ``item``."""
    if not isinstance(item, CoqItem) or item.kind == "identity" or item.reductions or item.facts:
        return item
    if not item.statement.has(sp.pi):
        return item
    return CoqPiBounded(item.id, item)


def pi_bounded_text(b: CoqPiBounded, name: str):
    """``(text, main_lemma, lemmas)``; raises NotExportable (from the item's writer)."""
    from .emit import ItemWriter

    bound = [sp.StrictLessThan(PI_LO, sp.pi, evaluate=False), sp.StrictLessThan(sp.pi, PI_HI, evaluate=False)]
    inner = dataclasses.replace(b.item, hypotheses=tuple(b.item.hypotheses) + tuple(bound))
    text, main, lemmas = ItemWriter(inner, name).text()
    order, names, P, _hyps, goal = quantified(b.item.statement, b.item.hypotheses, b.item.variables)
    # every variable named: one that only a hypothesis mentions (``0 < rho T``) is not found by
    # unifying the conclusion
    vs = " ".join(names[v] for v in order)
    intro_vs = f"intros {vs}. " if vs else ""
    lines = text.splitlines()
    at = next(k for k, ln in enumerate(lines) if ln.startswith("Require"))
    lines.insert(at + 1, INTERVAL_REQUIRE)
    lines += ["", f"Lemma {main}_pi : {P.expr(PI_LO)} < PI < {P.expr(PI_HI)}.",
              "Proof. split; interval. Qed.", "",
              f"Lemma {main}_closed : {goal}.",
              f"Proof. {intro_vs}intros. destruct {main}_pi as [Hlo Hhi]. apply ({main} {vs}); assumption. Qed.", ""]
    return "\n".join(lines), f"{main}_closed", list(lemmas) + [f"{main}_pi", f"{main}_closed"]
