"""A time budget for one claim's decision.

A derivation can take far longer on one claim than on all others (a resultant of high degree, a
prover call on many variables); a run should then name the claim and go on, not stall.
:func:`claim_budget` bounds the wall time of the block it guards with a real-time interval timer
(``SIGALRM``); when the budget runs out, :class:`OutOfTime` is raised at the next Python
instruction of the decision, and :func:`dsm_symbolic.verdicts.registry.out_of_time` is the claim's outcome: UNDECIDED, naming the
budget.  A decision cut short says nothing about the claim, so nothing else may be concluded.

:class:`OutOfTime` derives from ``BaseException``, not ``Exception``: the decision procedures
catch ``Exception`` to fall back from one method to another, and a budget that ran out must
not look like a method that failed (the fallback would spend the time the budget denies, and
its verdict would rest on a method cut short).  Subprocesses started under the budget (QEPCAD B)
are killed by :func:`subprocess.run` when the exception passes through it.

The timer exists only in the main thread of a process on a platform with ``setitimer``; elsewhere
the block runs without a budget (the decisions are the same, only unbounded).  Nested budgets
are not supported: the inner block runs under the outer one, and a real-time timer armed by the
caller is left alone (the block then runs under the caller's timer).
"""

from __future__ import annotations

import contextlib
import signal
import threading

#: the default budget of one claim, in seconds (``dsm check --claim-timeout``)
DEFAULT_SECONDS = 300.0


def add_claim_timeout(p):
    """The ``--claim-timeout SECONDS`` option of a command that decides claims."""
    p.add_argument("--claim-timeout", type=float, default=None, metavar="SECONDS",
                   help=f"time budget of one claim; a claim out of time is UNDECIDED with the reason "
                        f"(default: {DEFAULT_SECONDS:g}; 0: none)")


def seconds_of(args):
    """The budget ``args.claim_timeout`` asks for (default :data:`DEFAULT_SECONDS`; ``0``: none),
    or a one-line error for a negative or non-finite one."""
    import math

    from ..errors import DsmError

    value = getattr(args, "claim_timeout", None)
    if value is None:
        return DEFAULT_SECONDS
    if not math.isfinite(value) or value < 0:
        raise DsmError(f"claim-timeout={value!r} must be positive (or 0 for no budget)")
    return value


class OutOfTime(BaseException):
    """The claim's time budget ran out."""

    def __init__(self, seconds):
        super().__init__(f"the claim's time budget of {seconds:g} s ran out")
        self.seconds = seconds


_ACTIVE = threading.local()


def available() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


@contextlib.contextmanager
def claim_budget(seconds):
    """Run the block within ``seconds`` of wall time (``None`` or ``0``: no budget)."""
    if (not seconds or seconds <= 0 or not available() or getattr(_ACTIVE, "on", False)
            or signal.getitimer(signal.ITIMER_REAL)[0] > 0):  # someone else's timer runs: keep it
        yield
        return

    def _alarm(signum, frame):  # noqa: ARG001 - signal handler signature
        raise OutOfTime(seconds)

    old = signal.signal(signal.SIGALRM, _alarm)
    _ACTIVE.on = True
    try:
        signal.setitimer(signal.ITIMER_REAL, float(seconds))
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
        _ACTIVE.on = False
