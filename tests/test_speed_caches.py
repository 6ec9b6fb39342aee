"""The shortcuts that make a check faster keep what it decides: a root in radicals is dropped as
no frequency only when a ball proves it non-real (the hysteresis loop's table cells then get
their exact HB values), and a side the second reader parsed once is not parsed again."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from dsm_symbolic.decision.exact.intervals import certainly_nonreal
from dsm_symbolic.reading.latex import second_reader as R

ROOT = Path(__file__).resolve().parents[1]
X = sp.Symbol("x")


def _cardano(k):
    """The roots of ``x^3 + x - k`` in radicals (one real root, a complex pair: each has I)."""
    return sorted(sp.roots(sp.Poly(X**3 + X - k, X)), key=sp.default_sort_key)


def test_a_complex_pair_in_radicals_is_proved_non_real_and_the_real_root_is_not():
    for k in (sp.Integer(3), 20000000 / sp.pi):
        roots = _cardano(k)
        assert sum(r.has(sp.I) for r in roots) >= 2
        told = {r: certainly_nonreal(r) for r in roots}
        real = [r for r in roots if abs(complex(sp.N(r, 40)).imag) < 1e-30]
        assert len(real) == 1 and told[real[0]] is False
        assert sum(told.values()) == 2


def test_real_roots_written_with_i_are_never_called_non_real():
    # casus irreducibilis: three real roots, each written with I in Cardano's form
    roots = list(sp.roots(sp.Poly(X**3 - 3 * X + 1, X)))
    assert len(roots) == 3 and all(r.has(sp.I) for r in roots)
    assert not any(certainly_nonreal(r) for r in roots)


@pytest.mark.parametrize("e, expected", [
    (sp.I, True), (sp.sqrt(-2), True), (-sp.I / 10**50, True), (1 + sp.I - sp.I, False),
    (sp.exp(sp.I), False),  # no ball for exp here: not shown, so False
    ((-8) ** sp.Rational(1, 3), True),  # the principal cube root, as SymPy's Pow
])
def test_certainly_nonreal_says_true_only_when_shown(e, expected):
    assert certainly_nonreal(e) is expected


def test_a_side_is_parsed_once_per_parser(monkeypatch):
    parser, tr = R._parser()
    seen = []

    class Spy:
        def parse(self, text):
            seen.append(text)
            return parser.parse(text)

    monkeypatch.setattr(R, "_PARSER", [(Spy(), tr)])
    a, b = sp.symbols("a b")
    text, names, calls = R.normalise("a + b", R.spelling_table([("a", a), ("b", b)]), {})
    first = R.read(text, names, calls)
    again = R.read(text, names, calls)
    assert first == again == [a + b]
    assert seen == [text]
    with pytest.raises(R.Unavailable) as one:
        R.read("Q_{a} + + )", names, calls)
    with pytest.raises(R.Unavailable) as two:
        R.read("Q_{a} + + )", names, calls)
    assert str(one.value) == str(two.value) and seen.count("Q_{a} + + )") == 1


def test_the_hysteresis_table_cells_are_exact_and_keep_their_verdicts():
    paper = ROOT / "examples" / "papers" / "hysteresis_first_order" / "paper.tex"
    out = subprocess.run([sys.executable, "-m", "dsm_symbolic.cli", "check", str(paper), "--json",
                          "--no-timings", "--label", "table:tau=0.01:omega-hb", "--label",
                          "table:tau=0.01:sigma-hb"], cwd=ROOT, capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    claims = {c["id"]: c for c in json.loads(out.stdout)["claims"]}
    for cid in ("table:tau=0.01:omega-hb", "table:tau=0.01:sigma-hb"):
        assert claims[cid]["verdict"] == "VERIFIED"
        assert claims[cid]["method"] == "exact HB value enclosed by arb vs printed digits"
