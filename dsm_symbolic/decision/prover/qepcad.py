"""QEPCAD B (cylindrical algebraic decomposition) on the polynomial form, by subprocess.

QEPCAD B reads an informal description, the variable list (free variables first), the number of
free variables and a prenex formula; ``assume [ ... ].`` (a formula in the free variables) is
given before normalization, ``finish`` runs to the end and prints "An equivalent
quantifier-free formula:" followed by the formula.  For a sentence that formula is ``TRUE`` or
``FALSE``: a decision.  Polynomials are written with integer coefficients (each relation
multiplied by the positive lcm of its denominators, which keeps its truth) and products by
juxtaposition (``2 x y``); connectives ``/\\``, ``\\/``, ``~``, ``==>``.

The quantifier-free output is parsed by a small recursive-descent reader (never ``eval``) into
SymPy, in the original objects (symbols, ``pi``...), for ``dsm prove --region`` and certificates.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import time
from fractions import Fraction

import sympy as sp

from ...errors import ProverError
from . import logic as L
from .polyform import poly_text

INSTALL = "apt-get install -y qepcad"
#: cells of QEPCAD's garbage-collected memory (+N), about 8 bytes each: small, since QEPCAD
#: initializes all of it at start (a run takes 11 ms with 200k cells, 13 ms with 500k, 19 ms with
#: 2M, 0.3 s with 20M); a run that runs out is repeated with the next size of :data:`CELL_LADDER`
CELLS = 500_000
MAX_CELLS = 100_000_000
CELL_LADDER = (CELLS, 8_000_000, MAX_CELLS)
_OPS = {"<": "<", "<=": "<=", ">": ">", ">=": ">=", "==": "=", "!=": "/="}
_RESERVED = {"A", "E", "TRUE", "FALSE", "F", "G", "X"}


#: QEPCAD B starts the Singular computer-algebra system at every run when its rc file names it
#: (Debian's does); the decision is QEPCAD's own either way, and Singular only speeds up large
#: projections: set DSM_QEPCAD_SINGULAR=1 to keep it
SINGULAR_ENV = "DSM_QEPCAD_SINGULAR"


def qepcad_env() -> dict:
    """The environment of a QEPCAD run: without Singular unless :data:`SINGULAR_ENV` is set.

    QEPCAD B reads ``$qe/default.qepcadrc`` (whose one setting is the path to Singular) and its
    help text ``$qe/bin/qepcad.help`` (``$qe`` unset: Debian's ``/usr/lib/qepcad``).  Here ``qe``
    points at a directory with an empty rc file and the installation's help text; starting
    Singular took 10 of the 17 ms of a small run.  Where the help text is not found, the
    installation's own setting is kept."""
    env = dict(os.environ)
    if not env.get(SINGULAR_ENV):
        home = _qe_without_singular(env.get("qe") or "/usr/lib/qepcad")
        if home is not None:
            env["qe"] = home
    return env


_QE_HOMES: dict = {}
_RC = "# written by dsm-symbolic: QEPCAD B without Singular\n"


def _qe_without_singular(qe):
    """A ``qe`` directory holding ``qe``'s help text and an rc file that names no Singular, in
    the user's cache directory (``$XDG_CACHE_HOME`` or ``~/.cache``); None where it cannot be
    made, or is not the user's own and closed to others (then QEPCAD runs as installed)."""
    if qe in _QE_HOMES:
        return _QE_HOMES[qe]
    import hashlib
    import stat

    help_file = os.path.join(qe, "bin", "qepcad.help")
    home = None
    if os.path.isfile(help_file):
        cache = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        if not os.path.isabs(cache):  # no home directory: never a directory relative to the cwd
            _QE_HOMES[qe] = None
            return None
        tag = hashlib.sha256(os.path.abspath(qe).encode()).hexdigest()[:12]
        home = os.path.join(cache, "dsm-symbolic", f"qepcad-{tag}")
        try:
            os.makedirs(os.path.join(home, "bin"), mode=0o700, exist_ok=True)
            for d in (home, os.path.join(home, "bin")):
                st = os.lstat(d)
                if not stat.S_ISDIR(st.st_mode) or st.st_uid != os.getuid() or st.st_mode & 0o022:
                    raise OSError(f"{d} is not the user's own directory")
            link = os.path.join(home, "bin", "qepcad.help")
            if os.path.realpath(link) != os.path.realpath(help_file):
                tmp = f"{link}.{os.getpid()}"
                os.symlink(os.path.abspath(help_file), tmp)
                os.replace(tmp, link)
            rc = os.path.join(home, "default.qepcadrc")
            if not os.path.isfile(rc) or open(rc).read() != _RC:
                tmp = f"{rc}.{os.getpid()}"
                with open(tmp, "w") as fh:
                    fh.write(_RC)
                os.replace(tmp, rc)
        except OSError:
            home = None  # QEPCAD as installed
    _QE_HOMES[qe] = home
    return home


def qepcad_available() -> bool:
    """Is ``qepcad`` on PATH (looked up now, not cached)?"""
    return shutil.which("qepcad") is not None


def qepcad_path() -> str:
    """The ``qepcad`` executable, or a one-line :class:`ProverError` saying how to install it."""
    exe = shutil.which("qepcad")
    if exe is None:
        raise ProverError(f"the decision procedure qepcad (QEPCAD B) is not on PATH; install it "
                          f"with {INSTALL} (Debian package qepcad)")
    return exe


def _int_poly(poly):
    """``poly`` times the positive lcm of its coefficients' denominators (integer coefficients)."""
    den = 1
    for c in poly.to_dict().values():
        den = den * int(c.q) // math.gcd(den, int(c.q))
    return poly * den if den != 1 else poly


class QepcadInput:
    """QEPCAD's input for a polyform ``pf``: names, formula text and variable order."""

    def __init__(self, pf):
        self.pf = pf
        used = set()
        self.qname = {}
        for i, n in enumerate(pf.names):
            q = n if n not in _RESERVED and n not in used else f"w{i}"
            used.add(q)
            self.qname[n] = q
        self.names = [self.qname[n] for n in pf.names]

    def leaf(self, i):
        return f"{poly_text(_int_poly(self.pf.polys[i]), self.names)} {_OPS[self.pf.ops[i]]} 0"

    def formula(self, f) -> str:
        tag = f[0]
        if tag == "T":
            return "0 = 0"
        if tag == "F":
            return "1 = 0"
        if tag in ("and", "or"):
            j = " /\\ " if tag == "and" else " \\/ "
            return "[ " + j.join(self.formula(p) for p in f[1]) + " ]"
        if tag == "not":
            return "[ ~" + self.formula(f[1]) + " ]"
        return "[ " + self.leaf(f[1]) + " ]"

    def order(self, free=()):
        """Free variables first, then constants, original variables, fresh (defined) ones."""
        rank = {"constant": 0, "variable": 1, "abs": 2, "max-min": 2, "radical": 2}
        rest = [n for n in self.pf.names if n not in free]
        rest.sort(key=lambda n: rank[self.pf.kinds[n]])
        return list(free) + rest

    def text(self, quantifiers, body, free=(), assume=None) -> str:
        order = self.order(free)
        qs = "".join(f"({q} {self.qname[n]})" for n, q in quantifiers)
        lines = ["[ dsm prove ]", "(" + ",".join(self.qname[n] for n in order) + ")", str(len(free)),
                 f"{qs}{body}."]
        if assume:
            lines.append(f"assume {assume}.")
        lines.append("finish")
        return "\n".join(lines) + "\n"


def run_qepcad(text: str, timeout=None, cells=CELLS):
    """``(status, formula_text, raw)`` with status ``"ok"``, ``"timeout"`` or ``"error"``; a run
    out of memory is repeated with the next larger size of :data:`CELL_LADDER` (up to
    :data:`MAX_CELLS`) in the time left."""
    t0 = time.perf_counter()
    got = _run_qepcad_once(text, timeout, cells)
    for larger in (c for c in CELL_LADDER if c > cells):
        if not (got[0] == "error" and "cells" in got[2].lower()):
            break
        left = None if timeout is None else timeout - (time.perf_counter() - t0)
        if left is not None and left <= 0.05:
            break
        got = _run_qepcad_once(text, left, larger)
    return got


def _run_qepcad_once(text, timeout, cells):
    exe = qepcad_path()
    env = qepcad_env()
    try:
        p = subprocess.run([exe, f"+N{int(cells)}"], input=text, capture_output=True, text=True,
                           timeout=timeout, env=env, check=False)
    except subprocess.TimeoutExpired:
        return "timeout", None, ""
    out = p.stdout
    m = re.search(r"An equivalent quantifier-free formula:\s*\n(.*?)\n\s*\n\s*=+\s*The End", out, re.S)
    if not m:
        # "Too few cells" first: QEPCAD prints it after "Failure occurred in: GCSI", and it is
        # what run_qepcad repeats with more memory
        err = (re.search(r"Too few cells[^\n]*", out + p.stderr)
               or re.search(r"(Error[^\n]*|Failure[^\n]*)", out + p.stderr))
        return "error", None, (err.group(0) if err else f"exit code {p.returncode}, no formula")[:300]
    return "ok", " ".join(m.group(1).split()), out


def sentence_text(qi: QepcadInput, body_formula, quant="A", prefix=()):
    """QEPCAD's input for the closed formula ``(Q v)... body``."""
    quantifiers = list(prefix) + [(n, quant) for n in qi.order() if n not in {p for p, _q in prefix}]
    return qi.text(quantifiers, qi.formula(body_formula))


def _no_answer(pf, status, out, seconds):
    """Why QEPCAD B gave no answer, in one line: what ran out (or failed) on what."""
    names = list(pf.names)
    radicals = sum(1 for n in names if pf.kinds.get(n) == "radical")
    size = (f"a sentence in {len(names)} variables ({', '.join(names)[:80]}"
            + (f"; {radicals} of them radicals" if radicals else "") + ")")
    if status == "timeout":
        return (f"QEPCAD B reached its timeout after {seconds:.0f} s on {size} (each decision "
                f"procedure has its own limit per statement; --claim-timeout bounds the whole claim, "
                f"not this)")
    return f"QEPCAD B failed ({status}) on {size}: {(out or '').strip()[:160] or 'no output'}"


def decide(pf, timeout=None):
    """Decide the universal statement of ``pf`` by QEPCAD B.

    Returns
    -------
    dict
        ``{"verdict": "VERIFIED"|"REFUTED"|"UNDEFINED"|"DEPENDS"|"UNKNOWN", "sentences":
        [{"input", "output"}], "seconds"}``.  ``REFUTED`` means: for every value of the constants
        in their enclosures a counterexample exists (so for the constants themselves);
        ``DEPENDS``: false for some values in the enclosures, true for others possibly.
    """
    t0 = time.perf_counter()
    sentences = []
    if pf.vacuous:
        return {"verdict": "VERIFIED", "sentences": [], "seconds": 0.0, "reason": "the domain is empty"}
    qi = QepcadInput(pf)
    hyp = L.AND(pf.graphs, pf.enclosure_formula(), pf.domain)

    def left():
        return None if timeout is None else max(0.01, timeout - (time.perf_counter() - t0))

    answered = {}  # input text -> (status, output): a sentence that prints alike is asked once

    def ask(body, quant="A", prefix=()):
        if body in (L.TRUE, L.FALSE):  # folded already: nothing to ask
            return "ok", "TRUE" if body == L.TRUE else "FALSE"
        text = sentence_text(qi, body, quant, prefix)
        if text not in answered:
            status, formula, raw = run_qepcad(text, left())
            answered[text] = status, (formula if status == "ok" else raw)
            out = answered[text][1]
            sentences.append({"input": text, "output": out if status == "ok" else f"{status}: {out}"})
        return answered[text]

    def done(verdict, **kw):
        return {"verdict": verdict, "sentences": sentences, "seconds": time.perf_counter() - t0, **kw}

    # Defined and true everywhere: one sentence, hyp -> (defined and statement), which holds iff
    # both questions below answer TRUE; its polynomials are the first question's, so it costs
    # one QEPCAD run where the two questions cost two.  Any other answer: ask them in turn.
    both_false = False  # the combined sentence answered FALSE
    if pf.defined != L.TRUE:
        status, out = ask(L.IMPLIES(hyp, L.AND(pf.defined, pf.statement)))
        if status == "ok" and out == "TRUE":
            return done("VERIFIED")
        both_false = status == "ok" and out == "FALSE"
    # false where defined (as Z3's first query), then undefined somewhere
    status, out = ask(L.IMPLIES(L.AND(hyp, pf.defined), pf.statement))
    if status != "ok":
        return done("UNKNOWN", reason=_no_answer(pf, status, out, time.perf_counter() - t0))
    if out not in ("TRUE", "FALSE"):
        return done("UNKNOWN", reason=f"qepcad answered {out[:200]!r} for a sentence")
    if out == "TRUE":
        if both_false:  # true where defined, not (defined and true) everywhere: undefined somewhere
            return done("UNDEFINED")
        if pf.defined != L.TRUE:
            status, out = ask(L.IMPLIES(hyp, pf.defined))
            if status != "ok":
                return done("UNKNOWN", reason=_no_answer(pf, status, out, time.perf_counter() - t0))
            if out != "TRUE":
                return done("UNDEFINED" if out == "FALSE" else "UNKNOWN")
        return done("VERIFIED")
    if not pf.enclosures:
        return done("REFUTED")
    # for every value of the constants in their enclosures: does a counterexample exist?
    consts = [n for n in qi.order() if pf.kinds[n] == "constant"]
    body = L.IMPLIES(pf.enclosure_formula(),
                     L.AND(pf.graphs, pf.domain, pf.defined, L.NOT(pf.statement)))
    status, out = ask(body, "E", prefix=[(c, "A") for c in consts])
    if status != "ok":
        return done("UNKNOWN", reason=_no_answer(pf, status, out, time.perf_counter() - t0))
    if out == "TRUE":
        return done("REFUTED")
    return done("DEPENDS", reason="false for some values of the constants in their enclosures, "
                                  "true for others")


def region(pf, free, timeout=None):
    """The quantifier-free formula, in the ``free`` variables, of the set where the statement holds
    for all values of the other variables; constants are free too, with their enclosures assumed,
    and so are the domain conditions on the free variables alone.

    Returns ``(status, text, sympy_boolean_or_None, input)``.
    """
    qi = QepcadInput(pf)
    consts = [n for n in pf.names if pf.kinds[n] == "constant" and n not in free]
    free = list(free) + consts
    free_set = set(free)
    # split the domain into conditions on the free variables alone and the rest
    parts = list(pf.domain[1]) if pf.domain[0] == "and" else [pf.domain]
    on_free, rest = [], []
    for p in parts:
        vs = set()
        for leaf in L.leaves(p):
            if leaf[0] == "r":
                for exps in pf.polys[leaf[1]].to_dict():
                    vs |= {pf.names[j] for j, k in enumerate(exps) if k}
        (on_free if vs <= free_set else rest).append(p)
    assume = L.AND(pf.enclosure_formula(), *on_free)
    body = L.IMPLIES(L.AND(pf.graphs, *rest), pf.statement)
    quantifiers = [(n, "A") for n in qi.order(free) if n not in free_set]
    text = qi.text(quantifiers, qi.formula(body), free=free,
                   assume=None if assume == L.TRUE else qi.formula(assume))
    status, formula, raw = run_qepcad(text, timeout)
    if status != "ok":
        return status, raw, None, text
    origin = {qi.qname[n]: pf.origin[n] for n in pf.names}
    try:
        parsed = parse_formula(formula, origin)
    except ProverError:
        parsed = None
    return status, formula, parsed, text


# ----------------------------------------------------------------------------- output reader

_TOKEN = re.compile(r"\s*(<==>|==>|<==|/\\|\\/|/=|<=|>=|[<>=~\[\]\(\)\+\-\^]|\d+(?:/\d+)?|[A-Za-z_][A-Za-z0-9_]*)")


def _tokens(text):
    pos, out = 0, []
    text = text.strip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ProverError(f"qepcad output {text[pos:pos + 20]!r} is not a formula this reader knows")
        out.append(m.group(1))
        pos = m.end()
    return out


def parse_formula(text: str, names: dict):
    """QEPCAD's quantifier-free formula as a SymPy Boolean; ``names`` maps QEPCAD names to
    SymPy objects.  Extended atoms (``_root_``) raise :class:`ProverError`."""
    reader = _FormulaReader(text, names)
    out = reader.formula()
    if reader.peek() is not None:
        raise ProverError(f"qepcad output {text[:80]!r}: unexpected {reader.peek()!r}")
    return out


class _FormulaReader:
    """Recursive descent over the tokens of one QEPCAD formula (see :func:`parse_formula`)."""

    def __init__(self, text, names):
        self.text = text
        self.names = names
        self.toks = _tokens(text)
        self.pos = 0

    def peek(self):
        return self.toks[self.pos] if self.pos < len(self.toks) else None

    def take(self, expect=None):
        t = self.peek()
        if t is None or (expect is not None and t != expect):
            raise ProverError(f"qepcad output {self.text[:80]!r}: expected {expect or 'more'}, found {t!r}")
        self.pos += 1
        return t

    def formula(self):
        a = self.conj()
        while self.peek() in ("\\/", "==>", "<==", "<==>"):
            op = self.take()
            b = self.conj()
            a = {"\\/": sp.Or, "==>": sp.Implies, "<==": lambda x, y: sp.Implies(y, x),
                 "<==>": sp.Equivalent}[op](a, b)
        return a

    def conj(self):
        a = self.unary()
        while self.peek() == "/\\":
            self.take()
            a = sp.And(a, self.unary())
        return a

    def unary(self):
        t = self.peek()
        if t == "~":
            self.take()
            return sp.Not(self.unary())
        if t == "[":
            self.take()
            f = self.formula()
            self.take("]")
            return f
        if t == "TRUE":
            self.take()
            return sp.true
        if t == "FALSE":
            self.take()
            return sp.false
        lhs = self.poly()
        op = self.take()
        rel = {"<": sp.Lt, "<=": sp.Le, ">": sp.Gt, ">=": sp.Ge, "=": sp.Eq, "/=": sp.Ne}.get(op)
        if rel is None:
            raise ProverError(f"qepcad output {self.text[:80]!r}: {op!r} is not a relation")
        return rel(lhs, self.poly())

    def poly(self):
        terms = []
        sign = 1
        if self.peek() in ("+", "-"):
            sign = -1 if self.take() == "-" else 1
        terms.append(sign * self.term())
        while self.peek() in ("+", "-"):
            sign = -1 if self.take() == "-" else 1
            terms.append(sign * self.term())
        return sp.Add(*terms)

    def term(self):
        fs = [self.factor()]
        while self.peek() is not None and (re.match(r"\d|[A-Za-z_]", self.peek()) or self.peek() == "(") \
                and self.peek() not in ("TRUE", "FALSE"):
            fs.append(self.factor())
        return sp.Mul(*fs)

    def factor(self):
        t = self.take()
        if re.match(r"\d", t):
            base = sp.Rational(Fraction(t))
        elif t == "(":
            base = self.poly()
            self.take(")")
        elif t.startswith("_root_"):
            raise ProverError(f"qepcad output {self.text[:80]!r} uses an extended atom ({t})")
        elif t in self.names:
            base = self.names[t]
        else:
            raise ProverError(f"qepcad output {self.text[:80]!r}: unknown name {t!r}")
        if self.peek() == "^":
            self.take()
            base = base ** int(self.take())
        return base
