"""The second reader's grammar cut to what a normalised text can hold reads every such text as
SymPy's whole (widened) grammar does: the same parse forest, token for token."""

import pytest

lark = pytest.importorskip("lark")

from lark import Token  # noqa: E402

from dsm_symbolic.reading.latex import second_grammar as sg  # noqa: E402
from dsm_symbolic.reading.latex import second_reader as sr  # noqa: E402

#: normalised texts as the second reader produces them (from the example papers' claims and
#: lint steps): names, numbers, products, powers, fractions, roots, functions, |.|
TEXTS = [
    " F_{a}  (  F_{b} ( Q_{c}  Q_{d} ) )  +   |   Q_{d}    | ",
    " Q_{a} ( Q_{b}  + 1) +  F_{c} ( Q_{b} )",
    " Q_{a} ^2 - 2 Q_{a}  + 2",
    "( Q_{a}  +  Q_{b}  )^{2}  /  Q_{c}",
    "( Q_{a}  - 2)( Q_{a}  + 2)",
    "-\\frac {9}{8 Q_{a} }",
    "0.0640",
    "2 Q_{b} \\sqrt {1 +  Q_{c} ^2 Q_{d} ^2}",
    "3.34 \\times  10^{-1}",
    "2.5 \\cdot  4",
    "F_{a}   F_{b} ( Q_{c}  Q_{d} )",
    "Q_{a}  -  Q_{e}   Q_{d} ^{-1}  Q_{c}",
    "\\cos  Q_{a}   Q_{b}",
    "\\frac { F_{a} (5/4)}{ F_{a} (7/4)}",
    "\\frac { Q_{b}   Q_{c} }{ Q_{d} \\sqrt { Q_{b} ^2  Q_{c} ^2 + 8  Q_{e} / Q_{f} }}",
    "\\frac { Q_{c} }{ Q_{b}  { ( Q_{b} ^2  Q_{d} ^2 +2  Q_{b}   Q_{d}  +1 )}}",
    "\\frac {1}{ Q_{a} } (\\frac {1}{9} - 1 )",
    "\\frac {2 Q_{b} }{ Q_{c} } | F_{d} ( Q_{e}  Q_{f} ) |",
    "| - \\frac {3  Q_{b}   Q_{c} } { Q_{d} } |",
    "Q_{a}   Q_{b} ^2   Q_{c} ^3 + Q_{d}    Q_{c} ^2  Q_{b}  + Q_{e}   Q_{c}  +  Q_{f}   Q_{g}",
    # a function applied to a parenthesis: its forest holds the grammar's cos((x) - sin(x)),
    # which the reader drops (second_grammar.argument_alternatives), and, with the widened
    # product's function_parenthesised, cos(x) y beside cos((x) y)
    "\\cos ( Q_{a} ) - \\sin ( Q_{a} )", "\\cos ( Q_{a} )  Q_{b}", "\\cos ^2 ( Q_{a} ) + 1",
    # every kept control word, once
    "\\sqrt [3]{ Q_{a} }", "\\dfrac {1}{ Q_{a} }", "\\tfrac {1}{2}", "\\exp ( Q_{a} )",
    "\\ln  Q_{a} ", "\\log ( Q_{a} )", "\\sin ( Q_{a} )", "\\tan  Q_{a} ", "\\sinh  Q_{a} ",
    "\\cosh ( Q_{a} )", "\\tanh  Q_{a} ", "\\arctan ( Q_{a} )", "\\arcsin  Q_{a} ",
    "\\arccos  Q_{a} ", "\\cot  Q_{a} ", "\\sec  Q_{a} ", "\\csc  Q_{a} ", "\\sin ^2 Q_{a} ",
    "Q_{a} \\le  Q_{b} ", "Q_{a} \\geq  2", "Q_{a} \\ne  0", "Q_{a} = Q_{b} ", "3!",
]


