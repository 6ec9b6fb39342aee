"""Kind ``hb_error``: "the harmonic balance errs by less than 5 % in the amplitude of the exact
orbit", over the rows of a table, the bound read from the paper.

The loop: a relay with hysteresis ``b`` on the integrator ``1/s`` through the first-order actuator
``1/(tau s + 1)``; its HB values (the positive root of ``tau^2 w^3 + w = 4K/(pi b)``) and its
exact orbit are those the table kind computes, so the table's own cells are decided beside the
sentence (they are its oracle: the relative error of the printed cells is close to the computed
one)."""

import random
from fractions import Fraction

import pytest

from _claimsfile import compile_paper, run_paper
from dsm_symbolic.reading.claimsfile.hberror import relative_error
from dsm_symbolic.reading.claimsfile.schema import ClaimsFileError

TABLE = r"""\documentclass{article}
\begin{document}
\section{Example}
Table~\ref{tab:values} lists harmonic balance and exact orbit for $K = 1$ and $b = 0.001$.
\begin{table}
\centering
\begin{tabular}{lcccc}
$\tau$ & $\omega_p$ HB & $\hat\sigma$ HB & $\omega$ orbit & $\hat\sigma$ orbit \\
0.01 & 219.3 & 0.002410 & 220.7 & 0.002345 \\
0.05 & 78.19 & 0.004035 & 78.61 & 0.003891 \\
\end{tabular}
\label{tab:values}
\end{table}
"""

HEAD = r"""
[symbols]
tau = { assume = "positive", example = "0.01" }
K = { assume = "positive", example = "1" }
b = { assume = "positive", example = "0.001" }

[models.hyst]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{\tau s+1}', manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay_hysteresis", hysteresis = "b" }

[models.bare]
smc = { plant = '\frac{1}{s}', manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay_hysteresis", hysteresis = "b" }

[[claims]]
id = "table"
kind = "table"
table = "tab:values"
model = "hyst"
rows = [
  { row = 2, name = "tau=0.01", values = { tau = "0.01" } },
  { row = 3, name = "tau=0.05", values = { tau = "0.05" } },
]
columns = [
  { column = 2, name = "omega-hb", quantity = "hb_frequency" },
  { column = 3, name = "sigma-hb", quantity = "hb_amplitude" },
  { column = 4, name = "omega-orbit", quantity = "orbit_frequency" },
  { column = 5, name = "sigma-orbit", quantity = "orbit_amplitude" },
]
"""


def _claim(cid, sentence, quantity, number=1, extra=""):
    return (f'\n[[claims]]\nid = "{cid}"\nkind = "hb_error"\nat = {{ sentence = "{sentence}", '
            f'number = {number} }}\nmodel = "hyst"\ntable = "tab:values"\nquantity = "{quantity}"\n{extra}')


def _paper(*sentences):
    return TABLE + "\n" + "\n\n".join(sentences) + "\n\\end{document}\n"


SENTENCE = ("The harmonic balance errs by less than 1\\% in the frequency and by less than 5\\% in the "
            "amplitude of the exact orbit.")
BOTH = (_claim("ef", "The harmonic balance errs by less than", "frequency", 1)
        + _claim("ea", "The harmonic balance errs by less than", "amplitude", 2))


def _verdicts(res):
    return {i: str(r.verdict) for i, r in res.items()}


def _error(outcome, row):
    """The relative error's interval at ``row`` as the outcome's certificate gives it."""
    p = next(p for p in outcome.certificate["points"] if p["row"] == row)
    return [float(x) for x in p["relative_error"]]


def test_a_true_bound_is_verified_and_agrees_with_the_printed_cells(tmp_path):
    res = run_paper(tmp_path, _paper(SENTENCE), HEAD, BOTH)
    assert _verdicts(res) == {i: "VERIFIED" for i in res}
    ef, ea = res["ef"].outcome, res["ea"].outcome
    assert ef.certificate["bound"] == "1/100" and ea.certificate["bound"] == "1/20"
    # the errors the printed cells give (4 significant digits) are near the computed ones
    for row, cells in (("tau=0.01", (219.3, 220.7, 0.002410, 0.002345)),
                       ("tau=0.05", (78.19, 78.61, 0.004035, 0.003891))):
        lo, hi = _error(ef, row)
        assert abs(abs(cells[0] - cells[1]) / cells[1] - lo) < 5e-4 and lo <= hi < 0.01
        lo, hi = _error(ea, row)
        assert abs(abs(cells[2] - cells[3]) / cells[3] - lo) < 5e-3 and lo <= hi < 0.05
    assert "tau=0.05" in ea.why and "3.71" in ea.why  # the largest error, named


