r"""Monotonicity of an HB frequency without a closed form (a quintic's zero, with hysteresis) by
the implicit function theorem: ``dw/dx = -F_x/F_w`` at the zeros of the frequency equation.
It was UNDECIDED ("cannot solve ... in closed form").  A false direction is never VERIFIED: it
is REFUTED at a counterexample exactly on the zeros (an HB frequency where the derivative has
the wrong sign), else UNDECIDED (the prover's point need not lie on the zeros).  A ``forall``
statement on such a frequency holds at every balancing zero of its equation."""

import pytest

from _claimsfile import run_paper

HEAD = r"""
[symbols]
K = { assume = "positive", example = "1/2" }
M = { assume = "positive", example = "1" }
T1 = { assume = "positive", example = "4", latex = 'T_1' }
T2 = { assume = "positive", example = "1", latex = 'T_2' }
h = { assume = "positive", example = "1/50" }
Omegah = { assume = "positive", latex = '\Omega_h' }

[models.hyst]
loop = { transfer_function = '\frac{K}{s(T_1 s + 1)(T_2 s + 1)}' }
nonlinearity = { kind = "relay_hysteresis", amplitude = "M", hysteresis = "h" }
"""

PAPER = r"""
\documentclass{article}
\begin{document}
The frequency $\Omega_h$ changes with the hysteresis.
\end{document}
"""

CLAIM = """
[[claims]]
id = "mono"
kind = "monotone"
at = { sentence = "changes with the hysteresis", latex = '\\Omega_h' }
over = "%s"
direction = "%s"
derive = { Omegah = { model = "hyst", quantity = "hb_frequency" } }
"""


@pytest.mark.parametrize("over, direction, verdict", [
    ("h", "decreasing", "VERIFIED"),      # F_h > 0 and F_w > 0 at every positive zero
    ("h", "increasing", "UNDECIDED"),     # false: never VERIFIED
    ("M", "increasing", "VERIFIED"),      # F_M = 4K(T1T2 w^2 - 1) < 0 at a zero (F = 0 gives T1T2 w^2 < 1)
    ("M", "decreasing", "UNDECIDED"),
])
def test_the_hb_frequency_by_the_implicit_function_theorem(tmp_path, over, direction, verdict):
    got = run_paper(tmp_path, PAPER, HEAD, CLAIM % (over, direction))["mono"]
    assert got.verdict.value == verdict, got.outcome.why
    if verdict == "VERIFIED":
        assert "implicit function theorem" in got.outcome.method


STATEMENT = r"""
[[claims]]
id = "slower"
kind = "statement"
at = { sentence = "changes with the hysteresis", latex = '\\Omega_h' }
statement = "the hysteresis frequency against the ideal relay's"
where = "test"
derive = { Omegah = { model = "hyst", quantity = "hb_frequency" } }
"""

PAPER_ST = r"""
\documentclass{article}
\begin{document}
The hysteresis always slows the oscillation down: $%s$.
\end{document}
"""


@pytest.mark.parametrize("printed, verdict", [
    (r"\Omega_h < \frac{1}{\sqrt{T_1 T_2}}", "VERIFIED"),        # F = 0 gives T1 T2 w^2 < 1
    (r"\Omega_h^2 T_1 T_2 < 1", "VERIFIED"),                     # a rewrite
    (r"\Omega_h > \frac{1}{\sqrt{T_1 T_2}}", "not VERIFIED"),    # false edits
    (r"\Omega_h < \frac{1}{2\sqrt{T_1 T_2}}", "not VERIFIED"),
])
def test_a_statement_holds_at_every_hb_frequency(tmp_path, printed, verdict):
    claim = STATEMENT.replace("changes with the hysteresis", "slows the oscillation down").replace(
        "latex = '\\\\Omega_h'", f"latex = '{printed}'")
    got = run_paper(tmp_path, PAPER_ST % printed, HEAD, claim)["slower"]
    if verdict == "VERIFIED":
        assert got.verdict.value == "VERIFIED", got.outcome.why
        assert "every HB frequency" in got.outcome.method
    else:
        assert got.verdict.value != "VERIFIED", got.outcome.why


FILTER_HEAD = r"""
[symbols]
m = { assume = "positive", example = "1" }
d = { assume = "positive", example = "2" }
lambda = { assume = "positive", example = "40" }
tau_f = { assume = "positive", example = "3/40", latex = '\tau_f' }
omegap = { assume = "positive", latex = '\omega_p' }

[models.filt]
loop = { transfer_function = '\frac{s+\lambda}{s(m s+d)(\tau_f s+1)}' }
nonlinearity = { kind = "relay", amplitude = "1" }
"""

FILTER_PAPER = r"""
\documentclass{article}
\begin{document}
The frequency $\omega_p$ changes with the filter.
\end{document}
"""

FILTER_CLAIM = """
[[claims]]
id = "mono"
kind = "monotone"
at = { sentence = "changes with the filter", latex = '\\omega_p' }
over = "tau_f"
direction = "%s"
derive = { omegap = { model = "filt", quantity = "hb_frequency" } }
"""


@pytest.mark.parametrize("direction, verdict", [("decreasing", "VERIFIED"), ("increasing", "REFUTED")])
def test_a_counterexample_on_the_zeros_refutes(tmp_path, direction, verdict):
    # omega_p^2 = lambda d/(tau_f(lambda m - d) - m), whose sign the declarations leave open (no
    # closed form without the existence condition): decided at the zeros of F
    got = run_paper(tmp_path, FILTER_PAPER, FILTER_HEAD, FILTER_CLAIM % direction)["mono"]
    assert got.verdict.value == verdict, got.outcome.why
    if verdict == "REFUTED":
        cx = {k: __import__("sympy").Rational(v) for k, v in got.outcome.counterexample.items()}
        F = cx["w"] ** 2 * (cx["d"] * cx["tau_f"] - cx["lambda"] * cx["m"] * cx["tau_f"] + cx["m"]) + cx["d"] * cx["lambda"]
        assert F == 0 and cx["w"] > 0   # an HB frequency of the loop, exactly
