"""The prover on each univariate claim of the paper, against SymPy on the same polynomial.

For every claim: the median time of ``prove`` (both methods, deciding it) and the median time of
the first step one would take by hand in SymPy, ``factor(together(lhs - rhs))`` of the claim's
relation with SymPy's cache cleared (the baseline, measured here, now; it decides nothing), and
their ratio.  The issue's floor: every claim decided in well under
0.5 s; the target is a few milliseconds.  Exits 1 if a claim is not decided as expected or takes
0.5 s or more.

Run: ``.venv/bin/python bench/bench_prover.py``
"""

from __future__ import annotations

import statistics
import sys
import time

import sympy as sp
from sympy.core.cache import clear_cache

from proofs import symbols as S
from dsm_symbolic.decision.prover.core import prove

ft, K, tau = S.ftilde, S.K, S.tau
P = 2 * ft**2 - 5 * ft + 2
THM2 = sp.Abs(2 * (ft - 1) / ((1 - 2 * ft) ** sp.Rational(1, 2) * P)) < 1

#: name -> (statement, assumptions, expected verdict)
CLAIMS = {
    "thm1: 4Kt/(pi p) < 2Kt/pi": (4 * K * tau / (sp.pi * P) < 2 * K * tau / sp.pi, (ft < 0,), "VERIFIED"),
    "thm1: 4/(pi p) < 2/pi": (4 / (sp.pi * P) < 2 / sp.pi, (ft < 0,), "VERIFIED"),
    "thm1: 2f^2 - 5f > 0": (2 * ft**2 - 5 * ft > 0, (ft < 0,), "VERIFIED"),
    "thm1: <=> chain": (sp.Equivalent(4 * K * tau / (sp.pi * P) < 2 * K * tau / sp.pi, 2 * ft**2 - 5 * ft > 0),
                        (ft < 0,), "VERIFIED"),
    "thm2: |2(f-1)/(..)| < 1": (THM2, (ft < 0,), "VERIFIED"),
    "thm2: (1-2f)^(1/2) > 1": (sp.sqrt(1 - 2 * ft) > 1, (ft < 0,), "VERIFIED"),
    "lars_inequality": (P > 2 * (1 - ft), (ft < 0,), "VERIFIED"),
    "thm2 without f < 0": (THM2, (), "REFUTED"),
}


def _median(fn, n):
    ts = []
    out = None
    for _ in range(n):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), out


def main(n=7):
    prove(ft > -1, (ft < 0,))  # import and warm the lazy modules once
    status = 0
    print(f"{'claim':28s} {'prove':>9s} {'exact':>8s} {'interval':>9s} {'sympy':>9s} {'ratio':>6s}  verdict")
    total = 0.0
    for name, (st, hyps, expected) in CLAIMS.items():
        t_prove, res = _median(lambda: prove(st, hyps), n)
        rel = next(iter(st.atoms(sp.core.relational.Relational)))

        def baseline(rel=rel):
            clear_cache()
            return sp.factor(sp.together(rel.lhs - rel.rhs))
        t_base, _ = _median(baseline, n)
        ex = res.methods["exact"]["seconds"]
        iv = res.methods["interval"]["seconds"]
        ok = str(res.verdict) == expected and t_prove < 0.5
        status |= 0 if ok else 1
        total += t_prove
        print(f"{name:28s} {1e3 * t_prove:7.2f}ms {1e3 * ex:6.2f}ms {1e3 * iv:7.2f}ms "
              f"{1e3 * t_base:7.2f}ms {t_prove / t_base:6.2f}  {res.verdict}"
              f"{'' if ok else '  <-- expected ' + expected}")
    print(f"total {1e3 * total:.1f} ms for {len(CLAIMS)} claims (floor: each < 500 ms)")
    return status


if __name__ == "__main__":
    sys.exit(main())
