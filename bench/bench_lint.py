"""`dsm lint` on the first paper against `python -c "import sympy"`, both measured here, now.

Both are fresh processes; the runs alternate (baseline, lint, baseline, ...) so that a burst of
load on a shared machine falls on both, and the medians are compared.  What is timed is the
command as a user runs it, ``dsm lint proofs/paper/paper.tex`` (table printed to a pipe; it
exits 1 since the paper has a refuted step), with the virtual environment already built.

    python bench/bench_lint.py [--runs N]
"""

import argparse
import statistics
import sys
from pathlib import Path

from _timing import once

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "proofs" / "paper" / "paper.tex"
#: a few seconds at most on this machine, where importing SymPy takes about half a second
FLOOR = 6.0


def _once(cmd, ok=(0,)):
    return once(cmd, ok)[0]


def main(runs=5):
    py = sys.executable
    base_cmd = [py, "-c", "import sympy"]
    lint_cmd = [py, "-c", "from dsm_symbolic.cli import entry; entry()", "lint", str(PAPER)]
    _once(lint_cmd, ok=(0, 1))  # settles the bytecode and file caches; not counted
    base, lint = [], []
    for _ in range(runs):
        base.append(_once(base_cmd))
        lint.append(_once(lint_cmd, ok=(0, 1)))
    base.append(_once(base_cmd))
    b, t = statistics.median(base), statistics.median(lint)
    ratio = t / b
    print(f"import sympy   median {b:.3f} s  ({', '.join(f'{x:.2f}' for x in base)})")
    print(f"dsm lint       median {t:.3f} s  ({', '.join(f'{x:.2f}' for x in lint)})")
    print(f"ratio lint / import sympy = {ratio:.2f}  (floor: <= {FLOOR:g})")
    return ratio


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="timed runs of each (default %(default)s)")
    r = main(ap.parse_args().runs)
    sys.exit(0 if r <= FLOOR else 1)
