"""A solver query runs in a child process stopped at a hard limit: a call into C that ignores its
own time limit cannot hold a claim past its budget."""

import os
import time

import pytest

from dsm_symbolic.verdicts.budget import OutOfTime, claim_budget
from dsm_symbolic.decision.prover.isolated import HardLimit, call


def _stuck():
    # a child that does not answer in time, like a solver stuck in C
    time.sleep(30)
    return "never"


def test_the_value_and_the_exceptions_come_back():
    assert call(lambda: {"x": (1, 2)}, 30) == {"x": (1, 2)}
    with pytest.raises(ZeroDivisionError):
        call(lambda: 1 // 0, 30)


def test_a_call_past_its_limit_is_stopped():
    t0 = time.perf_counter()
    with pytest.raises(HardLimit, match="hard limit of 0.5 s"):
        call(_stuck, 0.5)
    assert time.perf_counter() - t0 < 10


def test_the_claim_budget_stops_the_call_and_its_child():
    t0 = time.perf_counter()
    with pytest.raises(OutOfTime):
        with claim_budget(0.5):
            call(_stuck, 60)
    assert time.perf_counter() - t0 < 10
    with pytest.raises(ChildProcessError):  # the child was killed and reaped
        os.waitpid(-1, os.WNOHANG)