def _forest(tree):
    """A parse forest with the names of anonymous terminals left out (their numbering depends
    on the order the grammar's literals are met) and the readings of an ambiguity as a set."""
    if isinstance(tree, Token):
        return ("token", "anonymous" if tree.type.startswith("__ANON") else tree.type, str(tree))
    kids = [_forest(c) for c in tree.children]
    return (str(tree.data), tuple(sorted(kids, key=repr)) if tree.data == "_ambig" else tuple(kids))


@pytest.fixture(scope="module")
def parsers():
    return sg.parser(sr.EMITTED, cut_grammar=False), sg.parser(sr.EMITTED)


def _reading(parser, text):
    try:
        return _forest(parser.parse(text))
    except lark.exceptions.LarkError as exc:
        return ("refused", type(exc).__name__)


@pytest.mark.parametrize("text", TEXTS)
def test_cut_grammar_reads_as_the_whole_grammar(parsers, text):
    whole, cut = parsers
    got = _reading(cut, text)
    assert got == _reading(whole, text)
    if not text.endswith("!"):  # every text above is read (factorials: as the grammar reads them)
        assert got[0] != "refused", text


def test_the_cut_removes_what_no_normalised_text_holds(parsers):
    whole, cut = parsers
    names = {r.origin.name for r in cut.rules}
    assert len(cut.rules) < 0.7 * len(whole.rules)
    for gone in ("limit", "normal_integral", "matrix", "summation", "binomial", "determinant"):
        assert gone not in names
    for kept in ("fraction", "square_root", "abs", "superscript", "function_applied", "cos"):
        assert kept in names
    # a text with a control word the normaliser never hands on: the whole grammar reads it,
    # the cut one does not (it is never asked to)
    assert _reading(whole, "\\binom{4}{2}")[0] != "refused"
    assert _reading(cut, "\\binom{4}{2}")[0] == "refused"


def test_cut_on_a_small_grammar():
    """An alternative that needs a word outside the emitted set goes; an optional one leaves the
    empty match; a rule left with nothing goes with every alternative that needs it."""
    from lark.load_grammar import load_grammar

    text = r'''
start: a | b | c
a: "\\foo" X | X
b: "\\bar" d
c: X ("\\baz" X)? Y
d: "\\qux"
X: "x"
Y: "\\le" | "y"
'''
    g, _ = load_grammar(text, "<test>", [], True)
    p = lark.Lark(sg.cut(g, {"\\leq"}), parser="earley", start="start", lexer="dynamic")
    names = {r.origin.name for r in p.rules}
    assert "b" not in names and "d" not in names
    assert p.parse("x").children[0].data == "a"
    assert p.parse("x\\le").children[0].data == "c"  # \le: a prefix of \leq, kept
    with pytest.raises(lark.exceptions.LarkError):
        p.parse("\\foo x")
    with pytest.raises(lark.exceptions.LarkError):
        p.parse("x \\baz x y")


@pytest.mark.parametrize("text", TEXTS)
def test_the_cut_to_a_texts_own_words_reads_it_as_the_wider_cut(parsers, text):
    """Each text is read by the grammar cut to the control words it holds (the reader's
    parsers, one per set of words): the same forest as the cut to every emitted word."""
    _, cut = parsers
    own = sg.parser(sg.words_of(text))
    assert _reading(own, text) == _reading(cut, text)
    if sg.words_of(text) != sr.EMITTED:
        assert len(own.rules) < len(cut.rules)


def test_the_reader_keeps_one_parser_per_set_of_words():
    parsers = sg.Parsers(sr.EMITTED)
    for text in ("Q_{a} + 1", "Q_{b} ^2", "\\frac {1}{ Q_{a} }", "\\frac { Q_{b} }{2}", "\\binom{4}{2}"):
        try:
            parsers.parse(text)
        except lark.exceptions.LarkError:
            assert text.startswith("\\binom")  # a word never emitted: the cut to EMITTED refuses it
    assert set(parsers._by_words) == {frozenset(), frozenset({"\\frac"}), sr.EMITTED}
