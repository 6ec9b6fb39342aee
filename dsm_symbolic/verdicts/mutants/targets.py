"""Mutation testing: the targets, the paper's claims that compare a printed side with a derived side."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..registry import ERRATUM, REFUTED

# --------------------------------------------------------------------------- targets


@dataclass
class Target:
    """One printed side and everything its claim's decision uses.

    Attributes
    ----------
    claim_id, label : str
        The claim and the display its printed side was read from.
    kind : str
        ``"equal"`` (``printed == derived``) or ``"holds"`` (a printed relation).
    printed : sympy object
        The printed side as the claim parsed it (expression, matrix or relation).
    derived : sympy object or None
        The derived side (``None`` for ``"holds"``).
    assumptions : tuple
        The SymPy relations the claim decides under.
    original : str
        The claim's verdict for the unmutated printed side.
    """

    claim_id: str
    label: str | None
    kind: str
    printed: object
    derived: object
    assumptions: tuple
    original: str = ""


def _is_plain(e):
    """An expression or matrix without undefined functions (what the mutation operators take)."""
    if isinstance(e, sp.MatrixBase):
        return all(_is_plain(x) for x in e)
    if not isinstance(e, sp.Expr):
        return False
    return not e.atoms(sp.core.function.AppliedUndef) and not e.has(sp.Integral, sp.Limit)


def targets_from_results(results, ctx=None):
    """Targets from the results of :func:`dsm_symbolic.verdicts.registry.run`.

    A claim is a target when it behaves as specified (its verdict is its expected verdict) and
    its outcome carries a printed and a derived side that ``decide.equal`` compares, or (kind
    ``inequality``) a relation printed in its display that ``decide.holds`` decides.
    Re-deciding the unmutated side must reproduce the claim's verdict, so the target is the
    claim's own decision and nothing else.  With ``ctx`` a relation counts as printed only if
    it is one of the relations of the display's rows (a derived statement is no target).
    """
    from ...decision.exact.decide import equal, holds

    out = []
    for r in results:
        o = r.outcome
        c = r.claim
        if not r.ok:
            continue
        if o.paper is not None and o.derived is not None and _is_plain(o.paper) and _is_plain(o.derived):
            again = equal(o.paper, o.derived, o.assumptions)
            if _norm(again.verdict) != _norm(o.verdict):
                continue
            out.append(Target(c.id, c.label, "equal", o.paper, o.derived, tuple(o.assumptions),
                              str(o.verdict)))
        elif (c.kind in ("inequality", "statement") and o.paper is None and isinstance(o.derived, sp.core.relational.Relational)
              and not isinstance(o.derived, (sp.Eq, sp.Ne)) and _is_plain(o.derived.lhs)
              and _is_plain(o.derived.rhs) and c.label):
            if ctx is not None and not _printed(ctx, c.label, o.derived):
                continue
            again = holds(o.derived, o.assumptions)
            if again.verdict is not o.verdict:
                continue
            out.append(Target(c.id, c.label, "holds", o.derived, None, tuple(o.assumptions),
                              str(o.verdict)))
    return out


_OPS = {"<": sp.Lt, ">": sp.Gt, "\\le": sp.Le, "\\ge": sp.Ge}


def _printed(ctx, label, rel):
    """Is ``rel`` one of the order relations printed in the display ``label``?"""
    from ..context import canon as _canon

    if getattr(ctx, "paper", None) is not None:  # a client's context: its paper's notation
        doc = ctx.paper

        def canon(e):
            return _canon(e, getattr(ctx.paper, "notation", None))
    else:  # a claims file's: its document, the names compared without their assumptions
        doc = getattr(ctx, "doc", None)

        def canon(e):
            return e.xreplace({s: sp.Symbol(s.name) for s in e.free_symbols}) if isinstance(e, sp.Basic) else e

    try:
        disp = doc.display(label)
        chains = list(disp.row_chains()) + list(disp.chains())
    except Exception:  # noqa: BLE001 - a display we cannot read holds no printed relation
        return False
    want = canon(rel)
    for ch in chains:
        for k, op in enumerate(ch.relations):
            if op in _OPS and k + 1 < len(ch.parts):
                try:
                    cand = _OPS[op](canon(ch.parts[k]), canon(ch.parts[k + 1]))
                except TypeError:
                    continue
                if cand == want:
                    return True
    return False


def _norm(v):
    return "false" if v in (REFUTED, ERRATUM) else str(v)


#: claim kinds that are no target: prose, theorems and derived statements (compound, nothing
#: printed to mutate), and table cells (printed numbers, checked by their own digits)
NOT_TARGET_KINDS = ("prose", "theorem", "derived", "table")


def paper_targets(registry, ctx, *, results=None):
    """The targets of a paper's claims: ``registry`` and ``ctx`` are its claims file compiled
    against its LaTeX (:meth:`dsm_symbolic.outputs.paper.Paper.registry_context`, as ``dsm check
    PAPER`` compiles it); the claims with a label are decided once.

    ``results`` (of :func:`dsm_symbolic.verdicts.registry.run` on the whole registry, with ``ctx``) are
    used instead of deciding the claims again."""
    from .. import registry as C

    wanted = [c.id for c in registry if c.label and c.kind not in NOT_TARGET_KINDS]
    ids, todo = set(), list(wanted)
    while todo:  # the claims they rest on, so the dependency rule sees every verdict
        i = todo.pop()
        if i in ids or i not in registry:
            continue
        ids.add(i)
        todo.extend(registry[i].depends_on)
    if results is None:
        results = C.run(registry, ctx, ids=[c.id for c in registry if c.id in ids])
    return targets_from_results([r for r in results if r.claim.id in set(wanted)], ctx)
