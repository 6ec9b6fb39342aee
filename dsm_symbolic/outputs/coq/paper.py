"""The Coq export of any decided paper: one item (or :class:`NoLemma`) per claim.

``dsm coq PAPER`` decides a paper's claims as ``dsm check`` does and hands the results here.
:func:`claim_items` turns each result into export items without knowing the paper:

* VERIFIED: the decision itself through :func:`.bridge.item_from_outcome` (identities,
  relations, printed decimals against exact values), or where the bridge has no form for it,
  the generic extensions of :mod:`.extend` (a complex identity split into its real and
  imaginary parts, a chain step by step, a limit by continuity);
* REFUTED: the counterexample, at the exact point the decision found
  (:class:`CoqCounterexample` of ``printed = derived``), or the printed decimal that does not
  round from the exact value (:class:`~.numbers.CoqRounding` with ``rounds=False``);
* ERRATUM: two parts, ``<id>#corrected`` (the correction equals the derived form) and
  ``<id>#printed`` (the printed form refuted at the counterexample);
* a claim decided by a floating-point orbit, shooting or simulation: :class:`NoLemma` with the
  reason (a float has no algebraic statement).

:func:`coverage` counts, from coqc's results, the VERIFIED claims not decided by an orbit with
every lemma accepted, and the REFUTED/ERRATUM claims with their counterexample accepted.
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from .bridge import identity_statement, is_statement, item_from_outcome, item_from_record
from .items import CoqCounterexample, NoLemma
from .printer import NotExportable

#: separator of a claim id and the name of one of its lemmas
PART = "#"

#: method prefixes of decisions made in floating point (orbits, shooting, simulation)
NUMERIC_METHODS = ("exact symmetric orbit", "shooting orbit", "simulation", "simulated")


def default_out(paper):
    """Where ``dsm coq`` writes a paper's export by default, and where ``dsm check`` looks for
    it: ``build/coq/<name>``, the paper's stem, or for ``.../NAME/paper.tex`` the directory's
    name (the examples keep one paper.tex per directory)."""
    from pathlib import Path

    p = Path(paper)
    name = p.parent.resolve().name if p.stem == "paper" else p.stem
    return Path("build") / "coq" / (name or "paper")


def numeric_reason(outcome):
    """Why a decision has no algebraic statement (a floating-point orbit or simulation), or None."""
    meth = outcome.method or ""
    if any(meth.startswith(p) for p in NUMERIC_METHODS):
        return (f"decided by {meth.split(' +-')[0]} (floating-point numeric layer), not by an "
                "algebraic statement")
    return None


def claim_items(results):
    """Every result's export items, in order: ``(items, decided)``.

    ``decided`` is ``{id: (verdict, method)}`` of every claim, what :func:`coverage` counts."""
    out, decided = [], {}
    for r in results:
        cid, o = r.claim.id, r.outcome
        decided[cid] = (str(r.verdict), o.method or "")
        out.extend(result_items(r))
    return out, decided


def result_items(r):
    """The export items of one decided claim (a list; a :class:`NoLemma` when there is none).

    Never raises: a decision the export has no statement for, or one whose statement the
    exporter fails on (an error of its own), is a :class:`NoLemma` naming why."""
    try:
        return _result_items(r)
    except Exception as exc:  # noqa: BLE001 - no lemma, never a traceback (reported per claim)
        return [NoLemma(r.claim.id, exporter_error(exc))]


def exporter_error(exc):
    """The reason recorded for a claim whose export failed with ``exc`` (one line)."""
    msg = " ".join(str(exc).split())[:160]
    return f"the exporter cannot state this decision ({type(exc).__name__}: {msg})"


def _result_items(r):
    from ...verdicts.registry import ERRATUM, REFUTED, VERIFIED

    cid, o = r.claim.id, r.outcome
    why = numeric_reason(o)
    if why is not None:
        return [NoLemma(cid, why)]
    if isinstance(o.derived, sp.Float):
        return [NoLemma(cid, f"decided by {(o.method or '').split(' +-')[0]}: a floating-point value,"
                             " no exact one to state (counted as without a lemma)")]
    if r.verdict is not o.verdict:
        return [NoLemma(cid, f"verdict {r.verdict} after the dependency rule ({r.note})")]
    if getattr(r.claim, "kind", None) == "extremum" and o.verdict is VERIFIED and not is_statement(o.derived):
        # its outcome pairs the printed point or value with the function (what the table shows),
        # which are no identity: the decided facts (f - f(x0) of one sign, the attainment) are
        # not in it, so there is nothing sound to state
        return [NoLemma(cid, "an extremum decided by " + (o.method or "")[:60] + ": the printed point or value "
                             "and the function are no identity, and its one-sign and attainment facts are not exported")]
    try:
        if o.verdict is VERIFIED:
            return [_verified(cid, o)]
        if o.verdict is REFUTED:
            return [_refuted(cid, o)]
        if o.verdict is ERRATUM:
            return _erratum(cid, o)
    except NotExportable as exc:
        return [NoLemma(cid, str(exc))]
    return [NoLemma(cid, f"{o.verdict}: nothing was decided to export")]


def _verified(cid, o):
    from .extend import extended_item

    rounding = _enclosed_rounding(cid, o)
    if rounding is not None:
        return rounding
    forms = (o.certificate or {}).get("forms") if isinstance(o.certificate, dict) else None
    if forms and (o.method or "").startswith("exact:"):
        # a printed chain of forms, each decided as an identity: all of them, not the last alone
        o = dataclasses.replace(o, paper=sp.Matrix([p for p, _ in forms]),
                                derived=sp.Matrix([d for _, d in forms]), certificate=None)
    try:
        item = item_from_outcome(cid, o)
    except NotExportable as first:
        item = extended_item(cid, o)
        if item is None:
            raise first
    constant = _numeric(item)
    if constant is not None:
        return constant
    if (o.method or "").startswith("prover:"):
        from .pibound import pi_bounded

        return pi_bounded(item)
    return _squared(item)


def _numeric(item):
    """A statement about numbers alone (a witness, two values compared: no variable and no
    hypothesis left) as a :class:`~.numbers.CoqNumeric`, proved by ``lra`` or the Interval
    library; else None."""
    from .items import CoqItem
    from .numbers import CoqNumeric

    if not isinstance(item, CoqItem) or item.reductions or item.facts:
        return None
    if item.statement.free_symbols or any(getattr(h, "free_symbols", None) for h in item.hypotheses):
        return None
    if any(h is sp.false for h in item.hypotheses):
        return None
    return CoqNumeric(item.id, item.statement,
                      note=(item.note + "; " if item.note else "") + "a relation of exact numbers")


def _squared(item):
    """An identity with square roots proved by squaring (:mod:`.squared`), else ``item``."""
    from .items import CoqItem
    from .squared import squared_item

    if not isinstance(item, CoqItem) or item.reductions or item.facts or item.kind not in (None, "identity"):
        return item
    return squared_item(item.id, item.statement, list(item.hypotheses), item.note) or item


def _refuted(cid, o, note=""):
    from .numbers import CoqNumeric

    cert = o.certificate or {}
    if "printed" in cert and "accepted_interval" in cert:
        return _enclosed_rounding(cid, o)  # the printed decimal does not round from the value
    if (not o.counterexample and isinstance(o.paper, sp.Expr) and isinstance(o.derived, sp.Expr)
            and not o.paper.free_symbols and not o.derived.free_symbols):
        # two constants: the printed one is not the derived one (no point to give)
        return CoqNumeric(cid, sp.Ne(o.paper, o.derived, evaluate=False),
                          note=note or "the printed constant is not the derived one")
    return counterexample_item(cid, o, o.paper, o.derived, note=note)


def _enclosed_rounding(cid, o):
    """A printed decimal against the exact value the decision enclosed, over the interval its
    certificate accepted (:func:`.constants.enclosed_rounding`), or None (not a rounding)."""
    from ...verdicts.registry import VERIFIED
    from .constants import enclosed_rounding

    cert = o.certificate or {}
    if "printed" not in cert or "accepted_interval" not in cert or o.derived is None:
        return None
    return enclosed_rounding(cid, o.derived, cert["accepted_interval"], str(cert["printed"]),
                             o.verdict is VERIFIED)


def counterexample_item(cid, o, paper, derived, note=""):
    """``paper = derived`` refuted at the decision's exact counterexample point."""
    if not o.counterexample:
        raise NotExportable("REFUTED without an exact counterexample point")
    if paper is None and is_statement(derived):
        stmt = derived  # a statement the prover refuted: it fails at the point
    elif paper is None or derived is None:
        raise NotExportable("REFUTED without the printed and the derived side")
    else:
        stmt = _real_statement(identity_statement(paper, derived))
    syms = {s.name: s for s in stmt.free_symbols}
    for h in o.assumptions or ():
        syms.update({s.name: s for s in getattr(h, "free_symbols", ())})
    values = {}
    for name, v in o.counterexample.items():
        if name not in syms:
            continue
        values[syms[name]] = _rational(v)
    hyps = [h for h in o.assumptions or () if isinstance(h, sp.logic.boolalg.Boolean)]
    return CoqCounterexample(id=cid, statement=stmt, hypotheses=hyps, values=values,
                             note=note or "the printed and the derived side differ at this point")


