"""`make proofs` against `python -c "import sympy"`, both measured here, now.

The issue's floor: the proofs take at most 6 times as long as importing SymPy on the same
machine.  Both are fresh processes; the runs alternate (baseline, proofs, baseline, ...) so that
a burst of load on a shared machine falls on both, and the medians are compared.  What is timed
is the main job exactly as a user runs it, ``make proofs`` (table printed, results/proofs.json
written), with the virtual environment already built.

    python bench/bench_proofs.py [--runs N]
"""

import argparse
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FLOOR = 6.0


def _once(cmd):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=ROOT, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    dt = time.perf_counter() - t0
    if p.returncode != 0:  # a failing run is not a fast run
        raise SystemExit(f"{' '.join(cmd)} failed with exit code {p.returncode}: {p.stderr.decode()[-300:]}")
    return dt


def main(runs=7):
    py = sys.executable
    base_cmd = [py, "-c", "import sympy"]
    make = shutil.which("make")
    proofs_cmd = ([make, "--no-print-directory", "-s", "proofs"] if make else
                  [py, "-m", "dsm_symbolic.cli", "proofs"])
    _once(proofs_cmd)  # settles the venv stamp and the file cache; not counted
    base, proofs = [], []
    for _ in range(runs):
        base.append(_once(base_cmd))
        proofs.append(_once(proofs_cmd))
    base.append(_once(base_cmd))
    b, p = statistics.median(base), statistics.median(proofs)
    ratio = p / b
    print(f"import sympy   median {b:.3f} s  ({', '.join(f'{t:.2f}' for t in base)})")
    print(f"{'make proofs' if make else 'dsm proofs':<14} median {p:.3f} s  "
          f"({', '.join(f'{t:.2f}' for t in proofs)})")
    print(f"ratio proofs / import sympy = {ratio:.2f}  (floor: <= {FLOOR:g})")
    return ratio


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7, help="timed runs of each (default %(default)s)")
    r = main(ap.parse_args().runs)
    sys.exit(0 if r <= FLOOR else 1)
