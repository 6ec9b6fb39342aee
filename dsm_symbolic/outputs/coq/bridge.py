"""Coq items from decided claims: ``(id, statement, hypotheses, kind)`` records.

A claim's decision (:class:`dsm_symbolic.verdicts.registry.Outcome`) carries the expressions it was
decided on: the paper's side (read by the LaTeX reader), the derived side and the assumptions.
:func:`item_from_outcome` turns such an outcome into an export item without knowing which paper
it came from, and :func:`item_from_record` does the same for a plain record
``{"id", "statement", "hypotheses", "kind", ...}`` (what a claims file gives):

==================  =======================================================================
kind                exported as
==================  =======================================================================
``identity``        :class:`CoqItem`: ``paper = derived`` (a matrix entrywise), hypotheses
                    the decision's assumptions and ``q <> 0`` for every denominator factor
                    (:func:`pole_hypotheses`); ``sign(e)`` is printed as ``dsm_sgn e``
``statement``       :class:`CoqItem`: the decided relation itself (``derived``), hypotheses
                    the assumptions (the prover's statements); ``off_poles`` adds
                    ``q <> 0`` for the denominators (:func:`pole_hypotheses`)
``rounding``        :class:`~.numbers.CoqRounding`: the exact value ``derived`` rounds (or
                    does not round) to the printed decimal
``counterexample``  :class:`CoqCounterexample`: the statement fails at the exact point
==================  =======================================================================

Nothing is typed in as Coq text: every statement is the SymPy expression the decision used.
An outcome that cannot be exported raises :class:`NotExportable` naming why (a statement SymPy
already evaluated to ``True``, a float, a function such as ``N(a)``): the caller records that
reason for the claim.
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp
from sympy.core.relational import Relational
from sympy.logic.boolalg import BooleanFalse, BooleanTrue

from .items import CoqCounterexample, CoqItem
from .numbers import CoqRounding
from .printer import NotExportable, exportable

#: the kinds :func:`item_from_record` accepts
KINDS = ("identity", "statement", "rounding", "counterexample")


def _clean_hyps(hyps):
    """Drop hypotheses SymPy evaluated to True; refuse a False one."""
    out = []
    for h in hyps or ():
        if h is True or isinstance(h, BooleanTrue):
            continue
        if h is False or isinstance(h, BooleanFalse):
            raise NotExportable("a hypothesis evaluated to False")
        out.append(h)
    return out


def is_statement(e):
    """A relation or a connective of relations (a SymPy ``Symbol`` is a Boolean too: not this)."""
    return isinstance(e, (Relational, sp.logic.boolalg.BooleanFunction))


def pole_hypotheses(exprs, known=()):
    """``Ne(q, 0)`` for every non-constant factor ``q`` of a denominator of ``exprs`` that is not
    positive by its symbols' assumptions: an identity of rational functions (what ``cancel``
    decides) holds off the poles, and Coq's ``x / 0 = 0`` would otherwise make it a different
    statement."""
    out, seen = [], {sp.srepr(h) for h in known}
    todo = []
    for e in exprs:
        if isinstance(e, sp.MatrixBase):
            todo.extend(e)
        elif isinstance(e, (sp.core.relational.Relational, sp.logic.boolalg.BooleanFunction)):
            todo.extend(x for r in e.atoms(sp.core.relational.Relational) for x in (r.lhs, r.rhs))
        else:
            todo.append(e)
    for e in todo:
        e = sp.sympify(e, strict=True)
        for sub in sp.preorder_traversal(e):
            if isinstance(sub, sp.Pow) and sub.exp.is_negative and sub.base.free_symbols:
                # a base with denominators of its own (``T/mu + 2 + mu/T``): its zeros are
                # those of its numerator (the inner denominators are visited on their own)
                _, fs = sp.factor_list(sp.numer(sp.together(sub.base)))
                for b, _k in fs:
                    if not b.free_symbols or b.is_positive:
                        continue
                    h = sp.Ne(b, 0, evaluate=False)
                    if sp.srepr(h) not in seen:
                        seen.add(sp.srepr(h))
                        out.append(h)
    return out


def identity_statement(paper, derived):
    """``Eq(paper, derived)`` unevaluated; matrices entrywise (an ``And`` of equations)."""
    if isinstance(paper, sp.MatrixBase) or isinstance(derived, sp.MatrixBase):
        P, Q = sp.Matrix(paper), sp.Matrix(derived)
        if P.shape != Q.shape:
            raise NotExportable(f"shapes differ: {P.shape} and {Q.shape}")
        eqs = [sp.Eq(a, b, evaluate=False) for a, b in zip(P, Q)]
        return eqs[0] if len(eqs) == 1 else sp.And(*eqs, evaluate=False)
    return sp.Eq(sp.sympify(paper, strict=True), sp.sympify(derived, strict=True), evaluate=False)


def item_from_record(rec):
    """An export item from a record ``{"id", "kind", ...}`` (see the module table).

    ``identity``: ``paper``, ``derived``; ``statement``: ``statement``; ``rounding``: ``value``
    (exact SymPy constant), ``printed`` (the decimal as printed, a string), ``rounds`` (bool);
    ``counterexample``: ``statement`` (an ``Implies`` or a relation) and ``values`` (exact
    rationals).  All kinds take ``hypotheses`` and ``note``.  Raises :class:`NotExportable`.
    """
    kind = rec.get("kind")
    cid = rec.get("id")
    if not cid:
        raise NotExportable("record without an id")
    if kind not in KINDS:
        raise NotExportable(f"kind {kind!r} is not one of {', '.join(KINDS)}")
    hyps = _clean_hyps(rec.get("hypotheses"))
    note = rec.get("note", "")
    if kind == "identity":
        stmt = identity_statement(rec["paper"], rec["derived"])
        ok, why = exportable(stmt)
        if not ok:
            raise NotExportable(why)
        hyps = hyps + pole_hypotheses([rec["paper"], rec["derived"]], hyps)
        return CoqItem(id=cid, statement=stmt, hypotheses=hyps, kind="identity", note=note)
    if kind == "statement":
        stmt = rec["statement"]
        ok, why = exportable(stmt)
        if not ok:
            raise NotExportable(why)
        if rec.get("off_poles"):
            hyps = hyps + pole_hypotheses([stmt], hyps)
        return CoqItem(id=cid, statement=stmt, hypotheses=hyps, kind=rec.get("proof_kind"), note=note)
    if kind == "rounding":
        return CoqRounding(id=cid, value=rec["value"], printed=str(rec["printed"]),
                           rounds=bool(rec["rounds"]), note=note)
    values = {}
    for s, v in rec["values"].items():
        v = sp.Rational(Fraction(v).numerator, Fraction(v).denominator) if isinstance(v, str) \
            else sp.sympify(v, strict=True)
        values[s] = v
    return CoqCounterexample(id=cid, statement=rec["statement"], hypotheses=hyps, values=values,
                             note=note)


def item_from_outcome(cid, outcome, note=""):
    """An export item from a claim's decision (see the module doc); raises NotExportable.

    * exact identities (``method`` starting ``exact:``, VERIFIED): ``paper = derived``;
    * rounding decisions (a certificate with ``printed``): the derived value rounds, or not;
    * prover decisions (``method`` starting ``prover:``) on a statement SymPy kept: that
      statement under the assumptions;
    * anything else, or a statement SymPy already evaluated: NotExportable with the reason.
    """
    from ...verdicts.registry import VERIFIED

    v = outcome.verdict
    meth = outcome.method or ""
    hyps = list(outcome.assumptions or ())
    cert = outcome.certificate or {}
    if "printed" in cert and "accepted_interval" in cert:
        return item_from_record({"id": cid, "kind": "rounding", "value": outcome.derived,
                                 "printed": cert["printed"], "rounds": v is VERIFIED, "note": note})
    if v is not VERIFIED:
        raise NotExportable(f"decision {v} by {meth!r} has no exported form here")
    if meth.startswith("exact:") and outcome.paper is not None and outcome.derived is not None:
        if is_statement(outcome.paper):
            P, Q = outcome.paper, outcome.derived
            if isinstance(P, Relational) and type(P) is type(Q):
                # the same relation with identical differences of sides: p - q = p' - q'
                # gives the equivalence (lra from it)
                return item_from_record({
                    "id": cid, "kind": "identity", "paper": P.lhs - P.rhs, "derived": Q.lhs - Q.rhs,
                    "hypotheses": hyps, "note": note or f"{type(P).__name__} with identical sides:"
                    " the printed and the derived relation compare the same difference with 0"})
            stmt = sp.Equivalent(P, Q, evaluate=False)
            return item_from_record({"id": cid, "kind": "statement", "statement": stmt,
                                     "hypotheses": hyps, "note": note, "off_poles": True})
        return item_from_record({"id": cid, "kind": "identity", "paper": outcome.paper,
                                 "derived": outcome.derived, "hypotheses": hyps, "note": note})
    if meth.startswith("prover:") and is_statement(outcome.derived):
        return item_from_record({"id": cid, "kind": "statement", "statement": outcome.derived,
                                 "hypotheses": hyps, "note": note})
    raise NotExportable(f"decided by {meth!r}: no statement to export")
