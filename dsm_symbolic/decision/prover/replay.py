"""The prover calls a paper's claims make, recorded, to replay them through other methods.

:func:`paper_prover_calls` decides the claims of a paper (its claims file, found as ``dsm check
PAPER`` finds it) in this process (as ``dsm check PAPER --workers 1`` does) with
:func:`dsm_symbolic.decision.prover.core.prove` wrapped, and returns every call with the claim
that made it and its verdict.  The test suite and ``bench/bench_prover_qe.py`` replay
them through QEPCAD B and Z3 nlsat and compare verdicts and times with the methods that decided
them.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class ProverCall:
    claim: str
    statement: object
    assumptions: tuple
    kwargs: dict
    verdict: str
    method: str
    seconds: float
    method_seconds: dict = field(default_factory=dict)
    nvars: int = 0


def paper_prover_calls(paper, claims=None, ids=None) -> list[ProverCall]:
    """Decide the claims of the LaTeX file ``paper`` (with its claims file, found as ``dsm check
    PAPER`` finds it, or ``claims``; optionally only the claims ``ids``) and record each prover
    call."""
    from ...outputs.paper import of_claims
    from ...reading.claimsfile.paper import for_paper

    return prover_calls(*of_claims(for_paper(paper, claims)).registry_context(), ids=ids)


def prover_calls(registry, ctx, ids=None) -> list[ProverCall]:
    """Decide the claims of ``registry`` in ``ctx`` in this process (optionally only ``ids``)
    and record each prover call, with the claim that made it and its verdict."""
    from . import core as P  # the module the decisions import prove from, at each call
    from ...verdicts import registry as C
    from .core import prove as real_prove

    calls: list[ProverCall] = []

    def recording(statement, assumptions=(), **kw):
        res = real_prove(statement, assumptions, **kw)
        calls.append(ProverCall(None, statement, tuple(assumptions), dict(kw), str(res.verdict),
                                res.method, res.seconds,
                                {n: m["seconds"] for n, m in res.methods.items()}, len(res.variables)))
        return res

    def progress(i, n, cid):  # called once a claim is decided: its calls are the unnamed ones
        for c in calls:
            if c.claim is None:
                c.claim = cid

    P.prove = recording
    try:
        C.run(registry, ctx, ids=ids, progress=progress)
    finally:
        P.prove = real_prove
    return calls
