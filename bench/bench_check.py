"""`dsm check` of every example paper, and of a 48-claim and a 125-claim composite of them,
against `python -c "import sympy"`, all measured here, now.

The papers are ``proofs/paper/paper.tex`` and every ``examples/papers/*/paper.tex``, each checked
through its claims file exactly as a user runs it.  No example paper has the 40 or 120 claims of
the targets (tracker issue 23: a 40-claim paper within 5x the import of SymPy, a 120-claim paper
within a minute on 2 cores), so two composites stand in for them (:mod:`_composite`): the bodies
of super_twisting and hysteresis_first_order one after the other with their claims files merged
(48 claims), and the same five times over, alternating (super_twisting three times,
hysteresis_first_order twice: 125 claims, of which 77 repeat an earlier copy's derivations and
may be served by its caches, so that time is a lower bound for 125 distinct claims).  Before
any timing, every claim of a composite must get the verdict it gets in its own paper.

Every command is a fresh process; each round runs the baseline, then every paper, and the rounds
repeat, so that a burst of load on a shared machine falls on all; the medians are compared.  CPU
times (user + system, children included) are printed beside the wall-clock times: on a loaded
machine they show what the programs themselves cost.

    python bench/bench_check.py [--runs N] [--paper PAPER.tex ...]

``--paper`` measures only the papers given (relative to the repository), no composites.

``examples/papers/servo_relay/paper.tex``: 41 claims in the notation papers print, with certified
roots of a quintic and exact orbits.
"""

import argparse
import json
import statistics
import sys
import tempfile
from pathlib import Path

import _composite
from _timing import once

ROOT = Path(__file__).resolve().parents[1]
STA = ROOT / "examples" / "papers" / "super_twisting" / "paper.tex"
HYST = ROOT / "examples" / "papers" / "hysteresis_first_order" / "paper.tex"
#: the composites: name -> (parts, the floor's kind and bound)
COMPOSITES = {
    "composite of 48 claims (40-claim target)": ([STA, HYST], ("ratio", 5.0)),
    "composite of 125 claims (120-claim target)": ([STA, HYST, STA, HYST, STA], ("seconds", 60.0)),
}
#: floors of single papers (the ratio to the import of SymPy)
FLOORS = {"smc_third_order": ("ratio", 3.0)}


def papers():
    return [ROOT / "proofs" / "paper" / "paper.tex"] + sorted((ROOT / "examples" / "papers").glob("*/paper.tex"))


def _check_cmd(paper, *extra):
    return [sys.executable, "-m", "dsm_symbolic.cli", "check", str(paper), *extra]


def _verdicts(paper):
    """The ``dsm check --json`` document of ``paper`` (one untimed run, which also settles the
    file cache and the bytecode)."""
    out = once(_check_cmd(paper, "--json", "--no-timings"), ok=(0, 1), keep_output=True)[2]
    return json.loads(out[out.index("{"):out.rindex("}") + 1])


def targets(tmp, only=None):
    """``[(name, paper, claims, floor)]``: the papers, then the composites (built in ``tmp``,
    their verdicts checked against their parts')."""
    out, own = [], {}
    for paper in (only or papers()):
        own[Path(paper).resolve()] = doc = _verdicts(paper)
        name = Path(paper).parent.name if Path(paper).name == "paper.tex" else Path(paper).stem
        name = "proofs/paper (the first paper)" if name == "paper" else name
        out.append((name, paper, len(doc["claims"]), FLOORS.get(name)))
    if only:
        return out
    for name, (parts, floor) in COMPOSITES.items():
        if not all(p.is_file() for p in parts):
            continue
        tex, origin = _composite.build(parts, Path(tmp) / f"c{len(parts)}", title=name)
        doc = _verdicts(tex)
        mine = {p.resolve(): own[p.resolve()] for p in parts}
        bad = _composite.same_verdicts(doc, mine, {t: Path(p).resolve() for t, p in origin.items()})
        if bad:
            raise SystemExit(f"{name}: a verdict differs from its own paper's: {bad[0]}")
        out.append((name, tex, len(doc["claims"]), floor))
    return out


def _ok(floor, wall, ratio):
    if floor is None:
        return True
    kind, bound = floor
    return (ratio if kind == "ratio" else wall) <= bound


def main(runs=3, only=None):
    base_cmd = [sys.executable, "-c", "import sympy"]
    with tempfile.TemporaryDirectory() as tmp:
        ts = targets(tmp, only)
        base, times = [], {name: [] for name, *_ in ts}
        for _ in range(runs):
            base.append(once(base_cmd)[:2])
            for name, paper, _, _ in ts:
                times[name].append(once(_check_cmd(paper, "--quiet"))[:2])
        base.append(once(base_cmd)[:2])
    b, bc = statistics.median(t for t, _ in base), statistics.median(u for _, u in base)
    print(f"{'import sympy':<44} {'':>6}  median {b:6.2f} s wall {bc:6.2f} s cpu"
          f"  ({', '.join(f'{t:.2f}' for t, _ in base)})")
    ok = True
    for name, _, n, floor in ts:
        w = statistics.median(t for t, _ in times[name])
        c = statistics.median(u for _, u in times[name])
        good = _ok(floor, w, w / b)
        ok &= good
        bound = "" if floor is None else (f"  floor {'<=' if floor[0] == 'ratio' else 'wall <='} {floor[1]:g}"
                                          f"{'' if floor[0] == 'ratio' else ' s'}: {'met' if good else 'MISSED'}")
        print(f"{name:<44} {n:>3} cl  median {w:6.2f} s wall {c:6.2f} s cpu  ratio {w / b:5.2f} wall"
              f" {c / bc:5.2f} cpu{bound}")
    return ok


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="timed runs of each (default %(default)s)")
    ap.add_argument("--paper", action="append", default=None,
                    help="measure only this paper, relative to the repository (repeatable)")
    a = ap.parse_args()
    sys.exit(0 if main(a.runs, a.paper) else 1)
