"""latex2sympy's tree of an arithmetic skeleton, read without ANTLR.

The converter (:mod:`dsm_symbolic.reading.latex.convert`) flattens every construct of a side into a
placeholder, so what is left for the parser is a string in a language of six operators::

    additive := mp (("+" | "-") mp)*
    mp       := unary (("\\cdot" | "/") unary)*
    unary    := ("+" | "-") unary | power+              (adjacent powers: implicit product)
    power    := comp ("^" "{" additive "}")?
    comp     := "\\variable{a<k>}" | "\\frac{" additive "}{" additive "}"
              | "\\sqrt" ("[" additive "]")? "{" additive "}"

This is the fragment of latex2sympy's grammar that skeletons use, with its associativity
(``\\cdot`` and ``/`` left to right at one level, implicit products binding tighter, a unary sign
taking the whole implicit product after it).  :func:`read` returns exactly the unevaluated tree
latex2sympy's converter builds for it (its ``mul_flat``/``add_flat`` flattening, a subtraction
as ``Mul(-1, x)``, a quotient as ``Mul(a, Pow(b, -1))``, ``\\sqrt`` as ``Pow(a, 1/2)``, a flat sum
as one ``Add``), or None for any other string; then the converter asks latex2sympy itself, which
parses or reports the error.  ANTLR's Python runtime costs milliseconds per parse (tens of
milliseconds while its prediction cache is cold), this reader microseconds; the equality of the
trees is tested on every skeleton of the first paper and on generated ones
(``tests/test_latex_safety.py``).

Leaves are placeholders only (the converter turns numbers into placeholders too), so none of
latex2sympy's rules for numbers (mixed fractions, integer quotients) and matrices (the leaves are
symbols) can apply.
"""

from __future__ import annotations

import re

import sympy as sp

_TOKEN = re.compile(r"\s*(?:\\variable\{(a[0-9]+)\}|(\\frac|\\sqrt|\\cdot)(?![a-zA-Z])|([-+/^{}\[\]]))")
_MINUS_ONE = sp.Integer(-1)


class _Reject(Exception):
    """Not a skeleton of the fragment above (latex2sympy decides)."""


def _tokens(src):
    out, pos, n = [], 0, len(src)
    while pos < n:
        m = _TOKEN.match(src, pos)
        if m is None:
            if src[pos:].strip() == "":
                break
            raise _Reject
        name, cmd, op = m.groups()
        out.append(("var", name) if name else (cmd or op, None))
        pos = m.end()
    return out


def _mul_flat(lh, rh):
    """latex2sympy's ``mul_flat``: one unevaluated ``Mul``, either side's factors spliced in."""
    if lh.is_Mul or rh.is_Mul:
        args = (list(lh.args) if lh.is_Mul else [lh]) + (list(rh.args) if rh.is_Mul else [rh])
        return sp.Mul(*args, evaluate=False)
    return sp.Mul(lh, rh, evaluate=False)


class _Reader:
    def __init__(self, toks):
        self.t = toks
        self.i = 0

    def peek(self):
        return self.t[self.i][0] if self.i < len(self.t) else None

    def take(self, kind):
        if self.peek() != kind:
            raise _Reject
        self.i += 1

    def additive(self):
        terms = [self.mp()]
        while self.peek() in ("+", "-"):
            op = self.peek()
            self.i += 1
            rh = self.mp()
            terms.append(rh if op == "+" else _mul_flat(_MINUS_ONE, rh))
        if len(terms) == 1:
            return terms[0]
        # no term is an Add (a group is a placeholder), so latex2sympy's add_flat and its
        # one-pass fold of a longer sum (l2s._make_converters) both give one flat Add
        return sp.Add(*terms, evaluate=False)

    def mp(self):
        lh = self.unary()
        while self.peek() in ("\\cdot", "/"):
            op = self.peek()
            self.i += 1
            rh = self.unary()
            lh = _mul_flat(lh, rh) if op == "\\cdot" else \
                sp.Mul(lh, sp.Pow(rh, -1, evaluate=False), evaluate=False)
        return lh

    def unary(self):
        op = self.peek()
        if op == "+":
            self.i += 1
            return self.unary()
        if op == "-":
            self.i += 1
            return _mul_flat(_MINUS_ONE, self.unary())
        factors = [self.power()]
        while self.peek() in ("var", "\\frac", "\\sqrt"):
            factors.append(self.power())
        out = factors[-1]
        for f in reversed(factors[:-1]):  # latex2sympy multiplies from the right end
            out = _mul_flat(f, out)
        return out

    def power(self):
        base = self.comp()
        if self.peek() == "^":
            self.i += 1
            base = sp.Pow(base, self.braced(), evaluate=False)
            if self.peek() == "^":
                raise _Reject  # a double superscript: the converter never writes one
        return base

    def braced(self):
        self.take("{")
        e = self.additive()
        self.take("}")
        return e

    def comp(self):
        kind = self.peek()
        if kind == "var":
            name = self.t[self.i][1]
            self.i += 1
            return sp.Symbol(name)
        if kind == "\\frac":
            self.i += 1
            top, bot = self.braced(), self.braced()
            return sp.Mul(top, sp.Pow(bot, -1, evaluate=False), evaluate=False)
        if kind == "\\sqrt":
            self.i += 1
            if self.peek() == "[":
                self.i += 1
                r = self.additive()
                self.take("]")
                return sp.Pow(self.braced(), 1 / r, evaluate=False)
            return sp.Pow(self.braced(), sp.S.Half, evaluate=False)
        raise _Reject


def read(src: str):
    """latex2sympy's unevaluated tree of the skeleton ``src``, or None if ``src`` is not in the
    fragment (module docstring)."""
    try:
        toks = _tokens(src)
        if not toks:
            return None
        r = _Reader(toks)
        tree = r.additive()
        return tree if r.i == len(toks) else None
    except (_Reject, RecursionError):
        return None
