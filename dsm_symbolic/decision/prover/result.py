"""Results of the prover: one per method, and the combined :class:`ProofResult`."""

from __future__ import annotations

import json
from dataclasses import dataclass, field


NOT_APPLICABLE = "NOT-APPLICABLE"

__all__ = ["MethodResult", "ProofResult", "NOT_APPLICABLE"]


@dataclass
class MethodResult:
    """What one method decided on the reduced problem.

    ``point`` (symbol -> Rational) is a counterexample of the *reduced* problem, checked exactly
    there; the combined result re-checks it in the original statement before reporting it.
    """

    name: str
    verdict: str
    certificate: dict = field(default_factory=dict)
    seconds: float = 0.0
    reason: str = ""
    point: dict | None = None

    def as_dict(self) -> dict:
        d = {"verdict": str(self.verdict), "certificate": self.certificate,
             "seconds": round(self.seconds, 6)}
        if self.reason:
            d["reason"] = self.reason
        if self.point is not None:
            d["counterexample"] = {k.name: str(v) for k, v in sorted(self.point.items(), key=lambda kv: kv[0].name)}
        return d


@dataclass
class ProofResult:
    """The prover's answer.

    Attributes
    ----------
    verdict : {"VERIFIED", "REFUTED", "UNDECIDED"}
        (members of :class:`dsm_symbolic.verdicts.registry.Verdict`, equal to those strings).
    method : str
        How the verdict was reached, e.g. ``"exact+interval"``.
    methods : dict
        Method name -> ``{"verdict", "certificate", "seconds", ...}``.
    certificate : dict
        JSON-serialisable: the certificates of the methods that decided, keyed by method.
    counterexample : dict or None
        Symbol name -> exact rational string; re-checked by exact substitution into the original
        statement and assumptions before it is reported.
    reductions : list of dict
        ``{kind, from, to, side_conditions}`` (strings); ``reduction_exprs`` holds the same steps
        as ``(kind, from_expr, to_expr, side_conditions)`` with SymPy objects.
    reason : str
        One line: why UNDECIDED, or a summary.
    seconds : float
    """

    verdict: str
    method: str
    methods: dict
    certificate: dict
    counterexample: dict | None
    steps: list = field(repr=False, default_factory=list)
    reason: str = ""
    seconds: float = 0.0
    problem: object = field(repr=False, default=None)
    variables: list = field(default_factory=list)

    @property
    def reductions(self) -> list:
        """The reductions as ``{kind, from, to, side_conditions}`` dicts of strings."""
        cached = self.__dict__.get("_reductions")
        if cached is None:
            cached = [r.as_dict() for r in self.steps]
            self.__dict__["_reductions"] = cached
        return cached

    @property
    def reduction_exprs(self) -> list:
        """The reductions as ``(kind, from_expr, to_expr, side_conditions)`` (SymPy objects)."""
        return [r.as_tuple() for r in self.steps]

    @property
    def statement(self) -> str:
        return "" if self.problem is None else str(self.problem.original_statement)

    @property
    def assumptions(self) -> list:
        return [] if self.problem is None else [str(a) for a in self.problem.original_assumptions]

    def to_json(self) -> dict:
        """Everything as a JSON-serialisable dict (strings for all exact values)."""
        return {
            "verdict": str(self.verdict),
            "method": self.method,
            "reason": self.reason,
            "statement": self.statement,
            "assumptions": list(self.assumptions),
            "variables": list(self.variables),
            "counterexample": self.counterexample,
            "reductions": self.reductions,
            "methods": self.methods,
            "certificate": self.certificate,
            "seconds": round(self.seconds, 6),
        }

    def dumps(self, **kw) -> str:
        """``json.dumps(self.to_json())`` with sorted keys."""
        kw.setdefault("sort_keys", True)
        return json.dumps(self.to_json(), **kw)
