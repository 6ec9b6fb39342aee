"""A printed frequency equation with an arc tangent, one branch of a delayed loop's
(:mod:`dsm_symbolic.reading.claimsfile.freqbranch`).

The loop ``k e^{-theta s}/(s (T s + 1))`` behind a relay: the frequency equation is
``k cos(theta w) - T w k sin(theta w) = 0`` with the balance ``sin(theta w) > 0`` (and ``T > 0``
puts ``theta w`` in a first quadrant, ``(2 n pi, 2 n pi + pi/2)``).  ``theta w + arctan(T w) = pi/2``
is ``T w = cot(theta w)`` with ``0 < theta w < pi``: the first crossing, TRUE.  With ``pi`` on the
right it is ``T w = -tan(theta w)``, never a zero of the loop's equation: at ``w = 1, theta = 2``,
``T = -tan 2 = 2.185`` it holds (``2 + arctan(2.185) = pi``) while ``cos 2 - T sin 2 = -2.40``.
"""

import math

import pytest

from _claimsfile import run_paper

HEAD = r"""
[paper]
imaginary_unit = "j"

[symbols]
k = { assume = "positive", example = "12.5" }
T = { assume = "positive", example = "0.04" }
c = { assume = "positive", example = "0.5" }
theta = { assume = "positive", example = "0.0127" }
Omega = { assume = "positive", latex = '\Omega' }

[models.hyd]
loop = { transfer_function = '\frac{k}{s(Ts+1)}', delay = "theta" }
nonlinearity = { kind = "relay", amplitude = "c" }
"""

CLAIM = """
[[claims]]
id = "f"
kind = "hb_frequency"
at = "eq:freq"
model = "hyd"
variable = "Omega"
"""


def _paper(eq):
    return ("The slow crossing is the root of\n\\begin{equation}\n  " + eq
            + " . \\label{eq:freq}\n\\end{equation}\n")


def test_the_numbers_of_the_docstring():
    T = -math.tan(2)
    assert f"{T:.3f}" == "2.185" and abs(2 + math.atan(T) - math.pi) < 1e-12
    assert f"{math.cos(2) - T * math.sin(2):.2f}" == "-2.40"


@pytest.mark.parametrize("eq, expected", [
    (r"\theta\Omega + \arctan(T\Omega) = \frac{\pi}{2}", "VERIFIED"),
    (r"\arctan(T\Omega) = \frac{\pi}{2} - \theta\Omega", "VERIFIED"),     # the same, rearranged
    (r"2\arctan(T\Omega) + 2\theta\Omega = \pi", "VERIFIED"),             # the same, doubled
    (r"\theta\Omega + \arctan(T\Omega) = \frac{5\pi}{2}", "VERIFIED"),    # the third crossing: HB too
    (r"\theta\Omega + \arctan(T\Omega) = \pi", "REFUTED"),
    (r"\theta\Omega + \arctan(T\Omega) = \frac{\pi}{4}", "REFUTED"),
    (r"\theta\Omega - \arctan(T\Omega) = \frac{\pi}{2}", "REFUTED"),
])
def test_an_arctan_equation_is_decided_on_its_branch(tmp_path, eq, expected):
    r = run_paper(tmp_path, _paper(eq), HEAD, CLAIM)["f"]
    assert r.verdict.value == expected, r.outcome.why
    if expected == "REFUTED":
        assert "a root of the printed equation that is no HB frequency" in r.outcome.why


def test_the_refuting_point_is_the_docstrings(tmp_path):
    r = run_paper(tmp_path, _paper(r"\theta\Omega + \arctan(T\Omega) = \pi"), HEAD, CLAIM)["f"]
    assert r.outcome.counterexample == {"Omega": "1", "k": "1", "theta": "2"}, r.outcome.why
    assert "T = -tan(2)" in r.outcome.why


def test_the_branch_outside_the_balance_is_refuted(tmp_path):
    # 3 pi/2: T w = cot(theta w) on (pi, 2 pi), the loop's equation, but T > 0 needs the third
    # quadrant, where sin(theta w) < 0: the relay does not balance; no root is an HB frequency
    r = run_paper(tmp_path, _paper(r"\theta\Omega + \arctan(T\Omega) = \frac{3\pi}{2}"), HEAD, CLAIM)["f"]
    assert r.verdict.value == "REFUTED", r.outcome.why
    assert "the loop does not balance there" in r.outcome.why


def test_the_sign_of_a_sine_on_the_range_is_exact():
    import sympy as sp

    from dsm_symbolic.reading.claimsfile.freqbranch import _trig_sign, invert_arctan, positive_on_region

    w, th, k = (sp.Symbol(n, positive=True) for n in ("w", "theta", "k"))
    g = sp.pi / 2 - th * w                                   # theta w in (0, pi)
    assert _trig_sign(sp.sin(th * w), g, w) == 1
    assert _trig_sign(sp.cos(th * w), g, w) == 0             # changes sign at pi/2
    assert _trig_sign(sp.sin(th * w + 1), g, w) == 0         # ends 1/pi off a multiple of pi: not rounded
    assert _trig_sign(sp.cos(th * w / 2), g, w) == 1            # theta w/2 in (0, pi/2)
    assert _trig_sign(sp.sin(th * w), 3 * sp.pi / 2 - th * w, w) == -1  # theta w in (pi, 2 pi)
    assert _trig_sign(sp.sin(th * w), sp.pi - th * w, w) == 0        # (pi/2, 3 pi/2): both signs
    assert positive_on_region(sp.StrictGreaterThan(k * sp.sin(th * w) / w, 0), g, w)
    assert not positive_on_region(sp.StrictGreaterThan(-k * sp.sin(th * w) / w, 0), g, w)
    # one arc tangent with a number for its coefficient, else not this form
    T = sp.Symbol("T", positive=True)
    assert invert_arctan(th * w + sp.atan(T * w) - sp.pi / 2) == (T * w, sp.pi / 2 - th * w)
    assert invert_arctan(sp.atan(w) + sp.atan(T * w)) is None
    assert invert_arctan(k * sp.atan(T * w) - 1) is None
