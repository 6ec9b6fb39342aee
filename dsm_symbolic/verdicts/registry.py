"""Claims, verdicts and the runner behind ``make proofs``.

A claim is one statement of a paper: a stable id (the paper's ``\\label`` or an id for an
unlabeled display or a prose claim), where it stands, what it says, its expected verdict with a
one-line reason (the specification), and a ``decide`` function that *computes* the verdict from
the derivation.  The expected verdict is never consulted while deciding; the runner compares the
two afterwards and names every difference.

Verdicts (see DESIGN.md):

VERIFIED       decided true under the stated assumptions by a method that cannot pass a false claim
REFUTED        decided false; carries an exact counterexample or the differing term
ERRATUM        the printed text is wrong; carries the corrected form and why
UNDECIDED      no method decided it (never a pass)
NOT-CHECKABLE  no mathematical content (reason required)

A theorem lists the claims it rests on (``depends_on``); it is VERIFIED only if its own
decision is VERIFIED *and* every claim it rests on is VERIFIED.
"""

from __future__ import annotations

import enum
import json
import time
from dataclasses import dataclass, field
from typing import Callable, Iterable

from .budget import DEFAULT_SECONDS, OutOfTime, claim_budget


class Verdict(str, enum.Enum):
    VERIFIED = "VERIFIED"
    REFUTED = "REFUTED"
    ERRATUM = "ERRATUM"
    UNDECIDED = "UNDECIDED"
    NOT_CHECKABLE = "NOT-CHECKABLE"

    def __str__(self):
        return self.value


VERIFIED = Verdict.VERIFIED
REFUTED = Verdict.REFUTED
ERRATUM = Verdict.ERRATUM
UNDECIDED = Verdict.UNDECIDED
NOT_CHECKABLE = Verdict.NOT_CHECKABLE


@dataclass
class Outcome:
    """What a decision produced.  Only ``verdict`` and ``method`` are required."""

    verdict: Verdict
    method: str
    paper: object = None          # the paper's side (SymPy), parsed from LaTeX
    derived: object = None        # the derived side (SymPy)
    assumptions: tuple = ()       # SymPy relations used
    counterexample: dict | None = None   # name -> exact rational string
    differing_term: object = None  # SymPy expression (paper - derived, simplified)
    corrected: object = None      # corrected form for an ERRATUM (SymPy or str)
    why: str = ""                 # one line: what was shown
    certificate: dict | None = None
    extra: dict = field(default_factory=dict)
    rendered: dict | None = field(default=None, repr=False, compare=False)  # see render()
    corrected_outcome: object = field(default=None, repr=False, compare=False)  # the fix, decided (Coq)

    def __post_init__(self):
        self.verdict = Verdict(self.verdict)
        if self.verdict is NOT_CHECKABLE and not self.why:
            raise ValueError("NOT-CHECKABLE needs a reason")

    def _repr_latex_(self):
        """LaTeX for Jupyter (see :func:`dsm_symbolic.outputs.printing.outcome_latex`)."""
        from ..outputs.printing import outcome_latex

        return outcome_latex(self)

    def render(self):
        """The JSON fields printed from SymPy objects (LaTeX, srepr), computed once."""
        if self.rendered is None:
            from ..outputs.printing import latex_or_text as tex, portable_srepr as srepr

            self.rendered = {
                "paper_expr": srepr(self.paper),
                "derived_latex": tex(self.derived),
                "derived_expr": srepr(self.derived),
                "assumptions": [tex(a) for a in self.assumptions],
                "differing_term": tex(self.differing_term),
                "corrected": tex(self.corrected),
            }
        return self.rendered


