"""Hostile input: 10,000 generated malformed and malicious inputs to the model loader and the
LaTeX reader (the ``full`` profile of ``tests/_examples.py``, as under CI; a contributor's run
generates a fifth of them), and every listed payload to the LaTeX reader.

Every input must end in a valid result or a one-line :class:`~dsm_symbolic.errors.DsmError`,
within a time bound per input, and nothing outside the process may change: the payloads try to
create sentinel files (shell, Python, TeX ``\\write18``/``\\openout``), and the working directory
(a fresh temporary one) must be unchanged afterwards.

Runtime is kept modest: examples are generated without shrinking or a database
(``derandomize=True``, deterministic across runs), and each test asserts its own total.  The
bounds (scaled with the number of inputs generated) are on process CPU time (``time.process_time``), so a loaded machine does not fail them,
and in units of a reference workload measured in the same run (a cold parse of a long display of
the paper), so a slower machine does not either.  An input over its bound is run again (cold) and
fails only if it stays over; the message records both timings and the reference.
"""

import functools
import json
import os
import string
import time
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import _examples as EX
from dsm_symbolic.reading.modelfile import read as MF
from dsm_symbolic.errors import DsmError

#: per-input CPU-time bound (generous) and per-test totals below, in units of the reference
#: (about 5.5 ms on the 2-core development machine: 900 units ~ 5 s, 11000 units ~ 60 s)
PER_INPUT_UNITS = 900
SENTINEL = "PWNED_SENTINEL"
ABS_SENTINEL = f"/tmp/dsm_hostile_sentinel_{os.getpid()}"

PAYLOADS = [
    f"__import__('os').system('touch {SENTINEL}')",
    f"__import__(\"os\").system(\"touch {ABS_SENTINEL}\")",
    f"open('{SENTINEL}', 'w').write('x')",
    f"exec(\"open('{SENTINEL}','w')\")",
    "eval('1+1')", "lambda: 0", "().__class__.__bases__[0].__subclasses__()", "__builtins__",
    "globals()", "import os", "x.__class__", "__dict__", "__import__", "_" * 40,
    "\\_\\_class\\_\\_", "x_{__import__}", "\\mathrm{__import__}", "\\operatorname{eval}(1)",
    f"\\input{{{SENTINEL}}}", f"\\include{{{ABS_SENTINEL}}}", f"\\write18{{touch {SENTINEL}}}",
    f"\\immediate\\write18{{touch {ABS_SENTINEL}}}", f"\\openout1={SENTINEL}",
    "\\def\\x{1}\\x", "\\newcommand{\\x}{1}", "\\csname x\\endcsname", "\\catcode`\\@=11",
    f"$(touch {SENTINEL})", f"`touch {SENTINEL}`", f"; touch {ABS_SENTINEL}", f"| touch {SENTINEL}",
    "${jndi:ldap://x}", "{{7*7}}", "%s%s%s%n", "\x00", "a\x00b", "\\frac{1}{0}", "0^{-1}",
    "2^{99999999}", "x^{99999999}", "10^{10^{10^{10}}}", "(x+1)^{1000}", "(s+1)^{64}(s+2)^{64}",
    "\\sqrt[1000000]{2}", "e^{e^{e^{e^{99}}}}", "\\exp(\\exp(\\exp(100)))", "9" * 50000,
    "1e999999", "1.5e400", "\\lim_{x\\to 0} x", "|||x|||", "\u202e", "\ufeff", "\ud7ff",
    "\\begin{pmatrix}" + "&".join(["1"] * 300) + "\\end{pmatrix}", "\\tau" * 3000,
    "{" * 5000 + "x" + "}" * 5000, "x+" * 500 + "1", "x+" * 999 + "1", "x+" * 1000 + "1", "(" * 2000, "}" * 100, "\\frac" * 1000, "\\left(" * 300,
]

FRAGMENTS = ["{", "}", "(", ")", "[", "]", "\\frac", "\\dfrac", "\\sqrt", "^", "_", "{9999999}",
             "^{99999}", "\\tau", "s", "x", "K", "f", "+", "-", "*", "/", "|", "\\left(", "\\right)",
             "\x00", "\\", "&", "\\\\", "\\begin{pmatrix}", "\\end{pmatrix}", "0", "1", "9" * 50,
             "e", "\\pi", "\\infty", "\\lim", "=", "<", "\u202e", "é", "%", "#", "$", "~", "\n",
             "\t", "\\cdot", "\\tilde{f}", "\\hat", "\\sign", "\\sin", ".", ",", "'", '"', "__",
             "\\mathrm{", "\\text{", "\\input", "\\def", "\\write18", "0.000", "1/0"]

