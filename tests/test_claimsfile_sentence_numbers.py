"""A printed number that ends its sentence (``the ratio is 0.333.``) is a number: ``at =
{sentence = ..., number = 1}`` takes it, not the next number of the paragraph."""

import pytest

from dsm_symbolic.reading.latex.printed import NUMBER_IN_TEXT
from _claimsfile import run_paper

PAPER = r"""
The ratio of the two gains is %s
The other ratio is 0.25, which is smaller.
"""
HEAD = r"""
[symbols]
a = { assume = "positive", example = "1" }
"""
CLAIMS = r"""
[[claims]]
id = "r"
kind = "value"
at = { sentence = "The ratio of the two gains is", number = 1 }
exact = '\frac{1}{3}'
"""


@pytest.mark.parametrize("text, verdict", [
    ("0.333.", "VERIFIED"),          # the full stop ends the sentence, not the number
    ("0.333!", "VERIFIED"),
    (r"$3.33\cdot10^{-1}$.", "VERIFIED"),  # an equivalent spelling keeps the verdict
    ("0.334.", "REFUTED"),           # a false edit of the digits is seen
])
def test_a_number_ending_its_sentence_is_read(tmp_path, text, verdict):
    out = run_paper(tmp_path, PAPER % text, HEAD, CLAIMS)
    assert out["r"].verdict.value == verdict
    assert "0.25" not in out["r"].outcome.why


@pytest.mark.parametrize("text, numbers", [
    ("is 0.01199.", ["0.01199"]),
    ("is 1.2e-3. Then", ["1.2e-3"]),
    ("5 and 6.5, and 7.", ["5", "6.5", "7"]),
    ("version 1.2.3 and v1.2", []),   # a dotted version or a name is no number
])
def test_numbers_in_text(text, numbers):
    assert [m.group() for m in NUMBER_IN_TEXT.finditer(text)] == numbers


PERCENT_CLAIMS = CLAIMS.replace(r"\frac{1}{3}", r"\frac{1}{20}")


@pytest.mark.parametrize("text, verdict", [
    (r"5\%.", "VERIFIED"),
    (r"5\,\%.", "VERIFIED"),     # a thin space before the sign: still a percentage, not the bare 5
    (r"5~\%.", "VERIFIED"),
    (r"5\;\%.", "VERIFIED"),
    (r"0.05.", "VERIFIED"),      # an equivalent spelling
    (r"\SI{5}{\percent}.", "VERIFIED"),
    (r"\num{5}\%.", "VERIFIED"),   # siunitx's number with the sign after it: a percentage too
    (r"\num{5}\,\%.", "VERIFIED"),
    (r"6\,\%.", "REFUTED"),      # a false edit
])
def test_a_percentage_is_read_with_its_sign_whatever_the_space_before_it(tmp_path, text, verdict):
    out = run_paper(tmp_path, PAPER % text, HEAD, PERCENT_CLAIMS)
    assert out["r"].verdict.value == verdict, out["r"].outcome.why
