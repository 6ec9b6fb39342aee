r"""``dsm lint`` and ``dsm init`` read a letter in a math alphabet as a name of its own: a
function the paper defines as ``\mathcal{W}(s) = ...`` is applied where it is printed, beside a
plain ``W`` of its own; a bold name is never a product, and lint decides no product of bold
names (vectors or matrices); a draft names the function as the paper prints it."""

import pytest

from _lint import lint_text, show
from dsm_symbolic.reading.claimsfile.build import compile_file
from dsm_symbolic.reading.draft import draft_file
from dsm_symbolic.verdicts import registry as C
from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED

BODY = r"""
\section{Loop}
The loop and the plant are
\begin{equation}
  \mathcal{W}(s) = \frac{1}{s + 1} , \qquad W(s) = \frac{2}{s + 1} . \label{eq:W}
\end{equation}
On the imaginary axis, with $\mathrm{i}$ the imaginary unit and $s = \mathrm{i}\nu$,
\begin{equation}
  \mathcal{W}(\mathrm{i}\nu) = \frac{1}{1 + \mathrm{i}\nu} = \frac{1 - \mathrm{i}\nu}{1 + \nu^2} , \label{eq:Wiv}
\end{equation}
\begin{equation}
  \Re\{\mathcal{W}(\mathrm{i}\nu)\} = \frac{1}{1 + \nu^2} = \frac{1}{\nu^2 + 1} , \label{eq:re}
\end{equation}
\begin{equation}
  W(0) = 2\,\mathcal{W}(0) = 2 . \label{eq:zero}
\end{equation}
"""


def _steps(rep, label):
    return [s for s in rep.steps if s.label == label]


def test_a_calligraphic_function_is_defined_and_applied_apart_from_the_plain_one(tmp_path):
    rep = lint_text(tmp_path, BODY)
    defs = [s.reason for s in _steps(rep, "eq:W")]
    assert any("function Wcal(s) = 1/(s + 1)" in r for r in defs), show(rep)
    assert any("function W(s) = 2/(s + 1)" in r for r in defs), show(rep)
    for label in ("eq:Wiv", "eq:re", "eq:zero"):
        assert [s.verdict for s in _steps(rep, label)] == [VERIFIED, VERIFIED], show(rep)


@pytest.mark.parametrize("old, new, label", [
    (r"\frac{1 - \mathrm{i}\nu}{1 + \nu^2} , \label{eq:Wiv}", r"\frac{1 + \mathrm{i}\nu}{1 + \nu^2} , \label{eq:Wiv}", "eq:Wiv"),
    (r"\} = \frac{1}{1 + \nu^2} =", r"\} = \frac{2}{1 + \nu^2} =", "eq:re"),
    (r"W(0) = 2\,\mathcal{W}(0) = 2", r"W(0) = \mathcal{W}(0) = 2", "eq:zero"),   # W is not \mathcal{W}
])
def test_a_false_edit_through_the_calligraphic_function_is_refuted(tmp_path, old, new, label):
    assert old in BODY
    rep = lint_text(tmp_path, BODY.replace(old, new))
    assert REFUTED in [s.verdict for s in _steps(rep, label)], show(rep)


def test_an_equivalent_spelling_of_the_function_keeps_the_verdicts(tmp_path):
    body = BODY.replace(r"\mathcal{W}(\mathrm{i}\nu) = \frac", r"\mathcal W (\mathrm{i}\nu) = \frac")
    assert body != BODY
    rep = lint_text(tmp_path, body)
    assert [s.verdict for s in _steps(rep, "eq:Wiv")] == [VERIFIED, VERIFIED], show(rep)


@pytest.mark.parametrize("latex, verdicts", [
    (r"\mathbf{x} + \mathbf{y} = \mathbf{y} + \bm{x} = \boldsymbol{y} + \mathbf{x}", [VERIFIED] * 2),
    (r"\mathbf{x} + \mathbf{y} = \mathbf{y} + \mathbf{x} = 2\bm{x} + \mathbf{y}", [VERIFIED, REFUTED]),
    # an outer product need not commute; a square of a vector is no number
    (r"\mathbf{x}\mathbf{y} = \mathbf{y}\mathbf{x} = \mathbf{y}\bm{x}", [NOT_CHECKABLE] * 2),
    (r"\mathbf{x}^2 = \mathbf{x}\,\mathbf{x} = \bm{x}^2", [NOT_CHECKABLE] * 2),
])
def test_bold_names_are_names_and_their_products_are_not_decided(tmp_path, latex, verdicts):
    rep = lint_text(tmp_path, r"\begin{equation} %s \label{eq:v} \end{equation}" % latex)
    got = _steps(rep, "eq:v")
    assert [s.verdict for s in got] == verdicts, show(rep)
    assert all("printed bold" in s.reason for s in got if s.verdict == NOT_CHECKABLE)


