"""Hostile text ends in a ParseError or a SymPy object, promptly, and never reaches an evaluator."""

import builtins
import signal
import time
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import _examples as EX
import dsm_symbolic.reading.latex.convert as convert
from dsm_symbolic.reading.latex import l2s, skeleton
from dsm_symbolic.errors import ParseError
from dsm_symbolic.reading.latex.document import LatexDocument
from dsm_symbolic.reading.latex.convert import parse_chain, parse_math

ROOT = Path(__file__).resolve().parents[1]

HOSTILE = [
    "__import__('os').system('x')", "__import__", "__class__.__mro__", "().__class__", "eval(x)",
    "exec('1')", "lambda: 0", "import os", "os.system", "\\variable{__import__}", "\\variable{x}",
    "Symbol('x')", "x.__dict__", "getattr(x, 'y')", "\x00", "x\x00y", "\\frac{1}{\x00}",
    "10^{99999999}", "10^{999999}", "2^{2^{2^{2^{2^{2}}}}}", "9^{9^{9^{9}}}", "(10^{30000})^{3}",
    "\\frac{1}{0}", "0^{-1}", "\\frac{0}{0}", "{", "}", "}{", "\\frac{1}{", "\\frac{", "\\frac",
    "\\sqrt", "\\sqrt[", "\\left(", "\\right)", "\\left( x \\right]", "\\begin{pmatrix}", "\\end{pmatrix}",
    "\\begin{pmatrix} 1 & \\\\ \\end{pmatrix}", "\\begin{align} x \\end{align}", "\\begin{x}\\end{x}",
    "|", "||", "|||", "|a|b|", "a=", "=a", "==", "<>", "a < < b", "\\lim", "\\lim_{x}", "\\lim_{x \\to}",
    "\\lim_{1 \\to 2} x", "x \\lim_{x \\to 0} y", "^", "_", "x^", "x_", "x^^2", "x__1", "x_1_2", "x^2^3",
    "\\tilde", "\\tilde{}", "\\hat{1}", "\\dot{\\frac{1}{2}}", "G(", "G()", "G(,)", "N(x,", "\\Imag",
    "\\Imag\\lbrace\\rbrace", "\\sign", "\\sin^{}", "1 2", "1.2.3", ".5", "5.", "x'", "x!", "\\text{x}",
    "\\label{x}", "\\label", "&&&", "\\\\", "\\quad", "~", "\\SI{x}{s}", "\\SI{1}{2}", "\\in", "x \\in",
    "\\lbrace 1, 2 \\rbrace", "\\{ \\}", "a \\land", "\\Rightarrow", "a \\Leftrightarrow b",
    "\u00e9", "\u03c3", "\u2212x", "\ufeffx", "x\u200by", "\U0001f600", "\r\n", "\t", " " * 30000,
    "x" * 20001, "a+" * 2500 + "a", "-" * 3000 + "x", "{" * 150 + "x" + "}" * 150,
    "(" * 150 + "x" + ")" * 150, "\\frac{1}{" * 60 + "x" + "}" * 60, "\\left(" * 120 + "x" + "\\right)" * 120,
    "\\sqrt{" * 99 + "2" + "}" * 99, "|" * 99 + "x" + "|" * 99, "|-" * 99 + "x" + "|" * 99,
    "\\begin{pmatrix}" * 60 + "1" + "\\end{pmatrix}" * 60, "G(" * 99 + "x" + ")" * 99,
    "9" * 41, "0." + "0" * 60 + "1", "x^{" + "9" * 7 + "}",
]

#: LaTeX-ish tokens for random token soup
TOKENS = [
    "x", "y", "f", "g", "K", "\\tau", "\\tilde{f}", "\\hat{\\sigma}_{\\mathrm{D}}", "0", "1", "2", "0.98",
    "39.6", "+", "-", "*", "/", "=", "<", ">", "\\le", "\\Leftrightarrow", "\\Rightarrow", "\\land",
    "^", "_", "{", "}", "(", ")", "[", "]", "|", "\\left(", "\\right)", "\\left|", "\\right|", "\\frac",
    "\\sqrt", "\\lim\\limits_{\\tilde{g} \\rightarrow -\\tilde{f}}", "\\Imag", "\\Real", "\\lbrace",
    "\\rbrace", "\\sign", "\\sin", "\\imag", "\\pi", "G_{\\mathrm{S}}", "(t)", "&", "\\\\", ",", ".",
    "\\begin{pmatrix}", "\\end{pmatrix}", "\\cdot", "\\,", "\\quad", "\\nonumber", "\\label{a}", "~",
    "10^{99999999}", "__import__", "'", "\x00", "\\dot", "\\mathrm{p}", "\\SI{0.01}{s}", ":=", "\\in",
]