def test_a_false_edit_of_the_printed_bound_is_refuted_naming_the_point(tmp_path):
    false = SENTENCE.replace("less than 5\\%", "less than 0.5\\%")
    res = run_paper(tmp_path, _paper(false), HEAD, BOTH)
    assert str(res["ef"].verdict) == "VERIFIED"
    ea = res["ea"]
    assert str(ea.verdict) == "REFUTED"
    assert "row tau=0.05 (tau = 0.05)" in ea.outcome.why and "HB amplitude 0.0040353" in ea.outcome.why
    assert "exact orbit 0.00389095" in ea.outcome.why and "not less than 0.5\\%" in ea.outcome.why
    assert "2 of 2 rows fail" in ea.outcome.why
    assert ea.outcome.paper == Fraction(1, 200) and ea.outcome.derived > 0.037


@pytest.mark.parametrize("bound, verdict", [("5", "VERIFIED"), ("0.5", "REFUTED")])
def test_equivalent_rewrites_of_the_bound_keep_the_verdict(tmp_path, bound, verdict):
    value = Fraction(bound) / 100
    forms = [f"{bound}\\%", f"{bound} \\%", f"{bound}\\,\\%", f"{bound}~\\%", f"\\SI{{{bound}}}{{\\percent}}",
             f"\\num{{{bound}}}\\%", f"{bound} percent", f"{float(value):g}"]
    sentences = [f"In form {k} the amplitude errs by less than {f} of the orbit's" for k, f in enumerate(forms)]
    claims = "".join(_claim(f"f{k}", f"In form {k} the amplitude errs by less than", "amplitude")
                     for k in range(len(forms)))
    res = run_paper(tmp_path, _paper(*sentences), HEAD, claims)
    assert _verdicts(res) == {**{i: "VERIFIED" for i in res if i.startswith("table")},
                              **{f"f{k}": verdict for k in range(len(forms))}}
    for k in range(len(forms)):
        assert res[f"f{k}"].outcome.certificate["bound"] == str(value), forms[k]


def test_a_bare_percent_sign_is_read_both_ways(tmp_path):
    # ``5 %``: LaTeX takes the % for a comment, so the typeset bound is 5; the author meant 5 %
    paper = _paper("Here the amplitude errs by less than 5 % as typed",
                   "There the amplitude errs by less than 0.5 % as typed")
    claims = (_claim("five", "Here the amplitude errs by less than", "amplitude")
              + _claim("half", "There the amplitude errs by less than", "amplitude"))
    res = run_paper(tmp_path, paper, HEAD, claims)
    five, half = res["five"], res["half"]
    assert str(five.verdict) == "VERIFIED" and five.outcome.certificate["bound"] == "1/20"
    assert "the same under the reading 5 (as typeset" in five.outcome.why
    # 0.5 % fails (3.7 %), 0.5 holds: the readings disagree
    assert str(half.verdict) == "UNDECIDED"
    assert half.outcome.extra["readings"] == {"0.5 %": "REFUTED",
                                              "0.5 (as typeset: the bare % starts a LaTeX comment)": "VERIFIED"}


def test_a_bound_at_the_error_is_undecided_naming_the_row(tmp_path):
    res = run_paper(tmp_path, _paper(SENTENCE), HEAD, BOTH)
    lo, hi = _error(res["ea"].outcome, "tau=0.05")
    mid = (lo + hi) / 2
    assert lo < mid < hi and hi - lo < 1e-6
    at = SENTENCE.replace("less than 5\\%", f"less than {100 * mid:.14g}\\%")
    res = run_paper(tmp_path, _paper(at), HEAD, BOTH)
    ea = res["ea"].outcome
    assert str(res["ea"].verdict) == "UNDECIDED"
    assert "row tau=0.05" in ea.why and "straddles the bound" in ea.why and "tau=0.01" not in ea.why
    # just above the interval: VERIFIED; just below: REFUTED (strict, and at most alike)
    for bound, verdict in ((hi * (1 + 1e-7), "VERIFIED"), (lo * (1 - 1e-7), "REFUTED")):
        at = SENTENCE.replace("less than 5\\%", f"less than {bound:.14g}")
        for extra in ("", 'relation = "at_most"\n'):
            claims = (_claim("ea", "The harmonic balance errs by less than", "amplitude", 2, extra))
            assert str(run_paper(tmp_path, _paper(at), HEAD, claims)["ea"].verdict) == verdict, (bound, extra)


