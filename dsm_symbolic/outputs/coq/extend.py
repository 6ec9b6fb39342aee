"""Export forms for decisions the bridge (:mod:`.bridge`) has no direct statement for.

:func:`extended_item` is tried after :func:`.bridge.item_from_outcome` refused a VERIFIED
decision; it returns an item or None (the bridge's reason then stands):

* an exact identity with complex content (a describing function with a phase, a frequency
  response): over real symbols ``P = Q`` holds iff ``re P = re Q`` and ``im P = im Q``, so the
  two real identities are exported (SymPy's ``as_real_imag``, which needs every symbol real);
* a chain of relations the prover decided step by step in the paper's own variables: the
  conjunction of its steps; a chain with identity steps: the conjunction of what each step
  decided (the decision's ``derived``, the definitions expanded);
* a limit decided by continuity: ``is_lim`` of the function the decision carries
  (:mod:`.limits`);
* a decision on a Gamma value (:mod:`.constants`): the same item with the constant a variable
  bounded by its enclosure.

Nothing here knows a paper; every statement is built from the decision's own expressions.
"""

from __future__ import annotations

import sympy as sp

from .bridge import is_statement, item_from_record
from .printer import NotExportable, exportable


def extended_item(cid, outcome):
    """An export item for a VERIFIED ``outcome`` the bridge refused, or None."""
    from .constants import has_abstractable

    meth = outcome.method or ""
    if has_abstractable([outcome.paper, outcome.derived, *(outcome.assumptions or ())]):
        return enclosed_item(cid, outcome)
    if is_statement(outcome.derived) and not outcome.derived.free_symbols:
        # a statement of exact numbers, whatever decided it: the kernel redoes the arithmetic
        return item_from_record({"id": cid, "kind": "statement", "statement": outcome.derived,
                                 "hypotheses": list(outcome.assumptions or ()),
                                 "note": "a statement of exact numbers, as it was decided"})
    if meth.startswith("exact:") and outcome.paper is not None and outcome.derived is not None:
        return complex_identity(cid, outcome)
    if meth.startswith("every step:"):
        return relation_chain(cid, outcome)
    if meth.startswith("limit by continuity") and "limit" in (outcome.certificate or {}):
        return limit_item(cid, outcome)
    return None


def limit_item(cid, outcome):
    """``lim_{x -> c} F = printed`` for a limit decided by continuity (a rational ``F`` whose
    denominator does not vanish at ``c``), the function carried by the decision's certificate;
    the assumptions on the other symbols (one on ``x`` is dropped: the lemma holds without it),
    or None."""
    from .limits import CoqLimit, limit_hypotheses

    lim = outcome.certificate["limit"]
    F, x, c = lim["of"], lim["var"], lim["to"]
    if not all(isinstance(e, sp.Expr) for e in (outcome.paper, F, x, c)):
        return None
    try:
        hyps = [h for h in outcome.assumptions or () if x not in h.free_symbols]
        hyps += [h for h in limit_hypotheses(F, x, c) if h not in hyps]
    except NotExportable:
        return None
    return CoqLimit(cid, F, x, c, outcome.paper, tuple(hyps),
                    note="the limit by continuity: the function is rational and its denominator"
                         " does not vanish at the point")


def relation_chain(cid, outcome):
    """A chain of relations each decided by the prover in the paper's own variables: the
    conjunction of its steps (``paper``), or None when a step is an equation (an identity step
    may rest on the chain's definitions, which the decision does not carry)."""
    if isinstance(outcome.derived, sp.logic.boolalg.Boolean):
        return decided_chain(cid, outcome)
    steps = outcome.paper
    if steps is None or not isinstance(steps, sp.logic.boolalg.Boolean):
        return None
    parts = sp.And.make_args(steps) if isinstance(steps, sp.And) else (steps,)
    if any(isinstance(p, sp.Equality) or p.atoms(sp.Equality) for p in parts):
        return None
    ok, _ = exportable(steps)
    if not ok:
        return None
    return item_from_record({"id": cid, "kind": "statement", "statement": steps,
                             "hypotheses": list(outcome.assumptions or ()),
                             "note": "every step of the chain, as the prover decided it"})


def decided_chain(cid, outcome):
    """A chain whose decision carries what each step decided (``derived``: the steps with the
    chain's definitions expanded, an identity step as ``printed = derived``): their
    conjunction, off the poles of the identity steps, or None."""
    ok, _ = exportable(outcome.derived)
    if not ok:
        return None
    steps, shared = _hoisted(outcome.derived)
    return item_from_record({"id": cid, "kind": "statement", "statement": steps,
                             "hypotheses": list(outcome.assumptions or ()) + shared, "off_poles": True,
                             "note": "every step of the chain as it was decided, the chain's"
                                     " definitions expanded"})


