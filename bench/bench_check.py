"""`dsm check` of a 22-claim paper against `python -c "import sympy"`, both measured here, now.

The paper is ``examples/papers/smc_third_order`` (22 claims of every kind: transfer and
describing functions, HB equation, frequency and amplitude, chains, a limit, a statement,
printed values and eight table cells against exact HB values and exact orbits), checked through
its claims file exactly as a user runs it.  The floor: at most 3 times the import of SymPy.  Both
are fresh processes; the runs alternate so that a burst of load on a shared machine falls on
both, and the medians are compared.  CPU times (user + system, children included) are printed
beside the wall-clock times: on a loaded machine they show what the programs themselves cost.

    python bench/bench_check.py [--runs N] [--paper PAPER.tex]

``--paper`` measures another paper the same way (``examples/papers/super_twisting/paper.tex``:
29 claims, four of them shooting orbits of super-twisting; ``examples/papers/servo_relay/paper.tex``:
41 claims in the notation papers print, with certified roots of a quintic and exact orbits).
"""

import argparse
import statistics
import sys
from pathlib import Path

from _timing import once

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "examples" / "papers" / "smc_third_order" / "paper.tex"
FLOOR = 3.0


def _once(cmd):
    dt, cpu, _ = once(cmd)
    return dt, cpu


def main(runs=7, paper=PAPER):
    py = sys.executable
    base_cmd = [py, "-c", "import sympy"]
    check_cmd = [py, "-m", "dsm_symbolic.cli", "check", str(paper), "--quiet"]
    _once(check_cmd)  # settles the file cache and the bytecode; not counted
    base, check = [], []
    for _ in range(runs):
        base.append(_once(base_cmd))
        check.append(_once(check_cmd))
    base.append(_once(base_cmd))
    b, c = statistics.median(t for t, _ in base), statistics.median(t for t, _ in check)
    bc, cc = statistics.median(u for _, u in base), statistics.median(u for _, u in check)
    ratio = c / b
    print(f"import sympy   median {b:.3f} s wall, {bc:.3f} s cpu  ({', '.join(f'{t:.2f}' for t, _ in base)})")
    print(f"dsm check      median {c:.3f} s wall, {cc:.3f} s cpu  ({', '.join(f'{t:.2f}' for t, _ in check)})")
    print(f"ratio check / import sympy = {ratio:.2f} wall, {cc / bc:.2f} cpu  (floor: <= {FLOOR:g}, wall)")
    return ratio


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7, help="timed runs of each (default %(default)s)")
    ap.add_argument("--paper", default=str(PAPER), help="the paper to check, relative to the repository (default %(default)s)")
    a = ap.parse_args()
    r = main(a.runs, a.paper)  # relative to the repository (the runs start there)
    sys.exit(0 if r <= FLOOR else 1)
