"""The new kinds through a claims file: a printed describing function equal to the derived one
is VERIFIED only when the claim states the kind's domain (the three-level relay: ``a >= delta +
h``; below it ``N = 0``), as for the kinds with a threshold attribute."""

import pytest

from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.reading.claimsfile.build import compile_file

PAPER = r"""\documentclass{article}
\begin{document}
The three-level relay with dead zone $2h$ and hysteresis $h$ has
\begin{equation} N(a) = \frac{2M}{\pi a}\left(\sqrt{1 - \frac{9h^2}{a^2}} + \sqrt{1 - \frac{h^2}{a^2}}\right) - i \frac{4 M h}{\pi a^2} , \label{eq:N3} \end{equation}
\end{document}
"""

CLAIMS = r"""
[symbols]
h = { assume = "positive", example = "1/20" }
M = { assume = "positive", example = "1" }
a = "positive"

[models.tl]
loop = { transfer_function = '\frac{12}{s(s + 1)(s + 2)}' }
nonlinearity = { kind = "three_level_relay", amplitude = "M", dead_zone = "2h", hysteresis = "h" }

[[claims]]
id = "tl-df"
kind = "describing_function"
at = "eq:N3"
model = "tl"
"""


@pytest.mark.parametrize("assume,verdict", [("", "UNDECIDED"), ("assume = ['a \\ge 3h']\n", "VERIFIED"),
                                            ("assume = ['a > 3h']\n", "VERIFIED"),
                                            ("assume = ['a > 2h']\n", "UNDECIDED")])
def test_three_level_formula_is_verified_only_on_its_domain(tmp_path, assume, verdict):
    (tmp_path / "paper.tex").write_text(PAPER)
    (tmp_path / "claims.toml").write_text(CLAIMS + assume)
    reg, ctx = compile_file(tmp_path / "paper.tex", tmp_path / "claims.toml")
    (r,) = [r for r in C.run(reg, ctx) if r.claim.id == "tl-df"]
    assert str(r.verdict) == verdict
    if verdict == "UNDECIDED":
        assert "a >= 3*h" in r.outcome.why and "three_level_relay" in r.outcome.why
