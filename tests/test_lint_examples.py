"""dsm lint on every example paper: no REFUTED step that bench/lint_errata.toml does not list
as wrong (the example papers are ours, written with deliberate errors; that file says which
printed steps are wrong), and every step has a role."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[1] / "bench"


def _bench():
    sys.path.insert(0, str(BENCH))
    spec = importlib.util.spec_from_file_location("bench_lint", BENCH / "bench_lint.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_no_example_paper_has_a_false_refuted_step():
    rows = _bench().shares()
    assert len(rows) >= 4
    for rel, n, fiat, claimed, decided, refuted, false in rows:
        assert not false, (rel, [(s.line, s.latex, s.reason) for s in false])
        assert fiat + claimed == n and decided <= claimed


def test_the_known_wrong_steps_that_lint_refutes_are_listed():
    rows = {r[0]: r for r in _bench().shares()}
    refuted = {rel: [s.latex for s in r[5]] for rel, r in rows.items()}
    assert any("0.98 f = 39.6" in t for t in refuted["proofs/paper/paper.tex"])
    assert any("9}{8\\tau}" in t for t in refuted["examples/papers/smc_third_order/paper.tex"])
