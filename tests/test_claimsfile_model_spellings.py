"""A model's expressions in a claims file may write a declared symbol as the paper prints it
(its ``latex`` spelling, ``T_e`` for the symbol ``Te``)."""

from dsm_symbolic.cli import main

PAPER = r"""\documentclass{article}
\begin{document}
The relay sees
\begin{equation}
  W(s) = \frac{k}{s(T_e s + 1)^%s} . \label{eq:W}
\end{equation}
\end{document}
"""
CLAIMS = r"""[symbols]
Te = { assume = "positive", latex = 'T_e', example = "1" }
k = { assume = "positive", example = "2" }

[models.m]
loop = { transfer_function = '\frac{k}{s(%s s + 1)^2}' }
nonlinearity = { kind = "relay", amplitude = "1" }

[[claims]]
id = "W"
kind = "transfer_function"
at = "eq:W"
model = "m"
input = "feedback"
define = "W"
"""


def test_a_model_may_spell_a_symbol_as_the_paper_prints_it(tmp_path, capsys):
    spelling = "T_e"
    for power, verdict in (("2", "1 VERIFIED"), ("3", "1 REFUTED")):
        (tmp_path / "p.tex").write_text(PAPER % power)
        (tmp_path / "p.claims.toml").write_text(CLAIMS % spelling)
        main(["check", str(tmp_path / "p.tex"), "--no-timings"])
        out = capsys.readouterr()
        assert "1 claims from" in out.out and verdict in out.out, out.out + out.err


def test_an_undeclared_spelling_is_still_unknown(tmp_path, capsys):
    (tmp_path / "p.tex").write_text(PAPER % "2")
    (tmp_path / "p.claims.toml").write_text(CLAIMS % "T_m")
    assert main(["check", str(tmp_path / "p.tex")]) == 2
    assert "unknown symbol T_m" in capsys.readouterr().err
