"""``dsm prove``: LaTeX in, verdict out, exit 0/1/3, and one line with exit 2 for bad input."""

import json

import pytest

from dsm_symbolic.cli import main


def _run(capsys, *argv):
    code = main(["prove", *argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_a_true_statement_exits_0_and_prints_the_verdict_and_certificate_summary(capsys):
    code, out, err = _run(capsys, r"2\tilde{f}^2 - 5\tilde{f} > 0", "--assume", r"\tilde{f} < 0")
    assert code == 0
    assert out.startswith("VERIFIED")
    assert "exact:" in out and "interval:" in out
    assert err == ""


def test_theorem2_exits_0_and_reports_the_closed_end(capsys):
    code, out, _ = _run(capsys, r"\left|\frac{2(\tilde{f}-1)}{(1-2\tilde{f})^{1/2}(2\tilde{f}^2-5\tilde{f}+2)}\right| < 1",
                        "--assume", r"\tilde{f} < 0")
    assert code == 0
    assert "ftilde -> 0" in out


def test_a_false_statement_exits_1_with_a_counterexample(capsys):
    code, out, _ = _run(capsys, r"\tilde{f} + \tilde{g} < 0 \Rightarrow |\tilde{g}| < |\tilde{f}|",
                        "--assume", r"\tilde{f} < 0")
    assert code == 1
    assert out.startswith("REFUTED")
    assert "counterexample: ftilde = " in out


def test_an_undecided_statement_exits_3(capsys):
    code, out, _ = _run(capsys, r"x^2 \neq 2")
    assert code == 3
    assert out.startswith("UNDECIDED")


def test_json_prints_the_whole_result(capsys):
    code, out, _ = _run(capsys, r"x^2 + 1 > 0", "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["verdict"] == "VERIFIED"
    assert set(doc["methods"]) == {"exact", "interval"}
    assert doc["certificate"]["exact"]["cells"]


def test_quiet_prints_nothing_but_keeps_the_exit_code(capsys):
    code, out, _ = _run(capsys, r"x^2 < 0", "--quiet")
    assert code == 1
    assert out == ""


def test_one_method_can_be_chosen(capsys):
    code, out, _ = _run(capsys, r"x^2 + 1 > 0", "--method", "exact", "--json")
    assert code == 0
    assert list(json.loads(out)["methods"]) == ["exact"]


@pytest.mark.parametrize("argv, needle", [
    ([r"x <"], "without a right-hand side"),
    ([r"x > 2 \Rightarrow \sin(x) < 1"], "sin"),  # an implication: outside the transcendental method
    ([r"x + y + z < 1", "--method", "exact"], "x, y, z"),
    ([r"x + 1"], "not a relation"),
    ([r"x > 0", "--assume", r"\frac{1}{"], "--assume"),
])
def test_bad_input_exits_2_with_one_line_naming_the_problem(capsys, argv, needle):
    code, out, err = _run(capsys, *argv)
    assert code == 2
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("dsm prove: error:")
    assert needle in lines[0]
    assert "Traceback" not in err


def test_a_transcendental_statement_is_decided_from_latex(capsys):
    code, out, _ = _run(capsys, r"\arcsin r > r\sqrt{1 - r^2}", "--assume", "0 < r", "--assume", "r < 1")
    assert code == 0 and out.startswith("VERIFIED") and "transcendental" in out
    code, out, _ = _run(capsys, r"\arcsin r < r\sqrt{1 - r^2}", "--assume", "0 < r", "--assume", "r < 1")
    assert code == 1 and out.startswith("REFUTED")
