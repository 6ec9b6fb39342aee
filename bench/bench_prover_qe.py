"""The decision procedures (Z3 nlsat, cvc5, and QEPCAD B where it is on PATH) on the paper's
prover claims, beside the methods that decide them today.

Every prover call the paper's claims make (recorded while ``dsm check proofs/paper/paper.tex``
decides them in this process) is replayed through each decision procedure; the table prints,
per call, the verdict and the time of the current methods (exact + interval) and of each procedure, and the ratio of each
procedure's time to the current methods' (the baseline, measured here, now).  Then the statements
in three and four variables of the prover's tests, where only the procedures apply.  The floor:
every verdict equal to the current one, and each procedure <= 1 s per claim.  Exits 1 otherwise.

Run: ``.venv/bin/python bench/bench_prover_qe.py``
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import sympy as sp

from dsm_symbolic.reading.latex.convert import parse_math
from dsm_symbolic.decision.prover.core import prove
from dsm_symbolic.decision.prover.core import qe_methods
from dsm_symbolic.decision.prover.replay import paper_prover_calls

#: the paper whose prover calls are replayed (its claims file beside it)
PAPER = Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex"

FLOOR = 1.0

#: name -> (LaTeX statement, LaTeX assumptions, expected verdict)
BEYOND_TWO = {
    "super-twisting frequency < 1/mu": (
        r"\frac{1}{\mu}\sqrt{\frac{\pi c^2 k_1^2}{\pi c^2 k_1^2 + 16 k_2}} < \frac{1}{\mu}",
        [r"\mu > 0", "c > 0", "k_1 > 0", "k_2 > 0"], "VERIFIED"),
    "tuned amplitude < 2 M mu / pi": (
        r"6.3137 \mu^2 L < \frac{2 M \mu}{\pi}", [r"\mu < 0.2 M/L", r"\mu > 0", "M > 0", "L > 0"], "REFUTED"),
    "x y + z w < pi gamma / 3 (4 vars)": (
        r"x y + z w < \frac{2\pi\Gamma(5/4)}{3\sqrt{\pi}\Gamma(7/4)}",
        ["x > 0", "y > 0", "z > 0", "w > 0", "x + y + z + w < 2"], "VERIFIED"),
    "AM-GM, three variables": (r"a^3 + b^3 + c^3 \ge 3 a b c", ["a > 0", "b > 0", "c > 0"], "VERIFIED"),
    "thin: (x-y)^2+(y-z)^2+|z-1| > 0": (r"(x - y)^2 + (y - z)^2 + |z - 1| > 0", [], "REFUTED"),
}


def _short(s, n=44):
    s = str(s)
    return s if len(s) <= n else s[: n - 1] + "…"


def main() -> int:
    qe = qe_methods()
    prove(sp.Symbol("x") ** 2 >= 0, methods=qe)  # import the solvers (and start qepcad) once, not counted
    status = 0
    t0 = time.perf_counter()
    calls = paper_prover_calls(PAPER)
    print(f"{len(calls)} prover calls recorded from the paper's claims in {time.perf_counter() - t0:.2f} s; "
          f"procedures: {', '.join(qe)}")
    cols = "".join(f" {m + ' ms':>10s}" for m in qe) + "".join(f" {m + '/cur':>10s}" for m in qe)
    print(f"{'claim':44s} {'vars':>4s} {'current':>9s} {'ms':>7s}{cols}  verdict")
    totals = dict.fromkeys(qe, 0.0)
    tc = worst = 0.0
    for c in calls:
        res = prove(c.statement, c.assumptions, methods=qe)
        secs = {m: res.methods[m]["seconds"] for m in qe}
        cur = c.seconds
        ok = str(res.verdict) == c.verdict and max(secs.values()) <= FLOOR
        status |= 0 if ok else 1
        tc += cur
        for m in qe:
            totals[m] += secs[m]
        worst = max(worst, *secs.values())
        print(f"{_short(c.claim):44s} {c.nvars:4d} {c.method:>9.9s} {1e3 * cur:7.1f}"
              + "".join(f" {1e3 * secs[m]:10.1f}" for m in qe)
              + "".join(f" {secs[m] / max(cur, 1e-6):10.1f}" for m in qe) + f"  {res.verdict}"
              + ("" if str(res.verdict) == c.verdict else f"  <-- current {c.verdict}"))
    print(f"totals: current {1e3 * tc:.0f} ms, "
          + ", ".join(f"{m} {1e3 * t:.0f} ms ({t / tc:.1f}x)" for m, t in totals.items())
          + f"; slowest procedure call {1e3 * worst:.0f} ms (floor {FLOOR:g} s)")
    print()
    print(f"{'beyond two variables':44s}" + "".join(f" {m + ' ms':>10s}" for m in qe) + "  verdict")
    for name, (st, hyps, expected) in BEYOND_TWO.items():
        res = prove(parse_math(st, source=name), [parse_math(h, source=name) for h in hyps], methods=qe)
        secs = {m: res.methods[m]["seconds"] for m in qe}
        ok = str(res.verdict) == expected and max(secs.values()) <= FLOOR
        status |= 0 if ok else 1
        print(f"{name:44s}" + "".join(f" {1e3 * secs[m]:10.1f}" for m in qe) + f"  {res.verdict}"
              + ("" if ok else f"  <-- expected {expected}, each <= {FLOOR:g} s"))
    return status


if __name__ == "__main__":
    from dsm_symbolic.errors import ProverError

    try:
        sys.exit(main())
    except ProverError as exc:  # a decision procedure is not installed: one line, no traceback
        print(f"bench_prover_qe: {exc}")
        sys.exit(2)
