"""The branch a paper names for a root ("the only positive root", "the smallest", "the first
crossing") as a certified number in value, table and statement claims.

Numbers: the relay on ``e^{-theta s}/s^2`` balances where ``-pi - w theta = -pi - k pi``: the
smallest root of ``Im = 0`` is ``pi/theta`` (there ``Re P > 0``: no balance), the first crossing
``2 pi/theta`` (62.83 at ``theta = 1/10``, 31.42 at ``1/5``), amplitude ``4/(pi w^2)``.  The
relay on ``(10 s + 1)^3/(s + 1)^6`` has two positive roots of ``Im P(i w) = 0``: ``2/sqrt(5)``
(``Re P > 0``) and 3.5313 (the balance)."""

import pytest

from dsm_symbolic.errors import DsmError
from _claimsfile import run_paper

PAPER = r"""
The delayed double integrator oscillates at $\omega_1 = %s$ with amplitude $a_1 = %s$,
the lead loop at $\omega_2 = %s$.
\begin{table}\begin{tabular}{ccc}
$\theta$ & $\omega_1$ \\
0.1 & %s \\
0.2 & 31.42 \\
\end{tabular}\label{tab:w}\end{table}
"""
HEAD = r"""
[symbols]
theta = { assume = "positive", example = "1/10" }
omegaone = { assume = "positive", latex = '\omega_1' }
aone = { assume = "positive", latex = 'a_1' }
omegatwo = { assume = "positive", latex = '\omega_2' }

[models.d]
loop = { transfer_function = '\frac{1}{s^2}', delay = "theta" }
nonlinearity = { kind = "relay" }

[models.lead]
loop = { transfer_function = '\frac{(10 s + 1)^3}{(s+1)^6}' }
nonlinearity = { kind = "relay" }
"""


def _value(cid, sym, model, quantity, branch, expected="VERIFIED"):
    return f"""
[[claims]]
id = "{cid}"
kind = "value"
at = {{ after = "{ {'w1': 'oscillates at', 'a1': 'with amplitude', 'w2': 'lead loop at'}[cid] }" }}
exact = '{sym}'
derive = {{ {sym.replace(chr(92), '').replace('_1', 'one').replace('_2', 'two').replace('omega', 'omega')} = {{ model = "{model}", quantity = "{quantity}", branch = "{branch}" }} }}
expected = "{expected}"
reason = "as stated"
"""


def _claims(branch, exp=("VERIFIED",) * 3):
    return (_value("w1", r"\omega_1", "d", "hb_frequency", branch, exp[0])
            + _value("a1", "a_1", "d", "hb_amplitude", branch, exp[1])
            + _value("w2", r"\omega_2", "lead", "hb_frequency", branch, exp[2]))


def _paper(w1="62.83", a1=r"3.225\cdot10^{-4}", w2="3.531", cell="62.83"):
    return PAPER % (w1, a1, w2, cell)


def _run(tmp_path, paper, claims):
    return {k: (r.verdict.value, r.outcome.why) for k, r in run_paper(tmp_path, paper, HEAD, claims).items()}


def _located(claims):
    # the value claims locate their math by the inline snippet that follows the phrase
    return (claims.replace('{ after = "oscillates at" }', "{ after = \"oscillates at\", math = '\\omega_1 = W1' }")
            .replace('{ after = "with amplitude" }', "{ after = \"with amplitude\", math = 'a_1 = A1' }")
            .replace('{ after = "lead loop at" }', "{ after = \"lead loop at\", math = '\\omega_2 = W2' }"))


def _check(tmp_path, branch, exp, w1="62.83", a1=r"3.225\cdot10^{-4}", w2="3.531"):
    claims = _located(_claims(branch, exp)).replace("W1", w1).replace("A1", a1).replace("W2", w2)
    return _run(tmp_path, _paper(w1, a1, w2), claims)


def test_the_first_crossing_is_a_certified_number(tmp_path):
    got = _check(tmp_path, "first", ("VERIFIED",) * 3)
    assert {k: v[0] for k, v in got.items()} == {"w1": "VERIFIED", "a1": "VERIFIED", "w2": "VERIFIED"}
    assert "62.83185307" in got["w1"][1]


