"""The relay orbits' root finder returns what ``scipy.optimize.brentq`` returns, to the bit: the
same roots, the same errors (no sign change, a NaN value, no convergence, bad tolerances)."""

import math
import random

import pytest

scipy_optimize = pytest.importorskip("scipy.optimize")

from dsm_symbolic.analysis.orbits.brent import brentq  # noqa: E402


def _outcome(solver, f, a, b, **kw):
    try:
        return "root", solver(f, a, b, **kw)
    except (ValueError, RuntimeError) as exc:
        return type(exc).__name__, str(exc)


def _cases(n=600):
    rnd = random.Random(7)
    for k in range(n):
        c = [rnd.uniform(-3, 3) for _ in range(rnd.randint(2, 6))]
        s = rnd.uniform(0.1, 5)
        f = [lambda x, c=c: sum(ci * x**i for i, ci in enumerate(c)),
             lambda x, c=c, s=s: math.sin(s * x) + 0.3 * c[0],
             lambda x, c=c, s=s: math.exp(-s * x) * math.cos(3 * x) - 0.1 * c[1],
             lambda x, c=c, s=s: math.atan(s * (x - c[0])) ** 3][k % 4]
        a, b = sorted(rnd.uniform(-5, 5) for _ in range(2))
        xtol, rtol = rnd.choice([(2e-12, 4 * 2.220446049250313e-16), (1e-15 * abs(b) + 1e-300, 1e-15),
                                 (1e-9, 1e-12), (1e-4, 1e-10)])
        yield f, a, b, {"xtol": xtol, "rtol": rtol, "maxiter": rnd.choice([200, 100, 10, 5])}


def test_every_root_and_every_error_is_scipys():
    roots = 0
    for f, a, b, kw in _cases():
        mine, theirs = _outcome(brentq, f, a, b, **kw), _outcome(scipy_optimize.brentq, f, a, b, **kw)
        assert mine == theirs, (a, b, kw)
        roots += mine[0] == "root"
    assert roots > 100  # brackets with a root; the others test the errors


def test_a_nan_value_and_bad_tolerances_are_errors_as_in_scipy():
    nan_at_mid = lambda x: math.nan if abs(x) < 0.5 else x  # noqa: E731
    for kw in ({}, {"xtol": 0.0}, {"rtol": 1e-17}):
        assert _outcome(brentq, nan_at_mid, -1.0, 2.0, **kw) == _outcome(scipy_optimize.brentq, nan_at_mid,
                                                                         -1.0, 2.0, **kw)
