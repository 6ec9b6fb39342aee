"""Printed decimals as rounded numbers: does a numeric equation fail for every value they round?

``y = 0.72 x = 21.9`` with ``x = -30``: if ``0.72`` stands for any number in [0.715, 0.725]
and ``21.9`` for any in [21.85, 21.95], the left side lies in [-21.75, -21.45] and cannot equal
the right: the step is false however the paper rounded.  ``2\\pi \\cdot 3 = 18.8 \\cdot 1`` is
not refuted: the coefficient may be a rounded 6.283...

Each decimal of a side is replaced by a fresh name, the side is read again by the project's
reader and evaluated in balls (python-flint ``arb``, :mod:`dsm_symbolic.decision.prover.arbeval`), each
name a ball of half a unit in the decimal's last place.  Nothing is evaluated as Python.
"""

from __future__ import annotations

import re

import sympy as sp

from ...errors import DsmError
from ...reading.latex.convert import parse_chain
from . import reader as R

_DECIMAL = re.compile(r"(?<![\d.^_])(?<![_^]\{)(?<![_^]\{\s)(\d+)\.(\d+)(?![\d.])")
_NAME = "\\zeta_{{90{}}}"   # a name no paper prints; the reader keeps it apart


def _side(latex, values):
    """(expression with decimal names, {name: (centre, half width)}) or None."""
    widths, names = {}, []

    def put(m):
        k = len(names)
        name = _NAME.format(k)
        names.append(name)
        widths[k] = (sp.Rational(m.group(0)), sp.Rational(1, 2 * 10 ** len(m.group(2))))
        return " " + name + " "

    text = _DECIMAL.sub(put, latex)
    if len(names) > 8:
        return None
    try:
        chain = parse_chain(text, symbols=R._PlainNames())
    except DsmError:
        return None
    if chain.relations or not isinstance(chain.parts[0], sp.Expr):
        return None
    expr = chain.parts[0].xreplace(values)
    syms = {sp.Symbol(f"zeta90{k}"): w for k, w in widths.items()}
    if expr.free_symbols - set(syms):
        return None
    return expr, {s: w for s, w in syms.items() if s in expr.free_symbols}


def apart(la, lb, values):
    """Do the two printed sides differ for every value their decimals may have been rounded
    from?  False when it cannot be shown (names left, an unreadable side, balls that meet)."""
    from flint import arb, fmpq

    from ...decision.prover import arbeval

    balls = []
    for latex in (la, lb):
        got = _side(latex, values)
        if got is None:
            return False
        expr, widths = got
        order = sorted(widths, key=lambda s: s.name)
        try:
            f = arbeval.compile_expr(expr, order)
            v = f(tuple(arb(fmpq(int(widths[s][0].p), int(widths[s][0].q)),
                            fmpq(int(widths[s][1].p), int(widths[s][1].q))) for s in order))
        except (DsmError, ArithmeticError, TypeError, ValueError):
            return False
        if not v.is_finite():
            return False
        balls.append(v)
    d = balls[0] - balls[1]
    return bool(d > 0 or d < 0)