def _paper_rows():
    rows = []
    for p in [ROOT / "proofs" / "paper" / "paper.tex"]:
        doc = LatexDocument.from_file(p)
        for d in doc.displays():
            rows.extend(d.environment.rows)
        rows.extend(m[0] for m in doc.inline_math())
    return rows


PAPER_ROWS = _paper_rows()


@st.composite
def mutated_paper_row(draw):
    row = draw(st.sampled_from(PAPER_ROWS))
    for _ in range(draw(st.integers(1, 3))):
        i = draw(st.integers(0, len(row)))
        op = draw(st.sampled_from(["delete", "insert", "duplicate"]))
        if op == "delete" and row:
            row = row[:max(i - 1, 0)] + row[i:]
        elif op == "insert":
            row = row[:i] + draw(st.sampled_from(TOKENS + list("{}()[]|^_&$\\"))) + row[i:]
        else:
            row = row[:i] + row[i:i + draw(st.integers(1, 20))] + row[i:]
    return row


@st.composite
def deep_nesting(draw):
    n = draw(st.integers(1, 160))
    left, right = draw(st.sampled_from([("{", "}"), ("(", ")"), ("\\left(", "\\right)"), ("\\frac{1}{", "}"),
                                        ("\\sqrt{", "}"), ("|", "|"), ("2^{", "}"), ("G(", ")"),
                                        ("\\Imag\\lbrace", "\\rbrace")]))
    extra = draw(st.sampled_from(["", "}", "{", ")", "("]))
    return left * n + "x" + right * n + extra


HOSTILE_TEXT = st.one_of(
    st.sampled_from(HOSTILE),
    st.text(max_size=200),
    st.text(alphabet=st.characters(min_codepoint=0, max_codepoint=127), max_size=200),
    st.lists(st.sampled_from(TOKENS), max_size=60).map(" ".join),
    st.lists(st.sampled_from(TOKENS), max_size=60).map("".join),
    mutated_paper_row(),
    deep_nesting(),
    st.from_regex(r"\A[0-9]{1,12}(\^\{[0-9]{1,12}\})+\Z"),
)


class _Hang(Exception):
    pass


def _alarm(signum, frame):  # pragma: no cover - only on a hang
    raise _Hang()


def _cpu_seconds(fn, *args):
    """CPU seconds of this process for a cold ``fn(*args)`` (the skeleton cache cleared first):
    another process's load does not count."""
    convert._skeleton.cache_clear()
    t0 = time.process_time()
    try:
        fn(*args)
    except ParseError:
        pass
    return time.process_time() - t0


def _reference_time():
    """CPU seconds for a cold parse of a long display of the paper, measured in this run."""
    text = [r for r in PAPER_ROWS if "\\pi \\left(1-2" in r][0]
    parse_chain(text)  # warm the ANTLR parser
    return _cpu_seconds(parse_chain, text)


def _still_slow(text, factor):
    """Re-time a text found slow against a fresh reference, best of three each (a collector pause
    or a descheduled process inflates one timing, not three); (slow?, text seconds, reference)."""
    ref = min(_reference_time() for _ in range(3))
    dt = min(_cpu_seconds(parse_math, text) for _ in range(3))
    return dt > factor * max(ref, 1e-3), dt, ref


