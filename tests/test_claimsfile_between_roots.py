"""Derived quantities that are certified roots (an HB frequency without a closed form) at the
values a claim names: the two ends of a ``between``, a witness, a value claim, a table row; and
statements between two certified numbers.

The loop: a relay with hysteresis ``h`` (amplitude ``M``) on ``K/(s (T1 s + 1)(T2 s + 1))`` at
``K = 1/2, M = 1, T1 = 4, T2 = 1``.  Harmonic balance, ``-1/N(A)`` on the line
``Im = -pi h/(4M)``: ``4 M K (1 - w^2 T1 T2) = pi h w (1 + w^2 T1^2)(1 + w^2 T2^2)``, a quintic in
``w`` with ``pi`` in its coefficients (no closed form), one positive root; the amplitude is
``A = 4 M |G(i w)|/pi``.  The numbers below are the positive root of that equation by
``sympy.nroots`` (an independent numeric solve, :func:`_omega`), not the checker's:
``Omega_h(1/50) = 0.478040``, ``Omega_h(1/5) = 0.375128``, ``A_h(1/50) = 0.556802``,
``A_h(1/5) = 0.881185``; the ideal relay (``h = 0``) gives ``Omega_0 = 1/sqrt(T1 T2) = 1/2``.
So ``Omega_h`` decreases and ``A_h`` increases from ``h = 1/50`` to ``h = 1/5``.
"""

import pytest
import sympy as sp

from _claimsfile import run_paper

PAPER = r"""
\section{Analysis}
\begin{equation}
  \Omega_0 = \frac{1}{\sqrt{T_1 T_2}} \label{eq:ideal}
\end{equation}
The hysteresis slows the oscillation down: $\Omega_h < \Omega_0$. The frequency
$\Omega_h$ decreases as the hysteresis $h$ grows, and the amplitude $A_h$ grows with it.
With the larger hysteresis the frequency is $\Omega_h = 0.3751$ and the swing $A_h = 0.8812$.
\begin{table}\begin{tabular}{cc}
$h$ & $\Omega_h$ \\
0.02 & 0.4780 \\
0.2 & 0.3751 \\
\end{tabular}\label{tab:w}\end{table}
"""

HEAD = r"""
[symbols]
K = { assume = 'positive', example = '1/2' }
M = { assume = 'positive', example = '1' }
T1 = { assume = 'positive', example = '4', latex = 'T_1' }
T2 = { assume = 'positive', example = '1', latex = 'T_2' }
h = { assume = 'positive', example = '1/50' }
Omega0 = { assume = 'positive', latex = '\Omega_0' }
Omegah = { assume = 'positive', latex = '\Omega_h' }
Omegahh = { assume = 'positive', latex = '\Omega_{hh}' }
Ah = { assume = 'positive', latex = 'A_h' }

[models.hyst]
loop = { transfer_function = '\frac{K}{s(T_1 s + 1)(T_2 s + 1)}' }
nonlinearity = { kind = "relay_hysteresis", amplitude = "M", hysteresis = "h" }

[models.ideal]
loop = { transfer_function = '\frac{K}{s(T_1 s + 1)(T_2 s + 1)}' }
nonlinearity = { kind = "relay", amplitude = "M" }

[[claims]]
id = "omega0"
kind = "hb_frequency"
at = "eq:ideal"
model = "ideal"
define = "Omega0"
"""

VALUES = 'values = { K = "1/2", M = "1", T1 = "4", T2 = "1" }'
FREQ = '{ model = "hyst", quantity = "hb_frequency", branch = "only" }'
AMPL = '{ model = "hyst", quantity = "hb_amplitude", branch = "only" }'


def _omega(h):
    """The positive root of the HB equation of the module docstring, numerically (nroots)."""
    w = sp.Symbol("w")
    K, M, T1, T2 = sp.Rational(1, 2), 1, 4, 1
    eq = sp.expand(4 * M * K * (1 - w**2 * T1 * T2) - sp.pi * h * w * (1 + w**2 * T1**2) * (1 + w**2 * T2**2))
    pos = [r for r in sp.Poly(eq, w).nroots(n=30) if r.is_real and r > 0]
    assert len(pos) == 1
    w0 = pos[0]
    return w0, 4 * M * K / (sp.pi * w0 * sp.sqrt((1 + w0**2 * T1**2) * (1 + w0**2 * T2**2)))


def test_the_independent_numbers_of_the_docstring():
    (w1, a1), (w2, a2) = _omega(sp.Rational(1, 50)), _omega(sp.Rational(1, 5))
    assert [f"{float(v):.6f}" for v in (w1, w2, a1, a2)] == ["0.478040", "0.375128", "0.556802", "0.881185"]


