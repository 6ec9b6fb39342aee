"""A counterexample is re-evaluated on a second, independent parse of the printed LaTeX (SymPy's
Lark grammar), so one reader's bug cannot make a REFUTED alone: confirmed, the verdict stands and
says so; the readers disagree, UNDECIDED; the second parser cannot read the text, the verdict
stands with the reason.  The second parser only ever sees normalised text."""

import re

import pytest
import sympy as sp

from _claimsfile import run_paper
from dsm_symbolic.reading.claimsfile import mathtext
from dsm_symbolic.reading.claimsfile.second import CONFIRMED
from dsm_symbolic.reading.latex import second_reader as R

PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  K(\mu + 1) = K\mu + 2K \label{eq:false}
\end{equation}
\begin{equation}
  K(\mu + 1) = K\mu + K \label{eq:true}
\end{equation}
\begin{equation}
  K\mu^{\top} = 2 K \mu \label{eq:bars}
\end{equation}
\begin{equation}
  \left(\tilde\omega + \omega_{\mathrm{p}}\right)^{2} \Big/ K = \frac{\tilde\omega^2 + \omega_{\mathrm{p}}^2}{K} \label{eq:names}
\end{equation}
\end{document}
"""

HEAD = r"""
[symbols]
mu = "positive"
K = "positive"
omegat = { assume = "positive", latex = '\tilde\omega' }
omegap = { assume = "positive", latex = '\omega_{\mathrm{p}}' }
"""


def _claim(cid, at, expected):
    return f'[[claims]]\nid = "{cid}"\nkind = "identity"\nat = "{at}"\nexpected = "{expected}"\nreason = "r"\n'


def test_a_refuted_identity_is_confirmed_by_the_second_reading(tmp_path):
    r = run_paper(tmp_path, PAPER, HEAD, _claim("f", "eq:false", "REFUTED"))["f"]
    assert str(r.verdict) == "REFUTED" and r.outcome.counterexample
    assert r.outcome.extra["second_reading"] == CONFIRMED == "confirmed (sympy lark)"


def test_a_misreading_of_the_project_alone_cannot_refute(tmp_path, monkeypatch):
    # the project's reader is made to misread the right side of a true identity (K mu + 2K for
    # K mu + K): it refutes, the second reading makes the sides equal at its counterexample
    chain = mathtext.Notation.chain

    def misread(self, text, where, *, check=True):
        ch = chain(self, text, where, check=check)
        if r"K\mu + K" in text:
            K, mu = self.symbols["K"], self.symbols["mu"]
            ch.parts = list(ch.parts[:-1]) + [K * mu + 2 * K]
        return ch

    monkeypatch.setattr(mathtext.Notation, "chain", misread)
    r = run_paper(tmp_path, PAPER, HEAD, _claim("t", "eq:true", "UNDECIDED"))["t"]
    assert str(r.verdict) == "UNDECIDED"
    assert r.outcome.extra["as_read"] == "REFUTED" and r.outcome.extra["counterexample_as_read"]
    assert r.outcome.counterexample is None
    assert r.outcome.extra["second_reading"].startswith("disagree: the project reads part 2 as")
    assert "sides are equal there" in r.outcome.why



def test_a_function_of_a_product_is_read_as_papers_write_it(tmp_path):
    # the issue's \cos\theta\omega: a bare argument runs over the names juxtaposed after it
    # (\sin\omega t is sin(omega t)), as SymPy's grammar reads it too, so the printed
    # \cos\mu K = \cos(\mu K) holds (it was read cos(mu) K, and UNDECIDED by the disagreement);
    # a space ends the argument: \cos\mu\,K = K\cos\mu is cos(mu) K on both sides
    paper = PAPER.replace(r"K(\mu + 1) = K\mu + K \label{eq:true}", r"\cos\mu K = \cos(\mu K) \label{eq:true}")
    r = run_paper(tmp_path, paper, HEAD, _claim("c", "eq:true", "VERIFIED"))["c"]
    assert str(r.verdict) == "VERIFIED", r.outcome.why
    paper = PAPER.replace(r"K(\mu + 1) = K\mu + K \label{eq:true}", r"\cos\mu\,K = K\cos\mu \label{eq:true}")
    r = run_paper(tmp_path, paper, HEAD, _claim("c", "eq:true", "VERIFIED"))["c"]
    assert str(r.verdict) == "VERIFIED", r.outcome.why
    paper = PAPER.replace(r"K(\mu + 1) = K\mu + K \label{eq:true}", r"\cos\mu K = K\cos(\mu) \label{eq:true}")
    r = run_paper(tmp_path, paper, HEAD, _claim("c", "eq:true", "REFUTED"))["c"]
    assert str(r.verdict) == "REFUTED", r.outcome.why

def test_text_the_second_parser_cannot_read_keeps_the_verdict_with_the_reason(tmp_path):
    r = run_paper(tmp_path, PAPER, HEAD, _claim("b", "eq:bars", "REFUTED"))["b"]
    assert str(r.verdict) == "REFUTED"
    assert r.outcome.extra["second_reading"].startswith("second reading unavailable: \\top")


def test_the_second_parser_sees_only_normalised_text(tmp_path, monkeypatch):
    seen = []
    parser, tr = R._parser()

    class Spy:
        def parse(self, text):
            seen.append(text)
            return parser.parse(text)

    monkeypatch.setattr(R, "_PARSER", [(Spy(), tr)])
    wrong = PAPER.replace(r"{\tilde\omega^2 + \omega_{\mathrm{p}}^2}{K}", r"{\tilde\omega^2 + 3\omega_{\mathrm{p}}^2}{K}")
    r = run_paper(tmp_path, wrong, HEAD, _claim("n", "eq:names", "REFUTED"))["n"]
    assert str(r.verdict) == "REFUTED" and r.outcome.extra["second_reading"] == CONFIRMED
    assert len(seen) == 2
    for text in seen:
        commands = set(re.findall(r"\\([A-Za-z]+)", text))
        assert commands <= R._KEEP, commands   # no \tilde, \mathrm, \left, \Big, \label
        bare = re.sub(r"\\[A-Za-z]+", "", re.sub(r"[QF]_\{[a-z]+\}", "", text))
        assert not re.search(r"[A-Za-z]", bare), text  # every letter is a fresh name's


@pytest.mark.parametrize("latex, why", [
    (r"\myop{K} + 1", r"\myop"),               # a paper's macro: never guessed at
    (r"\hat K + 1", r"\hat"),                   # an accent outside a declared name
    (r"K + x", "'x'"),                          # a letter no declaration spells
    (r"\text{for all } K", r"\text"),
])
def test_normalise_refuses_what_it_does_not_know(latex, why):
    with pytest.raises(R.Unavailable, match=re.escape(why)):
        R.normalise(latex, {"K": sp.Symbol("K")})


def test_a_symbol_before_parentheses_is_a_factor_and_a_defined_function_is_applied():
    K, x = sp.symbols("K x")
    W = sp.Function("W")
    text, names, calls = R.normalise(r"K(x + 1) + W(x)", {"K": K, "x": x}, {"W": W})
    assert R.read(text, names, calls) == [K * (x + 1) + W(x)]
    text, names, calls = R.normalise(r"\frac{\Gamma(5/4)}{\Gamma(7/4)}", {}, {r"\Gamma": sp.gamma})
    assert R.read(text, names, calls) == [sp.gamma(sp.Rational(5, 4)) / sp.gamma(sp.Rational(7, 4))]


def test_spellings_match_as_the_paper_writes_them():
    w, wp, k1 = sp.symbols("omegat omegap k_1")
    spell = {r"\tilde\omega": w, r"\omega_p": wp, "k_1": k1}
    for latex in (r"\tilde{\omega} + \omega_{\mathrm{p}} k_{1}", r"\tilde \omega+\omega_p k_1"):
        for sp_ in (spell, {r"\tilde{\omega}": w, r"\omega_{\mathrm{p}}": wp, "k_{1}": k1}):
            text, names, calls = R.normalise(latex, sp_)
            assert R.read(text, names, calls) == [w + wp * k1]
    with pytest.raises(R.Unavailable):       # k_{12} is not k_1 followed by 2
        R.normalise(r"k_{12}", spell)


def test_values_are_compared_exactly_or_with_a_margin():
    x = sp.Symbol("x")
    assert R.agree_at(x + 1, x + 1, {}) is True
    assert R.agree_at(x**2, x, {"x": "1"}) is True
    assert R.agree_at(x**2, x, {"x": "2"}) is False
    assert R.agree_at(sp.sqrt(x) * sp.sqrt(x), x, {"x": "3"}) is True
    assert R.agree_at((1 + sp.sqrt(x))**2, 3 + 2 * sp.sqrt(x), {"x": "2"}) is True
    assert R.agree_at(sp.sqrt(x) + sp.Rational(1, 10**50), sp.sqrt(x), {"x": "2"}) is False  # exact
    close = sp.Rational(int(sp.sqrt(2).evalf(80) * 10**70), 10**70)
    assert R.agree_at(sp.sqrt(x), close, {"x": "2"}) is None      # within the margin, not shown equal
    assert R.agree_at(sp.sqrt(x), close + sp.Rational(1, 10**20), {"x": "2"}) is False
    assert R.agree_at(x, x + 1, {}) is None       # the point does not fix x


LINT_PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
\frac{\tilde\omega_{\mathrm{p}}}{k_1} (x + 1) = \frac{\tilde\omega_{\mathrm{p}} x}{k_1} + \frac{\tilde\omega_{\mathrm{p}}}{k_1} = \frac{2\tilde\omega_{\mathrm{p}} x}{k_1}
\end{equation}
\end{document}
"""


