"""``dsm explain`` and the report of ``dsm check`` say why a refuted orbit cell is not searched.

The search simulates the loops of ``[smc]`` models with the unit relay, and amplitude cells
(``orbit_amplitude``) only: a table of a ``[loop]`` model, or a frequency cell, is left out, and
the message names the row, its model and the rule (it once said only "known: 0 cells").
"""

from __future__ import annotations

from dsm_symbolic import cli

PAPER = r"""\documentclass{article}
\begin{document}
The double integrator $\ddot\theta = b u_a$ through a second-order actuator, switched by a relay.
\begin{table}[h]
\begin{tabular}{ccc}
case & $\nu$ orbit & $a$ orbit \\
one & %s \\
\end{tabular}
\label{tab:orbit}
\end{table}
\end{document}
"""

SYMBOLS = """
[symbols]
b = { assume = 'positive', example = '2' }
c = { assume = 'positive', example = '2' }
zeta = { assume = 'positive', example = '1/2' }
varpi_n = { assume = 'positive', example = '20' }
M = { assume = 'positive', example = '1' }
"""

#: the relay alone, u = -M sign(theta' + c theta): exact orbit w = 18.8164..., max|sigma| = 0.143103...
LOOP = """
[models.relay]
loop = { A = [['0', '1', '0', '0'], ['0', '0', 'b', '0'], ['0', '0', '0', '1'], ['0', '0', '-\\varpi_n^2', '-2\\zeta\\varpi_n']], B = [['0'], ['0'], ['0'], ['\\varpi_n^2']], C = [['c', '1', '0', '0']] }
nonlinearity = { kind = "relay", amplitude = "M" }
"""

#: with the equivalent control: exact orbit w = 18.9668..., max|sigma| = 0.0792785...
SMC = """
[models.relay]
smc = { plant = '\\frac{b}{s^2}', actuator = '\\frac{\\varpi_n^2}{s^2 + 2\\zeta\\varpi_n s + \\varpi_n^2}', manifold = { kind = "static", c = ["c", "1"] }, K = "1" }
nonlinearity = { kind = "relay" }
"""

TABLE = """
[[claims]]
id = "tab"
kind = "table"
table = "tab:orbit"
model = "relay"
rows = [ { row = 2, name = "one" } ]
columns = [ { column = 2, name = "nu", quantity = "orbit_frequency" },
            { column = 3, name = "a", quantity = "orbit_amplitude" } ]
cells = %s
"""


def _paper(tmp_path, model, cells, row="18.82 & 0.1432"):
    (tmp_path / "paper.tex").write_text(PAPER % row)
    (tmp_path / "paper.claims.toml").write_text(SYMBOLS + model + TABLE % cells)
    return str(tmp_path / "paper.tex")


REFUTED_A = '{ "one:a" = { expected = "REFUTED", reason = "the orbit amplitude is 0.143103..." } }'


def test_explain_says_a_loop_model_is_not_searched(tmp_path, capsys):
    paper = _paper(tmp_path, LOOP, REFUTED_A)
    assert cli.main(["explain", paper, "tab:one:a"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert ("claim 'tab:one:a' is not searched: row one of table tab:orbit is of model relay, "
            "a [loop] model") in err
    assert "[smc] models with the unit relay only" in err
    assert cli.main(["explain", paper, "--all"]) == 2
    assert "a [loop] model" in capsys.readouterr().err


def test_the_report_line_says_why_no_cell_was_searched(tmp_path, capsys):
    paper = _paper(tmp_path, LOOP, REFUTED_A)
    rc = cli.main(["check", paper, "--workers", "1", "--report", str(tmp_path / "r" / "report.html"),
                   "--report-no-figures"])
    cap = capsys.readouterr()
    assert rc == 0, cap.out
    line = [x for x in cap.err.splitlines() if x.startswith("wrote ")][-1]
    assert "(0 refuted simulated cell(s) searched; 1 refuted orbit cell(s) not searched: tab:one:a: " in line
    assert "a [loop] model" in line


def test_explain_says_a_frequency_cell_is_not_searched(tmp_path, capsys):
    cells = '{ "one:nu" = { expected = "REFUTED", reason = "the orbit frequency is 18.9668..." } }'
    paper = _paper(tmp_path, SMC, cells)
    assert cli.main(["explain", paper, "tab:one:nu"]) == 2
    assert "is not searched: an orbit_frequency cell" in capsys.readouterr().err


def test_the_orbit_cells_of_a_transfer_function_plant_are_decided(tmp_path, capsys):
    # a plant b/s^2 given as a transfer function: its orbit is computed (it was UNDECIDED with a
    # NameError), w = 18.96685562, max|sigma| = 0.07927853359; the printed 0.07929 is refuted
    cells = '{ "one:a" = { expected = "REFUTED", reason = "max|sigma| is 0.0792785..., 0.07928" } }'
    for row, cells in (("18.97 & 0.07928", "{}"), ("18.97 & 0.07929", cells)):
        rc = cli.main(["check", _paper(tmp_path, SMC, cells, row), "--workers", "1"])
        out = capsys.readouterr().out
        assert "2/2 as expected" in out and rc == 0, out
