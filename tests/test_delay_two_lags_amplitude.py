"""The HB amplitude of a relay around a delayed loop with two lags, decided in seconds.

With ``T1`` eliminated through the frequency equation, ``printed^2 - derived^2`` is a large
rational function of ``cos(Omega tau)`` and ``sin(Omega tau)``; built in a sparse fraction
field after the half-angle substitution it is 0 at once
(:func:`dsm_symbolic.decision.exact.exponentials._zero_by_half_angle`), and the search for a
point where the sides differ certifies the branch conditions in arb, not by SymPy's
assumptions.  A wrong amplitude (the factor ``4`` missing) is still refuted.
"""

import resource

import pytest
import sympy as sp

from _claimsfile import run_paper
from dsm_symbolic.decision.exact.exponentials import _zero_by_half_angle, zero_in_exponentials

HEAD = r"""
[paper]
imaginary_unit = "j"

[symbols]
km = { assume = "positive", latex = 'k_m', example = "5" }
T1 = { assume = "positive", example = "1/10" }
T2 = { assume = "positive", example = "1/50" }
U = { assume = "positive", example = "1" }
taud = { assume = "positive", latex = '\tau_d', example = "3/250" }
Omega_d = { assume = "positive", latex = '\Omega_{\mathrm{d}}' }
X0d = { assume = "positive", latex = 'X_{0,\mathrm{d}}' }

[models.delay]
loop = { transfer_function = '\frac{k_m}{s(T_1 s + 1)(T_2 s + 1)}', delay = "taud" }
nonlinearity = { kind = "relay", amplitude = "U" }
"""

CLAIM = r"""
[[claims]]
id = "a"
kind = "hb_amplitude"
at = "eq:Xd"
model = "delay"
frequency = '\Omega_{\mathrm{d}}'
"""

TRUE = r"\dfrac{4 U k_m}{\pi\Omega_{\mathrm{d}}\sqrt{(1 + \Omega_{\mathrm{d}}^2 T_1^2)(1 + \Omega_{\mathrm{d}}^2 T_2^2)}}"


def _paper(rhs):
    return ("The amplitude at that frequency is\n\\begin{equation}\n  X_{0,\\mathrm{d}} = " + rhs
            + " . \\label{eq:Xd}\n\\end{equation}\n")


def _cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


@pytest.mark.parametrize("rhs, expected", [
    (TRUE, "VERIFIED"),
    (TRUE.replace("4 U k_m", "U k_m"), "REFUTED"),
])
def test_the_delayed_amplitude_is_decided_in_seconds(tmp_path, rhs, expected):
    t0 = _cpu()
    r = run_paper(tmp_path, _paper(rhs), HEAD, CLAIM)["a"]
    assert r.verdict.value == expected, r.outcome.why
    assert _cpu() - t0 < 30, "the decision should take seconds, not the claim budget"


def test_the_half_angle_identity_is_exact():
    u, a, b = sp.symbols("u a b", positive=True)
    assert _zero_by_half_angle(sp.cos(u) ** 2 + sp.sin(u) ** 2 - 1) is True
    assert _zero_by_half_angle(a / (b + a * sp.sin(u)) - a * (b - a * sp.sin(u)) / (b**2 - a**2 * sp.sin(u) ** 2)) is True
    assert _zero_by_half_angle(sp.cos(u) ** 2 - sp.sin(u) ** 2 - 1) is False   # cos 2u, not 1
    assert _zero_by_half_angle(sp.cos(2 * u) - 2 * sp.cos(u) ** 2 + 1) is None   # two arguments
    assert zero_in_exponentials(sp.cos(2 * u) - 2 * sp.cos(u) ** 2 + 1)          # the general path