def test_a_subset_of_rows_by_name(tmp_path):
    # tau = 0.01 alone: its amplitude errs by 2.77 %, under 3 %; tau = 0.05 by 3.71 %
    paper = _paper("With the fast actuator the amplitude errs by less than 3\\% of the orbit's.")
    at = "With the fast actuator the amplitude errs by less than"
    res = run_paper(tmp_path, paper, HEAD, _claim("fast", at, "amplitude", extra='rows = ["tau=0.01"]\n')
                    + _claim("all", at, "amplitude"))
    assert str(res["fast"].verdict) == "VERIFIED" and str(res["all"].verdict) == "REFUTED"
    assert [p["row"] for p in res["fast"].outcome.certificate["points"]] == ["tau=0.01"]


BAD = {
    "unknown quantity": (_claim("x", "errs by less than", "phase"), r"claim x\.quantity: phase is not one of"),
    "a point that is no row": (_claim("x", "errs by less than", "amplitude", extra='rows = ["tau=0.1"]\n'),
                               r"claim x\.rows\[0\]: tau=0\.1 is not a row of table tab:values"),
    "no printed bound": (_claim("x", "errs by less than", "amplitude", 3),
                         r"claim x\.at\.number: 2 printed number\(s\) after the sentence errs by less than"),
    "a sentence not in the paper": (_claim("x", "errs by more than", "amplitude"),
                                    r"sentence errs by more than is not in the paper"),
    "no number location": (_claim("x", "errs by less than", "amplitude").replace(
        'number = 1 }', 'latex = "0.05" }'), r"claim x\.at: the bound is read from the paper"),
    "unknown model": (_claim("x", "errs by less than", "amplitude").replace('"hyst"', '"hyst2"'),
                      r"claim x\.model: no model named hyst2"),
    "a row of another model": (_claim("x", "errs by less than", "amplitude").replace('"hyst"', '"bare"'),
                               r"claim x\.rows\[0\]: row tau=0\.01 of table tab:values is of model hyst, not bare"),
    "no table claim": (_claim("x", "errs by less than", "amplitude").replace('"tab:values"', '"tab:other"'),
                       r"claim x\.table: no table claim of the file checks table tab:other"),
    "unknown relation": (_claim("x", "errs by less than", "amplitude", extra='relation = "below"\n'),
                         r"claim x\.relation: below is not one of less, at_most"),
    "bad output": (_claim("x", "errs by less than", "amplitude", extra='output = "y"\n'), r"claim x\.output"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_input_is_one_line_naming_it(tmp_path, name):
    claims, message = BAD[name]
    paper = _paper("The amplitude errs by less than 5\\% and 7\\%.")
    with pytest.raises(ClaimsFileError, match=message) as exc:
        compile_paper(tmp_path, paper, HEAD, claims)
    assert "\n" not in str(exc.value)


def test_the_relative_error_interval_holds_every_point():
    rng = random.Random(7)
    for _ in range(2000):
        h = sorted(Fraction(rng.randint(-50, 50), rng.randint(1, 9)) for _ in range(2))
        o = sorted(Fraction(rng.randint(-50, 50), rng.randint(1, 9)) for _ in range(2))
        got = relative_error(*h, *o)
        if o[0] <= 0 <= o[1]:
            assert got is None
            continue
        for _ in range(5):
            x = h[0] + (h[1] - h[0]) * Fraction(rng.randint(0, 8), 8)
            y = o[0] + (o[1] - o[0]) * Fraction(rng.randint(0, 8), 8)
            assert got[0] <= abs(x - y) / abs(y) <= got[1]
