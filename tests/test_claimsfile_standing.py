"""``[paper] assume``: standing assumptions of the whole paper, inherited by every claim."""

import pytest

from dsm_symbolic.errors import DsmError
from _claimsfile import run_paper

PAPER = r"""
\begin{equation} \frac{1}{\tau} > 2\tau \label{eq:x} \end{equation}
\begin{equation} |\tau - 1| = 1 - \tau \label{eq:abs} \end{equation}
"""
HEAD = """[paper]
assume = %s

[symbols]
tau = "positive"
"""
CLAIMS = """
[[claims]]
id = "x"
kind = "statement"
at = "eq:x"
expected = "%s"
reason = "as stated"

[[claims]]
id = "abs"
kind = "identity"
at = "eq:abs"
expected = "%s"
reason = "as stated"
"""


def _verdicts(tmp_path, assume, x="VERIFIED", abs_="VERIFIED"):
    out = run_paper(tmp_path, PAPER, HEAD % assume, CLAIMS % (x, abs_))
    return {k: r.verdict.value for k, r in out.items()}, out


def test_every_claim_inherits_the_standing_assumption(tmp_path):
    # tau < 1/2: 1/tau > 2 > 2 tau, and |tau - 1| = 1 - tau
    got, _ = _verdicts(tmp_path, r"['\tau < \frac{1}{2}']")
    assert got == {"x": "VERIFIED", "abs": "VERIFIED"}


def test_an_equivalent_rewrite_keeps_the_verdicts(tmp_path):
    got, _ = _verdicts(tmp_path, r"'2\tau < 1'")          # one string, the same set
    assert got == {"x": "VERIFIED", "abs": "VERIFIED"}


def test_a_false_standing_assumption_refutes_what_it_no_longer_implies(tmp_path):
    # tau < 1 admits tau = 0.9: 1/0.9 < 1.8 (refuted); |tau - 1| = 1 - tau still holds
    got, out = _verdicts(tmp_path, r"['\tau < 1']", x="REFUTED")
    assert got == {"x": "REFUTED", "abs": "VERIFIED"}
    # without the standing assumption neither holds for every tau > 0
    got, _ = _verdicts(tmp_path, "[]", x="REFUTED", abs_="REFUTED")
    assert got == {"x": "REFUTED", "abs": "REFUTED"}


def test_the_claims_own_assumptions_add_to_the_standing_ones(tmp_path):
    claims = (CLAIMS % ("VERIFIED", "VERIFIED")).replace('at = "eq:x"', 'at = "eq:x"\nassume = [\'\\tau < \\frac{1}{4}\']')
    out = run_paper(tmp_path, PAPER, HEAD % r"['\tau < 1']", claims)
    assert out["x"].verdict.value == "VERIFIED"


@pytest.mark.parametrize("assume, message", [
    (r"['\tau < 0']", r"paper.assume: .* leaves no point with the declarations"),
    (r"['\tau < -1', '\tau > 2']", r"paper.assume: .* leaves no point"),
    (r"['\nu < 1']", r"paper.assume\[0\]"),
    ("[1]", r"paper.assume\[0\]: expected string"),
])
def test_a_contradictory_or_unreadable_standing_assumption_is_one_line_error(tmp_path, assume, message):
    with pytest.raises(DsmError, match=message) as exc:
        _verdicts(tmp_path, assume)
    assert "\n" not in str(exc.value)
