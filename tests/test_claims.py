"""The claims runner: verdicts are computed, dependencies gate theorems, differences are named."""

import json

import pytest
import sympy as sp

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.verdicts.parallel import run_parallel
from dsm_symbolic.loops import symbols as S
from dsm_symbolic.verdicts.registry import ERRATUM, REFUTED, UNDECIDED, VERIFIED, Outcome, Registry
from dsm_symbolic.decision.exact.decide import equal


class _Ctx:
    def paper_latex(self, label):
        return None


def _registry():
    R = Registry()

    @R.claim("a", section="I", where="x", statement="a", expected=VERIFIED, reason="r")
    def _(ctx):
        return equal(S.K * (S.tau + 1), S.K * S.tau + S.K)

    @R.claim("b", section="I", where="x", statement="b", expected=ERRATUM, reason="r")
    def _(ctx):
        return equal(S.K * S.tau, S.K * S.tau**2, correction=S.K * S.tau**2)

    @R.claim("thm", section="I", where="x", statement="t", expected=VERIFIED, reason="r", depends_on=("a", "b"))
    def _(ctx):
        return Outcome(VERIFIED, "by hand")

    return R


def test_a_theorem_resting_on_a_claim_that_is_not_verified_is_not_verified():
    res = {r.claim.id: r for r in C.run(_registry(), _Ctx())}
    assert res["a"].verdict is VERIFIED
    assert res["b"].verdict is ERRATUM
    assert res["thm"].verdict is UNDECIDED
    assert "b (ERRATUM)" in res["thm"].note


def test_every_difference_from_the_expected_verdict_is_named_in_the_totals():
    t = C.totals(C.run(_registry(), _Ctx()))
    assert t["mismatches"] == ["thm"]
    assert t["VERIFIED"] == 1 and t["ERRATUM"] == 1 and t["UNDECIDED"] == 1


def test_the_json_is_deterministic_but_for_timings():
    reg = _registry()
    a = C.to_json(C.run(reg, _Ctx()), timings=False)
    b = C.to_json(C.run(reg, _Ctx()), timings=False)
    assert a == b
    doc = json.loads(a)
    assert set(doc["claims"][0]) >= {"id", "label", "section", "statement", "paper_latex", "derived_latex",
                                     "verdict", "expected", "method", "assumptions", "counterexample",
                                     "depends_on"}


def test_a_decision_that_raises_is_undecided_with_the_error_as_reason():
    R = Registry()

    @R.claim("boom", section="I", where="x", statement="s", expected=VERIFIED, reason="r")
    def _(ctx):
        raise ZeroDivisionError("nope")

    (r,) = C.run(R, _Ctx())
    assert r.verdict is UNDECIDED and "ZeroDivisionError" in r.outcome.why


def test_not_checkable_needs_a_reason():
    with pytest.raises(ValueError):
        Outcome(C.NOT_CHECKABLE, "prose")


def test_a_changed_coefficient_sign_or_exponent_is_refuted_with_an_exact_point():
    G = -S.K / (S.s * (S.s**2 * S.tau**2 + 2 * S.s * S.tau + 1))
    for mutant in (-S.K / (S.s * (S.s**2 * S.tau**2 + 3 * S.s * S.tau + 1)),
                   S.K / (S.s * (S.s**2 * S.tau**2 + 2 * S.s * S.tau + 1)),
                   -S.K / (S.s * (S.s**3 * S.tau**2 + 2 * S.s * S.tau + 1))):
        out = equal(mutant, G)
        assert out.verdict is REFUTED
        pt = {sp.Symbol(k, positive=k in ("K", "tau")) if k in ("K", "tau") else sp.Symbol(k): sp.Rational(v)
              for k, v in out.counterexample.items()}
        subs = {S.K: pt.get(S.K, None), S.tau: pt.get(S.tau, None), S.s: pt.get(sp.Symbol("s"), None)}
        subs = {k: v for k, v in subs.items() if v is not None}
        assert sp.cancel(mutant.subs(subs) - G.subs(subs)) != 0


def test_a_mismatch_without_a_documented_correction_is_refuted_and_a_wrong_correction_does_not_help():
    assert equal(S.K * S.tau, S.K * S.tau**2).verdict is REFUTED
    assert equal(S.K * S.tau, S.K * S.tau**2, correction=S.K * S.tau**3).verdict is REFUTED
    out = equal(S.K * S.tau, S.K * S.tau**2, correction=S.tau**2 * S.K)
    assert out.verdict is ERRATUM and out.corrected == S.K * S.tau**2


