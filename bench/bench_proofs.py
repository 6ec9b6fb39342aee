"""`make proofs` against `python -c "import sympy"`, both measured here, now.

The floor: the proofs take at most 4 times as long as importing SymPy on the same machine (it
was 6 before the first paper's claims moved into its claims file).  Both are fresh processes; the runs alternate (baseline, proofs, baseline, ...) so that
a burst of load on a shared machine falls on both, and the medians are compared.  What is timed
is the main job exactly as a user runs it, ``make proofs`` (table printed, results/proofs.json
written), with the virtual environment already built.

    python bench/bench_proofs.py [--runs N]
"""

import argparse
import resource
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FLOOR = 4.0


_CPU = []  # (command kind, CPU seconds of the run's processes): user + system of the children


def _children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _once(cmd):
    c0 = _children_cpu()
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=ROOT, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    dt = time.perf_counter() - t0
    _CPU.append((cmd[-1], _children_cpu() - c0))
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
    cpu_b = statistics.median(c for k, c in _CPU[1:] if k == base_cmd[-1])
    cpu_p = statistics.median(c for k, c in _CPU[1:] if k != base_cmd[-1])
    print(f"CPU (user + system, all processes): import sympy {cpu_b:.2f} s, proofs {cpu_p:.2f} s "
          f"(ratio {cpu_p / cpu_b:.2f}; the proofs run on two processes)")
    print(f"ratio proofs / import sympy = {ratio:.2f}  (floor: <= {FLOOR:g})")
    return ratio


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7, help="timed runs of each (default %(default)s)")
    r = main(ap.parse_args().runs)
    sys.exit(0 if r <= FLOOR else 1)