def _monotone(cid, latex, direction, derive, extra=VALUES, between='["1/50", "1/5"]', expected="VERIFIED"):
    span = f"between = {between}\n" if between else ""
    return f"""
[[claims]]
id = "{cid}"
kind = "monotone"
at = {{ sentence = "decreases as the hysteresis", latex = '{latex}' }}
over = "h"
direction = "{direction}"
{span}{extra}
derive = {derive}
expected = "{expected}"
reason = "as stated"
"""


def _run(tmp_path, claims, paper=PAPER):
    return {k: (r.verdict.value, r.outcome.why) for k, r in run_paper(tmp_path, paper, HEAD, claims).items()}


def test_between_on_a_certified_frequency_compares_the_two_ends(tmp_path):
    got = _run(tmp_path, _monotone("dec", r"\Omega_h", "decreasing", "{ Omegah = %s }" % FREQ)
               + _monotone("inc", r"\Omega_h", "increasing", "{ Omegah = %s }" % FREQ, expected="REFUTED"))
    assert got["dec"][0] == "VERIFIED", got
    assert got["inc"][0] == "REFUTED", got
    # both ends are in the reason, each the root at its own h (never the example's twice)
    for cid in ("dec", "inc"):
        why = got[cid][1]
        assert why.startswith("h = 1/50: 0.478040, h = 1/5: 0.375128; "), why
    assert "0.375128 < 0.478040" in got["inc"][1]


def test_between_with_the_entrys_own_values_and_the_first_branch(tmp_path):
    # the entry's values hold no h: the end of the between sets it (h's example is 1/50)
    derive = '{ Omegah = { model = "hyst", quantity = "hb_frequency", branch = "first", %s } }' % VALUES
    got = _run(tmp_path, _monotone("dec", r"\Omega_h", "decreasing", derive, extra="")
               + _monotone("inc", r"\Omega_h", "increasing", derive, extra="", expected="REFUTED"))
    assert (got["dec"][0], got["inc"][0]) == ("VERIFIED", "REFUTED"), got
    # an entry's own h is overridden by the end too: still the two different roots
    derive_h = derive.replace('T2 = "1" }', 'T2 = "1", h = "1/50" }')
    got = _run(tmp_path, _monotone("dec", r"\Omega_h", "decreasing", derive_h, extra=""))
    assert got["dec"][0] == "VERIFIED" and "h = 1/5: 0.375128" in got["dec"][1], got


def test_between_without_a_branch_derives_at_the_claims_values(tmp_path):
    derive = '{ Omegah = { model = "hyst", quantity = "hb_frequency" } }'
    got = _run(tmp_path, _monotone("dec", r"\Omega_h", "decreasing", derive)
               + _monotone("inc", r"\Omega_h", "increasing", derive, expected="REFUTED"))
    assert (got["dec"][0], got["inc"][0]) == ("VERIFIED", "REFUTED"), got
    # without values for K, M, T1, T2 there is no point to derive it at: UNDECIDED, the
    # equation printed whole (never a term cut to a bare '_')
    got = _run(tmp_path, _monotone("open", r"\Omega_h", "decreasing", derive, extra="", expected="UNDECIDED"))
    verdict, why = got["open"]
    assert verdict == "UNDECIDED"
    assert "pi*h*w - 4*K*M = 0 for w in closed form" in why, why
    assert "_w" not in why and " _ " not in why and "(and K, M, T1, T2 without a value" in why


def test_between_on_a_certified_amplitude(tmp_path):
    got = _run(tmp_path, _monotone("inc", "A_h", "increasing", "{ Ah = %s }" % AMPL)
               + _monotone("dec", "A_h", "decreasing", "{ Ah = %s }" % AMPL, expected="REFUTED"))
    assert (got["inc"][0], got["dec"][0]) == ("VERIFIED", "REFUTED"), got
    assert got["dec"][1].startswith("h = 1/50: 0.556802, h = 1/5: 0.881185; 0.881185 > 0.556802"), got


def test_between_on_a_closed_form_is_unchanged(tmp_path):
    # Omega_0 = 1/sqrt(T1 T2): decreasing in T2, with T1 left a symbol (no values)
    claims = "".join(
        _monotone(cid, r"\Omega_h", direction, '{ Omegah = { model = "ideal", quantity = "hb_frequency" } }',
                  extra="", between='["1", "2"]', expected=exp).replace('over = "h"', 'over = "T2"')
        for cid, direction, exp in (("dec", "decreasing", "VERIFIED"), ("inc", "increasing", "REFUTED")))
    got = _run(tmp_path, claims)
    assert (got["dec"][0], got["inc"][0]) == ("VERIFIED", "REFUTED"), got
    assert got["dec"][1].startswith("T2 = 1: 1/sqrt(T1), T2 = 2: sqrt(2)/(2*sqrt(T1)); "), got


