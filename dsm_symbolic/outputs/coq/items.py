"""What is exported: a claim with its hypotheses and reduction chain, or a counterexample."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

#: reduction kinds and what their step lemma states (``from`` is the statement before the step)
#:
#: * ``"equivalent"`` (also ``"scale"``, ``"clear_denominator"``, ``"multiply"``, ``"divide"``,
#:   ``"rearrange"``, ``"substitute"``): ``from <-> to``; each changed relation is multiplied by
#:   a positive factor (any non-zero factor for ``=``) and rearranged, the factor is computed.
#: * ``"abs"``: ``from <-> to`` where ``to`` has ``Abs(E)`` replaced by ``E`` or ``-E``; the
#:   sign of every ``E`` must be among the side conditions (``E < 0``, ``E >= 0``, ...).
#: * ``"square"``: ``a < b  <->  a**2 < b**2`` (rearranged), with ``0 <= a`` and ``0 <= b`` (or
#:   strict) among the side conditions.
#: * ``"implies"``: ``to -> from`` (a sufficient condition: "the squared form implies the
#:   original", a weakening); proved by the leaf tactics with ``to`` as hypothesis.
EQUIVALENCE_KINDS = frozenset({
    "equivalent", "scale", "clear_denominator", "multiply", "divide", "rearrange",
    "substitute", "abs", "square",
})
REDUCTION_KINDS = EQUIVALENCE_KINDS | {"implies"}


@dataclass(frozen=True)
class CoqItem:
    """A claim to export as a Coq lemma.

    Parameters
    ----------
    id : str
        The claim id (``"thm:inequality"``); the lemma is named after it (``thm_inequality``).
    statement : sympy Boolean
        A relation, or ``And``/``Or``/``Not``/``Implies``/``Equivalent`` of relations.
    hypotheses : sequence of sympy Boolean
        Assumptions (``q < 0``, ``Ne(s, 0)``).  A hypothesis ``Eq(x, expr)`` with ``x`` a
        symbol not in ``expr`` *defines* ``x``: the proofs ``subst`` it.  Symbol assumptions
        (``positive=True`` ...) are added as hypotheses (``0 < tau``).
    variables : sequence of Symbol, optional
        Order of the universally quantified variables (default: free symbols sorted by name).
    kind : ``"identity"`` or ``"inequality"``, optional
        Default: ``"identity"`` when the statement is made of equations only.
    reductions : sequence of ``(kind, from_expr, to_expr, side_conditions)``
        The chain from the statement to the fact that is finally checked; ``from_expr`` of the
        first step is the statement, each next ``from_expr`` is the previous ``to_expr``.  Each
        step and each side condition becomes its own lemma.  See :data:`REDUCTION_KINDS`.
    facts : sequence of sympy relations
        Auxiliary facts proved first (each its own lemma) and available to the last step: the
        paper's own intermediate inequalities.
    proof : ``"auto"``, ``"tactic"`` or ``"certificate"``
        For inequality leaves: try ``lra``/``nra``/positivity and then a certificate (``auto``),
        the tactics only, or the certificate only.
    note : str
        A comment written above the lemma.
    """

    id: str
    statement: Any
    hypotheses: Sequence = ()
    variables: Optional[Sequence] = None
    kind: Optional[str] = None
    reductions: Sequence = ()
    facts: Sequence = ()
    proof: str = "auto"
    note: str = ""


@dataclass(frozen=True)
class CoqCounterexample:
    """A claim refuted at exact values.

    The export states, at ``values``, that the hypotheses and the premises of ``statement`` (an
    ``Implies``) hold and its conclusion fails (lemma ``<name>_cex``), and derives from it the
    negation of the universally quantified claim (lemma ``<name>_refuted``).
    """

    id: str
    statement: Any
    hypotheses: Sequence = ()
    values: dict = field(default_factory=dict)
    variables: Optional[Sequence] = None
    note: str = ""


@dataclass(frozen=True)
class NoLemma:
    """A claim that gets no Coq lemma, and why (recorded in the manifest and ``results.json``)."""

    id: str
    reason: str
