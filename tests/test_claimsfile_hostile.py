"""Hostile claims files: every value of a small valid file replaced, one at a time, by hostile
text (Python payloads, LaTeX that does not parse, wrong types, huge numbers, control characters).
Each compiles or fails with one DsmError line; nothing is executed, nothing else escapes."""

import os
import random
import tomllib
from pathlib import Path

import pytest

from dsm_symbolic.reading.claimsfile.build import compile_file
from dsm_symbolic.errors import DsmError

PAPER = Path(__file__).resolve().parent.parent / "examples" / "papers" / "smc_third_order" / "paper.tex"
SENTINEL = f"/tmp/dsm_claimsfile_hostile_{os.getpid()}"

GOOD = r"""
[symbols]
tau = { assume = "positive", example = "0.01" }
K = { assume = "positive", example = "1" }
a = "positive"
[models.smc]
smc = { plant = '\frac{1}{s}', actuator = '\frac{1}{(\tau s+1)^3}', manifold = { kind = "static", c = ["1"] }, K = "K" }
nonlinearity = { kind = "relay" }
[[claims]]
id = "tf"
kind = "transfer_function"
at = { label = "eq:G" }
model = "smc"
input = "feedback"
[[claims]]
id = "df"
kind = "describing_function"
at = { after = "for the input", math = 'N(a) = \frac{4}{\pi a}' }
model = "smc"
"""

HOSTILE = [
    f"__import__('os').system('touch {SENTINEL}')", "eval('1')", "lambda: 0", "\\input{/etc/passwd}",
    "\\def\\x{1}", "\\frac{1}{", "}{", "\\left(", "9" * 5000, "1e999999", "\x00", "\x1b[2J", "",
    "\\csname x\\endcsname", "\\Gamma(", "\\Gamma(\\Gamma(\\Gamma(1)))", "x" * 300, "$$", "%", "&&",
    "\\lim_{", "s^{10000000}", "(" * 200 + ")" * 200, "\\begin{pmatrix}", "..", "REFUTED", -1, 0,
    3.5, True, [], {}, ["x"], {"label": 1}, {"after": ""}, 10**400,
]


def _paths(d, prefix=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield from _paths(v, prefix + (i,))
    yield prefix


def _set(d, path, value):
    for k in path[:-1]:
        d = d[k]
    d[path[-1]] = value


def _dump(v):
    """A TOML value (strings as literal-free basic strings with escapes)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return '"' + "".join(c if c.isprintable() and c not in '"\\' else f"\\u{ord(c):04x}" for c in v) + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_dump(x) for x in v) + "]"
    return "{" + ", ".join(f'"{k}" = {_dump(x)}' for k, x in v.items()) + "}"


def _toml(doc):
    return "\n".join(f'"{k}" = {_dump(v)}' for k, v in doc.items())


def _cases(n=60):
    base = tomllib.loads(GOOD)
    paths = [p for p in _paths(base) if p]
    rng = random.Random(20261217)
    for _ in range(n):
        doc = tomllib.loads(GOOD)
        _set(doc, rng.choice(paths), rng.choice(HOSTILE))
        yield doc


def test_a_hostile_claims_file_compiles_or_fails_in_one_line(tmp_path):
    seen_errors = 0
    for k, doc in enumerate(_cases()):
        f = tmp_path / f"c{k}.toml"
        f.write_text(_toml(doc))
        try:
            compile_file(PAPER, f)
        except DsmError as exc:
            msg = str(exc)
            assert msg and "\n" not in msg.strip() and "Traceback" not in msg, msg
            seen_errors += 1
        assert not os.path.exists(SENTINEL)
    assert seen_errors > 30  # most mutations are errors, each one line


def test_the_unmutated_file_compiles(tmp_path):
    f = tmp_path / "good.toml"
    f.write_text(GOOD)
    reg, _ = compile_file(PAPER, f)
    assert [c.id for c in reg] == ["tf", "df"]