def test_an_equivalent_spelling_keeps_the_verdict_and_an_edit_is_refuted(tmp_path):
    got = _check(tmp_path, "first", ("VERIFIED",) * 3, w1=r"\num{6.283e1}", a1=r"\num{3.225e-4}")
    assert [v[0] for v in got.values()] == ["VERIFIED"] * 3
    got = _check(tmp_path, "first", ("REFUTED",) * 3, w1="62.93", a1=r"3.325\cdot10^{-4}", w2="3.513")
    assert [v[0] for v in got.values()] == ["REFUTED"] * 3


def test_the_smallest_root_that_does_not_balance_is_no_hb_frequency(tmp_path):
    got = _check(tmp_path, "smallest", ("UNDECIDED",) * 3)
    assert [v[0] for v in got.values()] == ["UNDECIDED"] * 3
    assert "smallest positive root 31.41592654 does not balance" in got["w1"][1]
    assert "smallest positive root 0.894427191 does not balance" in got["w2"][1]


def test_the_only_positive_root_is_refused_when_there_are_more(tmp_path):
    got = _check(tmp_path, "only", ("UNDECIDED",) * 3)
    assert "'the only positive root' does not hold: 2 positive roots (0.894427191, 3.531329526)" in got["w2"][1]
    assert "roots on every turn" in got["w1"][1]
    assert all("\n" not in why for _, why in got.values())


TABLE = """
[[claims]]
id = "tab"
kind = "table"
table = "tab:w"
model = "d"
rows = [ { row = 2, name = "t1", values = { theta = "1/10" } }, { row = 3, name = "t2", values = { theta = "1/5" } } ]
columns = [ { column = 2, name = "w", quantity = "hb_frequency", branch = "first" } ]
%s
"""


def test_table_cells_of_the_first_crossing(tmp_path):
    got = _run(tmp_path, _paper(), TABLE % "")
    assert {k: v[0] for k, v in got.items()} == {"tab:t1:w": "VERIFIED", "tab:t2:w": "VERIFIED"}
    got = _run(tmp_path, _paper(cell="62.38"),
               TABLE % 'cells = { "t1:w" = { expected = "REFUTED", reason = "digits swapped" } }')
    assert got["tab:t1:w"][0] == "REFUTED" and got["tab:t2:w"][0] == "VERIFIED"


STATEMENT = r"""
[[claims]]
id = "st"
kind = "statement"
at = { sentence = "oscillates at", latex = '%s' }
derive = { omegaone = { model = "d", quantity = "hb_frequency", branch = "first" } }
expected = "%s"
reason = "as stated"
%s
"""


@pytest.mark.parametrize("latex, extra, expected", [
    (r"\omega_1 > 60", "", "VERIFIED"),                   # at the example theta = 1/10: 62.83
    (r"\omega_1 \theta > 6", "", "VERIFIED"),             # the claim is at the same values: 6.283
    (r"\omega_1 > 63", "", "REFUTED"),
    (r"\omega_1 < 32", 'quantifier = "exists"\nwitness = { theta = "1/5" }', "VERIFIED"),
    (r"\omega_1 < 31", 'quantifier = "exists"\nwitness = { theta = "1/5" }', "REFUTED"),
])
def test_statements_on_the_first_crossing(tmp_path, latex, extra, expected):
    got = _run(tmp_path, _paper(), STATEMENT % (latex, expected, extra))
    assert got["st"][0] == expected, got


def test_an_unknown_branch_is_one_line_error(tmp_path):
    claims = _located(_claims("largest")).replace("W1", "62.83").replace("A1", r"3.225\cdot10^{-4}").replace("W2", "3.531")
    with pytest.raises(DsmError, match="branch: largest is not one of only, smallest, first") as exc:
        _run(tmp_path, _paper(), claims)
    assert "\n" not in str(exc.value)
    with pytest.raises(DsmError, match="branch: first needs quantity hb_frequency"):
        _run(tmp_path, _paper(), (TABLE % "").replace('"hb_frequency", branch', '"orbit_frequency", branch'))


@pytest.mark.parametrize("latex, expected", [(r"\omega_1 > 31", "VERIFIED"), (r"\omega_1 > 32", "REFUTED"),
                                             (r"\omega_1\theta > 6.28", "VERIFIED")])
def test_a_branch_at_the_entrys_own_values_sets_the_claim_there_too(tmp_path, latex, expected):
    # at theta = 1/5 the first crossing is 10 pi = 31.416, and theta in the claim is 1/5 as well
    claims = (STATEMENT % (latex, expected, "")).replace('branch = "first" }', 'branch = "first", values = { theta = "1/5" } }')
    assert _run(tmp_path, _paper(), claims)["st"][0] == expected