def _hoisted(st):
    """``(steps, hypotheses)``: a conjunction whose every step is ``P -> S_k`` with one ``P``
    as the conjunction ``S_1, ..., S_n`` under the hypotheses ``P`` (the same statement), else ``(st, [])``."""
    parts = st.args if isinstance(st, sp.And) else (st,)
    if not all(isinstance(p, sp.Implies) for p in parts) or len({p.args[0] for p in parts}) != 1:
        return st, []
    premise = parts[0].args[0]
    body = [p.args[1] for p in parts]
    hyps = list(premise.args) if isinstance(premise, sp.And) else [premise]
    return (body[0] if len(body) == 1 else sp.And(*body, evaluate=False)), hyps


def enclosed_item(cid, outcome):
    """The bridge's item for the decision with its certified roots and Gamma values replaced by
    enclosed variables (:mod:`.constants`), or None."""
    import dataclasses

    from ...verdicts.registry import Outcome
    from .bridge import item_from_outcome
    from .constants import abstract

    a = abstract([outcome.paper, outcome.derived, *(outcome.assumptions or ())])

    def sub(e):
        return e.xreplace(a.subs) if isinstance(e, sp.Basic) else e

    o = Outcome(outcome.verdict, outcome.method, paper=sub(outcome.paper), derived=sub(outcome.derived),
                assumptions=tuple(sub(h) for h in outcome.assumptions or ()) + tuple(a.hypotheses))
    try:
        item = item_from_outcome(cid, o)
    except NotExportable:
        item = extended_item(cid, o)
    if item is None or a.sign_changes:
        return None  # a root of a polynomial in a symbolic statement: not exported
    note = "; ".join(["constants as enclosed variables", *a.trusted])
    return dataclasses.replace(item, note=(item.note + "; " if item.note else "") + note)


def _real_symbols(exprs):
    syms = set()
    for e in exprs:
        syms |= getattr(e, "free_symbols", set())
    return all(s.is_real for s in syms)


def real_imag(e):
    """``(re, im)`` of an expression over real symbols, as written (never simplified: the lemma
    must compare the paper's form, not SymPy's canonical one); NotExportable if ``e`` is not
    ``p + I q`` with ``p``, ``q`` free of ``I`` once its products are distributed (outermost
    level only).  A square root of a real radicand stays in ``p`` or ``q``, which is right where
    the radicand is not negative: coqc proves the radicand's sign where the proof needs it."""
    ex = sp.expand(sp.sympify(e, strict=True), deep=False)
    terms = sp.Add.make_args(ex)
    re_t, im_t = [], []
    for t in terms:
        c, rest = t.as_independent(sp.I, as_Add=False)
        if rest == 1:
            re_t.append(t)
        elif rest == sp.I:
            im_t.append(c)
        else:
            raise NotExportable("the real and imaginary parts are not separable")
    out = (sp.Add(*re_t), sp.Add(*im_t))
    if any(part.has(sp.I, sp.re, sp.im) for part in out):
        raise NotExportable("the real and imaginary parts are not separable")
    return out


def complex_identity(cid, outcome):
    """``re P = re Q`` and ``im P = im Q`` for an identity ``P = Q`` with ``I`` in it (every
    symbol real), or None when it has no complex content or a symbol is not real."""
    P, Q = outcome.paper, outcome.derived
    if isinstance(P, sp.MatrixBase) or isinstance(Q, sp.MatrixBase):
        return None
    if not (getattr(P, "has", None) and (P.has(sp.I) or Q.has(sp.I))):
        return None
    if not _real_symbols([P, Q]):
        return None
    try:
        (rp, ip), (rq, iq) = real_imag(P), real_imag(Q)
    except NotExportable:
        return None
    stmt = sp.And(sp.Eq(rp, rq, evaluate=False), sp.Eq(ip, iq, evaluate=False), evaluate=False)
    ok, _ = exportable(stmt)
    if not ok:
        return None
    item = item_from_record({"id": cid, "kind": "statement", "statement": stmt,
                             "hypotheses": list(outcome.assumptions or ()), "off_poles": True,
                             "proof_kind": "identity",
                             "note": "over real symbols an identity holds iff its real and "
                                     "imaginary parts do: both are checked"})
    return item
