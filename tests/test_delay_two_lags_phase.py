"""A phase condition with two lags, a sum of arc tangents
(:func:`dsm_symbolic.reading.claimsfile.freqbranch.decide_phase_sum`).

The loop ``k e^{-theta s}/(s (T1 s + 1)(T2 s + 1))`` behind a relay: ``G_sw = -G`` has the
argument ``pi/2 - theta w - arctan(T1 w) - arctan(T2 w)`` for ``w > 0``, and the relay balances
iff it is a multiple of ``2 pi``.  ``theta w + arctan(T1 w) + arctan(T2 w) = pi/2`` is the first
crossing (TRUE); ``= 5 pi/2`` the third (TRUE, a branch too); ``= pi`` puts ``G_sw`` on the
imaginary axis and ``= 3 pi/2`` on the negative real axis (no balance); a dropped lag or a
wrong sign is no constant multiple of the phase, refuted where the loop's frequency equation is
certified nonzero around a root of the printed one.
"""

import math

import pytest

from _claimsfile import run_paper

HEAD = r"""
[paper]
imaginary_unit = "j"

[symbols]
k = { assume = "positive", example = "5" }
T1 = { assume = "positive", example = "1/10" }
T2 = { assume = "positive", example = "1/50" }
c = { assume = "positive", example = "1" }
h = { assume = "positive", example = "1/100" }
theta = { assume = "positive", example = "3/250" }
Omega = { assume = "positive", latex = '\Omega' }

[models.d]
loop = { transfer_function = '\frac{k}{s(T_1 s + 1)(T_2 s + 1)}', delay = "theta" }
nonlinearity = { kind = "relay", amplitude = "c" }

[models.dh]
loop = { transfer_function = '\frac{k}{s(T_1 s + 1)(T_2 s + 1)}', delay = "theta" }
nonlinearity = { kind = "relay_hysteresis", amplitude = "c", hysteresis = "h" }
"""


def _claim(model="d"):
    return f"""
[[claims]]
id = "f"
kind = "hb_frequency"
at = "eq:freq"
model = "{model}"
variable = "Omega"
"""


def _paper(eq):
    return ("The delayed loop oscillates at the root of\n\\begin{equation}\n  " + eq
            + " . \\label{eq:freq}\n\\end{equation}\n")


LHS = r"\theta\Omega + \arctan(\Omega T_1) + \arctan(\Omega T_2)"


def test_the_first_crossing_of_the_example_is_a_zero_of_the_phase():
    # at the example values the printed root is where the loop's response is negative real
    k, T1, T2, th = 5, 0.1, 0.02, 0.012
    lo, hi = 1.0, 100.0
    for _ in range(80):
        mid = (lo + hi) / 2
        f = th * mid + math.atan(mid * T1) + math.atan(mid * T2) - math.pi / 2
        lo, hi = (lo, mid) if f > 0 else (mid, hi)
    G = k * complex(math.cos(th * lo), -math.sin(th * lo)) / (1j * lo * (1 + 1j * lo * T1) * (1 + 1j * lo * T2))
    assert abs(G.imag) < 1e-9 and G.real < 0 and f"{lo:.2f}" == "17.00"


@pytest.mark.parametrize("eq, expected", [
    (LHS + r" = \frac{\pi}{2}", "VERIFIED"),
    (r"\arctan(T_1\Omega) + \arctan(T_2\Omega) = \frac{\pi}{2} - \theta\Omega", "VERIFIED"),  # rearranged
    (r"2\theta\Omega + 2\arctan(\Omega T_1) + 2\arctan(\Omega T_2) = \pi", "VERIFIED"),      # doubled
    (LHS + r" = \frac{5\pi}{2}", "VERIFIED"),        # the third crossing: HB frequencies too
    (LHS + r" = \pi", "REFUTED"),                    # G_sw on the imaginary axis
    (LHS + r" = \frac{3\pi}{2}", "REFUTED"),         # G_sw < 0: no balance
    (r"\theta\Omega + \arctan(\Omega T_1) = \frac{\pi}{2}", "REFUTED"),                           # a lag dropped
    (r"\theta\Omega + \arctan(\Omega T_1) - \arctan(\Omega T_2) = \frac{\pi}{2}", "REFUTED"),     # a sign
])
def test_a_sum_of_arc_tangents_is_decided_on_its_branch(tmp_path, eq, expected):
    r = run_paper(tmp_path, _paper(eq), HEAD, _claim())["f"]
    assert r.verdict.value == expected, r.outcome.why
    if expected == "REFUTED":
        assert "a root of the printed equation that is no HB frequency" in r.outcome.why
        assert r.outcome.counterexample
    else:
        assert "arg G_sw" in r.outcome.why


def test_the_reason_of_a_wrong_branch_names_the_phase(tmp_path):
    r = run_paper(tmp_path, _paper(LHS + r" = \pi"), HEAD, _claim())["f"]
    assert "the loop's phase there is -pi/2, no multiple of 2 pi" in r.outcome.why, r.outcome.why


def test_a_hysteresis_relay_is_not_compared_by_phase(tmp_path):
    # the hysteresis adds the phase of -1/N(a): the delay-only condition is not that loop's; it
    # is refuted where the loop's own frequency equation is certified nonzero near its root
    r = run_paper(tmp_path, _paper(LHS + r" = \frac{\pi}{2}"), HEAD, _claim("dh"))["f"]
    assert r.verdict.value == "REFUTED", r.outcome.why
    assert "frequency equation is certified nonzero on that interval" in r.outcome.why


def test_without_a_root_to_refute_at_it_says_what_was_tried(tmp_path):
    # the left side is positive for Omega > 0: the printed equation has no positive root, so no
    # root refutes it, and no branch of the phase makes it the loop's
    r = run_paper(tmp_path, _paper(LHS + r" = -\frac{\pi}{2}"), HEAD, _claim())["f"]
    assert r.verdict.value == "UNDECIDED", r.outcome.why
    assert "no root of the printed equation was found" in r.outcome.why
    assert "one arctan per first-order lag" in r.outcome.why
    assert "no parameter occurs linearly" not in r.outcome.why
