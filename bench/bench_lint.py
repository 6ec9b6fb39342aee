"""`dsm lint` on every example paper: the share of decided steps, false REFUTED, and the time
of the first paper's run against `python -c "import sympy"`.

Shares.  For each example paper (``proofs/paper/paper.tex`` and ``examples/papers/*/paper.tex``,
found by glob) the steps lint reads are split by their role (:mod:`dsm_symbolic.verdicts.lint.roles`):
definitions and stated assumptions, which the paper states by fiat, and the other steps, which
it claims.  The share is the part of the claimed steps that lint decides (VERIFIED or
REFUTED).  A REFUTED step is false unless ``bench/lint_errata.toml`` lists it: the example
papers are ours, written with deliberate errors, and that file says which printed steps are
wrong.  Floors: at least 50 % decided on every paper, no false REFUTED.

Timing.  Both are fresh processes; the runs alternate (baseline, lint, baseline, ...) so that a
burst of load on a shared machine falls on both, and the medians are compared.  What is timed is
the command as a user runs it, ``dsm lint proofs/paper/paper.tex`` (table printed to a pipe; it
exits 1 since the paper has a refuted step), with the virtual environment already built.

    python bench/bench_lint.py [--runs N] [--no-timing]
"""

import argparse
import statistics
import sys
import tomllib
from pathlib import Path

from _timing import once

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "proofs" / "paper" / "paper.tex"
ERRATA = Path(__file__).with_name("lint_errata.toml")
#: a few seconds at most on this machine, where importing SymPy takes about half a second
FLOOR = 6.0
#: the least share of claimed steps decided on each paper
SHARE_FLOOR = 0.5


def papers():
    """The example papers: the first paper, then every ``examples/papers/*/paper.tex``."""
    return [PAPER] + sorted((ROOT / "examples" / "papers").glob("*/paper.tex"))


def _wrong(rel):
    table = tomllib.loads(ERRATA.read_text())
    return [w for w in table.get("wrong", []) if w["paper"] == rel]


def _known_wrong(step, wrong):
    return any(w.get("line", step.line) == step.line and w["step"] in step.latex for w in wrong)


def shares():
    """One row per paper: (name, steps, by fiat, claimed, decided, refuted, false refuted)."""
    sys.path.insert(0, str(ROOT))
    from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, lint_file

    rows = []
    for p in papers():
        rel = p.relative_to(ROOT).as_posix()
        rep = lint_file(p)
        claimed = [s for s in rep.steps if not s.role]
        decided = [s for s in claimed if s.verdict != NOT_CHECKABLE]
        refuted = [s for s in rep.steps if s.verdict == REFUTED]
        wrong = _wrong(rel)
        false = [s for s in refuted if not _known_wrong(s, wrong)]
        rows.append((rel, len(rep.steps), len(rep.steps) - len(claimed), len(claimed), len(decided),
                     refuted, false))
    return rows


def print_shares(rows):
    ok = True
    print(f"{'paper':<48} {'steps':>5} {'defs':>5} {'claims':>6} {'decided':>7} {'share':>6} "
          f"{'REFUTED':>7} {'false':>5}")
    for rel, n, fiat, claimed, decided, refuted, false in rows:
        share = decided / claimed if claimed else 1.0
        ok &= share >= SHARE_FLOOR and not false
        print(f"{rel:<48} {n:>5} {fiat:>5} {claimed:>6} {decided:>7} {share:>6.0%} "
              f"{len(refuted):>7} {len(false):>5}")
        for s in false:
            print(f"    false REFUTED: line {s.line}: {s.latex}  ({s.reason})")
    print(f"(defs: definitions and stated assumptions; share: decided / claims, floor "
          f"{SHARE_FLOOR:.0%} each; false: REFUTED steps not in {ERRATA.name}, floor 0)")
    return ok


def _once(cmd, ok=(0,)):
    return once(cmd, ok)[:2]


def timing(runs=5):
    py = sys.executable
    base_cmd = [py, "-c", "import sympy"]
    lint_cmd = [py, "-c", "from dsm_symbolic.cli import entry; entry()", "lint", str(PAPER)]
    _once(lint_cmd, ok=(0, 1))  # settles the bytecode and file caches; not counted
    base, lint = [], []
    for _ in range(runs):
        base.append(_once(base_cmd))
        lint.append(_once(lint_cmd, ok=(0, 1)))
    base.append(_once(base_cmd))
    b, t = statistics.median(w for w, _ in base), statistics.median(w for w, _ in lint)
    cpu_b, cpu_t = statistics.median(c for _, c in base), statistics.median(c for _, c in lint)
    ratio = t / b
    print(f"import sympy   median {b:.3f} s  ({', '.join(f'{w:.2f}' for w, _ in base)})")
    print(f"dsm lint       median {t:.3f} s  ({', '.join(f'{w:.2f}' for w, _ in lint)})")
    print(f"CPU (user + system, all processes): import sympy {cpu_b:.2f} s, lint {cpu_t:.2f} s "
          f"(ratio {cpu_t / cpu_b:.2f}; the steadier measure on a shared machine)")
    print(f"ratio lint / import sympy = {ratio:.2f}  (floor: <= {FLOOR:g})")
    return ratio


def main(runs=5, time_it=True):
    ok = print_shares(shares())
    if time_it:
        ok &= timing(runs) <= FLOOR
    return ok


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="timed runs of each (default %(default)s)")
    ap.add_argument("--no-timing", action="store_true", help="print the shares only")
    a = ap.parse_args()
    sys.exit(0 if main(a.runs, not a.no_timing) else 1)
