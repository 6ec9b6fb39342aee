"""``\\Delta`` as a name (a dead zone's half-width) and as an increment: lint reads ``N_\\Delta(A)``,
``\\Delta^2``, ``2\\Delta`` as the name; ``\\Delta x`` before a name may be an increment, unless the
paper uses ``\\Delta`` alone as a quantity.  A name given a number, or ordered against real
names, is a real scalar (not a matrix)."""

from _dead_zone import SECTION as DEAD_ZONE
from _lint import lint_text, show
from dsm_symbolic.verdicts.lint import REFUTED, VERIFIED
from dsm_symbolic.verdicts.lint import notation as N

#: the dead-zone section of a relay paper, as printed, and a derivation step after it
SECTION = DEAD_ZONE + r"""
It is largest at $A = \sqrt{2}\,\Delta$, where its maximum is
$N_\Delta^{\max} = \frac{4c}{\pi\sqrt{2}\,\Delta}\sqrt{1 - \frac{1}{2}} = \frac{2c}{\pi\Delta}$, and for
$A > \sqrt{2}\,\Delta$ it decreases with $A$.  The balance reads
$\bar a\sqrt{A^2 - \Delta^2} = A^2$, where $\bar a^2 (A^2 - \Delta^2)^2 = \bar a^2 A^4 - 2\bar a^2 A^2\Delta^2 + \bar a^2\Delta^4$.  For
$\Delta < \bar a/2$ it has two amplitudes.
With a dead zone $\Delta = 2\times10^{-2}$ the amplitude is small.
"""


def test_delta_with_a_script_a_subscript_or_as_a_factor_is_a_name():
    for text in (r"N_\Delta(A) = 1", r"\frac{\Delta^2}{A^2}", r"2\Delta < 1", r"\sqrt{2}\,\Delta",
                 r"N_{\Delta}^{\max}", r"\Delta \le A"):
        assert N.operators(text) == "", text


def test_delta_before_a_name_may_be_an_increment_unless_the_paper_uses_it_alone():
    for text in (r"\Delta x = x_1 - x_0", r"\Delta(x y) = 1", r"\Delta^2 x^2 = 2", r"\Delta\,t = 1"):
        assert "difference operator" in N.operators(text), text
        assert N.operators(text, delta_quantity=True) == "", text
    assert N.delta_is_a_quantity([r"x > 0", r"|y| \le \Delta"])
    assert N.delta_is_a_quantity([r"\Delta"])
    assert not N.delta_is_a_quantity([r"\Delta x = 1", r"N_\Delta(A) = 2", r"\Delta^2 x^2 = 2"])


def test_the_dead_zone_section_is_read_and_its_derivations_decided(tmp_path):
    rep = lint_text(tmp_path, SECTION)
    reasons = " ".join(s.reason for s in rep.steps)
    assert "difference operator" not in reasons and "capital-letter" not in reasons, show(rep)
    assert not any(s.verdict == REFUTED for s in rep.steps), show(rep)
    decided = [s.latex for s in rep.steps if s.verdict == VERIFIED]
    assert any("2c" in x for x in decided), show(rep)
    assert any("\\Delta^4" in x for x in decided), show(rep)


def test_a_false_step_in_the_section_is_refuted(tmp_path):
    wrong = SECTION.replace(r"= \frac{2c}{\pi\Delta}$", r"= \frac{4c}{\pi\Delta}$")
    assert wrong != SECTION
    rep = lint_text(tmp_path, wrong)
    assert [s.latex for s in rep.steps if s.verdict == REFUTED] and \
        all("4c" in s.latex for s in rep.steps if s.verdict == REFUTED), show(rep)


def test_an_increment_paper_keeps_delta_x_named(tmp_path):
    rep = lint_text(tmp_path, r"The step $\Delta x = x_1 - x_0$ gives $\Delta x \cdot 2 = 2 x_1 - 2 x_0$.")
    assert not any(s.verdict == VERIFIED for s in rep.steps), show(rep)
    assert any("difference operator" in s.reason for s in rep.steps), show(rep)


def test_a_name_given_zero_or_one_may_still_be_a_matrix(tmp_path):
    rep = lint_text(tmp_path, r"Let $P = 0$ and $Q = 1$, so that $P Q + A = A + Q P$.")
    assert not any(s.verdict == VERIFIED for s in rep.steps if "A" in s.latex), show(rep)


_CHAR = r"""The characteristic polynomial is
\begin{equation}
  \Delta(s) = (s + 1)(s^2 + s + 2) = %s .
\end{equation}
At the point $s = 1$ we get $\Delta(1) = %s$.
"""


def test_a_function_the_paper_defines_as_delta_is_a_name_not_an_operator(tmp_path):
    rep = lint_text(tmp_path, _CHAR % ("s^3 + 2s^2 + 3s + 2", "8"))
    got = {s.latex.strip(): s.verdict for s in rep.steps}
    assert got["(s + 1)(s^2 + s + 2) = s^3 + 2s^2 + 3s + 2"] == VERIFIED, show(rep)
    assert got[r"\Delta(1) = 8"] == VERIFIED, show(rep)
    rep = lint_text(tmp_path, _CHAR % ("s^3 + 2s^2 + 3s + 3", "9"))
    got = {s.latex.strip(): s.verdict for s in rep.steps}
    assert got["(s + 1)(s^2 + s + 2) = s^3 + 2s^2 + 3s + 3"] == REFUTED, show(rep)
    assert got[r"\Delta(1) = 9"] != VERIFIED, show(rep)