@dataclass
class Claim:
    """One claim of the paper: a stable ``id`` (the paper's label ``eq:...`` or an id such as
    ``thm:bound``), its ``section`` (``"II"``), ``where`` it stands for a reader (``"eq. (8)"``),
    its ``statement`` in one line, the ``expected`` verdict (the specification) with a one-line
    ``reason``, ``decide(ctx) -> Outcome``, the ``label`` whose LaTeX holds the paper's side (or
    None), and the claims it rests on (``depends_on``)."""

    id: str
    section: str
    where: str
    statement: str
    expected: Verdict
    reason: str
    decide: Callable
    label: str | None = None
    depends_on: tuple = ()
    kind: str = "equation"
    uses: tuple = ()  # claims whose derived quantities it uses: REFUTED only if they are VERIFIED
    #: ``uses`` found when first asked (:meth:`used`): a call that returns them
    uses_lazy: Callable | None = field(default=None, repr=False, compare=False)

    def used(self) -> tuple:
        """The claims whose derived quantities this claim uses (``uses``, or what ``uses_lazy``
        finds, asked once: only a REFUTED claim and a claim chosen alone need them)."""
        if self.uses_lazy is not None:
            self.uses, self.uses_lazy = tuple(self.uses_lazy()), None
        return self.uses

    def _repr_latex_(self):
        """LaTeX for Jupyter (see :func:`dsm_symbolic.outputs.printing.claim_latex`)."""
        from ..outputs.printing import claim_latex

        return claim_latex(self)


@dataclass
class Result:
    claim: Claim
    outcome: Outcome
    verdict: Verdict            # after dependencies
    seconds: float
    paper_latex: str | None
    note: str = ""
    kernel: dict | None = None
    source_file: str | None = None  # the LaTeX file the claim was read from

    @property
    def ok(self):
        return self.verdict is self.claim.expected

    def _repr_latex_(self):
        """LaTeX for Jupyter (see :func:`dsm_symbolic.outputs.printing.result_latex`)."""
        from ..outputs.printing import result_latex

        return result_latex(self)

    def _latex(self, e):
        from ..outputs.printing import latex_or_text

        return latex_or_text(e)

    def to_json(self):
        o = self.outcome
        rend = o.render()
        return {
            "id": self.claim.id, "label": self.claim.label,
            "section": self.claim.section,
            "where": self.claim.where,
            "kind": self.claim.kind,
            "statement": self.claim.statement,
            "paper_latex": self.paper_latex,
            "source_file": self.source_file,
            "paper_expr": rend["paper_expr"],
            "derived_latex": rend["derived_latex"],
            "derived_expr": rend["derived_expr"],
            "verdict": str(self.verdict),
            "decision": str(o.verdict),
            "expected": str(self.claim.expected),
            "expected_reason": self.claim.reason,
            "method": o.method,
            "why": o.why,
            "assumptions": rend["assumptions"],
            "counterexample": o.counterexample,
            "differing_term": rend["differing_term"],
            "corrected": rend["corrected"],
            "certificate": o.certificate,
            "depends_on": list(self.claim.depends_on),
            "note": self.note,
            "kernel": self.kernel,
            "seconds": round(self.seconds, 4),
            **({"extra": o.extra} if o.extra else {}),
        }


class Registry:
    """Ordered collection of claims; ids are unique."""

    def __init__(self):
        self._claims: dict[str, Claim] = {}

    def add(self, claim: Claim):
        if claim.id in self._claims:
            raise ValueError(f"duplicate claim id {claim.id!r}")
        self._claims[claim.id] = claim
        return claim

    def claim(self, id, *, section, where, statement, expected, reason, label=None,
              depends_on=(), kind="equation"):
        """Decorator: register ``decide`` as the decision of a claim."""

        def deco(fn):
            self.add(Claim(id, section, where, statement, Verdict(expected), reason, fn,
                           label, tuple(depends_on), kind))
            return fn

        return deco

    def __iter__(self):
        return iter(self._claims.values())

    def __len__(self):
        return len(self._claims)

    def __getitem__(self, id):
        return self._claims[id]

    def __contains__(self, id):
        return id in self._claims

    def merged(self, other, order=()):
        """A new registry with the claims of both (ids must stay unique).

        Claims whose ids are in ``order`` come first, in that order; the others follow, this
        registry's before ``other``'s, each in its own order.  An id of ``order`` in neither
        registry is an error (a claim was lost)."""
        both = {**self._claims}
        for c in other:
            if c.id in both:
                raise ValueError(f"duplicate claim id {c.id!r}")
            both[c.id] = c
        missing = [i for i in order if i not in both]
        if missing:
            raise ValueError(f"claim {missing[0]!r} is in the order but in neither registry")
        out = Registry()
        for i in order:
            out.add(both.pop(i))
        for c in both.values():
            out.add(c)
        return out


