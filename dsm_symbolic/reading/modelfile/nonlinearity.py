"""The ``[nonlinearity]`` table of a model file: its kind, its parameters, and for
``kind = "static"`` the user's piecewise element ``y = '\\begin{cases} ... \\end{cases}'``.

Split from :mod:`dsm_symbolic.reading.modelfile.read` (which re-exports :data:`NONLIN_KINDS`): one concern,
reading and checking the element.  Every entry goes through the model grammar
(:func:`~dsm_symbolic.reading.modelfile.grammar.parse_expression`, the LaTeX reader); nothing is evaluated.
Errors are one line naming the key and its value (:class:`~dsm_symbolic.errors.ModelError`).

A static element::

    [nonlinearity]
    kind = "static"
    input = "x"            # optional: the name of the element's input in y (default x)
    y = '\\begin{cases} -1 & x < -1 \\\\ x^3 & -1 \\le x \\le 1 \\\\ 1 & x > 1 \\end{cases}'

Each row is ``value & condition``: the value a polynomial in the input (coefficients numbers
or declared symbols with values), the condition one interval of the input (``x < c``,
``c \\le x``, ``c_1 \\le x < c_2``, ``|x| \\le c``) with rational ends at the values; the
intervals must cover the real line without overlapping (their ends may be open or closed:
single points do not change a describing function).  Only polynomial pieces have the exact
describing function of :mod:`dsm_symbolic.analysis.describing.fourier`; any other piece is refused
(certified quadrature is not implemented).
"""

from __future__ import annotations

import re

import sympy as sp

from ...errors import ModelError
from .grammar import MAX_TEXT, _check_keys, _fail, _latex, _prefix, _type_name, parse_expression
from ...analysis.describing.base import Nonlinearity

NONLIN_KINDS = {
    "relay": {"kind", "amplitude"},
    "relay_hysteresis": {"kind", "amplitude", "hysteresis"},
    "saturation": {"kind", "amplitude", "limit"},
    "dead_zone_relay": {"kind", "amplitude", "dead_zone"},
    "power_relay": {"kind", "amplitude", "exponent"},
    "super_twisting": {"kind", "k1", "k2"},
    "twisting": {"kind", "c1", "c2"},
    "backlash": {"kind", "width", "slope"},
    "three_level_relay": {"kind", "amplitude", "dead_zone", "hysteresis"},
    "dead_zone": {"kind", "slope", "dead_zone"},
    "asymmetric_saturation": {"kind", "slope", "lower", "upper"},
    "static": {"kind", "y", "input"},
}

#: limits of a static element (each piece's closed form is derived symbolically)
MAX_PIECES = 12
MAX_PIECE_DEGREE = 7

_INPUT = re.compile(r"\\?([A-Za-z]|alpha|beta|gamma|delta|epsilon|eta|theta|kappa|lambda|mu|nu|"
                    r"xi|rho|sigma|tau|phi|chi|psi|omega)\Z")


def parameter(table, key, where, symbols, values, default=None):
    """The exact value of ``table[key]`` (an expression of declared symbols at the values)."""
    if key not in table:
        if default is None:
            _fail(where, f"missing key {key}")
        return default
    e = parse_expression(table[key], f"{where}.{key}", symbols)
    v = e.xreplace(values)
    if v.free_symbols:
        raise ModelError(f"{where}.{key}: parameter without a value: "
                         f"{', '.join(sorted(s.name for s in v.free_symbols))}")
    return v


def positive_parameter(table, key, where, symbols, values, default=None):
    v = parameter(table, key, where, symbols, values, default)
    if not v > 0:
        _fail(f"{where}.{key}", f"{key}={v} must be positive")
    return v


