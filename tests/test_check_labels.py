"""``dsm check --label``: a comma-separated list and the option repeated select those claims; an
unknown or empty label is a one-line error naming it (exit code 2)."""

import json

import pytest

from dsm_symbolic.cli import main

PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation} (a + b)^2 = a^2 + 2ab + b^2 \label{eq:one} \end{equation}
\begin{equation} (a - b)^2 = a^2 - 2ab + b^2 \label{eq:two} \end{equation}
\begin{equation} (a + b)(a - b) = a^2 - b^2 \label{eq:three} \end{equation}
\end{document}
"""

CLAIMS = """
[symbols]
a = "real"
b = "real"
""" + "".join(f'[[claims]]\nid = "{i}"\nkind = "identity"\nat = "eq:{i}"\n' for i in ("one", "two", "three"))


def _check(capsys, tmp_path, *args):
    (tmp_path / "p.tex").write_text(PAPER)
    (tmp_path / "p.claims.toml").write_text(CLAIMS)
    code = main(["check", str(tmp_path / "p.tex"), "--json", "--workers", "1", "--no-timings", *args])
    out, err = capsys.readouterr()
    return code, (json.loads(out) if out.strip() else None), err


def _ids(doc):
    return sorted(r["id"] for r in doc["claims"])


def test_a_comma_separated_list_selects_those_claims(capsys, tmp_path):
    code, doc, _ = _check(capsys, tmp_path, "--label", "one, three")
    assert code == 0 and _ids(doc) == ["one", "three"]


def test_the_option_repeated_and_mixed_with_a_list(capsys, tmp_path):
    code, doc, _ = _check(capsys, tmp_path, "--label", "two", "--label", "one,three")
    assert code == 0 and _ids(doc) == ["one", "three", "two"]


def test_an_unknown_label_is_named_alone(capsys, tmp_path):
    code, doc, err = _check(capsys, tmp_path, "--label", "one,nope")
    assert code == 2 and doc is None
    line = err.strip()
    assert "\n" not in line and "'nope'" in line and "'one,nope'" not in line, err


def test_an_empty_label_is_an_error(capsys, tmp_path):
    try:
        code = main(["check", str(tmp_path / "p.tex"), "--label", "one,,two"])
    except SystemExit as exc:
        code = exc.code
    assert code == 2 and "empty label" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [["coq", "--only"], ["figures", "--only"], ["mutants", "--claim"]])
def test_the_other_id_options_take_lists_and_refuse_an_empty_id(argv, capsys):
    from dsm_symbolic.cli import build_parser

    p = build_parser()
    cmd, opt = argv
    ns = p.parse_args([cmd, "proofs/paper/paper.tex", opt, "a,b", opt, "c"])
    assert getattr(ns, opt.lstrip("-")) == ["a", "b", "c"]
    with pytest.raises(SystemExit) as e:
        p.parse_args([cmd, "proofs/paper/paper.tex", opt, "a,,b"])
    assert e.value.code == 2 and f"argument {opt}: an empty id in 'a,,b'" in capsys.readouterr().err