def report(progress, i, n, cid, seconds):
    """Tell ``progress`` that claim ``cid`` (the ``i``-th of ``n``) took ``seconds``: as
    ``progress(i, n, cid, seconds)`` when it says it takes the time (``takes_seconds``), else
    as ``progress(i, n, cid)``."""
    if getattr(progress, "takes_seconds", False):
        progress(i, n, cid, seconds)
    else:
        progress(i, n, cid)


def run(registry: Registry, ctx, ids: Iterable[str] | None = None, progress=None,
        budget=DEFAULT_SECONDS, decided=None):
    """Decide every claim (in registry order; ``ids``: those and what they rest on) and apply
    the dependency rule.  Each decision runs within ``budget`` seconds (:mod:`.budget`; ``None``
    or ``0``: none): a claim out of time is UNDECIDED, naming the budget.  A decision that raises
    is UNDECIDED with the error, except user errors (:class:`~dsm_symbolic.errors.DsmError`: a
    printed expression that does not parse), which fail the run; a claim whose LaTeX is not in
    the paper (:class:`~dsm_symbolic.errors.LabelNotFound`) fails it too, unless
    ``ctx.allow_absent``: then UNDECIDED, ``not located``.  Each result names the file it was
    read from (``source_file``) when the context says (``ctx.source_file(claim)``).

    ``decided``: ``{id: (outcome or exception, seconds, latex)}`` of claims decided elsewhere
    (the workers of :func:`~dsm_symbolic.verdicts.parallel.run_parallel`): their outcomes are
    taken as they are, and only the dependency rule is applied here."""
    from ..errors import LabelNotFound, ParseError

    asked = set(ids) if ids is not None else None
    wanted = with_dependencies(registry, ids)
    results: dict[str, Result] = {}
    claims = [c for c in registry if wanted is None or c.id in wanted]
    for i, c in enumerate(claims):
        t0 = time.perf_counter()
        dt = None
        try:
            if decided is not None:  # decided by a worker: its outcome and its time
                out, dt, latex = decided[c.id]
                if isinstance(out, BaseException):
                    raise out
            else:
                out = decide_within(c, ctx, budget)
        except LabelNotFound as exc:
            if not getattr(ctx, "allow_absent", False):
                raise
            out = not_located(exc)
        except ParseError:
            raise
        except Exception as exc:  # noqa: BLE001 - a failed derivation is UNDECIDED, loudly
            out = Outcome(UNDECIDED, "error", why=failure_reason(exc))
        if dt is None:
            dt = time.perf_counter() - t0
        if decided is None:
            latex = ctx.paper_latex(c.label) if c.label else None
        source = ctx.source_file(c) if hasattr(ctx, "source_file") else None
        results[c.id] = Result(c, out, out.verdict, dt, latex, source_file=source)
        if progress:
            report(progress, i + 1, len(claims), c.id, dt)
    # Dependency rule, in order (dependencies are declared on earlier or later claims alike).
    changed = True
    while changed:
        changed = False
        for r in results.values():
            if r.verdict is REFUTED and r.claim.used():
                _quantity_rule(r, results)
            if r.verdict is not VERIFIED:
                continue
            bad = [d for d in r.claim.depends_on
                   if d not in results or results[d].verdict is not VERIFIED]
            if bad:
                r.verdict = UNDECIDED
                r.note = "rests on claims that are not VERIFIED: " + ", ".join(
                    f"{d} ({results[d].verdict if d in results else 'missing'})" for d in bad)
                changed = True
    return [r for r in results.values() if asked is None or r.claim.id in asked]


def _quantity_rule(r, results):
    """A REFUTED claim using a quantity derived by a claim not VERIFIED is UNDECIDED.  An
    ERRATUM confirms its quantity as a VERIFIED claim does: its corrected form was decided equal
    to the derived quantity by the same kind (:mod:`~dsm_symbolic.reading.claimsfile.errata`),
    so what the later claim uses agrees with the paper as corrected."""
    bad = [d for d in r.claim.used() if d in results and results[d].verdict not in (VERIFIED, ERRATUM)]
    if bad:
        r.verdict, r.note = UNDECIDED, "REFUTED as read, but it uses the quantity of claims that are not " \
            "VERIFIED: " + ", ".join(f"{d} ({results[d].verdict})" for d in bad)


