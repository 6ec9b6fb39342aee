"""`make proofs` against `python -c "import sympy"`, both measured here, now.

The issue's floor: the proofs take at most 6 times as long as importing SymPy on the same
machine. Both are run as fresh processes, several times, and the medians compared.
"""

import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _time(cmd, n):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        p = subprocess.run(cmd, cwd=ROOT, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        ts.append(time.perf_counter() - t0)
        if p.returncode != 0:  # a failing run is not a fast run
            raise SystemExit(f"{' '.join(cmd)} failed with exit code {p.returncode}: "
                             f"{p.stderr.decode()[-300:]}")
    return statistics.median(ts), ts


def main(n=5):
    py = sys.executable
    base, base_all = _time([py, "-c", "import sympy"], n)
    proofs, proofs_all = _time([py, "-m", "dsm_symbolic.cli", "proofs", "--quiet",
                                "--out", "build/bench-proofs.json"], max(3, n // 2))
    ratio = proofs / base
    print(f"import sympy   median {base:.3f} s  ({', '.join(f'{t:.2f}' for t in base_all)})")
    print(f"dsm proofs     median {proofs:.3f} s  ({', '.join(f'{t:.2f}' for t in proofs_all)})")
    print(f"ratio proofs / import sympy = {ratio:.2f}  (floor: <= 6)")
    return ratio


if __name__ == "__main__":
    r = main()
    sys.exit(0 if r <= 6 else 1)