def test_hostile_strings_end_in_a_parse_error_or_a_sympy_object_in_bounded_time():
    # the bound is relative to a real display parsed in this run (no absolute time)
    factor = 200
    ref = _reference_time()
    bound = factor * max(ref, 1e-3)
    seen, slow = [], []
    old = signal.signal(signal.SIGALRM, _alarm)

    # deterministic (derandomize): the same texts on every run of a profile, so a slow text
    # found once is found again, never a failure of one unlucky run
    want = EX.examples(2000)

    @settings(max_examples=want, deadline=None, database=None, derandomize=True,
              suppress_health_check=list(HealthCheck))
    @given(HOSTILE_TEXT)
    def check(text):
        seen.append(text)
        signal.setitimer(signal.ITIMER_REAL, 60.0)
        t0 = time.process_time()
        try:
            out = parse_math(text)
        except ParseError as exc:
            assert str(exc)
        else:
            assert isinstance(out, (sp.Basic, sp.MatrixBase)), type(out)
            assert str(out) and sp.srepr(out)  # a well-formed object prints
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        dt = time.process_time() - t0
        if dt > bound:
            slow.append((dt, text))

    try:
        check()
        for text in HOSTILE:  # every listed case, not only those hypothesis drew
            check.hypothesis.inner_test(text)
    finally:
        signal.signal(signal.SIGALRM, old)
    assert len(seen) >= want
    # a text over the bound is timed again (best of three, fresh reference): it fails only if it
    # stays slow, and the message records the first and the repeated timings
    confirmed = []
    for dt, text in slow:
        again, dt2, ref2 = _still_slow(text, factor)
        if again:
            confirmed.append(f"{text!r}: {dt:.3f} s (reference {ref:.4f} s), again {dt2:.3f} s "
                             f"(reference {ref2:.4f} s)")
    assert not confirmed, f"slower than {factor}x the reference parse: {confirmed[:3]}"


def test_python_code_is_rejected_with_a_position():
    with pytest.raises(ParseError, match=r"<math>:1:1: subscript on something that is not a symbol"):
        parse_math("__import__('os').system('x')")
    with pytest.raises(ParseError, match=r"<math>:1:2: unexpected \"'\""):
        parse_math("('os')")
    with pytest.raises(ParseError, match=r"<math>:1:2: character '\"' is not allowed"):
        parse_math('("os")')
    with pytest.raises(ParseError, match=r"<math>:1:2: unexpected '\.'"):
        parse_math("x.__class__")
    with pytest.raises(ParseError, match=r"unknown control sequence \\variable"):
        parse_math(r"\variable{__import__}")


def test_huge_numbers_are_refused_before_they_are_computed():
    with pytest.raises(ParseError, match="more than 6 digits"):
        parse_math("10^{99999999}")
    with pytest.raises(ParseError, match="number too large"):
        parse_math("9^{9^{9^{9}}}")
    with pytest.raises(ParseError, match="more than 20000"):
        parse_math("x" * 20001)


def test_deep_nesting_is_refused_with_a_position():
    with pytest.raises(ParseError, match=r"<math>:1:101: nesting deeper than 100"):
        parse_math("{" * 101 + "x" + "}" * 101)


def test_the_whole_paper_reaches_no_evaluator(monkeypatch):
    calls = []

    def forbidden(name):
        def fail(*args, **kwargs):
            if args and isinstance(args[0], str):
                calls.append((name, args[0]))
                raise AssertionError(f"{name} called on text {args[0]!r}")
            return original[name](*args, **kwargs)
        return fail

    import latex2sympy2_extended.latex2sympy2 as l2s
    import sympy.parsing.sympy_parser as spp
    original = {"eval": builtins.eval, "exec": builtins.exec, "parse_expr": spp.parse_expr,
                "l2s.parse_expr": l2s.parse_expr}
    skeletons = []
    real_skeleton = convert._skeleton.__wrapped__

    def record(src):
        skeletons.append(src)
        return real_skeleton(src)

    convert._skeleton.cache_clear()
    monkeypatch.setattr(builtins, "eval", forbidden("eval"))
    monkeypatch.setattr(builtins, "exec", forbidden("exec"))
    monkeypatch.setattr(spp, "parse_expr", forbidden("parse_expr"))
    monkeypatch.setattr(l2s, "parse_expr", forbidden("l2s.parse_expr"))
    monkeypatch.setattr(convert, "_skeleton", record)
    for p in [ROOT / "proofs" / "paper" / "paper.tex"]:
        doc = LatexDocument.from_file(p)
        for id in doc.ids():
            if id.startswith(("tab:", "fig:", "sec:", "thm:", "lem:", "lemma:", "theorem:", "rem:", "remark:")):
                continue
            for ch in doc.display(id).row_chains():
                assert ch.parts
    assert calls == []
    # latex2sympy only ever sees placeholders and operators, never text from the file
    import re
    allowed = re.compile(r"^(?:\\variable\{a[0-9]+\}|\\frac|\\sqrt|\\cdot|[-+/^{}\[\] ])+$")
    assert skeletons and all(allowed.match(s) for s in skeletons)


