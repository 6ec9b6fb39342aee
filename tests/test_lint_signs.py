"""dsm lint with the paper's sign facts in equalities and limits with radicals, ``|.|`` and sign.

Each class: a true step is VERIFIED (never REFUTED), a false edit of it is never VERIFIED, an
equivalent rewrite keeps the verdict, and without the sign facts the step is not decided.
"""

from __future__ import annotations

import pytest

from dsm_symbolic.verdicts.lint import NOT_CHECKABLE, REFUTED, VERIFIED

from _lint import decided_as, last, lint_text, show

SIGNS = r"Let $T > 0$, $\mu > 0$, $K > 0$ and $\tau > 0$, and $f < 0$."


# (class, true display, false edit, equivalent rewrite)
EQUALITIES = [
    ("radical of a product",
     r"\frac{4K}{\pi}\,\frac{T\mu}{T + \mu}\cdot\frac{1}{\sqrt{T\mu}} = \frac{4K}{\pi}\,\frac{\sqrt{T\mu}}{T + \mu}",
     r"\frac{4K}{\pi}\,\frac{T\mu}{T + \mu}\cdot\frac{1}{\sqrt{T\mu}} = \frac{4K}{\pi}\,\frac{\sqrt{T}}{T + \mu}",
     r"\frac{4K\sqrt{T}\sqrt{\mu}}{\pi(T + \mu)} = \frac{4K T\mu}{\pi\sqrt{T\mu}(\mu + T)}"),
    ("absolute value",
     r"\left|-\frac{2K\tau}{\pi}\right| = \frac{2K\tau}{\pi}",
     r"\left|-\frac{2K\tau}{\pi}\right| = \frac{K\tau}{\pi}",
     r"\frac{2\tau K}{\pi} = \frac{|-2K\tau|}{\pi}"),
    ("negative name",
     r"\sqrt{f^2}\,\tau = -f\tau",
     r"\sqrt{f^2}\,\tau = f\tau",
     r"-\tau f = \tau\sqrt{f^2}"),
    ("sign of a name",
     r"\operatorname{sign}(K\tau)\,K = K",
     r"\operatorname{sign}(K\tau)\,K = -K",
     r"K\,\operatorname{sign}(\tau K) = K\operatorname{sign}(K)"),
]


def _display(body):
    return SIGNS + "\nThen\n\\begin{equation}\n" + body + "\n\\end{equation}\n"


@pytest.mark.parametrize("name,true,false,rewrite", EQUALITIES, ids=[c[0] for c in EQUALITIES])
def test_an_equality_under_the_sign_facts(tmp_path, name, true, false, rewrite):
    rep = lint_text(tmp_path, _display(true))
    assert last(rep).verdict == VERIFIED, show(rep)
    assert "sign facts" in last(rep).reason
    rep = lint_text(tmp_path, _display(false))
    assert last(rep).verdict != VERIFIED, show(rep)
    rep = lint_text(tmp_path, _display(rewrite))
    assert last(rep).verdict == VERIFIED, show(rep)


@pytest.mark.parametrize("name,true,false,rewrite", EQUALITIES, ids=[c[0] for c in EQUALITIES])
def test_without_the_sign_facts_it_is_not_decided(tmp_path, name, true, false, rewrite):
    rep = lint_text(tmp_path, "Then\n\\begin{equation}\n" + true + "\n\\end{equation}\n")
    assert last(rep).verdict == NOT_CHECKABLE, show(rep)


def test_a_nonzero_rest_is_never_refuted_by_the_sign_substitution(tmp_path):
    # false for the stated signs, but an equation for a new name: a result stated elsewhere
    rep = lint_text(tmp_path, _display(r"V = \sqrt{T\mu}\,|K| = \sqrt{T}\sqrt{\mu}\,K + 1"))
    assert all(s.verdict != REFUTED for s in rep.steps if "\\sqrt" in s.latex), show(rep)
    assert last(rep).verdict != VERIFIED, show(rep)


RESULT = (SIGNS + "\nThe amplitude is\n\\begin{equation}\n  A = \\frac{4K T\\mu}{\\pi(T + \\mu)} ,"
          "\\qquad \\omega = \\frac{1}{\\sqrt{T\\mu}} ,\n\\end{equation}\nso that\n"
          "\\begin{equation}\n  V = \\omega A = \\frac{4K}{\\pi}\\,\\frac{\\sqrt{T\\mu}}{T + \\mu} .\n"
          "\\end{equation}\nWith the ratio $\\rho := \\mu/T$ it reads\n\\begin{equation}\n  %s .\n"
          "\\end{equation}\n")


