"""The reader's notation of printed papers: decorated names as one symbol, ``\\operatorname``,
``\\min``/``\\max``, ``\\arctan``/``\\cot``, a bar after a factor, numbers with an exponent,
``\\num`` and percentages; and the refusals that name what to write instead."""

import pytest
import sympy as sp

from dsm_symbolic.errors import ParseError
from dsm_symbolic.reading.latex.convert import parse_chain, parse_math

EULER = {"e": sp.E}


def _names(tex, **kw):
    return sorted(s.name for s in parse_math(tex, **kw).free_symbols)


@pytest.mark.parametrize("tex, name", [
    (r"k_1^\star", "k1star"), (r"k^\star_1", "k1star"), (r"a^{*}", "astar"), (r"a^*", "astar"),
    (r"A_2^{\min}", "A2min"), (r"A_2^{\mathrm{T}}", "A2T"), (r"\sigma_{\max}", "sigma_max"),
    (r"\bar A_2", "A2bar"), (r"x'", "xprime"), (r"x^\prime", "xprime"), (r"\hat x_{\mathrm{D}}", "xhat_D"),
])
def test_a_decorated_name_is_one_symbol(tex, name):
    assert _names(tex) == [name]


def test_a_decoration_then_a_power():
    assert parse_math(r"{k^\star}^2") == sp.Symbol("kstar") ** 2
    assert parse_math(r"x^*^2") == sp.Symbol("xstar") ** 2
    assert sp.sstr(parse_math(r"x^{\mathrm{e}}")) == "x**e"  # the upright e is no label
    with pytest.raises(ParseError, match="must contain a name"):
        parse_math(r"x^{\mathrm{2}}")


def test_functions_papers_print():
    def read(tex):
        return sp.sstr(parse_math(tex))

    assert read(r"\operatorname{Im}\{q\}") == "im(q)"
    assert read(r"\operatorname{sgn}(q)") == "sign(q)"
    assert read(r"\max(a, b)") == "Max(a, b)"
    assert read(r"\min\{a, b\}") == "Min(a, b)"
    assert read(r"\arctan(q) + \cot q") == "cot(q) + atan(q)"
    with pytest.raises(ParseError, match=r"\\operatorname\{foo\} is no function the reader knows"):
        parse_math(r"\operatorname{foo}(x)")
    with pytest.raises(ParseError, match="extremum"):
        parse_math(r"\max_{x} a")


def test_bars_after_a_factor():
    assert sp.sstr(parse_math(r"k_1|\sigma|^{1/2}\sign(\sigma)")) == "k1*sqrt(Abs(sigma))*sign(sigma)"
    assert sp.sstr(parse_math(r"|a|b|c|")) == "b*Abs(a)*Abs(c)"


def test_numbers_as_printed():
    assert parse_math(r"6.31\cdot10^{-4}") == sp.Rational(631, 10**6)
    assert parse_math(r"6.31\times 10^{-4}") == sp.Rational(631, 10**6)
    assert parse_math("6.31e-4", symbols=EULER) == sp.Rational(631, 10**6)
    assert parse_math(r"\num{6.31e-4}", symbols=EULER) == sp.Rational(631, 10**6)
    assert parse_math(r"12\%") == sp.Rational(3, 25)
    assert parse_math("2 e-4", symbols=EULER) == 2 * sp.E - 4  # spaced: a product with e


@pytest.mark.parametrize("tex", [r"\num{}", r"\num{abc}", r"\num{1 + 2}"])
def test_num_holds_one_number(tex):
    with pytest.raises(ParseError, match=r"\\num\{...\} must hold one number"):
        parse_math(tex, symbols=EULER)


def test_si_quantities_in_math():
    assert parse_math(r"\SI{3}{\milli\second}") == sp.Rational(3, 1000)
    assert parse_math(r"2\SI{1.5}{\micro\second}") == sp.Rational(3, 10**6)
    with pytest.raises(ParseError, match="rad/s"):
        parse_math(r"\SI{3}{\kilo\hertz}")


def test_an_exponent_letter_that_is_a_symbol_is_refused():
    with pytest.raises(ParseError, match=r"ambiguous while e is a symbol.*6.31\\cdot10\^\{-4\}"):
        parse_math("6.31e-4")


def test_definition_signs_and_approx():
    for rel in (r"\triangleq", r"\coloneqq", ":="):
        ch = parse_chain(rf"\tilde\omega {rel} \omega\tau")
        assert ch.relations == [":="]
    ch = parse_chain(r"\frac{2}{\pi} \approx 0.637")
    assert ch.parts[-1] == sp.Rational(637, 1000)
    with pytest.raises(ParseError, match="value claim"):
        ch.statement()