def with_dependencies(registry, ids):
    """``ids`` and the claims they rest on, transitively (None: all): a claim chosen alone
    (``--label``) is decided with them, so the dependency rule sees verdicts, not absences."""
    if ids is None:
        return None
    seen, todo = set(), list(ids)
    while todo:
        cid = todo.pop()
        if cid in seen or cid not in registry:
            continue
        seen.add(cid)
        todo.extend(registry[cid].depends_on + registry[cid].used())
    return seen | set(ids)


def decide_within(claim, ctx, budget):
    """``claim.decide(ctx)`` within ``budget`` seconds: past it, UNDECIDED, naming the budget."""
    try:
        with claim_budget(budget):
            return claim.decide(ctx)
    except OutOfTime as exc:
        return out_of_time(exc)


class DecisionFailed(Exception):
    """A decision that failed inside the checker, its reason already said in words
    (:func:`failure_reason`); raised in a forked worker, where the traceback is still there,
    and sent to the parent in place of the exception."""


def failure_reason(exc):
    """The reason of a claim whose decision raised ``exc``, in words: an error raised on
    purpose (:class:`~dsm_symbolic.errors.DsmError`) says what is wrong already; any other
    exception is a failure of the checker, named with the function it arose in, never shown as
    a bare Python exception (``NameError: name 'b' is not defined``)."""
    from ..errors import DsmError

    text = str(exc).splitlines()[0] if str(exc) else ""
    if isinstance(exc, DecisionFailed):
        return text
    if isinstance(exc, DsmError):
        return text or f"the decision was refused ({type(exc).__name__}, no message)"
    where = _raised_in(exc.__traceback__)
    detail = f"{type(exc).__name__}: {text}" if text else type(exc).__name__
    return (f"the checker failed while deciding this claim{where}, a defect of the checker and "
            f"not a finding about the paper ({detail})")


def _raised_in(tb):
    """`` in module.function``: the innermost frame of the package in a traceback, or ``""``."""
    where = ""
    while tb is not None:
        name = tb.tb_frame.f_globals.get("__name__", "")
        if name.startswith("dsm_symbolic."):
            code = tb.tb_frame.f_code
            where = f" in {name.removeprefix('dsm_symbolic.')}.{getattr(code, 'co_qualname', code.co_name)}"
        tb = tb.tb_next
    return where


def out_of_time(exc):
    """The outcome of a claim whose time budget ran out (:mod:`.budget`): UNDECIDED, with it."""
    return Outcome(UNDECIDED, "out of time",
                   why=f"{exc}: nothing was shown (raise it with --claim-timeout, 0 for none)")


def not_located(reason):
    """The outcome of a claim whose LaTeX the paper does not hold: UNDECIDED, with the reason."""
    return Outcome(UNDECIDED, "not located", why=f"not located in the paper: {str(reason).splitlines()[0]}")


def totals(results):
    out = {"claims": len(results), "as_expected": sum(r.ok for r in results)}
    for v in Verdict:
        out[v.value] = sum(r.verdict is v for r in results)
    out["mismatches"] = [r.claim.id for r in results if not r.ok]
    return out


def to_json(results, *, timings=True):
    doc = {"claims": [r.to_json() for r in results], "totals": totals(results)}
    if not timings:
        doc = _without_timings(doc)
    return json.dumps(doc, indent=2, sort_keys=True, default=str)


def _without_timings(x):
    """``x`` without its timings (``seconds``, ``*_seconds``, at any depth: the prover's methods
    and certificates time themselves too), so that the same decisions give the same bytes."""
    if isinstance(x, dict):
        return {k: _without_timings(v) for k, v in x.items()
                if not (isinstance(k, str) and (k == "seconds" or k.endswith("_seconds")))}
    if isinstance(x, list):
        return [_without_timings(v) for v in x]
    return x