@pytest.mark.parametrize("step,verdict", [
    (r"V = \frac{4K}{\pi}\,\frac{\sqrt{\rho}}{1 + \rho}", VERIFIED),
    (r"\frac{4K}{\pi}\,\frac{\sqrt{\rho}}{\rho + 1} = V", VERIFIED),
    (r"V = \frac{4K}{\pi}\,\frac{\rho}{1 + \rho}", None),
    (r"V = \frac{2K}{\pi}\,\frac{\sqrt{\rho}}{1 + \rho}", None),
])
def test_the_last_form_of_a_chain_of_results_is_used(tmp_path, step, verdict):
    decided_as(lint_text(tmp_path, RESULT % step), verdict, "V = \\omega A")


def test_a_refuted_chain_gives_no_result(tmp_path):
    body = (SIGNS + "\nThen\n\\begin{equation}\n  V = 2T = T + T + 1 .\n\\end{equation}\n"
            "so that\n\\begin{equation}\n  V = T + T + 1 .\n\\end{equation}\n")
    rep = lint_text(tmp_path, body)
    assert any(s.verdict == REFUTED for s in rep.steps), show(rep)
    assert last(rep).verdict != VERIFIED, show(rep)


@pytest.mark.parametrize("step,verdict", [
    (r"\lim_{\mu \to 0} V = 0", VERIFIED),
    (r"\lim_{\mu \to 0} \frac{\sqrt{\mu}\,K}{1 + \mu} = 0", VERIFIED),
    (r"\lim_{\mu \to 1} \frac{\sqrt{\mu}\,K}{1 + \mu} = \frac{K}{2}", VERIFIED),
    (r"\lim_{\mu \to 0} V = \frac{4K}{\pi}", None),
    (r"\lim_{\mu \to 2} \frac{\sqrt{\mu}\,K}{1 + \mu} = K", None),
])
def test_a_limit_with_radicals_of_a_signed_name(tmp_path, step, verdict):
    rep = lint_text(tmp_path, RESULT % r"V = \frac{4K}{\pi}\,\frac{\sqrt{\rho}}{1 + \rho}"
                    + "It vanishes for a fast actuator,\n\\begin{equation}\n" + step + "\n\\end{equation}\n")
    assert all(s.verdict != REFUTED for s in rep.steps), show(rep)
    got = last(rep)
    assert (got.verdict != VERIFIED) if verdict is None else (got.verdict == verdict), show(rep)


def test_a_limit_outside_the_stated_sign_is_not_decided(tmp_path):
    rep = lint_text(tmp_path, SIGNS + "\n\\begin{equation}\n\\lim_{\\mu \\to -1} \\frac{\\sqrt{\\mu}\\,K}{1 - \\mu}"
                    " = \\frac{\\sqrt{-1}K}{2}\n\\end{equation}\n")
    assert last(rep).verdict != VERIFIED, show(rep)


FIRST = ("Let $\\tau > 0$. The frequency of the oscillation is\n\\begin{equation}\n  \\omega_p = \\frac{1}{\\tau} ,"
         "\n\\end{equation}\nwhere the real part reads\n\\begin{equation}\n  %s .\n\\end{equation}\n")


@pytest.mark.parametrize("step,verdict", [
    (r"\omega_p^2\tau^2 + 1 = 2", VERIFIED),
    (r"2 = 1 + \tau^2\omega_p^2", VERIFIED),
    (r"\omega_p^2\tau^2 + 1 = 3", None),
])
def test_the_first_equation_of_a_name_is_a_result_for_later_steps(tmp_path, step, verdict):
    rep = lint_text(tmp_path, FIRST % step)
    assert [s.role for s in rep.steps if s.latex.startswith("\\omega_p =")] == ["definition"], show(rep)
    decided_as(rep, verdict, "following from the paper's \\omega_p")


def test_a_first_equation_that_may_be_misread_is_no_result(tmp_path):
    rep = lint_text(tmp_path, (FIRST % r"\omega_p^2\tau^2 + 1 = 2").replace(r"\frac{1}{\tau}", r"1/2\tau"))
    assert last(rep).verdict != VERIFIED, show(rep)
