r"""A ``value`` claim without ``values`` is the printed number at the paper's example values (the
``example`` of each declared symbol): it was an error, "the exact value still holds ... (give
values)", shown as a verdict of method "error"."""

import pytest

from _claimsfile import run_paper
from _relay_lags import head

HEAD = head(("omega_h", r"\omega_h"), ("a_h", "a_h"))

PAPER = r"""
\documentclass{article}
\begin{document}
The example oscillates at $\omega_h = %s$ with the amplitude $a_h = %s$.
\end{document}
"""

CLAIMS = """
[[claims]]
id = "w"
kind = "value"
at = { after = "oscillates at", math = '\\omega_h = %s' }
exact = '\\omega_h'
derive = { omega_h = { model = "m", quantity = "hb_frequency" } }

[[claims]]
id = "a"
kind = "value"
at = { after = "amplitude", math = 'a_h = %s' }
exact = 'a_h'
derive = { a_h = { model = "m", quantity = "hb_amplitude" } }
"""

# T_2 = 1/10: omega = sqrt(10) = 3.162..., a = 8/(11 pi) = 0.23149...


@pytest.mark.parametrize("w, a, verdicts", [
    ("3.162", "0.2315", ("VERIFIED", "VERIFIED")),
    ("3.16", "0.232", ("VERIFIED", "REFUTED")),       # 0.23149 is not 0.232
    ("3.17", "0.2415", ("REFUTED", "REFUTED")),
])
def test_a_value_is_at_the_example_values(tmp_path, w, a, verdicts):
    got = run_paper(tmp_path, PAPER % (w, a), HEAD % ', example = "1/10"', CLAIMS % (w, a))
    assert (got["w"].verdict.value, got["a"].verdict.value) == verdicts, (got["w"].outcome.why, got["a"].outcome.why)
    assert "example values" in got["w"].outcome.why


def test_explicit_values_override_the_examples(tmp_path):
    claims = (CLAIMS % ("2", "0.2")).replace('exact = \'\\omega_h\'', 'exact = \'\\omega_h\'\nvalues = { T_2 = "1/4" }')
    got = run_paper(tmp_path, PAPER % ("2", "0.2"), HEAD % ', example = "1/10"', claims)
    assert got["w"].verdict.value == "VERIFIED", got["w"].outcome.why   # 1/sqrt(T_1 T_2) = 2


def test_a_parameter_without_an_example_leaves_it_undecided(tmp_path):
    got = run_paper(tmp_path, PAPER % ("3.162", "0.2315"), HEAD % "", CLAIMS % ("3.162", "0.2315"))
    for cid in ("w", "a"):
        assert got[cid].verdict.value == "UNDECIDED", got[cid].outcome.why
        assert got[cid].outcome.method != "error"


def test_the_claims_own_derive_wins_over_another_claims_define(tmp_path):
    paper = (PAPER % ("3.162", "0.2315")).replace(r"\end{document}",
                                                   "The frequency is\n\\begin{equation}\n  \\omega_h = "
                                                   "\\frac{2}{\\sqrt{T_1 T_2}} \\label{eq:w}\n\\end{equation}\n"
                                                   "\\end{document}")
    claims = CLAIMS % ("3.162", "0.2315") + """
[[claims]]
id = "wdef"
kind = "hb_frequency"
at = "eq:w"
model = "m"
define = "omega_h"
expected = "REFUTED"
reason = "the factor 2"
"""
    got = run_paper(tmp_path, paper, HEAD % ', example = "1/10"', claims)
    assert got["wdef"].verdict.value == "REFUTED", got["wdef"].outcome.why
    assert got["w"].verdict.value == "VERIFIED", got["w"].outcome.why


FILTER_HEAD = r"""
[symbols]
m = { assume = "positive", example = "1" }
d = { assume = "positive", example = "2" }
lambda = { assume = "positive", example = "40" }
k = { assume = "positive", example = "5" }
tau_f = { assume = "positive", example = "3/40", latex = '\tau_f' }
omegap = { assume = "positive", latex = '\omega_p' }

[models.filt]
loop = { transfer_function = '\frac{s+\lambda}{s(m s+d)(\tau_f s+1)}' }
nonlinearity = { kind = "relay", amplitude = "k" }
"""

FILTER_PAPER = r"""
\documentclass{article}
\begin{document}
The frequency is
\begin{equation}
  \omega_p^2 = \frac{\lambda d}{\tau_f(\lambda m - d) - m} , \label{eq:wp}
\end{equation}
and at the example the loop oscillates at $\omega_p = 6.576$.
\end{document}
"""

FILTER_CLAIMS = r"""
[[claims]]
id = "wp"
kind = "hb_frequency"
at = "eq:wp"
model = "filt"
define = "omegap"
expected = "UNDECIDED"
reason = "the sign of the root needs the existence condition"

[[claims]]
id = "val"
kind = "value"
at = { after = "oscillates at", math = '\omega_p = 6.576' }
exact = '\omega_p'
derive = { omegap = { model = "filt", quantity = "hb_frequency" } }
"""


def test_a_value_with_its_own_derive_does_not_wait_for_another_claims_define(tmp_path):
    # the claim wp (no existence condition) leaves its define without a value; the value claim
    # derives omega_p itself at the example values: sqrt(80/(3/40*38 - 1)) = 6.5759...
    got = run_paper(tmp_path, FILTER_PAPER, FILTER_HEAD, FILTER_CLAIMS)
    assert got["wp"].verdict.value == "UNDECIDED", got["wp"].outcome.why
    assert got["val"].verdict.value == "VERIFIED", got["val"].outcome.why