# ----------------------------------------------------------------------------- two processes

def _timed_registry(n, seconds, extra=None):
    import os
    import time

    R = Registry()
    for i in range(n):
        @R.claim(f"c{i:02d}", section="I", where="x", statement="s", expected=VERIFIED, reason="r")
        def _(ctx, i=i):
            time.sleep(seconds(i) if callable(seconds) else seconds)
            return Outcome(VERIFIED, "test", extra={"pid": os.getpid(), **(extra(i) if extra else {})})
    return R


def test_the_two_ended_queue_gives_each_process_a_contiguous_run_and_every_claim_once():
    import os

    n = 30
    res = run_parallel(_timed_registry(n, 0.02), _Ctx, workers=2)
    assert [r.claim.id for r in res] == [f"c{i:02d}" for i in range(n)]
    pids = [r.outcome.extra["pid"] for r in res]
    parent = os.getpid()
    assert len(set(pids)) == 2 and parent in pids
    # the forked worker took a prefix, the parent a suffix: one switch, from child to parent
    k = pids.index(parent)
    assert all(p != parent for p in pids[:k]) and all(p == parent for p in pids[k:])


def test_an_outcome_that_cannot_be_sent_back_is_undecided_and_named():
    # claim 0 goes to the forked worker (front of the queue) while the parent sleeps on claim 1
    R = _timed_registry(2, lambda i: 0.0 if i == 0 else 0.5,
                        extra=lambda i: {"f": (lambda: None)} if i == 0 else {})
    res = {r.claim.id: r for r in run_parallel(R, _Ctx, workers=2)}
    assert res["c00"].verdict is UNDECIDED and "could not be sent back" in res["c00"].outcome.why
    assert res["c01"].verdict is VERIFIED


def test_a_worker_that_dies_fails_the_run_with_a_message():
    import os

    parent = os.getpid()
    R = Registry()

    @R.claim("dies", section="I", where="x", statement="s", expected=VERIFIED, reason="r")
    def _(ctx):
        if os.getpid() != parent:
            os._exit(7)
        return Outcome(VERIFIED, "test")

    @R.claim("slow", section="I", where="x", statement="s", expected=VERIFIED, reason="r")
    def _(ctx):
        import time
        time.sleep(0.5)
        return Outcome(VERIFIED, "test")

    with pytest.raises(RuntimeError, match="worker process failed .exit code 7"):
        run_parallel(R, _Ctx, workers=2)


def test_parallel_outcomes_come_back_rendered_and_keep_expressions_on_request():
    seq = {r.claim.id: r for r in C.run(_registry(), _Ctx())}
    lean = {r.claim.id: r for r in run_parallel(_registry(), _Ctx, workers=2)}
    full = {r.claim.id: r for r in run_parallel(_registry(), _Ctx, workers=2, keep_expressions=True)}
    assert lean["b"].outcome.derived is None and full["b"].outcome.derived is not None
    # the JSON is the same either way: it is written from the rendered strings
    assert C.to_json(list(lean.values()), timings=False) == C.to_json(list(seq.values()), timings=False)
    assert C.to_json(list(full.values()), timings=False) == C.to_json(list(seq.values()), timings=False)


def test_an_interrupted_parent_stops_its_worker_and_lets_the_interruption_through(tmp_path):
    import os

    parent = os.getpid()
    pidfile = tmp_path / "worker.pid"
    R = Registry()

    @R.claim("long", section="I", where="x", statement="s", expected=VERIFIED, reason="r")
    def _(ctx):
        import time
        part = pidfile.with_suffix(".part")  # written whole, then renamed: never read half-written
        part.write_text(str(os.getpid()))
        part.rename(pidfile)
        time.sleep(120)  # the worker's claim: it is stopped, not waited for
        return Outcome(VERIFIED, "test")

    @R.claim("interrupt", section="I", where="x", statement="s", expected=VERIFIED, reason="r")
    def _(ctx):
        if os.getpid() == parent:
            import time
            for _ in range(200):  # let the worker take "long" first (up to 10 s on a loaded machine)
                if pidfile.exists():
                    break
                time.sleep(0.05)
            raise KeyboardInterrupt
        return Outcome(VERIFIED, "test")

    import time
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        run_parallel(R, _Ctx, workers=2)
    elapsed = time.perf_counter() - t0
    # waiting for the worker would take its whole 120 s sleep; the bound is far from both ends
    assert elapsed < 90, f"{elapsed:.1f} s: the parent waited for its worker's 120 s claim"
    if pidfile.exists():  # the worker took "long": it is gone (stopped and reaped), not sleeping on
        with pytest.raises(ProcessLookupError):
            os.kill(int(pidfile.read_text()), 0)


