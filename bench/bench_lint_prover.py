"""`dsm lint` of the first paper in this process: the CPU of the whole lint and of its prover
calls, without the interpreter's start and the imports.

CPU is user + system of this process and of its finished children (the solvers' forked
queries, QEPCAD B's runs), from ``os.times``; on a machine shared with other work it is a
steadier measure than wall time.  To compare two builds, run this in each checkout in turn
(alternating, several times) and compare the medians.

    python bench/bench_lint_prover.py [--runs N] [--paper PATH]
"""

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "proofs" / "paper" / "paper.tex"


def _cpu():
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def measure(paper):
    """``(lint CPU, lint wall, prover calls, prover CPU, prover wall)`` of one lint of ``paper``."""
    sys.path.insert(0, str(ROOT))
    from dsm_symbolic.decision.prover import core
    from dsm_symbolic.verdicts.lint import lint_file

    acc = [0, 0.0, 0.0]
    real = core.prove

    def prove(*args, **kw):
        c, w = _cpu(), time.perf_counter()
        try:
            return real(*args, **kw)
        finally:
            acc[0] += 1
            acc[1] += _cpu() - c
            acc[2] += time.perf_counter() - w

    core.prove = prove
    try:
        c, w = _cpu(), time.perf_counter()
        lint_file(paper)
        return _cpu() - c, time.perf_counter() - w, acc[0], acc[1], acc[2]
    finally:
        core.prove = real


def main(runs, paper):
    import subprocess

    rows = []
    for _ in range(runs):  # each run a fresh process: no derivation is shared between runs
        out = subprocess.run([sys.executable, __file__, "--one", "--paper", str(paper)], cwd=ROOT,
                             check=True, capture_output=True, text=True).stdout.split()
        rows.append(tuple(float(x) for x in out))
    for name, k in (("lint CPU", 0), ("lint wall", 1), ("prover CPU", 3), ("prover wall", 4)):
        vals = [r[k] for r in rows]
        print(f"{name:<12} median {statistics.median(vals):.2f} s  ({', '.join(f'{v:.2f}' for v in vals)})")
    print(f"prover calls {int(rows[0][2])}; load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="runs, each in a fresh process (default %(default)s)")
    ap.add_argument("--paper", default=str(PAPER), help="the paper to lint (default: the first paper)")
    ap.add_argument("--one", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.one:
        print(*(f"{v:.4f}" if isinstance(v, float) else v for v in measure(a.paper)))
    else:
        main(a.runs, a.paper)