PAPER = r"""\documentclass{article}
\begin{document}
\section{Harmonic balance}
The plant $\dot x = u_a$ is driven through the actuator $1/(\tau s + 1)^2$ by
$u = -K\sign(x)$. In negative feedback the relay sees
\begin{equation}
  W(s) = \frac{K}{s(\tau s + 1)^2} , \label{eq:W}
\end{equation}
and $1 + N(a)\,W(i\omega) = 0$ with $N(a) = 4/(\pi a)$ gives the frequency and amplitude
\begin{equation}
  \omega_p = \frac{1}{\tau} , \qquad \hat\sigma = \frac{2K\tau}{\pi} . \label{eq:hb}
\end{equation}
For $K = 1$ and $\tau = 0.02$ the chattering amplitude is $\hat\sigma = 0.0127$.
\end{document}
"""


def _drafted(tmp_path, paper):
    tmp_path.mkdir(exist_ok=True)
    tex, out = tmp_path / "p.tex", tmp_path / "p.claims.toml"
    tex.write_text(paper)
    out.write_text(draft_file(tex).toml())
    reg, ctx = compile_file(tex, out)
    return out.read_text(), {r.claim.id: str(r.verdict) for r in C.run(reg, ctx)}


def test_a_draft_of_a_calligraphic_loop_names_it_as_printed_and_checks_as_the_plain_one(tmp_path):
    plain_toml, plain = _drafted(tmp_path / "w", PAPER)
    font_toml, font = _drafted(tmp_path / "c", PAPER.replace("W(", r"\mathcal{W}("))
    assert "define = '\\mathcal{W}'" in font_toml and "define = 'W'" in plain_toml
    assert font == plain and set(font.values()) == {"VERIFIED"} and len(font) == 6
    # a false edit of the calligraphic loop is refuted in the draft's check
    _, edited = _drafted(tmp_path / "e", PAPER.replace("W(", r"\mathcal{W}(")
                         .replace(r"\hat\sigma = \frac{2K\tau}{\pi}", r"\hat\sigma = \frac{3K\tau}{\pi}"))
    assert "REFUTED" in edited.values()


def test_a_bold_name_and_the_plain_letter_are_two_names_for_lint(tmp_path):
    rep = lint_text(tmp_path, r"\begin{equation} \mathbf{x} + y = y + \mathbf{x} = y + x \label{eq:v} \end{equation}")
    got = _steps(rep, "eq:v")
    assert got[0].verdict == VERIFIED and got[1].verdict != VERIFIED, show(rep)
    assert "x, xbold" in got[1].reason


def test_a_font_letter_in_a_list_of_names_shares_the_condition(tmp_path):
    rep = lint_text(tmp_path, r"Let $\mathcal{K}, \tau > 0$. Then $|\mathcal{K}| = \mathcal{K}$.")
    assert [s.latex for s in rep.steps if s.role == "assumption"] == [r"\mathcal{K} > 0", r"\tau > 0"], show(rep)
    assert rep.steps[-1].verdict == VERIFIED and "Kcal > 0" in rep.steps[-1].reason, show(rep)
    # without the condition the step depends on a sign lint does not know
    rep = lint_text(tmp_path, r"Let $\tau > 0$. Then $|\mathcal{K}| = \mathcal{K}$.")
    assert rep.steps[-1].verdict == NOT_CHECKABLE, show(rep)


def test_a_font_function_of_s_applied_to_j_makes_j_the_imaginary_unit(tmp_path):
    body = (r"\begin{equation} \mathcal{W}(s) = \frac{1}{s + 1} . \label{eq:W} \end{equation}"
            r"\begin{equation} \mathcal{W}(j\nu) = \frac{1}{1 + j\nu} = \frac{1 - j\nu}{1 + \nu^2} . \label{eq:v} \end{equation}")
    assert [s.verdict for s in _steps(lint_text(tmp_path, body), "eq:v")] == [VERIFIED, VERIFIED]
    wrong = body.replace(r"\frac{1 - j\nu}{1 + \nu^2}", r"\frac{1 + j\nu}{1 + \nu^2}")
    assert REFUTED in [s.verdict for s in _steps(lint_text(tmp_path, wrong), "eq:v")]


@pytest.mark.parametrize("letter", [r"\mathsf{x}", r"\mathbb{A}", r"\mathcal{W}", r"\mathbf{x}"])
def test_a_refuted_step_in_a_font_name_is_confirmed_by_the_second_reading(tmp_path, letter):
    rep = lint_text(tmp_path, r"\begin{equation} %s + %s = 2%s = 3%s \label{eq:v} \end{equation}"
                    % ((letter,) * 4))
    got = _steps(rep, "eq:v")
    assert [s.verdict for s in got] == [VERIFIED, REFUTED], show(rep)
    assert "confirmed by a second reading" in got[1].method, got[1].method