def _real_statement(eq):
    """An equation with ``I`` over real symbols as the equations of its real and imaginary parts
    (:func:`.extend.real_imag`), which fail together with it; any other statement as it is."""
    from .extend import real_imag

    if not isinstance(eq, sp.Equality) or not eq.has(sp.I):
        return eq
    if not all(x.is_real for x in eq.free_symbols):
        raise NotExportable("complex content over symbols that are not all real")
    (rp, ip), (rq, iq) = real_imag(eq.lhs), real_imag(eq.rhs)
    return sp.And(sp.Eq(rp, rq, evaluate=False), sp.Eq(ip, iq, evaluate=False), evaluate=False)


def _rational(v):
    """An exact counterexample value: a decimal or fraction string read by ``Fraction`` (never
    parsed as Python), or a SymPy rational."""
    from fractions import Fraction

    if isinstance(v, str):
        try:
            f = Fraction(v)
        except ValueError:
            raise NotExportable(f"counterexample value {v!r} is not an exact rational") from None
        return sp.Rational(f.numerator, f.denominator)
    if isinstance(v, (int, sp.Rational)):
        return sp.Integer(v) if isinstance(v, int) else v
    raise NotExportable(f"counterexample value {v!r} is not an exact rational")


def _erratum(cid, o):
    """``<id>#corrected`` and ``<id>#printed`` (see the module doc)."""
    out = [_corrected(cid + PART + "corrected", o)]
    try:
        out.append(_refuted(cid + PART + "printed", o,
                            note="the printed form differs from the derived one here"))
    except NotExportable as exc:
        out.append(NoLemma(cid + PART + "printed", str(exc)))
    return out