def test_identities_with_radicals_are_decided_without_and_with_sympys_cancel():
    x, y = sp.Symbol("x", positive=True), sp.Symbol("y", real=True)
    # the same expression rearranged: zero with the radical as an opaque symbol
    a = sp.sqrt(x + 1) * (y**2 - 1) / (y - 1)
    b = sp.sqrt(x + 1) * (y + 1)
    assert equal(a, b).verdict is VERIFIED
    # equal only through sqrt(x^2) = x (x > 0): the squares decide it
    assert equal(x * sp.sqrt(1 + y**2), sp.sqrt(x**2 + x**2 * y**2)).verdict is VERIFIED
    # a wrong radical is never verified
    assert equal(sp.sqrt(x + 1) * (y + 1), sp.sqrt(x + 2) * (y + 1)).verdict is not VERIFIED
    assert equal(sp.sqrt(x + 1), -sp.sqrt(x + 1)).verdict is REFUTED


def test_the_modulus_of_a_complex_expression_is_decided_where_its_parts_are_real():
    from dsm_symbolic.errors import ProverError

    A, b, M, w = sp.symbols("A b M omega", positive=True)
    x = sp.Symbol("x", real=True)
    # |N_h(A)| of the relay with hysteresis: its real part holds sqrt(1 - b^2/A^2), real for A > b
    N = 4 * M / (sp.pi * A) * (sp.sqrt(1 - b**2 / A**2) - sp.I * b / A)
    assert equal(sp.Abs(N), 4 * M / (sp.pi * A), (A > b,)).verdict is VERIFIED
    assert equal(sp.Abs(N), 3 * M / (sp.pi * A), (A > b,)).verdict is REFUTED
    assert equal(sp.Abs(1 / (1 + sp.I * w)), 1 / sp.sqrt(1 + w**2)).verdict is VERIFIED
    out = equal(sp.Abs(1 + sp.I * w), 1 + w)
    assert out.verdict is REFUTED and out.counterexample
    # |z| is sqrt(u^2 + v^2) only for real u and v: without A > b, or with an odd root of a
    # negative number (SymPy's principal cube root of -8 is 1 + sqrt(3) i), nothing is decided
    for z, rhs, assume in ((N, 4 * M / (sp.pi * A), ()),
                           (sp.cbrt(x) + sp.I, sp.sqrt(x ** sp.Rational(2, 3) + 1), (x < 0,))):
        try:
            assert equal(sp.Abs(z), rhs, assume).verdict is not VERIFIED
        except ProverError:
            pass


def test_a_dummy_prints_the_same_index_in_every_run():
    # SymPy draws the first Dummy index at random on import: the JSON numbers them instead
    w1, w2 = sp.Dummy("w", positive=True), sp.Dummy("w", positive=True)
    r = Outcome(VERIFIED, "m", w1 + 2 * w2, w1 * w2).render()
    assert r["paper_expr"].count("dummy_index=0") == 1 and r["paper_expr"].count("dummy_index=1") == 1
    assert "dummy_index=0" in r["derived_expr"] and str(w1.dummy_index) not in r["derived_expr"]


def test_progress_is_told_as_each_claim_is_decided_in_whichever_process_decides_it(tmp_path):
    from types import SimpleNamespace

    from dsm_symbolic.outputs import progress

    n = 12
    log = tmp_path / "progress.log"
    with open(log, "a") as stream:  # appended to by the parent and the forked worker alike
        show = progress.claims(SimpleNamespace(progress=True, quiet=True, json=True), stream=stream)
        res = run_parallel(_timed_registry(n, 0.02), _Ctx, workers=2, progress=show)
    lines = log.read_text().splitlines()
    assert len(lines) == n and len(res) == n
    counts = sorted(int(line[1:line.index("/")]) for line in lines)
    assert counts == list(range(1, n + 1))  # one count per claim, shared by the processes
    assert sorted(line.split()[-3] for line in lines) == [f"c{i:02d}" for i in range(n)]
    assert all(line.endswith(" s") for line in lines)  # each with its time


def test_a_progress_callback_of_three_arguments_still_works():
    seen = []
    C.run(_registry(), _Ctx(), progress=lambda i, n, cid: seen.append((i, n, cid)))
    assert seen == [(1, 3, "a"), (2, 3, "b"), (3, 3, "thm")]