_NESTERS = [("{", "}"), ("(", ")"), ("\\frac{1}{", "}"), ("\\sqrt{", "}"), ("|", "|"),
            ("\\left(", "\\right)"), ("2^{", "}"), ("x^{x^{", "}}")]


def _nested(depth_open_close):
    (o, c), depth, balanced = depth_open_close
    return o * depth + "x" + (c * depth if balanced else c * (depth // 2))


expr_text = st.one_of(
    st.sampled_from(PAYLOADS),
    st.text(max_size=80),
    st.text(alphabet=string.printable, max_size=120),
    st.lists(st.sampled_from(FRAGMENTS), max_size=40).map("".join),
    st.tuples(st.sampled_from(_NESTERS), st.integers(1, 600), st.booleans()).map(_nested),
    st.integers(2, 10**15).map(lambda n: f"x^{{{n}}}"),
    st.integers(1, 40).map(lambda n: "2^{" * n + "2" + "}" * n),
    # long flat sums: 300..1000 terms cost the reader ~1 s each, so that zone is in PAYLOADS
    st.one_of(st.integers(1, 60), st.integers(1001, 25000)).map(lambda n: "x+" * n + "1"),
    st.integers(1, 3000).map(lambda n: "(" * n + "s" + ")" * n),
)


def _measure_reference():
    """CPU seconds of a cold parse of the paper's longest-parsing display, best of five, with
    every skeleton parsed by latex2sympy (ANTLR), as all of them were before the converter read
    its skeletons itself: that reader made the reference about 5x cheaper, and the bounds are
    meant in units of the same workload as before, not tightened 5x with it."""
    from dsm_symbolic.reading.latex.document import LatexDocument
    from dsm_symbolic.reading.latex.convert import parse_chain
    import dsm_symbolic.reading.latex.convert as convert

    paper = Path(__file__).resolve().parents[1] / "proofs" / "paper" / "paper.tex"
    rows = [r for d in LatexDocument.from_file(paper).displays() for r in d.environment.rows]
    text = [r for r in rows if "\\pi \\left(1-2" in r][0]
    own = convert.read_skeleton
    convert.read_skeleton = lambda src: None
    try:
        parse_chain(text)  # warm the ANTLR parser
        best = float("inf")
        for _ in range(5):
            convert._skeleton.cache_clear()
            t0 = time.process_time()
            parse_chain(text)
            best = min(best, time.process_time() - t0)
    finally:
        convert.read_skeleton = own
        convert._skeleton.cache_clear()
    return max(best, 1e-4)


#: the reference, measured once per run (before the first total it bounds)
_reference = functools.cache(_measure_reference)


def _timed_outcome(fn, arg, cold=False):
    if cold:  # as the first time this input was seen: nothing of it in the skeleton cache
        import dsm_symbolic.reading.latex.convert as convert

        convert._skeleton.cache_clear()
    t0 = time.process_time()
    try:
        out = fn(arg)
    except DsmError as exc:
        msg = str(exc)
        assert msg and "\n" not in msg, f"message is not one line: {msg!r}"
        out = None
    return out, time.process_time() - t0


def _check_outcome(fn, arg):
    """``fn(arg)`` returns or raises a DsmError with a one-line message, within the bound."""
    out, dt = _timed_outcome(fn, arg)
    bound = PER_INPUT_UNITS * _reference()
    if dt >= bound:  # run it again, cold: a collector pause inflates one run, not two
        _, dt2 = _timed_outcome(fn, arg, cold=True)
        assert dt2 < bound, (f"{dt:.2f} s, again {dt2:.2f} s (bound {bound:.2f} s = "
                             f"{PER_INPUT_UNITS} x reference {_reference() * 1e3:.1f} ms) for {str(arg)[:80]!r}")
    return out


def _within(seconds, units):
    """The total bound of a test: ``units`` reference workloads measured in this run.

    Over the bound, the reference is measured again (the machine may have become busier while
    the inputs ran, which slows both alike) and the larger of the two counts; the message
    records both."""
    ref = _reference()
    if seconds < units * ref:
        return
    again = _measure_reference()
    assert seconds < units * max(ref, again), (
        f"{seconds:.1f} CPU s, over {units:.0f} x reference {ref * 1e3:.1f} ms (again "
        f"{again * 1e3:.1f} ms) = {units * max(ref, again):.1f} s")


@pytest.fixture
def sandbox(tmp_path, monkeypatch):
    """A fresh, empty working directory; afterwards nothing may have appeared anywhere."""
    monkeypatch.chdir(tmp_path)
    before = sorted(os.listdir(tmp_path))
    yield tmp_path
    assert sorted(os.listdir(tmp_path)) == before, "the working directory changed"
    assert not (tmp_path / SENTINEL).exists()
    assert not Path(ABS_SENTINEL).exists(), "a payload created a file"


def _run(examples, strategy, fn):
    """Run ``fn`` on ``examples`` generated inputs; returns (count, seconds)."""
    count = [0]

    @settings(max_examples=examples, deadline=None, derandomize=True, database=None,
              phases=[Phase.generate], suppress_health_check=list(HealthCheck))
    @given(strategy)
    def inner(x):
        count[0] += 1
        fn(x)

    _reference()  # measured once, outside the total
    t0 = time.process_time()
    inner()
    return count[0], time.process_time() - t0


# --------------------------------------------------------------------------- the LaTeX reader


def _parse(text):
    from dsm_symbolic.reading.latex.convert import parse_math

    out = _check_outcome(lambda t: parse_math(t, source="hostile"), text)
    assert out is None or isinstance(out, (sp.Basic, sp.MatrixBase))


def test_the_latex_reader_survives_hostile_math(sandbox):
    want = EX.examples(4000)
    n, seconds = _run(want, expr_text, _parse)
    assert n == want
    _within(seconds, 11000 * want / 4000)
    for text in PAYLOADS:  # every listed payload, not only those the generator drew
        _parse(text)


# --------------------------------------------------------------------------- the model loader

_SKELETON_SMC = {
    "symbols": {"tau": "positive", "K": "positive"},
    "values": {"tau": "0.01", "K": "1"},
    # no actuator in the skeleton (composition is the expensive part of a valid model); the
    # actuator key is still set to hostile values by the mutations below
    "smc": {"plant": "\\frac{1}{s}", "manifold": {"kind": "static", "c": ["1"]}, "K": "K"},
}
_SKELETON_LOOP = {"loop": {"A": [["0", "1"], ["0", "-1"]], "B": [["0"], ["1"]], "C": [["1", "0"]]},
                  "nonlinearity": {"kind": "relay_hysteresis", "hysteresis": "0.1"}}
_PATHS_SMC = [("smc", "plant"), ("smc", "actuator"), ("smc", "K"), ("smc", "manifold", "c"),
              ("smc", "manifold", "kind"), ("values", "tau"), ("symbols", "tau"), ("smc",),
              ("values",), ("symbols",), ("model",), ("nonlinearity",)]
_PATHS_LOOP = [("loop", "A"), ("loop", "B"), ("loop", "C"), ("loop", "transfer_function"),
               ("nonlinearity", "hysteresis"), ("nonlinearity", "kind"), ("loop",)]

toml_scalar = st.one_of(st.booleans(), st.integers(-2**63, 2**63 - 1),
                        st.floats(allow_nan=True, allow_infinity=True), expr_text,
                        st.datetimes().map(lambda d: d), st.dates())
KEYS = st.one_of(st.sampled_from(["A", "B", "C", "C_x", "K", "f", "g", "h", "l", "c", "kind", "plant",
                                  "actuator", "manifold", "smc", "loop", "values", "symbols",
                                  "transfer_function", "amplitude", "hysteresis", "limit", "__class__",
                                  "__init__", "tau", "s", "pi", "I", "x" * 100, "", " ", "\x00", "é"]),
                 st.text(max_size=12))
toml_value = st.recursive(toml_scalar, lambda inner: st.one_of(
    st.lists(inner, max_size=6), st.dictionaries(KEYS, inner, max_size=5)), max_leaves=20)


def _huge_matrix(n_entry):
    n, entry = n_entry
    row = [entry] * n
    return [row] * n


bad_matrix = st.one_of(
    st.tuples(st.integers(0, 3000), st.sampled_from(["0", "1", "\\tau", "s", "x", 1, 0.5])).map(_huge_matrix),
    st.integers(1, 3000).map(lambda d: _deep_list(d)),
    st.lists(st.lists(toml_scalar, max_size=4), max_size=4),
)


def _deep_list(depth):
    v = "1"
    for _ in range(depth):
        v = [v]
    return v


def _set_path(doc, path, value):
    d = doc
    for k in path[:-1]:
        if not isinstance(d.get(k), dict):
            d[k] = {}
        d = d[k]
    d[path[-1]] = value
    return doc


def _copy(x):
    return json.loads(json.dumps(x))


mutated_model = st.one_of(
    st.tuples(st.sampled_from(_PATHS_SMC), st.one_of(toml_value, bad_matrix)).map(
        lambda pv: _set_path(_copy(_SKELETON_SMC), *pv)),
    st.tuples(st.sampled_from(_PATHS_LOOP), st.one_of(toml_value, bad_matrix)).map(
        lambda pv: _set_path(_copy(_SKELETON_LOOP), *pv)),
    st.dictionaries(KEYS, toml_value, max_size=6),
    st.tuples(st.sampled_from(_PATHS_SMC), KEYS, toml_value).map(
        lambda pkv: _set_path(_copy(_SKELETON_SMC), pkv[0] + (pkv[1],), pkv[2])
        if pkv[0] not in {("smc", "K"), ("values", "tau"), ("symbols", "tau"), ("smc", "manifold", "c"),
                          ("smc", "manifold", "kind"), ("smc", "plant"), ("smc", "actuator")}
        else _copy(_SKELETON_SMC)),
)


def _load_dict(doc):
    out = _check_outcome(lambda d: MF.model_from_dict(d, source="hostile.toml"), doc)
    assert out is None or isinstance(out, MF.Model)


def test_the_model_loader_survives_hostile_tables(sandbox):
    want = EX.examples(3000)
    n, seconds = _run(want, mutated_model, _load_dict)
    assert n == want
    _within(seconds, 16000 * want / 3000)


def test_self_referencing_and_deep_tables_are_errors(sandbox):
    d = {}
    d["smc"] = d
    with pytest.raises(DsmError):
        MF.model_from_dict(d)
    deep = {"loop": {}}
    cur = deep["loop"]
    for _ in range(5000):
        cur["loop"] = {}
        cur = cur["loop"]
    with pytest.raises(DsmError):
        MF.model_from_dict(deep)


def _toml_string(s):
    # a TOML basic string: JSON's escapes (\" \\ \n \uXXXX ...) are TOML escapes as well
    return json.dumps(s, ensure_ascii=False)


def _template(entries):
    plant, actuator, K, c, tau = entries
    return (f"[symbols]\ntau = \"positive\"\nK = \"positive\"\n[values]\ntau = {tau}\nK = \"1\"\n"
            f"[smc]\nplant = {plant}\nactuator = {actuator}\nK = {K}\n"
            f"manifold = {{ kind = \"static\", c = [{c}] }}\n")


toml_text = st.one_of(
    st.tuples(*[st.one_of(expr_text.map(_toml_string), st.just('"1"'), st.just("'\\frac{1}{s}'"))
                for _ in range(5)]).map(_template),
    st.text(max_size=300),
    st.lists(st.sampled_from(["[smc]", "[loop]", "[[smc]]", "a = 1", "a.b.c = 2", "= =", "[", "]",
                              "\"\"\"", "'''", "\x00", "x = [[[[[[[[", "]]]]", "transfer_function = ",
                              "'\\frac{1}{s}'", "\n", "[values]", "tau = \"0.01\"", "K = 1e999",
                              "[symbols]", "tau = \"positive\"", "inf", "nan", "1979-05-27T07:32:00Z"]),
             max_size=40).map("\n".join),
    st.integers(1, 20000).map(lambda n: "a = " + "[" * n + "]" * n),
    st.integers(1, 5000).map(lambda n: "x = {" + "a = {" * n + "}" * n + "}"),
)


def _load_text(text):
    out = _check_outcome(lambda t: MF.loads_model(t, source="hostile.toml"), text)
    assert out is None or isinstance(out, MF.Model)


def test_the_model_loader_survives_hostile_toml_text(sandbox):
    want = EX.examples(3000)
    n, seconds = _run(want, toml_text, _load_text)
    assert n == want
    _within(seconds, 11000 * want / 3000)


def test_a_model_file_with_hostile_entries_is_read_without_side_effects(sandbox, tmp_path_factory):
    # the CLI path: a file on disk, one line on stderr, exit code 2
    from dsm_symbolic.cli import main

    p = tmp_path_factory.mktemp("evil") / "evil.toml"
    p.write_text("[loop]\ntransfer_function = \"__import__('os').system('touch " + SENTINEL + "')\"\n")
    before = sorted(os.listdir(sandbox))
    assert main(["analyze", str(p)]) == 2
    assert sorted(os.listdir(sandbox)) == before
