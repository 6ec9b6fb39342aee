"""The restricted grammar of model files: exact numbers, expressions, matrices, transfer functions.

Every expression goes through the LaTeX reader (:func:`dsm_symbolic.reading.latex.parse_math`) and is
then restricted to rational functions of declared symbols; numbers are read by a strict
decimal/rational grammar (:func:`exact_number`).  Nothing reaches ``eval``, ``exec``,
``sympify`` or ``parse_expr``.  Split from :mod:`dsm_symbolic.reading.modelfile.read` (which re-exports
these names) so that each module holds one concern.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

import sympy as sp

from ...loops import symbols as S
from ...errors import DsmError, ModelError, ParseError
from ...decision.exact.ratfunc import numer_denom

#: limits that keep every model small enough to analyse exactly (and every hostile file cheap)
MAX_FILE_BYTES = 256 * 1024
MAX_TEXT = 2000          # characters per expression
MAX_ORDER = 10           # states of a block (and of the composed loop)
MAX_EXPONENT = 64        # |integer exponent| in an expression
MAX_DIGITS = 60          # digits of a number in an expression or value
MAX_BITS = 200           # ~ MAX_DIGITS decimal digits
MAX_SYMBOLS = 32
MAX_DEGREE = 64          # bound on the total degree of an entry, checked before any expansion

# an exact number: optional sign, decimal (with optional exponent), optional /denominator
_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d{1,2})?(/\+?\d+)?\Z")


# --------------------------------------------------------------------------- helpers


def _type_name(v):
    return {str: "string", int: "integer", float: "float", bool: "boolean", list: "array",
            dict: "table"}.get(type(v), type(v).__name__)


def _prefix(value, n):
    """``str(value)[:n]`` without building all of ``str(value)``: a hostile value may be an
    array of millions of entries, whose full text costs seconds for the 30 characters a message
    shows.  Containers are written piece by piece as ``str`` writes them (elements by ``repr``,
    a container met again inside itself as ``[...]`` / ``{...}``) until ``n`` characters exist."""
    if not isinstance(value, (list, tuple, dict)):
        return str(value)[:n]
    out, size = [], 0
    for piece in _pieces(value, ()):
        out.append(piece)
        size += len(piece)
        if size >= n:
            break
    return "".join(out)[:n]


def _pieces(v, path):
    # the fragments of repr(v), lazily; ``path``: ids of the containers v lies inside
    if not isinstance(v, (list, tuple, dict)):
        yield repr(v)
        return
    if id(v) in path:
        yield {list: "[...]", dict: "{...}"}.get(type(v), "(...)")
        return
    path = path + (id(v),)
    if isinstance(v, dict):
        yield "{"
        for i, (k, x) in enumerate(v.items()):
            yield (", " if i else "") + repr(k) + ": "
            yield from _pieces(x, path)
        yield "}"
        return
    yield "[" if isinstance(v, list) else "("
    for i, x in enumerate(v):
        if i:
            yield ", "
        yield from _pieces(x, path)
    yield "]" if isinstance(v, list) else ("," if len(v) == 1 else "") + ")"


def _show(text, n=40):
    """A key or name for a one-line message: at most ``n`` characters, control characters
    escaped (a hostile key cannot break the line)."""
    short = _prefix(text, n + 1)
    out = short[:n].encode("unicode_escape").decode("ascii")
    return out + ("..." if len(short) > n else "")


def _fail(where, msg):
    raise ModelError(f"{where}: {msg}")


def _check_keys(table, allowed, where):
    """Unknown keys are errors naming the key (sorted, so the message is deterministic)."""
    if not isinstance(table, dict):
        _fail(where, f"expected a table, got {_type_name(table)}")
    unknown = sorted(k for k in table if k not in allowed)
    if unknown:
        key = unknown[0]
        pre = f"{where}." if where else ""
        raise ModelError(f"unknown key {pre}{_show(key, 60)} (allowed: {', '.join(sorted(allowed))})")


def exact_number(text, where="value"):
    """An exact rational from a decimal or rational literal (``"0.01"``, ``"-1/100"``, ``"2e-3"``).

    A strict grammar (regular expression), so no text is ever evaluated.  Raises
    :class:`ModelError` naming ``where`` for anything else.
    """
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        _fail(where, f"expected a number or a string holding one, got {_type_name(text)}")
    if isinstance(text, int):
        if abs(text) >= 10**MAX_DIGITS:
            _fail(where, "integer has too many digits")
        return sp.Integer(text)
    if isinstance(text, float):
        if not math.isfinite(text):
            _fail(where, f"{text!r} is not a finite number")
        text = repr(text)  # the shortest decimal that round-trips: what the file says
    t = text.strip()
    if len(t) > 2 * MAX_DIGITS or not _NUMBER.match(t):
        _fail(where, f"{text[:40]!r} is not an exact decimal or rational (e.g. \"0.01\", \"1/100\")")
    num, _, den = t.partition("/")
    q = Fraction(num)  # Fraction parses decimal and exponent notation exactly
    if den:
        d = int(den)
        if d == 0:
            _fail(where, f"{text!r} divides by zero")
        q = q / d
    return sp.Rational(q.numerator, q.denominator)


def _walk_check(e, where, allow_s, symbols):
    """Restrict a parsed expression to rational functions of declared symbols (and ``s``)."""
    for node in sp.preorder_traversal(e):
        if isinstance(node, sp.Symbol):
            continue
        if isinstance(node, (sp.Add, sp.Mul)):
            continue
        if isinstance(node, sp.Pow):
            ex = node.exp
            if ex.is_Rational and not ex.is_Integer:
                # a gain with a radical (k_1 = 1.5\sqrt{L}): a root of a positive parameter,
                # a real constant of the rational function in s
                if int(ex.q) > 4 or any(x.name == "s" for x in node.base.free_symbols):
                    _fail(where, f"exponent {ex} is not an integer (a root is allowed of a positive "
                                 "parameter, square to fourth, not of s)")
                if node.base.is_positive is not True:
                    _fail(where, f"the root of {node.base} is not known to be real: declare its "
                                 "symbols positive")
                continue
            if not ex.is_Integer:
                _fail(where, f"exponent {ex} is not an integer (only rational functions are allowed)")
            if abs(int(ex)) > MAX_EXPONENT:
                _fail(where, f"exponent {ex} exceeds {MAX_EXPONENT}")
            continue
        if isinstance(node, sp.Rational):
            # bit lengths, not str(): printing a huge integer is itself a ValueError
            if max(abs(int(node.p)).bit_length(), int(node.q).bit_length()) > MAX_BITS:
                _fail(where, f"number with more than {MAX_DIGITS} digits")
            continue
        if node is sp.pi:
            continue
        if isinstance(node, sp.Float):
            continue  # replaced by its exact decimal below
        if node in (sp.zoo, sp.oo, -sp.oo, sp.nan):
            _fail(where, "expression is not finite (division by zero?)")
        if isinstance(node, sp.Function) or isinstance(node, sp.core.function.AppliedUndef):
            _fail(where, f"function {type(node).__name__} is not allowed in a model "
                         "(only + - * / and integer powers)")
        if node is sp.I or (isinstance(node, sp.Number) and not node.is_real):
            _fail(where, "complex numbers are not allowed in a model")
        _fail(where, f"{type(node).__name__} is not allowed in a model (only + - * / and integer powers)")


def degree_bound(e):
    """An upper bound of the total degree of numerator and denominator of ``e`` (all symbols),
    computed on the unexpanded tree: ``deg(a + b) <= max``, ``deg(a b) <= sum``,
    ``deg(a^k) <= |k| deg(a)``.  Cheap, so a huge product is rejected before it is expanded."""
    if isinstance(e, sp.Symbol):
        return 1
    if isinstance(e, sp.Add):
        return max(degree_bound(a) for a in e.args)
    if isinstance(e, sp.Mul):
        return sum(degree_bound(a) for a in e.args)
    if isinstance(e, sp.Pow) and e.exp.is_Integer:
        return abs(int(e.exp)) * degree_bound(e.base)
    return 0


def parse_expression(value, where, symbols, *, allow_s=False):
    """Read one entry (a number or a LaTeX string) as a SymPy expression of declared symbols.

    Parameters
    ----------
    value : str, int or float
        The TOML value.  Strings go through the LaTeX reader; integers and floats are exact
        (a float is read as its shortest round-trip decimal).
    where : str
        Dotted path of the entry, used in every error message.
    symbols : dict
        Declared ``name -> Symbol`` (with its assumptions).
    allow_s : bool
        Whether the Laplace variable ``s`` may appear (transfer functions only).
    """
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        _fail(where, f"expected a string or a number, got {_type_name(value)}")
    if not isinstance(value, str):
        return exact_number(value, where)
    if len(value) > MAX_TEXT:
        _fail(where, f"expression longer than {MAX_TEXT} characters")
    if not value.strip():
        _fail(where, "empty expression")
    if _NUMBER.match(value.strip()):
        return exact_number(value, where)
    word = _whole_name(value, where, symbols)
    if word is not None:
        return word
    expr = _latex(value, where, symbols)
    if isinstance(expr, sp.MatrixBase) or not isinstance(expr, sp.Expr):
        _fail(where, f"expected an expression, got {type(expr).__name__}")
    _walk_check(expr, where, allow_s, symbols)
    if degree_bound(expr) > MAX_DEGREE:
        _fail(where, f"expression of degree up to {degree_bound(expr)}, more than {MAX_DEGREE}")
    floats = expr.atoms(sp.Float)
    if floats:
        expr = expr.xreplace({f: exact_number(str(f), where) for f in floats})
    rep = {}
    # by name: a set's order follows the hash seed, and the first unknown name is the message
    for sym in sorted(expr.free_symbols, key=lambda x: x.name):
        name = sym.name
        if name == "s":
            if not allow_s:
                _fail(where, "the Laplace variable s may appear only in a transfer function")
            rep[sym] = S.s
            continue
        if name not in symbols:
            _unknown_symbol(value, name, where, symbols)
        rep[sym] = symbols[name]
    return expr.xreplace(rep) if rep else expr


#: a plain name of several letters (no backslash): LaTeX reads ``theta`` as ``t h e t a``
_WORD = re.compile(r"[A-Za-z]{2,}")


def _whole_name(value, where, symbols):
    """The symbol an entry names when the entry is one plain word of several letters.

    In LaTeX ``theta`` is the product ``t h e t a``; a model file that declares ``theta``
    means the one symbol (``delay = "theta"``), and one that does not has an unknown symbol
    named ``theta``, not ``t``.  A word whose letters are all declared one-letter symbols
    (``ab`` with ``a`` and ``b`` declared) and the reserved names (``pi``) keep their LaTeX
    reading; ``None`` then (and for anything that is not one plain word of letters: ``c_1``
    and ``K1`` are the LaTeX reader's)."""
    w = value.strip()
    if not _WORD.fullmatch(w):
        return None
    if w in symbols:
        return symbols[w]
    if w in _RESERVED_WORDS or all(ch in symbols or ch == "s" for ch in w if ch.isalpha()):
        return None
    raise ModelError(f"{where}: unknown symbol {_show(w)} (declare it in [symbols])")


_RESERVED_WORDS = {"pi"}


def _unknown_symbol(value, name, where, symbols):
    """The one-line error for the unknown symbol ``name`` read from the entry ``value``.

    When a plain word of several letters in the entry holds the letter (``2 theta`` read as
    ``2 t h e t a``), the word is named: declared, it is read letter by letter inside an
    expression (``\\theta`` is the one symbol); undeclared, it is the unknown symbol."""
    for m in re.finditer(r"(?<![\\A-Za-z0-9_])[A-Za-z]{2,}(?![A-Za-z0-9_])", value):
        w = m.group(0)
        if name not in w or w in _RESERVED_WORDS:
            continue
        if w in symbols:
            from ..latex.names import GREEK

            how = f"write \\{w}" if w in GREEK else f"give {_show(w)} as the whole entry"
            raise ModelError(f"{where}: {_show(w)} inside an expression is read letter by letter "
                             f"(unknown symbol {_show(name)}); {how}")
        raise ModelError(f"{where}: unknown symbol {_show(w)} (declare it in [symbols])")
    raise ModelError(f"{where}: unknown symbol {_show(name)} (declare it in [symbols])")


def _latex(text, where, symbols=None):
    """The LaTeX reader, with the declared symbols as its name table (so the file's
    assumptions win over the library's) and its errors labelled by the entry's path."""
    from ..latex.convert import parse_math

    try:
        return parse_math(text, source=where, symbols=dict(symbols or {}))
    except DsmError as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        if msg.startswith(where):
            raise ParseError(msg) from None
        raise ParseError(f"{where}: {msg}") from None
    except RecursionError:
        raise ParseError(f"{where}: expression nested too deeply") from None


def read_matrix(value, where, symbols, *, vector=None):
    """A matrix from a TOML array of rows (or a flat array for a vector).

    ``vector="column"`` reads a flat array as a column, ``"row"`` as a row.
    """
    if not isinstance(value, list):
        _fail(where, f"expected an array of rows, got {_type_name(value)}")
    if not value:
        _fail(where, "matrix is empty")
    if all(not isinstance(r, list) for r in value):
        if vector is None:
            _fail(where, "expected an array of rows (e.g. [[\"0\", \"1\"], [\"-1\", \"-2\"]])")
        rows = [[v] for v in value] if vector == "column" else [value]
    elif all(isinstance(r, list) for r in value):
        rows = value
    else:
        _fail(where, "mixes rows and entries (every element must be a row, or none)")
    if len(rows) > MAX_ORDER + 1 or any(len(r) > MAX_ORDER + 1 for r in rows):
        _fail(where, f"matrix larger than {MAX_ORDER} x {MAX_ORDER}")
    width = len(rows[0])
    for i, r in enumerate(rows):
        if len(r) != width:
            _fail(where, f"ragged matrix: row {i + 1} has {len(r)} entries, row 1 has {width}")
        if width == 0:
            _fail(where, f"row {i + 1} is empty")
    entries = [[parse_expression(v, f"{where}[{i}][{j}]", symbols) for j, v in enumerate(r)]
               for i, r in enumerate(rows)]
    return sp.Matrix(entries)


def _shape_error(name, got, want, ref=None):
    extra = f" to match {ref}" if ref else ""
    raise ModelError(f"matrix {name} has shape {got}, expected {want}{extra}")


def read_transfer_function(value, where, symbols):
    """``(num, den)`` polynomials in ``s`` of a strictly proper rational transfer function."""
    G = parse_expression(value, where, symbols, allow_s=True)
    if not G.has(S.s):
        _fail(where, f"transfer function {G} does not depend on s")
    try:
        num, den = numer_denom(G)  # lowest terms (the sparse field; sympy.cancel for the rest)
    except ZeroDivisionError:
        _fail(where, f"transfer function {G} divides by zero")
    G = num / den
    try:
        pn, pd = sp.Poly(num, S.s), sp.Poly(den, S.s)
    except sp.PolynomialError:
        _fail(where, f"{G} is not a rational function of s")
    if pd.is_zero or pn.is_zero:
        _fail(where, "transfer function is zero")
    if pd.degree() > MAX_ORDER:
        _fail(where, f"denominator degree {pd.degree()} exceeds {MAX_ORDER}")
    if pn.degree() >= pd.degree():
        _fail(where, f"transfer function {G} is not strictly proper "
                     f"(numerator degree {pn.degree()} >= denominator degree {pd.degree()})")
    return pn.as_expr(), pd.as_expr()
