"""`make test` against `python -c "import sympy"`, both measured here, now.

The target: the suite takes at most 2 minutes on a quiet 2-core machine, where importing SymPy
takes about 0.40 s, so the ceiling is 300 times the import.  The baseline runs before and after
each suite run (a burst of load on a shared machine falls on both) and its median is compared
with the median suite run.  The suite's CPU seconds (every worker, user + sys) are printed too:
on a machine shared with other processes the wall time is inflated, the CPU time much less, and
CPU seconds / cores is the least wall time the suite could take on a quiet machine.  So a
second ratio is printed beside the wall-time one: the suite's CPU seconds per core against the
import's CPU seconds (both measured from ``getrusage`` of the finished process trees, so a
process that only competes for the cores inflates neither much).  The exit status is the
wall-time ratio's, as the issue asks; the CPU ratio says what a quiet machine would show.

    python bench/bench_tests.py [--runs N]
"""

import argparse
import os
import shutil
import statistics
import sys

from _timing import once

CEILING = 300.0  # 2 min / 0.40 s


def _once(cmd):
    dt, cpu, out = once(cmd, keep_output=True)
    return dt, cpu, out.strip().splitlines()[-1:]


def main(runs=1):
    py = sys.executable
    base_cmd = [py, "-c", "import sympy"]
    make = shutil.which("make")
    test_cmd = [make, "--no-print-directory", "-s", "test"] if make else [py, "-m", "pytest", "-n", "auto"]
    _once(base_cmd)  # the file cache; not counted
    first = _once(base_cmd)
    base, base_cpu, tests, cpus = [first[0]], [first[1]], [], []
    for _ in range(runs):
        dt, cpu, last = _once(test_cmd)
        tests.append(dt)
        cpus.append(cpu)
        for _ in range(2):
            bdt, bcpu, _ = _once(base_cmd)
            base.append(bdt)
            base_cpu.append(bcpu)
        print(f"  suite run: {dt:.1f} s wall, {cpu:.1f} CPU s; {' '.join(last)}")
    b, t, c = statistics.median(base), statistics.median(tests), statistics.median(cpus)
    bc = statistics.median(base_cpu)
    ratio = t / b
    cores = os.cpu_count() or 1
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"import sympy   median {b:.3f} s  ({', '.join(f'{x:.2f}' for x in base)}); "
          f"CPU median {bc:.3f} s")
    print(f"{'make test' if make else 'pytest':<14} median {t:.1f} s  ({', '.join(f'{x:.1f}' for x in tests)})")
    print(f"suite CPU      median {c:.1f} s on {cores} cores: at least {c / cores:.1f} s wall on a quiet machine")
    print(f"load average   {load:.2f} (1 min) after the runs")
    print(f"ratio make test / import sympy = {ratio:.0f}  (ceiling: <= {CEILING:g}, 2 min at 0.40 s)")
    print(f"ratio suite CPU per core / import sympy CPU = {c / cores / max(bc, 1e-3):.0f}  "
          f"(the wall ratio a quiet machine with {cores} cores would at best show)")
    return ratio


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=1, help="timed suite runs (default %(default)s)")
    r = main(ap.parse_args().runs)
    sys.exit(0 if r <= CEILING else 1)
