"""Orbit values in prose (kind ``orbit_value``), read from the paper's own digits: the exact
relay orbit of ``1/(s (tau s + 1)^2)`` with ``K = 1`` has max|sigma| = 0.6583134 at ``tau = 1``
and the frequency 9.7800969 at ``tau = 0.1`` (numbers of the exact event-driven orbit)."""

import pytest

from dsm_symbolic.errors import DsmError
from _claimsfile import run_paper

PAPER = r"""
In simulation the chattering amplitude is %s and, with the faster actuator, its frequency is $\omega = %s$.

A second paragraph holds 3 more numbers: 1, 2.
"""
HEAD = r"""
[symbols]
tau = { assume = "positive", example = "1" }
K = { assume = "positive", example = "1" }
omega = "positive"

[models.m]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{(\tau s+1)^2}', manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay" }
"""
CLAIMS = """
[[claims]]
id = "a"
kind = "orbit_value"
at = { sentence = "the chattering amplitude is", number = 1 }
model = "m"
quantity = "orbit_amplitude"
expected = "%s"
reason = "as printed"

[[claims]]
id = "w"
kind = "orbit_value"
at = { sentence = "the chattering amplitude is", number = 2 }
model = "m"
quantity = "orbit_frequency"
values = { tau = "0.1" }
expected = "%s"
reason = "as printed"
"""


def _run(tmp_path, a, w, ea="VERIFIED", ew="VERIFIED"):
    out = run_paper(tmp_path, PAPER % (a, w), HEAD, CLAIMS % (ea, ew))
    return {k: r.verdict.value for k, r in out.items()}, out


def test_the_printed_prose_values_are_the_orbits(tmp_path):
    got, out = _run(tmp_path, "0.658", "9.780")
    assert got == {"a": "VERIFIED", "w": "VERIFIED"}
    assert "0.6583134" in out["a"].outcome.why


def test_equivalent_spellings_keep_the_verdict(tmp_path):
    got, _ = _run(tmp_path, r"$\num{6.58e-1}$", r"9.78\cdot10^{0}")
    assert got == {"a": "VERIFIED", "w": "VERIFIED"}


def test_an_edited_value_is_refuted(tmp_path):
    got, out = _run(tmp_path, "0.668", "9.880", "REFUTED", "REFUTED")
    assert got == {"a": "REFUTED", "w": "REFUTED"}
    assert "0.6583134" in out["a"].outcome.why


def test_a_discrepancy_within_ten_error_bounds_is_undecided(tmp_path):
    # 0.658313408 misses the enclosure 0.6583134058..0.6583134071 by less than ten bounds
    got, out = _run(tmp_path, "0.658313408", "9.780", "UNDECIDED")
    assert got["a"] == "UNDECIDED" and "10 times the error bound" in out["a"].outcome.why
    # and far away, at the same number of digits, it is refuted
    got, _ = _run(tmp_path, "0.658313508", "9.780", "REFUTED")
    assert got["a"] == "REFUTED"


@pytest.mark.parametrize("claim, message", [
    ('at = { sentence = "the chattering amplitude is", number = 3 }', "2 printed number.*not 3"),
    ('at = { sentence = "no such words", number = 1 }', "is not in the paper"),
    ('at = { sentence = "the chattering amplitude is", number = 1, latex = "1" }', "give sentence, not latex"),
    ('at = { sentence = "the chattering amplitude is", number = 0 }', "is not a position"),
])
def test_bad_locations_are_one_line_errors(tmp_path, claim, message):
    claims = (CLAIMS % ("VERIFIED", "VERIFIED")).replace(
        'at = { sentence = "the chattering amplitude is", number = 1 }', claim, 1)
    with pytest.raises(DsmError, match=message) as exc:
        run_paper(tmp_path, PAPER % ("0.658", "9.780"), HEAD, claims)
    assert "\n" not in str(exc.value)


def test_a_quantity_that_is_no_orbit_value_is_refused(tmp_path):
    claims = (CLAIMS % ("VERIFIED", "VERIFIED")).replace('"orbit_amplitude"', '"hb_amplitude"')
    with pytest.raises(DsmError, match="quantity: hb_amplitude is not one of orbit_amplitude"):
        run_paper(tmp_path, PAPER % ("0.658", "9.780"), HEAD, claims)


@pytest.mark.parametrize("printed, expected", [("1.414", "VERIFIED"), (r"$\num{1.414}$", "VERIFIED"),
                                               ("1.441", "REFUTED")])
def test_a_value_claim_reads_a_prose_number_too(tmp_path, printed, expected):
    paper = f"The gain is set to {printed} here.\n"
    claims = ('\n[[claims]]\nid = "g"\nkind = "value"\nat = { sentence = "The gain is set to", number = 1 }\n'
              f"exact = '\\sqrt{{2}}'\nexpected = \"{expected}\"\nreason = \"as printed\"\n")
    assert run_paper(tmp_path, paper, HEAD, claims)["g"].verdict.value == expected