def read_nonlinearity(table, values, symbols):
    """The :class:`Nonlinearity` of the ``[nonlinearity]`` table (``None``: the ideal relay)."""
    if table is None:
        return Nonlinearity()
    where = "nonlinearity"
    if not isinstance(table, dict):
        _fail(where, f"expected a table, got {_type_name(table)}")
    kind = table.get("kind")
    if kind is None:
        _fail(where, f"missing key kind (one of {', '.join(NONLIN_KINDS)})")
    if not isinstance(kind, str) or kind not in NONLIN_KINDS:
        _fail(f"{where}.kind", f"unknown kind {_prefix(kind, 30)!r} (one of {', '.join(NONLIN_KINDS)})")
    _check_keys(table, NONLIN_KINDS[kind], where)

    def pos(key, default=None):
        return positive_parameter(table, key, where, symbols, values, default=default)

    one = sp.Integer(1)
    if kind in ("super_twisting", "twisting", "backlash", "dead_zone",
                "asymmetric_saturation", "static"):
        M = one
    else:
        M = pos("amplitude", one)
    if kind == "relay_hysteresis":
        return Nonlinearity(kind, M, hysteresis=pos("hysteresis"))
    if kind == "saturation":
        return Nonlinearity(kind, M, limit=pos("limit"))
    if kind == "dead_zone_relay":
        return Nonlinearity(kind, M, dead_zone=pos("dead_zone"))
    if kind == "power_relay":
        rho = pos("exponent")
        if not rho < 1:
            _fail(f"{where}.exponent", f"exponent={rho} must be below 1 (0 < rho < 1; rho = 1 is "
                                       "linear, use a [loop] gain)")
        return Nonlinearity(kind, M, exponent=rho)
    if kind == "super_twisting":
        return Nonlinearity(kind, M, k1=pos("k1"), k2=pos("k2"))
    if kind == "twisting":
        c1, c2 = pos("c1"), pos("c2")
        if not c1 > c2:
            _fail(f"{where}.c2", f"twisting needs c1 > c2 > 0, got c1={c1}, c2={c2}")
        return Nonlinearity(kind, M, c1=c1, c2=c2)
    if kind == "relay":
        return Nonlinearity(kind, M)
    return _read_new_kind(kind, table, where, symbols, values, M)


def _read_new_kind(kind, table, where, symbols, values, M):
    from ...analysis.describing import hysteretic, piecewise_kinds

    def val(key):
        return parameter(table, key, where, symbols, values)

    if kind == "backlash":
        b, k = val("width"), val("slope")
        hysteretic.check_backlash(b, k)
        return Nonlinearity(kind, M, width=b, slope=k)
    if kind == "three_level_relay":
        d, h = val("dead_zone"), val("hysteresis")
        hysteretic.check_three_level(d, h)
        return Nonlinearity(kind, M, dead_zone=d, hysteresis=h)
    if kind == "dead_zone":
        k, d = val("slope"), val("dead_zone")
        piecewise_kinds.check_dead_zone(k, d)
        return Nonlinearity(kind, M, slope=k, dead_zone=d)
    if kind == "asymmetric_saturation":
        k, lo, up = val("slope"), val("lower"), val("upper")
        piecewise_kinds.check_saturation(k, lo, up)
        return Nonlinearity(kind, M, slope=k, lower=lo, upper=up)
    if kind == "static":
        return Nonlinearity(kind, M, pieces=read_pieces(table, symbols, values))
    raise AssertionError(kind)  # pragma: no cover - NONLIN_KINDS lists the kinds above


# --------------------------------------------------------------------------- static elements


def _input_symbol(table, symbols):
    name = table.get("input", "x")
    if not isinstance(name, str) or not _INPUT.match(name.strip()):
        _fail("nonlinearity.input", f"{_prefix(name, 30)!r} is not a one-letter or Greek name "
                                    "(e.g. \"x\" or \"\\\\sigma\")")
    name = name.strip().lstrip("\\")
    if name in symbols:
        _fail("nonlinearity.input", f"input {name} is declared in [symbols]; the element's input "
                                    "must be a name of its own")
    if name in ("s", "e", "i", "I", "E"):
        _fail("nonlinearity.input", f"input {name} is reserved (the Laplace variable, e or i)")
    return sp.Symbol(name, real=True)


def _rows(text, where):
    t = text.strip()
    begin, end = r"\begin{cases}", r"\end{cases}"
    if not t.startswith(begin):
        return [(t, None)]  # one polynomial on the whole line
    if not t.endswith(end):
        _fail(where, "\\begin{cases} without a closing \\end{cases}")
    inner = t[len(begin):-len(end)]
    if begin in inner or end in inner:
        _fail(where, "nested cases are not supported")
    rows = [r for r in re.split(r"\\\\", inner) if r.strip()]
    if not rows:
        _fail(where, "empty cases")
    if len(rows) > MAX_PIECES:
        _fail(where, f"{len(rows)} pieces, more than {MAX_PIECES}")
    out = []
    for i, r in enumerate(rows, 1):
        parts = r.split("&")
        if len(parts) != 2 or not parts[0].strip() or not parts[1].strip():
            _fail(where, f"row {i} {r.strip()[:40]!r} is not 'value & condition'")
        out.append((parts[0].strip(), parts[1].strip()))
    return out