def test_a_refuted_lint_step_is_confirmed_by_the_second_reading(tmp_path):
    from dsm_symbolic.verdicts.lint import REFUTED, lint_file

    (tmp_path / "p.tex").write_text(LINT_PAPER)
    steps = lint_file(tmp_path / "p.tex").steps
    refuted = [s for s in steps if s.verdict == REFUTED]
    assert len(refuted) == 1 and "confirmed by a second reading (sympy lark)" in refuted[0].method


def test_a_lint_step_the_readers_read_differently_is_not_checkable():
    from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED
    from dsm_symbolic.verdicts.lint.judge import Verdict
    from dsm_symbolic.verdicts.lint.second import checked

    a = sp.Symbol("a")
    # lint's reader made to read "a + 2a" as 2a: refuted at a = 2; the second reading, 3a, is
    # the right side there
    v = checked(Verdict(REFUTED, "r", "exact", {"a": "2"}), "a + 2a", "3a", 2 * a, 3 * a, lambda e: e)
    assert v.verdict == NOT_CHECKABLE and "readers disagree" in v.reason
    # a misreading under which the step is still false keeps it refuted
    v = checked(Verdict(REFUTED, "r", "exact", {"a": "2"}), "a + a", "3a", a, 3 * a, lambda e: e)
    assert v.verdict == REFUTED and "sides differ under both" in v.method
    v = checked(Verdict(REFUTED, "r", "exact", {"a": "2"}), r"a^{\top}", "3a", a, 3 * a, lambda e: e)
    assert v.verdict == REFUTED and "second reading unavailable: \\top" in v.method


