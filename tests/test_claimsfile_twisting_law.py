r"""A twisting law printed in the paper's names, ``u = -r_1\,\mathrm{sign}(y) - r_2\,
\mathrm{sign}(\dot y)``, against the model's twisting element (``n = c1 sign(sigma) + c2
sign(sigma')``, ``u = -n``): the two signs are the element's, and the law is decided as a form
in the states and the signs.  It was UNDECIDED ("decided only for a relay")."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[symbols]
K = { assume = "positive", example = "20" }
T = { assume = "positive", example = "1/10" }
r_1 = { assume = "positive", latex = 'r_1', example = "1" }
r_2 = { assume = "positive", latex = 'r_2', example = "2/5" }
y = "real"
ydot = { latex = '\dot y' }
u = "real"

[models.tw]
loop = { A = [['0', '1'], ['0', '-1/T']], B = [['0'], ['K/T']], C = [['1', '0']] }
nonlinearity = { kind = "twisting", c1 = "r_1", c2 = "r_2" }
signals = { y = "w1", ydot = "w1'", u = "u" }
"""

PAPER = r"""
\documentclass{article}
\begin{document}
The twisting law is
\begin{equation}
  %s \label{eq:law}
\end{equation}
\end{document}
"""

CLAIM = """
[[claims]]
id = "law"
kind = "model_equation"
at = "eq:law"
model = "tw"
quantity = "equation"
"""


@pytest.mark.parametrize("law, verdict", [
    (r"u = -r_1\,\mathrm{sign}(y) - r_2\,\mathrm{sign}(\dot y)", "VERIFIED"),
    (r"u = -(r_1\,\mathrm{sign}(y) + r_2\,\mathrm{sign}(\dot y))", "VERIFIED"),       # rewrites
    (r"u = -r_1\,\mathrm{sign}(2y) - r_2\,\mathrm{sign}(\dot y)", "VERIFIED"),
    (r"u = r_2\,\mathrm{sign}(-\dot y) - r_1\,\mathrm{sign}(y)", "VERIFIED"),
    (r"u = -r_1\,\mathrm{sign}(y) + r_2\,\mathrm{sign}(\dot y)", "REFUTED"),          # false edits
    (r"u = -r_2\,\mathrm{sign}(y) - r_1\,\mathrm{sign}(\dot y)", "REFUTED"),
    (r"u = -r_1\,\mathrm{sign}(y) - r_2\,\mathrm{sign}(\dot y) + y", "REFUTED"),
    (r"u = -r_1\,\mathrm{sign}(y)", "REFUTED"),
])
def test_a_twisting_law_is_decided_against_the_element(tmp_path, law, verdict):
    got = run_paper(tmp_path, PAPER % law, HEAD, CLAIM)["law"]
    assert got.verdict.value == verdict, got.outcome.why
    if verdict == "REFUTED":
        assert "n1 = sign(sigma), n2 = sign(sigma')" in got.outcome.why


def test_a_sign_of_another_signal_is_undecided(tmp_path):
    head = HEAD.replace('signals = { y = "w1", ydot = "w1\'", u = "u" }',
                        'signals = { y = "w1", ydot = "w2", u = "u" }')
    got = run_paper(tmp_path, PAPER % r"u = -r_1\,\mathrm{sign}(y) - r_2\,\mathrm{sign}(\dot y)", head, CLAIM)["law"]
    # w2 is sigma'/1 here (sigma' = w2): the same form, so still decided
    assert got.verdict.value == "VERIFIED", got.outcome.why
    got = run_paper(tmp_path, PAPER % r"u = -r_1\,\mathrm{sign}(y) - r_2\,\mathrm{sign}(y + \dot y)", head, CLAIM)["law"]
    assert got.verdict.value == "UNDECIDED" and "another signal" in got.outcome.why, got.outcome.why
