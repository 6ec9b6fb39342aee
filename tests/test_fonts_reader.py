r"""A letter in a math alphabet (``\mathcal{W}``, ``\mathbf{x}``, ``\boldsymbol{\sigma}``) is a
name of its own: never the plain letter, never a product, usable as a symbol and as a function
name; and the second reader's normalisation takes it as a declared spelling like any other."""

import pytest
import sympy as sp

from dsm_symbolic.errors import ParseError
from dsm_symbolic.reading.latex import second_reader as R
from dsm_symbolic.reading.latex.convert import parse_math
from dsm_symbolic.reading.latex.names import DEFAULT


def names(text, **kw):
    return sorted(s.name for s in parse_math(text, **kw).free_symbols)


@pytest.mark.parametrize("text, name", [
    (r"\mathcal{W}", "Wcal"), (r"\mathcal W", "Wcal"), (r"\mathscr{L}", "Lscr"),
    (r"\mathfrak{g}", "gfrak"), (r"\mathbb{R}", "Rbb"), (r"\mathsf{x}", "xsf"),
    (r"\mathbf{x}", "xbold"), (r"\boldsymbol{x}", "xbold"), (r"\bm{x}", "xbold"),
    (r"\boldsymbol\sigma", "sigmabold"), (r"\mathbf{x}_0", "x0bold"),
    (r"\hat{\mathcal{W}}", "Wcalhat"), (r"\hat\mathcal{W}", "Wcalhat"),
    (r"\mathcal{W}_{\mathrm{a}}", "Wcal_a"), (r"\mathcal{W}^\star", "Wcalstar"),
])
def test_a_letter_in_an_alphabet_is_one_name(text, name):
    assert names(text) == [name]


def test_the_names_print_back_in_their_alphabet():
    # SymPy's printer spells the suffixes (the outputs print a paper's names through it)
    assert sp.latex(sp.Symbol("Wcal")) == r"\mathcal{W}"
    assert sp.latex(sp.Symbol("xbold")) == r"\boldsymbol{x}"
    assert sp.latex(sp.Symbol("Lscr")) == r"\mathscr{L}"


def test_a_font_letter_and_the_plain_letter_are_two_names():
    e = parse_math(r"\mathcal{W} - W")
    assert e != 0 and names(r"\mathcal{W} - W") == ["W", "Wcal"]
    assert parse_math(r"\mathcal{W} - \mathcal{W}") == 0          # the same name twice
    assert parse_math(r"\mathbf{x} - \bm{x}") == 0                # the bold commands print alike
    assert parse_math(r"\mathcal{W} - \mathscr{W}") != 0          # two alphabets, two names


def test_a_bold_name_is_never_a_product():
    e = parse_math(r"\mathbf{x}\mathbf{y}")
    assert str(e) == "xbold*ybold" and names(r"\mathbf{x}\mathbf{y}") == ["xbold", "ybold"]


@pytest.mark.parametrize("text", [r"\mathcal{WX}", r"\mathbf{0}", r"\mathcal{}", r"\mathcal",
                                  r"\mathcal{\hat W}", r"\mathcal{W + 1}"])
def test_an_alphabet_takes_one_letter_and_says_so(text):
    with pytest.raises(ParseError, match=r"must be applied to one letter"):
        parse_math(text)


def test_typewriter_letters_are_refused_naming_the_command():
    with pytest.raises(ParseError, match=r"unknown control sequence \\mathtt \(typewriter"):
        parse_math(r"\mathtt{x}")


def test_a_font_name_is_a_function_where_the_notation_says_so():
    n = DEFAULT.extend(function_bases={"Wcal"})
    applied = parse_math(r"\mathcal{W}(\nu)", symbols=n)
    assert type(applied).__name__ == "Wcal" and str(applied.args[0]) == "nu"
    assert isinstance(parse_math(r"|\mathcal{W}(\nu)|", symbols=n), sp.Abs)
    assert isinstance(parse_math(r"\Re\{\mathcal{W}(\nu)\}", symbols=n), sp.re)
    # the function is Wcal: the plain W before a parenthesis stays a product, and the reverse
    assert str(parse_math(r"W(\nu)", symbols=n)) == "W*nu"
    plain = DEFAULT.extend(function_bases={"W"})
    assert str(parse_math(r"\mathcal{W}(\nu)", symbols=plain)) == "Wcal*nu"
    # a subscript after the letter keeps the function, as G_c(s) is G's
    assert type(parse_math(r"\mathcal{W}_{\mathrm{a}}(\nu)", symbols=n)).__name__ == "Wcal_a"