@pytest.mark.parametrize("direction", ["decreasing", "independent"])
def test_a_number_at_values_has_no_derivative_in_h(tmp_path, direction):
    # derived at h = 1/50 (the example) the quantity is a number: d/dh = 0 would refute a true
    # "decreasing" and verify a false "independent"; neither is decided
    got = _run(tmp_path, _monotone("d", r"\Omega_h", direction, "{ Omegah = %s }" % FREQ, between=None,
                                   expected="UNDECIDED"))
    verdict, why = got["d"]
    assert verdict == "UNDECIDED", got
    assert "a number at h = 1/50" in why and "between = [a, b]" in why


def _statement(cid, latex, derive, expected, extra=""):
    return f"""
[[claims]]
id = "{cid}"
kind = "statement"
at = {{ sentence = "slows the oscillation down", latex = '{latex}' }}
derive = {derive}
expected = "{expected}"
reason = "as stated"
{extra}
"""


AT_EXAMPLE = '{ model = "hyst", quantity = "hb_frequency", branch = "only", %s }' % VALUES


@pytest.mark.parametrize("latex, expected", [
    (r"\Omega_h < \Omega_0", "VERIFIED"),   # 0.478040 < 1/2, Omega_0 defined by another claim
    (r"\Omega_h > \Omega_0", "REFUTED"),
    (r"\Omega_h < 0.48", "VERIFIED"),
])
def test_a_statement_between_a_certified_root_and_a_defined_quantity(tmp_path, latex, expected):
    got = _run(tmp_path, _statement("s", latex, "{ Omegah = %s }" % AT_EXAMPLE, expected))
    assert got["s"][0] == expected, got


TWO = '{ Omegah = %s, Omegahh = %s }'


@pytest.mark.parametrize("latex, hh, expected", [
    (r"\Omega_h > \Omega_{hh}", "1/5", "VERIFIED"),   # 0.478040 > 0.375128
    (r"\Omega_h < \Omega_{hh}", "1/5", "REFUTED"),
    (r"\Omega_h < \Omega_{hh}", "1/50", "REFUTED"),   # one number: not below itself, exactly
    (r"\Omega_h \le \Omega_{hh}", "1/50", "VERIFIED"),
])
def test_a_statement_between_two_certified_roots(tmp_path, latex, hh, expected):
    derive = TWO % (AT_EXAMPLE, AT_EXAMPLE.replace('T2 = "1" }', f'T2 = "1", h = "{hh}" }}'))
    got = _run(tmp_path, _statement("s", latex, derive, expected))
    assert got["s"][0] == expected, got


def test_a_witness_and_a_value_claim_derive_at_their_own_h(tmp_path):
    # the entry's values say h = 1/50; the witness and the claim's values say h = 1/5
    derive = "{ Omegah = %s }" % AT_EXAMPLE.replace('T2 = "1" }', 'T2 = "1", h = "1/50" }')
    witness = 'quantifier = "exists"\nwitness = { h = "1/5" }'
    claims = (_statement("w-true", r"\Omega_h < 0.38", derive, "VERIFIED", witness)
              + _statement("w-false", r"\Omega_h > 0.38", derive, "REFUTED", witness) + f"""
[[claims]]
id = "value"
kind = "value"
at = {{ after = "the frequency is", math = '\\Omega_h = 0.3751' }}
exact = '\\Omega_h'
values = {{ h = "1/5" }}
derive = {derive}

[[claims]]
id = "amp"
kind = "value"
at = {{ after = "the swing", math = 'A_h = 0.8812' }}
exact = 'A_h'
values = {{ h = "1/5" }}
derive = {{ Ah = {AMPL} }}
""")
    got = _run(tmp_path, claims)
    assert {k: v[0] for k, v in got.items() if k != "omega0"} == {
        "w-true": "VERIFIED", "w-false": "REFUTED", "value": "VERIFIED", "amp": "VERIFIED"}, got
    assert "0.3751" in got["value"][1]


def test_a_table_row_derives_at_its_own_h(tmp_path):
    claims = """
[[claims]]
id = "tab"
kind = "table"
table = "tab:w"
model = "hyst"
rows = [ { row = 2, name = "small", values = { h = "1/50" } }, { row = 3, name = "large", values = { h = "1/5" } } ]
columns = [ { column = 2, name = "w", quantity = "hb_frequency", branch = "only" } ]
"""
    got = _run(tmp_path, claims)
    assert (got["tab:small:w"][0], got["tab:large:w"][0]) == ("VERIFIED", "VERIFIED"), got
    got = _run(tmp_path, claims, PAPER.replace("0.2 & 0.3751", "0.2 & 0.4780"))
    assert got["tab:large:w"][0] == "REFUTED", got