def test_the_cells_of_one_table_row_are_decided_in_one_process():
    # a row's cells share its orbit or HB solution: the queue hands the row out whole, so the
    # processes never both derive it (whatever the split, every claim once, in registry order)
    import os
    import time

    R = Registry()
    ids = [f"tab:r{r}:c{c}" for r in range(6) for c in range(4)]
    for cid in ids:
        @R.claim(cid, section="I", where="x", statement="s", expected=VERIFIED, reason="r", kind="table")
        def _(ctx):
            time.sleep(0.01)
            return Outcome(VERIFIED, "test", extra={"pid": os.getpid()})
    res = run_parallel(R, _Ctx, workers=2)
    assert [r.claim.id for r in res] == ids
    by_row = {}
    for r in res:
        by_row.setdefault(r.claim.id.rsplit(":", 1)[0], set()).add(r.outcome.extra["pid"])
    assert all(len(p) == 1 for p in by_row.values())
    assert len(set().union(*by_row.values())) == 2  # both processes took rows


def _quantity_registry(calls):
    """``q`` derives a quantity that ``use`` names; ``q``'s own verdict is ``q_verdict``."""
    def build(q_verdict, use_verdict):
        R = Registry()
        R.add(C.Claim("q", "I", "x", "q", q_verdict, "r", lambda ctx: Outcome(q_verdict, "by hand")))

        def uses():
            calls.append("use")
            return ("q",)

        R.add(C.Claim("use", "I", "x", "u", use_verdict, "r", lambda ctx: Outcome(use_verdict, "by hand"),
                      uses_lazy=uses))
        R.add(C.Claim("other", "I", "x", "o", VERIFIED, "r", lambda ctx: Outcome(VERIFIED, "by hand"),
                      uses_lazy=uses))
        return R
    return build


@pytest.mark.parametrize("parallel", [False, True])
def test_a_refutation_resting_on_a_quantity_not_verified_is_undecided(parallel):
    calls = []
    build = _quantity_registry(calls)
    go = (lambda R: run_parallel(R, _Ctx, workers=2)) if parallel else (lambda R: C.run(R, _Ctx()))
    res = {r.claim.id: r for r in go(build(REFUTED, REFUTED))}
    assert res["use"].verdict is UNDECIDED and "q (REFUTED)" in res["use"].note
    res = {r.claim.id: r for r in go(build(VERIFIED, REFUTED))}
    assert res["use"].verdict is REFUTED  # the quantity holds: the refutation stands
    # an erratum's corrected form was decided equal to the quantity: the refutation stands too
    res = {r.claim.id: r for r in go(build(ERRATUM, REFUTED))}
    assert res["use"].verdict is REFUTED
    res = {r.claim.id: r for r in go(build(UNDECIDED, REFUTED))}
    assert res["use"].verdict is UNDECIDED and "q (UNDECIDED)" in res["use"].note
    # the claims a claim uses are found only for a REFUTED claim (never for "other")
    assert calls == ["use"] * 4


def test_a_claim_chosen_alone_is_decided_with_the_quantities_it_uses():
    calls = []
    R = _quantity_registry(calls)(REFUTED, REFUTED)
    res = {r.claim.id: r for r in C.run(R, _Ctx(), ids=["use"])}
    assert set(res) == {"use"} and res["use"].verdict is UNDECIDED


def test_a_claim_that_derives_a_quantity_itself_uses_no_other_claims_quantity(tmp_path):
    """The quantity rule asks which claims' define-d quantities a claim uses; a name the claim's
    own derive gives comes from the model, not from the claim that defines it."""
    import shutil
    from pathlib import Path

    from dsm_symbolic.reading.claimsfile.build import compile_file

    root = Path(__file__).resolve().parents[1] / "examples" / "papers" / "servo_relay"
    shutil.copy(root / "paper.tex", tmp_path / "paper.tex")
    extra = """
[[claims]]
id = "mine"
kind = "monotone"
at = { sentence = "which scales", latex = 'A^\\star' }
over = "M"
direction = "increasing"
derive = { Astar = { model = "relay", quantity = "hb_amplitude" } }

[[claims]]
id = "theirs"
kind = "monotone"
at = { sentence = "which scales", latex = 'A^\\star' }
over = "M"
direction = "increasing"
"""
    (tmp_path / "claims.toml").write_text((root / "claims.toml").read_text() + extra)
    reg, _ = compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml")
    claims = {c.id: c for c in reg}
    assert "relay-amplitude" in claims["theirs"].used()
    assert "relay-amplitude" not in claims["mine"].used()