# ------------------------------------------------------------------ the two-stage parse


def _paper_skeletons(monkeypatch):
    seen = []
    real = convert._skeleton.__wrapped__

    def record(src):
        seen.append(src)
        return real(src)

    monkeypatch.setattr(convert, "_skeleton", record)
    for p in [ROOT / "proofs" / "paper" / "paper.tex"]:
        doc = LatexDocument.from_file(p)
        for id in doc.ids():
            if id.startswith(("tab:", "fig:", "sec:", "thm:", "lem:", "lemma:", "theorem:", "rem:", "remark:")):
                continue
            doc.display(id).row_chains()
    return sorted(set(seen))


def _sll_tree(src):
    return l2s.parse_sll(src)


def _has_sll():
    return l2s._loaded()[3] is not None


def test_the_fast_sll_parse_gives_the_full_ll_tree_for_every_skeleton_of_the_paper(monkeypatch):
    if not _has_sll():
        pytest.skip("latex2sympy without the SLL hook")
    skeletons = _paper_skeletons(monkeypatch)
    assert len(skeletons) > 20
    decided = 0
    for src in skeletons:
        tree = _sll_tree(src)
        if tree is not None:
            decided += 1
            assert sp.srepr(tree) == sp.srepr(l2s.parse_ll(src)), src
    assert decided >= len(skeletons) // 2


_ATOM = st.integers(0, 5).map(lambda k: "\\variable{a%d}" % k)


def _skeleton_text():
    expr = st.deferred(lambda: st.one_of(
        _ATOM,
        st.tuples(expr, st.sampled_from([" + ", " - ", " \\cdot ", " / ", " "]), expr).map("".join),
        expr.map(lambda e: "- " + e),
        st.tuples(expr, expr).map(lambda p: "\\frac{%s}{%s}" % p),
        expr.map(lambda e: "\\sqrt{%s}" % e),
        st.tuples(_ATOM, expr).map(lambda p: "%s ^{%s}" % p),
    ))
    return expr