def _bound(e, where, x, values):
    v = e.xreplace(values) if isinstance(e, sp.Basic) else e
    if not isinstance(v, sp.Basic) or v.has(x) or v.free_symbols or not v.is_Rational:
        _fail(where, f"interval end {e} is not a rational number at the values")
    return v


def _interval(cond, where, x, values):
    """``(lo, hi)`` of a condition on ``x`` (one interval)."""
    rels = list(cond.args) if isinstance(cond, sp.And) else [cond]
    lo, hi = -sp.oo, sp.oo
    for r in rels:
        if not isinstance(r, sp.core.relational.Relational) or isinstance(r, (sp.Eq, sp.Ne)):
            _fail(where, f"condition {cond} is not an interval of {x} (write e.g. "
                         f"{x} < 1, 0 \\le {x} < 1, |{x}| \\le 1)")
        small, big = (r.lhs, r.rhs) if isinstance(r, (sp.LessThan, sp.StrictLessThan)) else (r.rhs, r.lhs)
        if small == x:
            hi = min(hi, _bound(big, where, x, values))
        elif big == x:
            lo = max(lo, _bound(small, where, x, values))
        elif small == sp.Abs(x):
            c = _bound(big, where, x, values)
            lo, hi = max(lo, -c), min(hi, c)
        else:
            _fail(where, f"condition {r} is not of the form {x} < c, c < {x} or |{x}| < c")
    if not lo < hi:
        _fail(where, f"condition {cond} is empty or a single point")
    return lo, hi


def _polynomial(value, where, x, values):
    from ...analysis.describing import fourier

    v = value.xreplace(values)
    extra = sorted(s.name for s in v.free_symbols - {x})
    if extra:
        raise ModelError(f"{where}: parameter without a value: {', '.join(extra)}")
    try:
        P = sp.Poly(v, x)
    except sp.PolynomialError:
        P = None
    if P is None or not all(c.is_number and c.is_real for c in P.coeffs()):
        _fail(where, f"piece {v} is not a polynomial in {x} with real coefficients (only "
                     "polynomial pieces have an exact describing function; certified quadrature "
                     "of other pieces is not implemented)")
    if P.degree() > MAX_PIECE_DEGREE:
        _fail(where, f"piece of degree {P.degree()}, more than {MAX_PIECE_DEGREE}")
    return sp.expand(P.as_expr().xreplace({x: fourier.X}))


def read_pieces(table, symbols, values):
    """The ``(lo, hi, p)`` pieces of ``y`` (module docstring), sorted, covering the line."""
    where = "nonlinearity.y"
    if "y" not in table:
        _fail("nonlinearity", "missing key y (the element, e.g. '\\begin{cases} ... \\end{cases}')")
    text = table["y"]
    if not isinstance(text, str):
        _fail(where, f"expected a string, got {_type_name(text)}")
    if len(text) > MAX_PIECES * MAX_TEXT:
        _fail(where, f"longer than {MAX_PIECES * MAX_TEXT} characters")
    x = _input_symbol(table, symbols)
    syms = {**symbols, x.name: x}
    pieces = []
    for i, (vtext, ctext) in enumerate(_rows(text, where), 1):
        here = f"{where} row {i}"
        value = parse_expression(vtext, here, syms)
        if ctext is None:
            lo, hi = -sp.oo, sp.oo
        else:
            lo, hi = _interval(_latex(ctext, here, syms), here, x, values)
        pieces.append((lo, hi, _polynomial(value, here, x, values)))
    pieces.sort(key=lambda p: (p[0] != -sp.oo, p[0] if p[0] != -sp.oo else 0))
    if pieces[0][0] != -sp.oo:
        _fail(where, f"the pieces do not cover the real line: nothing for {x} < {pieces[0][0]}")
    if pieces[-1][1] != sp.oo:
        _fail(where, f"the pieces do not cover the real line: nothing for {x} > {pieces[-1][1]}")
    for (l1, h1, _), (l2, h2, _) in zip(pieces, pieces[1:]):
        if h1 < l2:
            _fail(where, f"the pieces do not cover the real line: nothing for {h1} < {x} < {l2}")
        if h1 > l2:
            _fail(where, f"the pieces overlap on {l2} < {x} < {h1}")
    return tuple(pieces)
