"""Mutation testing of the checker: is every false variant of a printed claim refuted?

Each *target* is one claim of the paper whose decision compares a printed side with a derived
side: an identity ``printed == derived`` decided by :func:`dsm_symbolic.decision.exact.decide.equal`, or a
printed inequality decided by :func:`dsm_symbolic.decision.exact.decide.holds`.  The printed side is the
expression the claim itself parsed from the paper's LaTeX display (``Outcome.paper``, or the
printed relation), and the derived side comes from the composed models through
:class:`dsm_symbolic.verdicts.context.Context`, exactly as in ``make proofs``.

A *mutant* is the printed side with one local change of its expression tree (the operators of
:data:`OPERATORS`): a sign flip of a term or of a power's base, a changed coefficient, a
changed exponent, a dropped term, a swapped pair of variables, a dropped absolute value, a
swapped or weakened inequality.  Some mutants are equivalent to the original (the negated base
of an even power, ``<`` weakened to ``<=`` where equality never holds): those are true and must
be accepted.  Each mutant is then decided twice:

* the **oracle** decides its truth independently of the checker: exact evaluation at rational
  points inside the assumptions (a difference is certain: exact rationals, or a rigorous arb
  enclosure that excludes zero); a mutant that agrees at every point is true (an equivalent
  mutant).  For inequalities the oracle looks for a counterexample among exact rational points
  and otherwise asks SymPy's univariate inequality solver (independent of the project's
  prover) whether the domain lies in the solution set;
* the **checker** is the claim's own decision code (``decide.equal`` / ``decide.holds`` with the
  claim's derived side and assumptions) applied to the mutated printed side.

A false mutant is *killed* when the checker returns REFUTED or ERRATUM; a *false VERIFIED* (the
checker accepting a false mutant) is the failure this measures.  A true mutant must be
VERIFIED.  ``dsm mutants`` prints the kill rate and the survivors.
"""


from __future__ import annotations

import random
import time

from ..registry import ERRATUM, REFUTED, UNDECIDED, VERIFIED
from .ops import mutants_of
from .oracle import BY_PROVER, UNDEFINED, oracle_equal, oracle_holds

# --------------------------------------------------------------------------- the checker


def check(mutant):
    """Decide the mutant with the claim's decision code; fills ``verdict`` and the timing."""
    from ...decision.exact.decide import equal, holds

    t = mutant.target
    t0 = time.perf_counter()
    try:
        if t.kind == "equal":
            out = equal(mutant.printed, t.derived, t.assumptions)
        else:
            out = holds(mutant.printed, t.assumptions)
        mutant.verdict = str(out.verdict)
        mutant.checker_method = out.method
    except Exception as exc:  # noqa: BLE001 - an error is a survivor, loudly
        mutant.verdict = str(UNDECIDED)
        mutant.checker_method = f"error: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"
    mutant.seconds = time.perf_counter() - t0
    return mutant


def decide_truth(mutant):
    t = mutant.target
    if t.kind == "equal":
        mutant.truth, mutant.truth_method = oracle_equal(mutant.printed, t.derived, t.assumptions)
    else:
        mutant.truth, mutant.truth_method = oracle_holds(mutant.printed, t.assumptions)
    return mutant


def classify(m):
    """``killed`` / ``false-verified`` / ``survived`` (false mutants), ``accepted`` /
    ``rejected`` (true mutants), ``undefined`` (not a real statement on the domain: must not be
    VERIFIED), ``unknown`` (the oracle could not decide)."""
    if m.truth is None:
        if m.truth_method.startswith(UNDEFINED):
            return "false-verified" if m.verdict == str(VERIFIED) else "undefined"
        return "unknown"
    if m.truth is False:
        if m.verdict in (str(REFUTED), str(ERRATUM)):
            return "killed"
        if m.verdict == str(VERIFIED):
            return "false-verified"
        return "survived"
    return "accepted" if m.verdict == str(VERIFIED) else "rejected"


def run(targets, *, sample=None, seed=0, max_per_target=None, progress=None):
    """Generate, decide and check the mutants of ``targets``; returns the report dict."""
    muts = [m for t in targets for m in mutants_of(t, max_per_target)]
    total = len(muts)
    if sample is not None and sample < len(muts):
        rng = random.Random(seed)
        muts = rng.sample(muts, sample)
    t0 = time.perf_counter()
    for i, m in enumerate(muts):
        decide_truth(m)
        check(m)
        if progress:
            progress(i + 1, len(muts), m)
    seconds = time.perf_counter() - t0
    return report(muts, total=total, seconds=seconds, targets=targets)


def report(muts, *, total, seconds, targets):
    cls = [classify(m) for m in muts]
    count = {k: cls.count(k) for k in ("killed", "false-verified", "survived", "accepted", "rejected",
                                       "undefined", "unknown")}
    count["true-by-prover"] = sum(1 for m in muts if m.truth and m.truth_method.startswith(BY_PROVER))
    false_n = count["killed"] + count["false-verified"] + count["survived"]
    true_n = count["accepted"] + count["rejected"]
    kill_rate = count["killed"] / false_n if false_n else 1.0
    rows = []
    for m, c in zip(muts, cls):
        rows.append({"id": m.id, "claim": m.target.claim_id, "label": m.target.label,
                     "operator": m.operator, "change": m.description, "class": c,
                     "truth": m.truth, "truth_method": m.truth_method, "verdict": m.verdict,
                     "checker_method": m.checker_method, "mutant": str(m.printed),
                     "seconds": round(m.seconds, 4)})
    return {
        "targets": [{"claim": t.claim_id, "label": t.label, "kind": t.kind, "printed": str(t.printed),
                     "verdict": t.original} for t in targets],
        "generated": total, "checked": len(muts), "false_mutants": false_n, "true_mutants": true_n,
        "counts": count, "kill_rate": kill_rate,
        "true_accepted_rate": count["accepted"] / true_n if true_n else 1.0,
        "survivors": [r for r in rows if r["class"] in ("survived", "false-verified", "rejected", "unknown")],
        "mutants": rows, "seconds": round(seconds, 2),
        "ok": (count["false-verified"] == 0 and count["survived"] == 0 and count["rejected"] == 0
               and count["unknown"] == 0),
    }


def render(rep):
    c = rep["counts"]
    lines = [f"{rep['checked']} mutants of {len(rep['targets'])} printed claims "
             f"(of {rep['generated']} generated), {rep['seconds']} s",
             f"  false mutants: {rep['false_mutants']}: killed {c['killed']}, survived {c['survived']}, "
             f"false VERIFIED {c['false-verified']}",
             f"  true (equivalent) mutants: {rep['true_mutants']}: accepted {c['accepted']}, "
             f"rejected {c['rejected']}",
             f"  not real on the domain (undefined; none VERIFIED): {c['undefined']}",
             f"  undecided by the oracle: {c['unknown']}",
             f"  true mutants whose truth only the prover established: {c['true-by-prover']}",
             f"  kill rate {100 * rep['kill_rate']:.1f}%"]
    if rep["survivors"]:
        lines.append("survivors:")
        for r in rep["survivors"]:
            lines.append(f"  [{r['class']}] {r['claim']}: {r['operator']}: {r['change']} -> "
                         f"{r['verdict']} ({r['truth_method']}; {r['checker_method']})")
    else:
        lines.append("survivors: none")
    return "\n".join(lines)
