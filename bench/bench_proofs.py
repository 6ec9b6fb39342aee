"""`make proofs` against `python -c "import sympy"`, both measured here, now.

The floor: the proofs take at most 4 times as long as importing SymPy on the same machine (it
was 6 before the first paper's claims moved into its claims file, 3.3 to 3.8 since the
decisions' exact algebra moved into the rational-function field).  Both are fresh processes;
the runs alternate (baseline, proofs, baseline, ...) so that
a burst of load on a shared machine falls on both, and the medians are compared.  What is timed
is the main job exactly as a user runs it, ``make proofs`` (table printed, results/proofs.json
written), with the virtual environment already built.

    python bench/bench_proofs.py [--runs N]
"""

import argparse
import shutil
import statistics
import sys

from _timing import once

FLOOR = 4.0


def _once(cmd):
    dt, cpu, _ = once(cmd)
    return dt, cpu


def main(runs=7):
    py = sys.executable
    base_cmd = [py, "-c", "import sympy"]
    make = shutil.which("make")
    proofs_cmd = ([make, "--no-print-directory", "-s", "proofs"] if make else
                  [py, "-m", "dsm_symbolic.cli", "check", "proofs/paper/paper.tex"])
    _once(proofs_cmd)  # settles the venv stamp and the file cache; not counted
    base, proofs = [], []
    for _ in range(runs):
        base.append(_once(base_cmd))
        proofs.append(_once(proofs_cmd))
    base.append(_once(base_cmd))
    b, p = statistics.median(t for t, _ in base), statistics.median(t for t, _ in proofs)
    cpu_b, cpu_p = statistics.median(c for _, c in base), statistics.median(c for _, c in proofs)
    ratio = p / b
    print(f"import sympy   median {b:.3f} s  ({', '.join(f'{t:.2f}' for t, _ in base)})")
    print(f"{'make proofs' if make else 'dsm check':<14} median {p:.3f} s  "
          f"({', '.join(f'{t:.2f}' for t, _ in proofs)})")
    print(f"CPU (user + system, all processes): import sympy {cpu_b:.2f} s, proofs {cpu_p:.2f} s "
          f"(ratio {cpu_p / cpu_b:.2f}; the proofs run on two processes)")
    print(f"ratio proofs / import sympy = {ratio:.2f}  (floor: <= {FLOOR:g})")
    return ratio


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7, help="timed runs of each (default %(default)s)")
    r = main(ap.parse_args().runs)
    sys.exit(0 if r <= FLOOR else 1)