def test_real_parts_brace_groups_and_rows_of_equations():
    w = sp.Symbol("omega", positive=True)
    G = sp.Function("G")
    re_ = lambda a: sp.re(a, evaluate=False)  # noqa: E731
    text, names, calls = R.normalise(r"\Re\{G(i\omega)\} + \left\lvert \omega \right\rvert",
                                     {r"\omega": w, "i": sp.I}, {r"\Re": re_, "G": G})
    assert R.read(text, names, calls) == [re_(G(sp.I * w)) + w]
    text, names, calls = R.normalise(r"\omega = 1 , \qquad \omega^2 = 1 .", {r"\omega": w})
    rows = [[R.read(t, names, calls) for t in R.split_parts(p)] for p in R.split_equations(text)]
    assert rows == [[[w], [1]], [[w**2], [1]]]


def test_a_spelling_of_two_symbols_is_not_read():
    a, b = sp.symbols("k1 k_1")
    table = R.spelling_table([("k_{1}", a), ("k_{1}", b), ("x", a)])
    assert table == {"x": a}
    with pytest.raises(R.Unavailable):
        R.normalise("k_1 + x", table)


def test_digits_apart_are_not_read():
    # 65\,536 is a digit group to one reader and a product to another
    with pytest.raises(R.Unavailable, match="digits separated"):
        R.normalise(r"65\,536 = 2^{16}", {})


def test_a_refuted_comparison_of_numbers_is_re_read_in_lint(tmp_path):
    from dsm_symbolic.verdicts.lint import REFUTED, lint_file

    (tmp_path / "p.tex").write_text("\\documentclass{article}\\begin{document}\n"
                                    "\\begin{equation} \\frac{1}{3} + \\frac{1}{6} = \\frac{2}{3} \\end{equation}\n"
                                    "\\end{document}\n")
    steps = [s for s in lint_file(tmp_path / "p.tex").steps if s.verdict == REFUTED]
    assert len(steps) == 1 and "confirmed by a second reading (sympy lark)" in steps[0].method


def test_products_read_alike_without_loading_sympy_physics_quantum():
    # SymPy's rule for juxtaposition loads sympy.physics.quantum (a third of a second) only to
    # ask whether a ket stands before a bra; the reader's readings are the same without it
    import subprocess
    import sys

    code = r"""
import sys
import sympy as sp
from dsm_symbolic.reading.latex import second_reader as R
K, x = sp.symbols("K x")
cases = [r"K(x + 1) + 2x", r"\frac{K x^2 (x + 1)}{2 K}", r"x^2 K \sqrt{2} x"]
def readings():
    return [R.read(*R.normalise(t, {"K": K, "x": x})) for t in cases]
before = readings()
assert "sympy.physics.quantum" not in sys.modules
import sympy.physics.quantum
assert readings() == before, (readings(), before)
print(before)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr[-2000:]


def test_the_transformer_loaded_from_its_file_reads_as_the_one_from_its_package():
    # the reader executes SymPy's transformer from its file (its package would build SymPy's own
    # parser, unused, at import); the readings are those of the package's transformer
    import subprocess
    import sys

    code = r"""
import sys
import sympy as sp
from dsm_symbolic.reading.latex import second_reader as R
K, x = sp.symbols("K x")
W = sp.Function("W")
cases = [r"K(x + 1) + W(x)", r"\frac{K x^2 (x + 1)}{2 K} - 0.25", r"\sqrt{x} K^{2} |x|", r"\frac{1}{K}(\frac{1}{9} - 1)"]
def readings():
    return [R.read(*R.normalise(t, {"K": K, "x": x}, {"W": W})) for t in cases]
private = readings()
assert "sympy.parsing.latex" not in sys.modules and "sympy.parsing.latex.errors" not in sys.modules
import sympy.parsing.latex.lark
R._PARSER.clear()
assert readings() == private
assert R._parser()[1].__class__.__mro__[1] is sympy.parsing.latex.lark.TransformToSymPyExpr
print(private)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr[-2000:]