@settings(max_examples=EX.examples(300), deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(_skeleton_text())
def test_the_fast_sll_parse_never_differs_from_the_full_ll_parse(src):
    if not _has_sll():
        return
    tree = _sll_tree(src)
    try:
        full = l2s.parse_ll(src)
    except Exception:
        assert tree is None
        return
    assert tree is None or sp.srepr(tree) == sp.srepr(full)


# ------------------------------------------------------------------ the skeleton reader


def _ll_or_none(src):
    try:
        return l2s.parse_ll(src)
    except Exception:  # noqa: BLE001 - latex2sympy rejects the string
        return None


def test_the_skeleton_reader_gives_latex2sympys_tree_for_every_skeleton_of_the_paper(monkeypatch):
    skeletons = _paper_skeletons(monkeypatch)
    assert len(skeletons) > 20
    for src in skeletons:
        mine = skeleton.read(src)
        assert mine is not None, src  # every skeleton the converter writes is in the fragment
        assert sp.srepr(mine) == sp.srepr(l2s.parse_ll(src)), src


# the fragment and a little beyond it: unary plus, root indices, signs after operators, implicit
# products of every operand kind, and strings outside it (double superscripts, stray brackets,
# dangling operators) which the reader must hand to latex2sympy
_PIECES = ["\\variable{a0}", "\\variable{a1}", "\\variable{a12}", "+", "-", "\\cdot", "/", "^",
           "{", "}", "[", "]", "\\frac", "\\sqrt"]


def _wide_skeleton_text():
    def extend(expr):
        return st.one_of(
            st.tuples(expr, st.sampled_from([" + ", " - ", " \\cdot ", " / ", " ", " + - ", " \\cdot - ",
                                             " / + ", " - - "]), expr).map("".join),
            expr.map(lambda e: "- " + e),
            expr.map(lambda e: "+ " + e),
            st.tuples(expr, expr).map(lambda p: "\\frac{%s}{%s}" % p),
            expr.map(lambda e: "\\sqrt{%s}" % e),
            st.tuples(expr, expr).map(lambda p: "\\sqrt[%s]{%s}" % p),
            st.tuples(_ATOM, expr).map(lambda p: "%s ^{%s}" % p),
            st.tuples(expr, expr).map(lambda p: "\\frac{%s}{%s} ^{\\variable{a2}}" % p),
            expr.map(lambda e: "\\sqrt{%s}^{\\variable{a3}}" % e),
        )

    expr = st.recursive(_ATOM, extend, max_leaves=10)
    noise = st.lists(st.sampled_from(_PIECES), min_size=1, max_size=6).map(" ".join)
    return st.one_of(expr, st.tuples(expr, noise).map(" ".join), st.tuples(noise, expr).map(" ".join))


@settings(max_examples=EX.examples(300), deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(_wide_skeleton_text())
@example("\\variable{a0} ^{\\variable{a1}} ^{\\variable{a2}}")
@example("\\variable{a0} \\cdot")
@example("- - \\variable{a0} \\variable{a1} / \\variable{a2} \\variable{a3} \\cdot - \\variable{a4}")
@example("\\variable{a0} - \\variable{a1} + \\variable{a2} - \\frac{\\variable{a3}}{\\variable{a4}}")
def test_the_skeleton_reader_is_latex2sympys_tree_or_hands_the_string_on(src):
    mine = skeleton.read(src)
    if mine is None:
        return  # latex2sympy decides (and reports): the converter's path for such strings
    full = _ll_or_none(src)
    assert full is not None, src  # the reader never accepts what latex2sympy rejects
    assert sp.srepr(mine) == sp.srepr(full), src


def test_the_converter_hands_a_string_outside_the_fragment_to_latex2sympy(monkeypatch):
    asked = []
    real = l2s.parse
    monkeypatch.setattr(l2s, "parse", lambda src: asked.append(src) or real(src))
    convert._skeleton.cache_clear()
    try:
        src = "\\variable{a0} ^{\\variable{a1}} ^{\\variable{a2}}"
        assert skeleton.read(src) is None
        assert sp.srepr(convert._skeleton(src)) == sp.srepr(l2s.parse_ll(src))
        assert asked == [src]
        asked.clear()
        convert._skeleton("\\variable{a0} + \\variable{a1}")
        assert asked == []
    finally:
        convert._skeleton.cache_clear()


# ------------------------------------------------------------------ the one-pass flat sum

_SUMMAND_TEXTS = ["\\variable{a0}", "\\variable{a1}", "2", "3.5", "0", "\\frac{\\variable{a0}}{2}",
                  "(\\variable{a0} + \\variable{a1})", "(\\variable{a1} - 2)",
                  "\\variable{a0} \\cdot \\variable{a1}", "\\sqrt{2}", "\\variable{a0} ^{2}",
                  "- \\variable{a1}", "\\frac{1}{\\variable{a0} - \\variable{a1}}"]
_SUMMAND = st.sampled_from(_SUMMAND_TEXTS)


# the fold is the same at every length past two terms: short sums exercise it, one long one
# (104 terms, each summand with each sign) shows it where the pairwise fold was slow
@settings(max_examples=EX.examples(100), deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(_SUMMAND, st.lists(st.tuples(st.sampled_from([" + ", " - "]), _SUMMAND), max_size=40))
@example("1", [(op, term) for term in _SUMMAND_TEXTS for op in (" + ", " - ")] * 4)
def test_a_flat_sum_folded_in_one_pass_is_latex2sympys_own_tree(first, rest):
    from latex2sympy2_extended import latex2sympy

    src = first + "".join(op + term for op, term in rest)
    own = latex2sympy(src, normalization_config=None, conversion_config=l2s.config())
    assert sp.srepr(l2s.parse_ll(src)) == sp.srepr(own), src
    tree = _sll_tree(src)
    assert tree is None or sp.srepr(tree) == sp.srepr(own), src
