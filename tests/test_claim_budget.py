"""A claim out of its time budget is UNDECIDED with the reason; the others are decided as usual."""

import subprocess
import sys
import time
from pathlib import Path

import pytest

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.verdicts.parallel import run_parallel
from dsm_symbolic.verdicts.budget import claim_budget
from dsm_symbolic.verdicts.registry import UNDECIDED, VERIFIED, Claim, Outcome, Registry

FIRST_PAPER = Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex"


def _spin(ctx):
    while True:
        pass


def _spin_catching(ctx):
    # a decision procedure that falls back on any Exception must not swallow the budget
    while True:
        try:
            sum(range(1000))
            raise ValueError("this method failed, try the next")
        except Exception:  # noqa: BLE001
            continue


def _sleep_in_subprocess(ctx):
    subprocess.run([sys.executable, "-c", "import time; time.sleep(60)"], check=False)
    return Outcome(VERIFIED, "never")


def _quick(ctx):
    return Outcome(VERIFIED, "exact", why="1 = 1")


def _registry(slow):
    reg = Registry()
    for cid, fn in (("quick-1", _quick), ("slow", slow), ("quick-2", _quick)):
        reg.add(Claim(id=cid, section="1", where="eq. (1)", statement=cid, expected=VERIFIED,
                      reason="a test claim", decide=fn))
    return reg


@pytest.mark.parametrize("slow", [_spin, _spin_catching, _sleep_in_subprocess])
def test_a_claim_out_of_time_is_undecided_and_the_run_goes_on(slow):
    t0 = time.perf_counter()
    results = {r.claim.id: r for r in C.run(_registry(slow), object(), budget=0.5)}
    assert time.perf_counter() - t0 < 20
    assert results["slow"].verdict is UNDECIDED
    assert results["slow"].outcome.method == "out of time"
    assert "time budget of 0.5 s ran out" in results["slow"].outcome.why
    assert results["quick-1"].verdict is VERIFIED and results["quick-2"].verdict is VERIFIED


def test_the_budget_holds_in_the_worker_processes():
    results = {r.claim.id: r for r in run_parallel(_registry(_spin), lambda: object(),
                                                      workers=2, budget=0.5)}
    assert results["slow"].verdict is UNDECIDED and "ran out" in results["slow"].outcome.why
    assert results["quick-1"].verdict is VERIFIED and results["quick-2"].verdict is VERIFIED


def test_no_budget_and_a_block_within_it_change_nothing():
    with claim_budget(None):
        assert sum(range(10)) == 45
    with claim_budget(5):
        assert sum(range(10)) == 45
    time.sleep(0.01)  # the timer was cancelled: nothing fires later
    results = C.run(_registry(_quick), object(), budget=0)
    assert all(r.verdict is VERIFIED for r in results)


def test_a_negative_budget_is_refused_in_one_line(tmp_path):
    p = subprocess.run([sys.executable, "-m", "dsm_symbolic.cli", "check", str(FIRST_PAPER), "--claim-timeout", "-1"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2
    assert p.stderr.strip().splitlines() == [p.stderr.strip()]
    assert "claim-timeout=-1.0" in p.stderr and "Traceback" not in p.stderr


class _SlowWarm:
    """A context whose shared derivations before the fork never end."""

    def warm(self):
        while True:
            pass


def test_the_shared_derivations_before_the_fork_are_bounded_too():
    t0 = time.perf_counter()
    results = {r.claim.id: r for r in run_parallel(_registry(_quick), _SlowWarm, workers=2, budget=0.5)}
    assert time.perf_counter() - t0 < 20
    assert all(r.verdict is VERIFIED for r in results.values())