def _corrected(pid, o):
    """The corrected form's lemma: the lemma of the corrected decision itself (the same kind
    decided on the corrected math, ``Outcome.corrected_outcome``), else ``corrected = derived``
    for a corrected expression; a :class:`NoLemma` with the reason when neither is stated."""
    from ...verdicts.registry import VERIFIED

    fix = getattr(o, "corrected_outcome", None)
    why = "no corrected expression to export"
    if fix is not None and fix.verdict is VERIFIED and numeric_reason(fix) is None:
        try:
            return _verified(pid, fix)
        except NotExportable as exc:
            why = str(exc)
    if isinstance(o.corrected, sp.Expr) and o.derived is not None:
        try:
            return item_from_record({"id": pid, "kind": "identity", "paper": o.corrected,
                                     "derived": o.derived, "hypotheses": list(o.assumptions or ()),
                                     "note": "the corrected form equals the derived one"})
        except NotExportable as exc:
            why = str(exc)
    elif o.corrected is not None and fix is None:
        why = "the corrected form is a statement whose decision is not carried to the export"
    return NoLemma(pid, why)


def _entry(cid, results):
    parts = {k: v for k, v in results.items() if k == cid or k.startswith(cid + PART)}
    if not parts:
        return False, "no Coq lemma for this claim (not in the export)"
    if all(not v.get("exportable", True) for v in parts.values()):
        return False, "; ".join(v.get("reason", "") for v in parts.values())
    if all(v.get("accepted") for v in parts.values()):
        return True, ""
    return False, "; ".join(f"{k}: " + (v.get("reason") or "rejected by coqc")
                            for k, v in sorted(parts.items()) if not v.get("accepted"))


def coverage(decided, results):
    """Kernel coverage: ``{"verified", "verified_accepted", "refuted", "refuted_accepted",
    "without"}`` from ``decided`` (:func:`claim_items`) and coqc's ``{id: result}``.

    Counted: VERIFIED claims not decided in floating point (an orbit, a simulation) with every
    lemma accepted; REFUTED and ERRATUM claims with their counterexample or correction accepted.
    ``without`` names, per claim counted and not accepted, why."""
    rows = {"verified": [], "verified_accepted": [], "refuted": [], "refuted_accepted": [],
            "without": {}}
    for cid, (verdict, method) in decided.items():
        if any(method.startswith(p) for p in NUMERIC_METHODS):
            continue
        if verdict not in ("VERIFIED", "REFUTED", "ERRATUM"):
            continue
        group = "verified" if verdict == "VERIFIED" else "refuted"
        ok, why = _entry(cid, results)
        rows[group].append(cid)
        if ok:
            rows[group + "_accepted"].append(cid)
        else:
            rows["without"][cid] = why
    return rows