@pytest.mark.parametrize("text", [r"x^{\mathsf{T}} y", r"x^\mathsf{T} y", r"x^{\mathsf T} y", r"x^\top y"])
def test_a_sans_serif_t_as_the_whole_superscript_is_the_transpose(text):
    assert str(parse_math(text)) == "x*y"
    col = parse_math(r"\begin{pmatrix} 1 & 2 \end{pmatrix}" + text[1:].replace(" y", ""))
    assert col.shape == (2, 1)


def test_any_other_sans_serif_superscript_is_a_power():
    assert str(parse_math(r"x^{\mathsf{S}}")) == "x**Ssf"


@pytest.mark.parametrize("text", [r"\mathrm{sgn}(x)", r"\mathrm{sgn}\,x", r"\mathrm{sgn} x",
                                  r"\mathrm{sign}\;x", r"\mathrm{sgn}\left(x\right)", r"\sgn x"])
def test_an_upright_sign_applied_to_a_parenthesis_or_one_name_is_the_sign(text):
    assert str(parse_math(text)) == "sign(x)"


def test_an_upright_sign_that_is_applied_to_nothing_stays_a_name():
    assert str(parse_math(r"u_\mathrm{sgn} x")) == "u_sgn*x"          # a label
    assert str(parse_math(r"\mathrm{sgn} \cdot x")) == "sgn*x"
    assert str(parse_math(r"\mathrm{sgn}(x) y")) == "y*sign(x)"


# ------------------------------------------------------------------ the second reader


def _second(text, spellings, functions=None):
    norm, names_, calls = R.normalise(text, spellings, functions)
    return R.read(norm, names_, calls)


def test_the_second_reader_takes_a_declared_font_spelling_as_its_own_name():
    W, Wc = sp.Symbol("W"), sp.Symbol("Wcal")
    spell = {"W": W, r"\mathcal{W}": Wc}
    assert _second(r"\mathcal{W} + 2W", spell) == [Wc + 2 * W]
    assert _second(r"\mathcal {W}W", spell) == [Wc * W]


def test_the_second_reader_never_reads_a_font_letter_as_the_plain_letter():
    with pytest.raises(R.Unavailable, match=r"\\mathcal"):
        R.normalise(r"\mathcal{W} + W", {"W": sp.Symbol("W")})
    with pytest.raises(R.Unavailable, match=r"\\mathscr"):
        R.normalise(r"\mathscr{W}", {r"\mathcal{W}": sp.Symbol("Wcal")})


def test_the_bold_spellings_are_one_for_the_second_reader():
    x = sp.Symbol("xbold")
    for spelling in (r"\mathbf{x}", r"\boldsymbol{x}", r"\bm x"):
        assert _second(r"\mathbf{x} - \bm{x} + \boldsymbol x", {spelling: x}) == [x]


def test_a_font_function_is_applied_by_the_second_reader():
    F = sp.Function("Wcal")
    got = _second(r"\mathcal{W}(\nu) + 1", {r"\nu": sp.Symbol("nu")}, {r"\mathcal{W}": F})
    assert got == [F(sp.Symbol("nu")) + 1]


def test_membership_in_a_blackboard_letter_is_refused_in_one_line():
    # \mathbb{R} is a name, no set: x \in \mathbb{R} says what no relation of the reader says
    with pytest.raises(ParseError, match=r"\\in needs a set of numbers on its right, not Rbb"):
        parse_math(r"x \in \mathbb{R}")
    assert str(parse_math(r"x \in \{1, 2\}")) == "Contains(x, {1, 2})"


def test_a_font_letter_is_a_bare_argument_and_runs_on_with_the_names_after_it():
    assert str(parse_math(r"\sin\mathbf{x}")) == "sin(xbold)"
    assert str(parse_math(r"\sin\omega\mathcal{T}")) == "sin(Tcal*omega)"
    assert str(parse_math(r"\sin\omega\,\mathcal{T}")) == "Tcal*sin(omega)"    # a space ends it
