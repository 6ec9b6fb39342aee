r"""An HB frequency or amplitude printed as a number (``\omega_p^2 = 820 + 60\sqrt{359}``) is a
value at the paper's example values, not an identity in the parameters: it was REFUTED at a
random point of the parameters although true at the paper's values."""

import pytest

from _claimsfile import run_paper
from _relay_lags import head

HEAD = head(("omega_p", r"\omega_p"), ("a_p", "a_p"))

PAPER = r"""
\documentclass{article}
\begin{document}
At the example values the relay oscillates at
\begin{equation}
  %s \label{eq:w}
\end{equation}
with the amplitude
\begin{equation}
  %s \label{eq:a}
\end{equation}
\end{document}
"""

CLAIMS = """
[[claims]]
id = "w"
kind = "hb_frequency"
at = "eq:w"
model = "m"

[[claims]]
id = "a"
kind = "hb_amplitude"
at = "eq:a"
model = "m"
"""

# T_2 = 1/10: omega^2 = 1/(T_1 T_2) = 10, a = 4 M K T_1 T_2 / (pi (T_1 + T_2)) = 8/(11 pi)
TRUE_W, TRUE_A = r"\omega_p^2 = 10", r"a_p = \frac{8}{11\pi}"


@pytest.mark.parametrize("w, a, verdicts", [
    (TRUE_W, TRUE_A, ("VERIFIED", "VERIFIED")),
    (r"\omega_p = \sqrt{10}", r"a_p = \frac{16}{22\pi}", ("VERIFIED", "VERIFIED")),   # rewrites
    (r"\omega_p^2 = 11", r"a_p = \frac{8}{10\pi}", ("REFUTED", "REFUTED")),         # false edits
])
def test_a_printed_number_is_decided_at_the_example_values(tmp_path, w, a, verdicts):
    got = run_paper(tmp_path, PAPER % (w, a), HEAD % ', example = "1/10"', CLAIMS)
    assert (got["w"].verdict.value, got["a"].verdict.value) == verdicts, (got["w"].outcome.why, got["a"].outcome.why)
    if verdicts[0] == "REFUTED":
        assert got["w"].outcome.counterexample == {"K": "2", "M": "1", "T_1": "1", "T_2": "1/10"} or \
            got["w"].outcome.counterexample.get("T_2") == "1/10", got["w"].outcome.counterexample
        assert "example values" in got["w"].outcome.why and "example values" in got["a"].outcome.why


def test_a_parameter_without_an_example_leaves_it_undecided(tmp_path):
    got = run_paper(tmp_path, PAPER % (TRUE_W, TRUE_A), HEAD % "", CLAIMS)
    for cid in ("w", "a"):
        assert got[cid].verdict.value == "UNDECIDED", got[cid].outcome.why
        assert "no example" in got[cid].outcome.why