IMPLICIT = r"""
[[claims]]
id = "eq"
kind = "hb_frequency"
at = "eq:freq"
model = "hyst"
variable = "Omegah"
"""
EQUATION = r"""
\begin{equation}
  4MK\left(1 - \Omega_h^2T_1T_2\right) = \pi h\,\Omega_h\left(1+\Omega_h^2T_1^2\right)\left(1+\Omega_h^2T_2^2\right) \label{eq:freq}
\end{equation}
"""


@pytest.mark.parametrize("claim", [
    # a root of the HB equation held as a free symbol would be constant in h: d/dh = 0 (REFUTED)
    _monotone("m", r"\Omega_h", "decreasing", "{}", extra="", between=None, expected="UNDECIDED"),
    # ... "does not depend on h" (VERIFIED), one value at both ends of a between
    _monotone("m", r"\Omega_h", "independent", "{}", extra="", between=None, expected="UNDECIDED"),
    _monotone("m", r"\Omega_h", "decreasing", "{}", extra=""),
    # a counterexample Omega_h = 1 is no point where Omega_h is the root (the claim is true)
    _statement("m", r"\Omega_h < \Omega_0", "{}", "UNDECIDED"),
    """
[[claims]]
id = "m"
kind = "extremum"
at = { sentence = "decreases as the hysteresis", latex = '\\Omega_h' }
of = '\\Omega_h'
over = "h"
find = "min"
""",
])
def test_a_root_named_by_an_equation_claim_is_no_free_symbol(tmp_path, claim):
    claim = claim.replace("derive = {}\n", "")
    got = _run(tmp_path, IMPLICIT + claim, PAPER + EQUATION)
    assert got["eq"][0] == "VERIFIED", got
    verdict, why = got["m"]
    assert verdict == "UNDECIDED", got
    assert "Omegah" in why and "root of model hyst's HB frequency equation" in why


def test_a_statement_true_for_every_value_of_the_root_symbol_stays_verified(tmp_path):
    got = _run(tmp_path, IMPLICIT + _statement("m", r"\Omega_h + 1 > \Omega_h", "{}", "VERIFIED")
               .replace("derive = {}\n", ""), PAPER + EQUATION)
    assert got["m"][0] == "VERIFIED", got


@pytest.mark.parametrize("assume, expected", [("T_1 > T_2", "VERIFIED"), ("T_1 < T_2", "UNDECIDED")])
def test_the_assumptions_are_taken_at_the_same_values(tmp_path, assume, expected):
    # T1 = 4 > T2 = 1 at the values: the assumption holds there, or leaves the claim vacuous
    extra = f"assume = ['{assume}']"
    got = _run(tmp_path, _statement("s", r"\Omega_h < \Omega_0", "{ Omegah = %s }" % AT_EXAMPLE, expected, extra)
               + _monotone("m", r"\Omega_h", "decreasing", "{ Omegah = %s }" % FREQ, extra=extra + "\n" + VALUES,
                           expected=expected))
    assert (got["s"][0], got["m"][0]) == (expected, expected), got


def test_an_assumption_free_of_the_variable_is_a_hypothesis_of_a_closed_form_between(tmp_path):
    # Omega_0 = 1/sqrt(T1 T2) decreases from T2 = 1 to T2 = 2 for every T1, so for T1 < 1 too:
    # the assumption restricts the parameters, it is no part of what is claimed (conjoined with
    # the comparison it was refuted at T1 = 2)
    claim = _monotone("dec", r"\Omega_h", "decreasing", '{ Omegah = { model = "ideal", quantity = "hb_frequency" } }',
                      extra="assume = ['T_1 < 1']", between='["1", "2"]').replace('over = "h"', 'over = "T2"')
    assert _run(tmp_path, claim)["dec"][0] == "VERIFIED"



@pytest.mark.parametrize("direction, between", [
    ("decreasing", None), ("increasing", None), ("independent", None),
    ("decreasing", '["1/50", "1/5"]'), ("increasing", '["1/50", "1/5"]'),  # (no independent between)
])
def test_a_declared_symbol_nothing_defines_is_no_constant_of_the_claim(tmp_path, direction, between):
    """A monotone claim on a declared symbol with no define or derive: as a free parameter it
    depends on nothing, which is no reading of the paper: UNDECIDED naming it, never REFUTED
    (d/dh = 0) nor VERIFIED ('does not depend on h')."""
    claim = _monotone("u", r"\Omega_h", direction, "{}", extra="", between=between, expected="UNDECIDED")
    claim = claim.replace("derive = {}\n", "")
    verdict, why = _run(tmp_path, claim)["u"]
    assert verdict == "UNDECIDED", why
    assert "Omegah itself, which nothing defines" in why, why
