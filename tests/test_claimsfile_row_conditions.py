r"""What a display prints beside its equations: a side condition after a separator
(``N(a) = ... \quad (a > \Delta)``) is no equation of its own, and an extremum's printed head
(``\min_{\zeta} f = v``) is the claim's ``of`` and ``over``, its value what the claim checks."""

import pytest

from _claimsfile import compile_paper, run_paper
from dsm_symbolic.reading.claimsfile.locate import _condition, _without_extremum_head

PAPER = r"""
\documentclass{article}
\begin{document}
\begin{equation}
  N(a) = \frac{4M}{\pi a} , \qquad
  N_{\Delta}(a) = \frac{4M}{\pi a}\sqrt{1 - \frac{\Delta^2}{a^2}} \quad (a > \Delta) . \label{eq:DF}
\end{equation}
\begin{equation}
  \max_{a} N_{\Delta}(a) = \frac{2M}{\pi\Delta} . \label{eq:max}
\end{equation}
\begin{equation}
  \min_{\zeta} \Big(\zeta + \frac{c^2}{\zeta}\Big) = 2c . \label{eq:min}
\end{equation}
It is least at $\zeta = c$.
\end{document}
"""

HEAD = r"""
[symbols]
M = "positive"
Delta = { assume = "positive", latex = '\Delta' }
a = "positive"
zeta = { assume = "positive", latex = '\zeta' }
c = "positive"
NDelta = { assume = "positive", latex = 'N_{\Delta}' }
"""

DF = r"\frac{4M}{\pi a}\sqrt{1 - \frac{\Delta^2}{a^2}}"


def identity(cid, equation, paper_side):
    return (f'\n[[claims]]\nid = "{cid}"\nkind = "identity"\nat = {{ label = "eq:DF", equation = {equation} }}\n'
            f"side = \"rhs\"\nequals = '{paper_side}'\nassume = ['a > \\Delta']\n")


def extremum(cid, label, of, over, find, assume=""):
    return (f'\n[[claims]]\nid = "{cid}"\nkind = "extremum"\nat = "{label}"\nof = \'{of}\'\n'
            f'over = "{over}"\nfind = "{find}"\n' + (f"assume = ['{assume}']\n" if assume else ""))


@pytest.mark.parametrize("piece, expected", [
    (r"(a > \Delta)", True), (r"\left( a \ge 0 \right)", True), (r"\text{for } a > 0", True),
    (r"(a + b) > (c)", False), (r"(x_1, x_2)", False), (r"(a = b)", False), (r"N(a) = 1", False),
])
def test_a_side_condition_is_told_from_an_equation(piece, expected):
    assert _condition(piece) is expected


def test_the_condition_is_no_equation_of_the_row(tmp_path):
    got = run_paper(tmp_path, PAPER, HEAD, identity("df", 2, DF) + identity("ideal", 1, r"\frac{4M}{\pi a}"))
    assert {k: str(r.verdict) for k, r in got.items()} == {"df": "VERIFIED", "ideal": "VERIFIED"}
    with pytest.raises(Exception, match="3 is not one of the 2 equations"):
        compile_paper(tmp_path, PAPER, HEAD, identity("three", 3, DF))


def test_a_wrong_factor_beside_the_condition_is_refuted(tmp_path):
    wrong = PAPER.replace(r"\sqrt{1 - \frac{\Delta^2}{a^2}} \quad", r"\sqrt{1 - \frac{2\Delta^2}{a^2}} \quad")
    got = run_paper(tmp_path, wrong, HEAD, identity("df", 2, DF))
    assert str(got["df"].verdict) == "REFUTED"


def test_an_extremum_head_is_not_read_as_an_expression():
    assert _without_extremum_head(r"\min_{\zeta} a^{\star} = \frac{8 M}{\pi}") == r" \frac{8 M}{\pi}"
    assert _without_extremum_head(r"\max\limits_{a \in (0, 1)} f(a) = 2") == " 2"
    assert _without_extremum_head(r"a^{\max} = 2") == r"a^{\max} = 2"


def test_an_extremum_printed_with_its_head(tmp_path):
    claims = (extremum("max", "eq:max", DF, "a", "max", r"a > \Delta") + extremum("min", "eq:min", r"\zeta + \frac{c^2}{\zeta}", "zeta", "min"))
    got = run_paper(tmp_path, PAPER, HEAD, claims)
    assert str(got["min"].verdict) == "VERIFIED", got["min"].outcome.why
    assert str(got["max"].verdict) == "VERIFIED", got["max"].outcome.why
    wrong = PAPER.replace(r"\Big) = 2c", r"\Big) = c").replace(r"= \frac{2M}{\pi\Delta}", r"= \frac{4M}{\pi\Delta}")
    got = run_paper(tmp_path, wrong, HEAD, claims)
    assert str(got["min"].verdict) == "REFUTED"
    assert str(got["max"].verdict) == "REFUTED"


def test_a_verified_extremum_exports_no_identity_of_its_point_and_function(tmp_path):
    """The outcome of an extremum pairs the printed value (or point) with the function; the
    Coq export must not state them equal (a false lemma), but say that nothing is exported."""
    from dsm_symbolic.outputs.coq.items import NoLemma
    from dsm_symbolic.outputs.coq.paper import result_items

    claims = extremum("min", "eq:min", r"\zeta + \frac{c^2}{\zeta}", "zeta", "min") + (
        '\n[[claims]]\nid = "argmin"\nkind = "extremum"\nat = { after = "It is least at", math = \'\\zeta = c\' }\n'
        "of = '\\zeta + \\frac{c^2}{\\zeta}'\nover = \"zeta\"\nfind = \"argmin\"\n")
    got = run_paper(tmp_path, PAPER, HEAD, claims)
    for cid in ("argmin", "min"):
        r = got[cid]
        assert str(r.verdict) == "VERIFIED", (cid, r.outcome.why)
        items = result_items(r)
        assert len(items) == 1 and isinstance(items[0], NoLemma) and "no identity" in items[0].reason, items
