"""One run lists every refusal of a claims file, as a compiler lists its errors: a schema
error in one claim, a missing label in another and an undeclared symbol in a third are
reported together, one line each, exit code 2."""

import pytest

from dsm_symbolic.reading.claimsfile.build import compile_file
from dsm_symbolic.reading.claimsfile.schema import Refusals
from dsm_symbolic.cli import main

PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  (\mu + 1)^2 = \mu^2 + 2\mu + 1 \label{eq:sq}
\end{equation}
\begin{equation}
  \mu q = q\mu \label{eq:q}
\end{equation}
\end{document}
"""

HEAD = '[symbols]\nmu = "positive"\nnu = "sometimes"\n'

CLAIMS = """
[[claims]]
id = "ok"
kind = "identity"
at = "eq:sq"
[[claims]]
id = "nolabel"
kind = "identity"
at = "eq:nosuch"
[[claims]]
id = "badkey"
kind = "identity"
at = "eq:sq"
colour = "red"
[[claims]]
id = "undeclared"
kind = "identity"
at = "eq:q"
"""


def _files(tmp_path, head=HEAD, claims=CLAIMS):
    (tmp_path / "p.tex").write_text(PAPER)
    (tmp_path / "p.claims.toml").write_text(head + claims)
    return tmp_path / "p.tex", tmp_path / "p.claims.toml"


def test_schema_refusals_are_listed_together(tmp_path):
    with pytest.raises(Refusals) as info:
        compile_file(*_files(tmp_path))
    msgs = info.value.messages
    assert len(msgs) == 2
    assert msgs[0].startswith("symbols.nu.assume: unknown assumption")
    assert msgs[1].startswith("claim badkey: unknown key colour")


def test_reading_refusals_are_listed_together(tmp_path):
    head = HEAD.replace('nu = "sometimes"\n', "")
    claims = CLAIMS.replace('colour = "red"\n', "")
    with pytest.raises(Refusals) as info:
        compile_file(*_files(tmp_path, head, claims))
    msgs = info.value.messages
    assert len(msgs) == 2
    assert msgs[0] == "claim nolabel: label eq:nosuch is not in the paper"
    assert msgs[1].startswith("claim undeclared, row 1: symbol q is not declared")


def test_the_command_prints_one_line_per_refusal_and_exits_2(tmp_path, capsys):
    tex, claims = _files(tmp_path)
    assert main(["check", str(tex), "--claims", str(claims)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == "dsm check: 2 refusals"
    assert all(line.startswith("dsm check: error: ") for line in err[:-1]) and len(err) == 3
    assert "Traceback" not in "".join(err)


def test_a_single_refusal_is_one_line_as_before(tmp_path, capsys):
    head = HEAD.replace('nu = "sometimes"\n', "")
    claims = CLAIMS.replace('colour = "red"\n', "").replace('at = "eq:nosuch"', 'at = "eq:sq"')
    tex, path = _files(tmp_path, head, claims)
    assert main(["check", str(tex), "--claims", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "symbol q is not declared" in err[0]
