"""Model files: a user's loop described in TOML, read safely and analysed like a paper's loops.

A model file has one of two forms.

``[smc]``: a sliding-mode design composed from its parts exactly as a paper's loops are
(:func:`dsm_symbolic.models.compose`): a plant, an optional actuator, a static manifold
(``sigma = c x``) or a dynamic one (``z' = f z + g y``, ``sigma = h z + l y``) and the reaching
law ``sigma' = -K sign(sigma)``.  The switching element is ``sign(sigma)`` (or the
``[nonlinearity]`` given), entering the partially closed loop ``w' = A w + B n(sigma)`` with the
gain ``-K`` inside ``B``.

``[loop]``: the linear part ``P`` seen by the switching element, as a transfer function or as
matrices ``A, B, C``, with the loop closed in *negative feedback*

    u = -n(y),   y = P u,

where ``n`` is the nonlinearity of ``[nonlinearity]`` with its amplitude ``M``
(``n = M sign`` for the ideal relay).  Sign convention (the one of :mod:`dsm_symbolic.hb` and the
numeric layer): the loop is rewritten as ``w' = A w + B_eff n1(sigma)``, ``sigma = C w`` with the
unit nonlinearity ``n1 = n / M`` and ``B_eff = -M B``; then the harmonic-balance equation is
``G_eff(i w) = 1/N1(a)`` with ``G_eff = -M P``, i.e. the textbook ``P(i w) = -1/N(a)``.

Every expression goes through the LaTeX reader (:func:`dsm_symbolic.latex.parse_math`); numbers
in ``[values]`` are read by a strict decimal/rational grammar (:func:`exact_number`).  Nothing
reaches ``eval``, ``exec``, ``sympify`` or ``parse_expr``.  Unknown keys are errors naming the
key; every error is a one-line :class:`~dsm_symbolic.errors.ModelError` or
:class:`~dsm_symbolic.errors.ParseError`.

Reference (keys marked * are required)::

    [model]         name, description                        (optional)
    [symbols]       NAME = "positive" | "negative" | "real" | "nonzero" | "nonnegative" | "nonpositive"
    [values]        NAME = "0.01" | "1/100" | 3              (exact; every symbol needs one)
    [smc]
      plant*        "\\frac{1}{s}"  or  {A, B, C}  or  {transfer_function}
      actuator      same forms (omitted: no actuator)
      manifold*     {kind = "static", c = [...]}  or  {kind = "dynamic", f, g, h, l}
      K*            reaching-law gain (expression)
    [loop]          transfer_function = "..."  or  A, B, C (and optionally C_x, the output x)
    [nonlinearity]  kind = "relay" | "relay_hysteresis" | "saturation",
                    amplitude (M, default 1), hysteresis (b), limit (d)

The nonlinearities (all odd):

* ``relay``: ``n(e) = M sign(e)``;
* ``relay_hysteresis``: ``n`` switches to ``+M`` when ``e`` rises through ``+b`` and to ``-M``
  when it falls through ``-b``;
* ``saturation``: ``n(e) = M e/d`` for ``|e| <= d``, ``M sign(e)`` beyond.

:func:`analyze` reports the transfer function, the Routh-Hurwitz conditions (of the sliding
dynamics for ``[smc]``, and of the linear part with its integrators set aside), the
harmonic-balance solutions with each nonlinearity's describing function
(:mod:`dsm_symbolic.hb`) and the exact symmetric periodic orbit: the ideal relay's from
:func:`dsm_symbolic.numeric.orbit.limit_cycle` (the numbers of ``dsm cycle``), the relay with
hysteresis from :func:`hysteresis_cycle` (switching at ``+-b``) and the saturation from
:func:`saturation_cycle` (piecewise-linear shooting), all with matrix exponentials.
"""

from __future__ import annotations

import keyword
import math
import re
import tomllib
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import sympy as sp

from . import symbols as S
from .errors import DsmError, ModelError, ParseError

#: limits that keep every model small enough to analyse exactly (and every hostile file cheap)
MAX_FILE_BYTES = 256 * 1024
MAX_TEXT = 2000          # characters per expression
MAX_ORDER = 10           # states of a block (and of the composed loop)
MAX_EXPONENT = 64        # |integer exponent| in an expression
MAX_DIGITS = 60          # digits of a number in an expression or value
MAX_BITS = 200           # ~ MAX_DIGITS decimal digits
MAX_SYMBOLS = 32
MAX_DEGREE = 64          # bound on the total degree of an entry, checked before any expansion

ASSUMPTIONS = {
    "positive": {"positive": True},
    "negative": {"negative": True},
    "real": {"real": True},
    "nonzero": {"real": True, "nonzero": True},
    "nonnegative": {"nonnegative": True},
    "nonpositive": {"nonpositive": True},
}
RESERVED = {"s": "the Laplace variable", "pi": "the constant pi", "I": "the imaginary unit",
            "E": "Euler's number", "i": "the imaginary unit"}

TOP_KEYS = {"model", "symbols", "values", "smc", "loop", "nonlinearity"}
MODEL_KEYS = {"name", "description"}
SMC_KEYS = {"plant", "actuator", "manifold", "K"}
BLOCK_KEYS = {"A", "B", "C", "transfer_function"}
LOOP_KEYS = {"A", "B", "C", "C_x", "transfer_function"}
STATIC_KEYS = {"kind", "c"}
DYNAMIC_KEYS = {"kind", "f", "g", "h", "l"}
NONLIN_KINDS = {
    "relay": {"kind", "amplitude"},
    "relay_hysteresis": {"kind", "amplitude", "hysteresis"},
    "saturation": {"kind", "amplitude", "limit"},
}

_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}\Z")
# an exact number: optional sign, decimal (with optional exponent), optional /denominator
_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d{1,2})?(/\+?\d+)?\Z")


# --------------------------------------------------------------------------- helpers


def _type_name(v):
    return {str: "string", int: "integer", float: "float", bool: "boolean", list: "array",
            dict: "table"}.get(type(v), type(v).__name__)


def _show(text, n=40):
    """A key or name for a one-line message: at most ``n`` characters, control characters
    escaped (a hostile key cannot break the line)."""
    t = str(text)
    short = t[:n]
    out = short.encode("unicode_escape").decode("ascii")
    return out + ("..." if len(t) > n else "")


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
    for sym in expr.free_symbols:
        name = sym.name
        if name == "s":
            if not allow_s:
                _fail(where, "the Laplace variable s may appear only in a transfer function")
            rep[sym] = S.s
            continue
        if name not in symbols:
            raise ModelError(f"{where}: unknown symbol {_show(name)} (declare it in [symbols])")
        rep[sym] = symbols[name]
    return expr.xreplace(rep) if rep else expr


def _latex(text, where, symbols=None):
    """The LaTeX reader, with the declared symbols as its name table (so the file's
    assumptions win over the library's) and its errors labelled by the entry's path."""
    from .latex import parse_math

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
    G = sp.cancel(sp.together(G))
    num, den = sp.fraction(G)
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


# --------------------------------------------------------------------------- the model


@dataclass(frozen=True)
class Nonlinearity:
    """The switching element ``n`` (see the module docstring).

    Attributes
    ----------
    kind : str
        ``"relay"``, ``"relay_hysteresis"`` or ``"saturation"``.
    amplitude : sympy.Rational
        ``M > 0``, the output level.
    hysteresis : sympy.Rational or None
        ``b > 0`` (``relay_hysteresis``).
    limit : sympy.Rational or None
        ``d > 0``, the end of the linear zone (``saturation``).
    """

    kind: str = "relay"
    amplitude: sp.Expr = sp.Integer(1)
    hysteresis: sp.Expr | None = None
    limit: sp.Expr | None = None

    def describing_function(self, a=S.sigmahat):
        """``N(a)`` of the unit nonlinearity ``n / M`` (derived in :mod:`dsm_symbolic.hb`)."""
        from . import hb

        if self.kind == "relay":
            return hb.relay_describing_function(a)
        if self.kind == "relay_hysteresis":
            return hb.hysteresis_relay_describing_function(a, sp.Integer(1), self.hysteresis)
        # n/M = e/d on |e| <= d: slope 1/d, level 1
        return hb.saturation_describing_function(a, 1 / self.limit, self.limit)

    def to_json(self):
        d = {"kind": self.kind, "amplitude": str(self.amplitude)}
        if self.hysteresis is not None:
            d["hysteresis"] = str(self.hysteresis)
        if self.limit is not None:
            d["limit"] = str(self.limit)
        return d


@dataclass
class Model:
    """A model read from a file: its parts, symbols, values and nonlinearity.

    ``form`` is ``"smc"`` or ``"loop"``; :meth:`linear_part` gives the loop in the numeric
    layer's form ``w' = A w + B n1(sigma)``, ``sigma = C w``, ``x = C_x w`` (unit nonlinearity
    ``n1 = n/M``; see the module docstring for the sign convention).
    """

    form: str
    source: str
    name: str
    description: str
    symbols: dict
    values: dict
    nonlinearity: Nonlinearity
    assumptions: dict = field(default_factory=dict)
    plant: object = None
    actuator: object = None
    manifold: object = None
    K: sp.Expr | None = None
    loop_A: sp.Matrix | None = None
    loop_B: sp.Matrix | None = None
    loop_C: sp.Matrix | None = None
    loop_C_x: sp.Matrix | None = None
    loop_tf: sp.Expr | None = None
    _composed: object = field(default=None, repr=False)

    # ------------------------------------------------------------------ composition
    def composed(self):
        """The :class:`~dsm_symbolic.models.Loop` of an ``[smc]`` model (symbolic parameters)."""
        if self.form != "smc":
            raise ModelError(f"{self.source}: a [loop] model has no sliding-mode composition")
        if self._composed is None:
            from .models import compose

            if self.K.is_number and not self.K > 0:
                raise ModelError(f"{self.source}: smc.K={self.K} must be positive")
            self._composed = compose(self.plant, self.actuator, self.manifold, _reaching_law(self.K))
            if self._composed.A.rows > MAX_ORDER:
                raise ModelError(f"{self.source}: composed loop has {self._composed.A.rows} states, "
                                 f"more than {MAX_ORDER}")
        return self._composed

    def linear_part(self):
        """``(A, B_eff, C, C_x)`` symbolic, in the form ``w' = A w + B_eff n1(sigma)``."""
        if self.form == "smc":
            L = self.composed()
            return L.A, L.B, L.C, L.C_x
        return self.loop_A, -self.loop_B, self.loop_C, self.loop_C_x

    def parameters(self):
        A, B, C, Cx = self.linear_part()
        syms = set()
        for M in (A, B, C, Cx):
            syms |= M.free_symbols
        return sorted(syms, key=lambda x: x.name)

    def check_values(self):
        """Every parameter of the loop has a value (else a one-line error naming it)."""
        missing = [p.name for p in self.parameters() if p not in self.values]
        if missing:
            raise ModelError(f"{self.source}: parameter without a value: {', '.join(missing)} "
                             "(give it in [values])")

    def at_values(self, expr):
        return expr.xreplace(self.values) if hasattr(expr, "xreplace") else expr


def _reaching_law(K):
    from .models import ReachingLaw

    return ReachingLaw(K)


# --------------------------------------------------------------------------- reading


def load_model(path, *, overrides=None):
    """Read a model file (TOML).  Raises :class:`ModelError` / :class:`ParseError` (one line).

    ``overrides`` (``{name: value}``, e.g. from ``--set tau=0.1``) replace entries of
    ``[values]`` before any check, so they are validated like the file's own values.
    """
    p = Path(path)
    try:
        size = p.stat().st_size
    except OSError as exc:
        raise ModelError(f"{path}: cannot read ({exc.strerror or exc})") from None
    if not p.is_file():
        raise ModelError(f"{path}: not a file")
    if size > MAX_FILE_BYTES:
        raise ModelError(f"{path}: file larger than {MAX_FILE_BYTES} bytes")
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise ModelError(f"{path}: cannot read ({exc.strerror or exc})") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ParseError(f"not UTF-8 ({exc.reason} at byte {exc.start})", file=str(path)) from None
    return loads_model(text, source=str(path), overrides=overrides)


def parse_overrides(items):
    """``["tau=0.1", ...]`` -> ``{"tau": "0.1"}`` (the values are read later, exactly)."""
    out = {}
    for item in items or ():
        name, sep, value = str(item).partition("=")
        name = name.strip()
        if not sep or not name:
            raise ModelError(f"--set {_show(item)}: expected NAME=VALUE (e.g. tau=0.1)")
        out[name] = value.strip()
    return out


def loads_model(text, *, source="<model>", overrides=None):
    """Read a model from TOML text (see the module docstring for the keys)."""
    if not isinstance(text, str):
        raise ModelError(f"{source}: expected TOML text, got {_type_name(text)}")
    if len(text) > MAX_FILE_BYTES:
        raise ModelError(f"{source}: model text longer than {MAX_FILE_BYTES} characters")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        msg = str(exc).splitlines()[0] if str(exc) else "malformed TOML"
        raise ParseError(f"{source}: malformed TOML: {msg}") from None
    except RecursionError:
        raise ParseError(f"{source}: malformed TOML: nested too deeply") from None
    if overrides:
        vals = data.setdefault("values", {})
        if not isinstance(vals, dict):
            _fail("values", f"expected a table, got {_type_name(vals)}")
        vals.update(overrides)
    return model_from_dict(data, source=source)


def model_from_dict(data, *, source="<model>"):
    """Build a :class:`Model` from the parsed TOML tables (all checks happen here)."""
    try:
        return _model_from_dict(data, source)
    except RecursionError:
        raise ModelError(f"{source}: model nested too deeply") from None


def _model_from_dict(data, source):
    _check_keys(data, TOP_KEYS, "")
    meta = data.get("model", {})
    _check_keys(meta, MODEL_KEYS, "model")
    for k in MODEL_KEYS:
        if k in meta and not isinstance(meta[k], str):
            _fail(f"model.{k}", f"expected a string, got {_type_name(meta[k])}")
    name = meta.get("name", Path(source).stem if source else "model")[:200]
    description = meta.get("description", "")[:2000]

    symbols, assumptions = _read_symbols(data.get("symbols", {}))
    values = _read_values(data.get("values", {}), symbols)

    forms = [k for k in ("smc", "loop") if k in data]
    if len(forms) != 1:
        raise ModelError(f"{source}: a model needs exactly one of [smc] or [loop], found "
                         f"{len(forms) and ' and '.join('[' + f + ']' for f in forms) or 'none'}")
    nonlin = _read_nonlinearity(data.get("nonlinearity"), values, symbols)
    form = forms[0]
    m = Model(form, source, name, description, symbols, values, nonlin, assumptions)
    if form == "smc":
        _read_smc(data["smc"], m)
    else:
        _read_loop(data["loop"], m)
    return m


def _read_symbols(table):
    _check_keys(table, set(table) if isinstance(table, dict) else set(), "symbols")
    if len(table) > MAX_SYMBOLS:
        _fail("symbols", f"more than {MAX_SYMBOLS} symbols")
    out = {}
    for name, kind in table.items():
        where = f"symbols.{_show(name)}"
        if not isinstance(name, str) or not _NAME.match(name):
            _fail(where, "a symbol name is a letter followed by letters, digits or _ (at most 32)")
        if name in RESERVED:
            _fail(where, f"{name} is reserved ({RESERVED[name]})")
        if keyword.iskeyword(name):
            _fail(where, f"{name} is a reserved word")
        if not isinstance(kind, str):
            _fail(where, f"expected one of {', '.join(ASSUMPTIONS)}, got {_type_name(kind)}")
        if kind not in ASSUMPTIONS:
            _fail(where, f"unknown assumption {kind[:30]!r} (one of {', '.join(ASSUMPTIONS)})")
        out[name] = sp.Symbol(name, **ASSUMPTIONS[kind])
    return out, {name: table[name] for name in out}


def _read_values(table, symbols):
    _check_keys(table, set(table) if isinstance(table, dict) else set(), "values")
    out = {}
    for name, v in table.items():
        where = f"values.{_show(name)}"
        if not isinstance(name, str) or name not in symbols:
            raise ModelError(f"{where}: unknown symbol {_show(name)} (declare it in [symbols])")
        q = exact_number(v, where)
        sym = symbols[name]
        if sym.is_positive and not q > 0:
            _fail(where, f"{name}={q} must be positive")
        if sym.is_negative and not q < 0:
            _fail(where, f"{name}={q} must be negative")
        if sym.is_nonnegative and not q >= 0:
            _fail(where, f"{name}={q} must be nonnegative")
        if sym.is_nonpositive and not q <= 0:
            _fail(where, f"{name}={q} must be nonpositive")
        if sym.is_nonzero and q == 0:
            _fail(where, f"{name}={q} must be nonzero")
        out[sym] = q
    return out


def _positive_parameter(table, key, where, symbols, values, default=None):
    if key not in table:
        if default is None:
            _fail(where, f"missing key {key}")
        return default
    e = parse_expression(table[key], f"{where}.{key}", symbols)
    v = e.xreplace(values)
    if v.free_symbols:
        raise ModelError(f"{where}.{key}: parameter without a value: "
                         f"{', '.join(sorted(s.name for s in v.free_symbols))}")
    if not v > 0:
        _fail(f"{where}.{key}", f"{key}={v} must be positive")
    return v


def _read_nonlinearity(table, values, symbols):
    if table is None:
        return Nonlinearity()
    where = "nonlinearity"
    if not isinstance(table, dict):
        _fail(where, f"expected a table, got {_type_name(table)}")
    kind = table.get("kind")
    if kind is None:
        _fail(where, f"missing key kind (one of {', '.join(NONLIN_KINDS)})")
    if not isinstance(kind, str) or kind not in NONLIN_KINDS:
        _fail(f"{where}.kind", f"unknown kind {str(kind)[:30]!r} (one of {', '.join(NONLIN_KINDS)})")
    _check_keys(table, NONLIN_KINDS[kind], where)
    M = _positive_parameter(table, "amplitude", where, symbols, values, default=sp.Integer(1))
    b = d = None
    if kind == "relay_hysteresis":
        b = _positive_parameter(table, "hysteresis", where, symbols, values)
    if kind == "saturation":
        d = _positive_parameter(table, "limit", where, symbols, values)
    return Nonlinearity(kind, M, b, d)


def _read_block(value, where, symbols, role):
    """A plant or actuator: a transfer-function string, or a table of A, B, C."""
    from .models import StateSpace, actuator_from_tf

    if isinstance(value, str):
        value = {"transfer_function": value}
    _check_keys(value, BLOCK_KEYS, where)
    if "transfer_function" in value:
        extra = sorted(set(value) & {"A", "B", "C"})
        if extra:
            _fail(where, f"give either transfer_function or A, B, C, not both (found {extra[0]})")
        num, den = read_transfer_function(value["transfer_function"], f"{where}.transfer_function",
                                          symbols)
        blk = actuator_from_tf(num, den, S.s, name=role)
        return _rename(blk, role)
    missing = [k for k in ("A", "B") if k not in value]
    if missing:
        _fail(where, f"missing key {missing[0]} (or give transfer_function)")
    A = read_matrix(value["A"], f"{where}.A", symbols)
    n = A.rows
    if A.cols != n:
        _shape_error(f"{where}.A", A.shape, f"({n}, {n}) (square)")
    if n > MAX_ORDER:
        _fail(where, f"{n} states, more than {MAX_ORDER}")
    B = read_matrix(value["B"], f"{where}.B", symbols, vector="column")
    if B.shape != (n, 1):
        _shape_error(f"{where}.B", B.shape, f"({n}, 1)", f"{where}.A {A.shape}")
    if "C" in value:
        C = read_matrix(value["C"], f"{where}.C", symbols, vector="row")
        if C.shape != (1, n):
            _shape_error(f"{where}.C", C.shape, f"(1, {n})", f"{where}.A {A.shape}")
    else:
        C = sp.Matrix([[1] + [0] * (n - 1)])
    return _rename(StateSpace(A, B, C, (), role), role)


def _rename(blk, role):
    """Name the states: the plant's ``x`` (or ``x1 .. xn``), the actuator's ``xi1 .. xin``."""
    from .models import StateSpace

    n = blk.order
    if role == "plant":
        states = (S.x,) if n == 1 else tuple(sp.symbols(f"x1:{n + 1}", real=True))
    else:
        states = tuple(sp.symbols(f"xi1:{n + 1}", real=True))
    return StateSpace(blk.A, blk.B, blk.C, states, role)


def _read_smc(table, m):
    from .models import DynamicManifold, StaticManifold

    where = "smc"
    _check_keys(table, SMC_KEYS, where)
    for k in ("plant", "manifold", "K"):
        if k not in table:
            _fail(where, f"missing key {k}")
    m.plant = _read_block(table["plant"], "smc.plant", m.symbols, "plant")
    if "actuator" in table:
        m.actuator = _read_block(table["actuator"], "smc.actuator", m.symbols, "actuator")
    man = table["manifold"]
    if not isinstance(man, dict):
        _fail("smc.manifold", f"expected a table, got {_type_name(man)}")
    kind = man.get("kind")
    if kind == "static":
        _check_keys(man, STATIC_KEYS, "smc.manifold")
        if "c" not in man:
            _fail("smc.manifold", "missing key c (the row of sigma = c x)")
        c = read_matrix(man["c"], "smc.manifold.c", m.symbols, vector="row")
        n = m.plant.order
        if c.shape != (1, n):
            _shape_error("smc.manifold.c", c.shape, f"(1, {n})", f"smc.plant.A ({n}, {n})")
        m.manifold = StaticManifold(c)
    elif kind == "dynamic":
        _check_keys(man, DYNAMIC_KEYS, "smc.manifold")
        for k in ("f", "g", "h", "l"):
            if k not in man:
                _fail("smc.manifold", f"missing key {k}")
        f, g, h, l = (parse_expression(man[k], f"smc.manifold.{k}", m.symbols) for k in "fghl")
        lv = l.xreplace(m.values)
        if lv == 0 or (lv.is_number and lv == 0):
            raise ModelError("smc.manifold.l: l=0: the dynamic manifold needs l != 0 "
                             "(relative degree one from x to sigma)")
        m.manifold = DynamicManifold(f, g, h, l)
    else:
        _fail("smc.manifold.kind", f"unknown kind {str(kind)[:30]!r} (static or dynamic)")
    m.K = parse_expression(table["K"], "smc.K", m.symbols)
    Kv = m.K.xreplace(m.values)
    if Kv.is_number and not Kv > 0:
        _fail("smc.K", f"K={Kv} must be positive")
    m.composed()


def _read_loop(table, m):
    where = "loop"
    _check_keys(table, LOOP_KEYS, where)
    if "transfer_function" in table:
        extra = sorted(set(table) & {"A", "B", "C", "C_x"})
        if extra:
            _fail(where, f"give either transfer_function or A, B, C, not both (found {extra[0]})")
        num, den = read_transfer_function(table["transfer_function"], "loop.transfer_function",
                                          m.symbols)
        from .models import actuator_from_tf

        blk = actuator_from_tf(num, den, S.s, name="loop")
        m.loop_A, m.loop_B, m.loop_C = blk.A, blk.B, blk.C
        m.loop_C_x = blk.C
        m.loop_tf = sp.cancel(num / den)
        return
    for k in ("A", "B", "C"):
        if k not in table:
            _fail(where, f"missing key {k} (or give transfer_function)")
    A = read_matrix(table["A"], "loop.A", m.symbols)
    n = A.rows
    if A.cols != n:
        _shape_error("loop.A", A.shape, f"({n}, {n}) (square)")
    B = read_matrix(table["B"], "loop.B", m.symbols, vector="column")
    if B.shape != (n, 1):
        _shape_error("loop.B", B.shape, f"({n}, 1)", f"loop.A {A.shape}")
    C = read_matrix(table["C"], "loop.C", m.symbols, vector="row")
    if C.shape != (1, n):
        _shape_error("loop.C", C.shape, f"(1, {n})", f"loop.A {A.shape}")
    Cx = C
    if "C_x" in table:
        Cx = read_matrix(table["C_x"], "loop.C_x", m.symbols, vector="row")
        if Cx.shape != (1, n):
            _shape_error("loop.C_x", Cx.shape, f"(1, {n})", f"loop.A {A.shape}")
    m.loop_A, m.loop_B, m.loop_C, m.loop_C_x = A, B, C, Cx
    from .models import resolvent_tf

    m.loop_tf = resolvent_tf(A, B, C)
    if m.loop_tf == 0:
        _fail(where, "the transfer function C (sI - A)^{-1} B is zero: the switching element "
                     "does not see its own output")


# =========================================================================== analysis

#: sign convention, printed with every analysis
CONVENTION = {
    "smc": "w' = A w + B n1(sigma), sigma = C w, with -K inside B (the partially closed "
           "loop); n1 = n/M; HB equation M G(i w) = 1/N1(a)",
    "loop": "the file gives P with the loop closed u = -n(y) (negative feedback); as "
            "w' = A w + B_eff n1(sigma) with B_eff = -B, n1 = n/M: G_eff = -P, HB equation "
            "M G_eff(i w) = 1/N1(a), i.e. P(i w) = -1/N(a)",
}
LOEB = ("Loeb: stable iff d Im G_eff(i w)/dw < 0 at the solution (d(1/N1)/da is real and positive "
        "for all three nonlinearities)")

_W = sp.Symbol("omega", positive=True)
_DPS = 30  # decimal digits of the high-precision evaluations


def _ratfun_at_values(expr, values, where):
    v = sp.cancel(sp.together(expr.xreplace(values)))
    if v.free_symbols - {S.s}:
        missing = sorted(x.name for x in v.free_symbols - {S.s})
        raise ModelError(f"{where}: parameter without a value: {', '.join(missing)}")
    return v


def _num(e, dps=_DPS):
    """A real number from an exact expression (mpmath at ``dps`` digits, then float)."""
    return float(sp.N(e, dps))


def _exact_str(e):
    """String of an exact value if it is a closed form (no RootOf), else None."""
    if e is None or e.has(sp.CRootOf) or e.has(sp.RootOf):
        return None
    return str(e)


def _positive_real_roots(poly_expr, w=_W):
    """Exact positive real roots of a polynomial in ``w`` with rational coefficients.

    Each irreducible factor over Q is solved in radicals when it has degree <= 2 in ``w`` or
    ``w^2`` (a biquadratic), otherwise its real roots are isolated exactly (``CRootOf``).
    """
    P = sp.Poly(poly_expr, w)
    if P.is_zero:
        return []
    out = []
    _, factors = sp.factor_list(P.as_expr(), w)
    for fac, _mult in factors:
        F = sp.Poly(fac, w)
        if F.degree() < 1 or F.as_expr() == w:
            continue
        even = all(k % 2 == 0 for (k,) in F.monoms())
        if F.degree() <= 2 or (even and F.degree() <= 4):
            rs = [r for r in sp.roots(F, w) if r.is_real]
        else:
            rs = F.real_roots()
        for r in rs:
            if _num(r) > 0:
                out.append(r)
    out.sort(key=_num)
    return out


@dataclass
class _Frequency:
    re: sp.Expr      # Re G_eff(i w) (rational in w)
    im: sp.Expr      # Im G_eff(i w)
    mag2_x: sp.Expr  # |G_x,eff(i w)|^2
    mag2: sp.Expr    # |G_eff(i w)|^2


def _frequency(Geff_v, Gx_v):
    from . import hb

    re, im = hb.frequency_response(Geff_v, S.s, _W)
    return _Frequency(re, im, hb.magnitude_squared(Gx_v, S.s, _W), hb.magnitude_squared(Geff_v, S.s, _W))


def _eval(expr, w0):
    """Exact value of a rational function of w at a root (radicals simplified when possible)."""
    v = expr.subs(_W, w0)
    if w0.has(sp.CRootOf):
        return v
    return sp.radsimp(sp.cancel(v)) if v.has(sp.Pow) else sp.cancel(v)


def _mp_ratfun(expr, w=_W):
    """A rational function of ``w`` (coefficients exact: rationals and pi) as an mpmath function:
    numerator and denominator coefficients evaluated once, then Horner (no code generation)."""
    import mpmath

    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    cn = [mpmath.mpf(sp.N(c, mpmath.mp.dps + 10)) for c in sp.Poly(num, w).all_coeffs()]
    cd = [mpmath.mpf(sp.N(c, mpmath.mp.dps + 10)) for c in sp.Poly(den, w).all_coeffs()]
    return lambda x: mpmath.polyval(cn, x) / mpmath.polyval(cd, x)


def hb_solutions(Geff_v, Gx_v, nl):
    """Harmonic-balance solutions of ``w' = A w + B n(sigma)`` with the nonlinearity ``nl``.

    Derivation (positive convention, module docstring): ``sigma = a sin(w t)`` gives
    ``sigma = M G_eff(i w) N1(a) sigma``, so ``M G_eff(i w) = 1/N1(a)``.

    * relay, ``N1 = 4/(pi a)`` real: ``Im G_eff(i w) = 0`` and ``a = 4 M Re G_eff(i w)/pi > 0``;
    * saturation, ``N1`` real and decreasing from ``1/d`` (at ``a = d``) to ``0``: the same
      frequencies, and ``N1(a) = 1/(M Re G_eff)`` has one root ``a > d`` iff ``M Re G_eff > d``
      (bracketed by ``[d, 4 M Re G_eff/pi]`` since ``N1(a) <= 4/(pi a)``);
    * relay with hysteresis, ``1/N1(a) = (pi/4)(sqrt(a^2 - b^2) + i b)``: the imaginary part
      gives ``Im G_eff(i w) = pi b/(4 M)``, the real part ``a = sqrt((4 M Re G_eff/pi)^2 + b^2)``
      with ``Re G_eff > 0``.

    The output amplitude of ``x`` is ``a |G_x(i w)| / |G_eff(i w)|`` (the same fundamental drives
    both).  Returns a list of dicts sorted by frequency.
    """
    import mpmath

    fr = _frequency(Geff_v, Gx_v)
    M = nl.amplitude
    dim = sp.cancel(sp.diff(fr.im, _W))
    sols = []
    if nl.kind in ("relay", "saturation"):
        num_im = sp.fraction(sp.cancel(fr.im))[0]
        for r in _positive_real_roots(num_im):
            reG = _eval(fr.re, r)
            reG_n = _num(reG)
            d_im = _num(_eval(dim, r))
            m2x = _eval(fr.mag2_x, r)
            entry = {"frequency": _num(r), "frequency_exact": _exact_str(r),
                     "re_G": reG_n, "d_im_G_dw": d_im, "stable": bool(d_im < 0),
                     "criterion": LOEB}
            if nl.kind == "relay":
                if not reG_n > 0:
                    continue
                a = sp.radsimp(4 * M * reG / sp.pi) if not r.has(sp.CRootOf) else 4 * M * reG / sp.pi
                ax = 4 * M * sp.sqrt(m2x) / sp.pi
                entry.update(amplitude=_num(a), amplitude_exact=_exact_str(a),
                             amplitude_x=_num(ax), amplitude_x_exact=_exact_str(sp.radsimp(ax)
                                                                               if not r.has(sp.CRootOf) else ax))
            else:
                d = nl.limit
                if not _num(M * reG) > _num(d):
                    continue
                with mpmath.workdps(_DPS):
                    target = 1 / (mpmath.mpf(_num(M * reG, _DPS + 5)))
                    dd = mpmath.mpf(sp.N(d, _DPS + 5))

                    def N1(a):
                        q = dd / a
                        return (2 / (mpmath.pi * dd)) * (mpmath.asin(q) + q * mpmath.sqrt(1 - q * q))

                    hi = max(dd * (1 + mpmath.mpf(10) ** -20), 4 * mpmath.mpf(_num(M * reG, _DPS + 5)) / mpmath.pi)
                    a = mpmath.findroot(lambda a: N1(a) - target, (dd, hi), solver="anderson")
                    ax = a * mpmath.sqrt(mpmath.mpf(_num(m2x, _DPS + 5)) / mpmath.mpf(_num(_eval(fr.mag2, r), _DPS + 5)))
                entry.update(amplitude=float(a), amplitude_exact=None, amplitude_x=float(ax),
                             amplitude_x_exact=None)
            entry["period"] = 2 * math.pi / entry["frequency"]
            sols.append(entry)
        return sols
    # relay with hysteresis: Im G_eff(i w) = pi b/(4 M)
    b = nl.hysteresis
    num_im, den_im = sp.fraction(sp.cancel(fr.im))
    with mpmath.workdps(_DPS + 10):
        P = sp.Poly(sp.expand(num_im - sp.pi * b / (4 * M) * den_im), _W)
        coeffs = [mpmath.mpf(sp.N(c, _DPS + 10)) for c in P.all_coeffs()]
        while coeffs and coeffs[0] == 0:
            coeffs.pop(0)
        roots = mpmath.polyroots(coeffs, maxsteps=200, extraprec=200) if len(coeffs) > 1 else []
        im_f = _mp_ratfun(fr.im - sp.pi * b / (4 * M))
        re_f = _mp_ratfun(fr.re)
        dim_f = _mp_ratfun(dim)
        m2x_f = _mp_ratfun(fr.mag2_x)
        m2_f = _mp_ratfun(fr.mag2)
        seen = []
        for r in roots:
            r = mpmath.mpc(r)
            if not (r.real > 0 and abs(r.imag) <= mpmath.mpf(10) ** -(_DPS // 2) * abs(r)):
                continue
            w = mpmath.findroot(im_f, r.real)
            if any(abs(w - v) <= mpmath.mpf(10) ** -(_DPS // 2) * w for v in seen):
                continue
            seen.append(w)
            reG = re_f(w)
            if not reG > 0:
                continue
            a = mpmath.sqrt((4 * mpmath.mpf(sp.N(M, _DPS)) * reG / mpmath.pi) ** 2
                            + mpmath.mpf(sp.N(b, _DPS)) ** 2)
            ax = a * mpmath.sqrt(m2x_f(w) / m2_f(w))
            d_im = dim_f(w)
            sols.append({"frequency": float(w), "frequency_exact": None, "re_G": float(reG),
                         "d_im_G_dw": float(d_im), "stable": bool(d_im < 0), "criterion": LOEB,
                         "amplitude": float(a), "amplitude_exact": None, "amplitude_x": float(ax),
                         "amplitude_x_exact": None, "period": float(2 * mpmath.pi / w)})
    sols.sort(key=lambda e: e["frequency"])
    return sols


# --------------------------------------------------------------------------- exact orbits


def hysteresis_cycle(A, B, C, C_x=None, *, hysteresis, relay_amplitude=1.0, hb_frequencies=()):
    """The exact symmetric orbit of ``w' = A w + B M h_b(sigma)`` (relay with hysteresis ``b``).

    Derivation (Tsypkin's switching condition with thresholds ``+-b``).  Put the switch to
    ``u = +1`` at ``t = 0``, where ``sigma`` rises through ``+b``; the next switch is where
    ``sigma`` first falls through ``-b``, at the half period ``T``, and the symmetric orbit has
    ``w(T) = -w(0)``.  With ``E = e^{A T}``, ``Gamma = int_0^T e^{A s} B ds`` (one augmented
    matrix exponential, :class:`~dsm_symbolic.numeric._linear.RelayLoop`):

        E w0 + Gamma = -w0   =>   w0 = -(I + E)^{-1} Gamma,   and   C w0 = b

    is the scalar condition ``phi(T) = C w0(T) - b = 0``.  A root is an orbit if ``sigma > -b``
    on ``(0, T)`` and the crossing at ``T`` is transversal (``sigma'(T-) < 0``).  Stability: the
    saltation matrix at the switch, ``S = I + (f+ - f-) C / (C f-)`` with ``f-+ = A w(T) +- B``
    (the surface ``C w = -b`` has the normal ``C``), and the half-period map with the symmetry
    ``w -> -w`` has the Jacobian ``J = -S E``; the flow direction gives the trivial multiplier 1,
    the orbit is stable iff the others lie inside the unit circle.  With ``b = 0`` this is the
    ideal relay's orbit (:func:`dsm_symbolic.numeric.orbit.limit_cycle`).

    Returns a dict with ``frequency``, ``period``, ``half_period``, ``amplitude`` (max
    ``|sigma|``), ``amplitude_x`` (max ``|x|``), ``stable`` and ``multipliers_abs``.
    """
    import numpy as np
    from scipy.optimize import brentq

    from .errors import NumericError
    from .numeric._linear import RelayLoop, as_loop

    loop = as_loop(A, B, C, C_x)
    Mf = float(relay_amplitude)
    loop = RelayLoop(loop.A, loop.B * Mf, loop.C, loop.C_x)
    b = float(hysteresis)
    n = loop.n

    def w0_of(T):
        E, G = loop.exp_parts(T)
        return -np.linalg.solve(np.eye(n) + E, G), E

    def phi(T):
        try:
            w0, _ = w0_of(T)
        except np.linalg.LinAlgError:
            return math.nan
        return float(loop.C @ w0) - b

    ev = np.abs(np.linalg.eigvals(loop.A))
    nz = ev[ev > 1e-12 * max(float(ev.max()) if ev.size else 1.0, 1e-300)]
    rho = float(nz.max()) if nz.size else 1.0
    rmin = float(nz.min()) if nz.size else 1.0
    centres = [math.pi / w for w in hb_frequencies if w > 0]
    grids = [[T0 * 1.1**k for k in range(-30, 31)] for T0 in centres]
    grids.append(list(np.geomspace(0.01 / rho, 100.0 / rmin, 400)))
    tried = []
    for grid in grids:
        vals = [phi(T) for T in grid]
        for a, c, fa, fc in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
            if not (math.isfinite(fa) and math.isfinite(fc)) or fa * fc > 0:
                continue
            T = brentq(phi, a, c, xtol=1e-15 * c, rtol=1e-15, maxiter=200)
            ok, why, data = _check_hysteresis_orbit(loop, T, b, w0_of)
            tried.append((T, why))
            if ok:
                return data
    why = "; ".join(f"T={T:.6g}: {r}" for T, r in tried[:3]) or "phi(T) = C w0(T) - b has no sign change"
    raise NumericError(f"no periodic orbit of the relay with hysteresis b={b:g}: {why}")


def _check_hysteresis_orbit(loop, T, b, w0_of):
    import numpy as np
    from scipy.optimize import brentq

    w0, E = w0_of(T)
    grid = 512
    h = T / grid
    Eh, Gh = loop.exp_parts(h)
    W = np.empty((grid + 1, loop.n))
    w = w0.copy()
    for i in range(grid + 1):
        W[i] = w
        w = Eh @ w + Gh
    sig = W @ loop.C
    scale = float(np.max(np.abs(sig))) + b
    if abs(sig[0] - b) > 1e-9 * scale or abs(sig[-1] + b) > 1e-7 * scale:
        return False, "switching condition not met (a pole of phi)", None
    if np.any(sig[1:grid] <= -b):
        return False, "sigma reaches -b inside the half period", None
    dsig = (W @ loop.A.T + loop.B) @ loop.C
    if not dsig[-1] < 0:
        return False, "sigma does not fall through -b at the half period (no transversal switch)", None
    if not float(loop.C @ (loop.A @ w0 - loop.B)) >= -1e-12 * scale:
        return False, "sigma does not rise through +b at t = 0", None

    def flow(t):
        return loop.flow(w0, 1.0, t)

    for i in range(grid):  # local minima of sigma between samples
        if dsig[i] < 0 < dsig[i + 1]:
            der = lambda t: float(loop.C @ loop.rhs(flow(t), 1.0))  # noqa: E731
            tm = brentq(der, i * h, (i + 1) * h, xtol=1e-15 * T)
            if float(loop.C @ flow(tm)) <= -b:
                return False, "sigma touches -b inside the half period", None

    def peak(row):
        vals = W @ row
        i = int(np.argmax(np.abs(vals)))
        sgn = 1.0 if vals[i] >= 0 else -1.0
        best = abs(vals[i])
        for lo, hi in ((i - 1, i), (i, i + 1)):
            if lo < 0 or hi > grid:
                continue
            der = lambda t: sgn * float(row @ loop.rhs(flow(t), 1.0))  # noqa: E731
            if der(lo * h) * der(hi * h) < 0:
                t = brentq(der, lo * h, hi * h, xtol=1e-15 * T)
                best = max(best, sgn * float(row @ flow(t)))
        return best

    wT = -w0
    fm, fp = loop.rhs(wT, 1.0), loop.rhs(wT, -1.0)
    cf = float(loop.C @ fm)
    Smat = np.eye(loop.n) + np.outer(fp - fm, loop.C) / cf
    ev = np.linalg.eigvals(-Smat @ E)
    k = int(np.argmin(np.abs(ev - 1.0)))
    if abs(ev[k] - 1.0) > 1e-6:
        return False, f"trivial multiplier {ev[k]:.6g} != 1", None
    rest = np.delete(ev, k)
    rest = rest[np.argsort(-np.abs(rest), kind="stable")]
    return True, "", {
        "frequency": math.pi / T, "period": 2 * T, "half_period": T,
        "amplitude": peak(loop.C), "amplitude_x": peak(loop.C_x),
        "stable": bool(np.all(np.abs(rest) < 1.0)),
        "multipliers_abs": [float(abs(m)) for m in rest],
        "method": "switching condition C w0(T) = b, w0 = -(I + e^{AT})^{-1} Gamma(T)",
    }


def saturation_cycle(A, B, C, C_x=None, *, limit, relay_amplitude=1.0, hb=()):
    """The exact symmetric orbit of ``w' = A w + B M sat(sigma/d)`` (unit saturation, zone ``d``).

    Derivation.  The loop is linear in each zone: ``w' = A_L w`` with ``A_L = A + (M/d) B C`` for
    ``|sigma| < d`` and ``w' = A w + M B`` above ``+d``.  A unimodal symmetric orbit crosses the
    zone upwards from ``sigma = -d`` to ``+d`` (time ``t1``), stays above ``+d`` (time ``t2``)
    and, by the symmetry ``w(t + T) = -w(t)``, ``T = t1 + t2``, repeats negated.  With exact flows
    ``w1 = e^{A_L t1} w0`` and ``w2 = e^{A t2} w1 + Gamma(t2)`` the orbit solves the shooting
    system

        w2 + w0 = 0,   C w0 = -d (phase condition),   C w1 = +d,

    (``n + 2`` equations in ``w0, t1, t2``).  The vector field is continuous across
    ``sigma = +-d`` (no saltation), so the half-period map has the Jacobian ``J = -e^{A t2}
    e^{A_L t1}`` with the eigenvalue 1 along the flow -- which is also why ``w0`` cannot be
    eliminated through ``(I + e^{A t2} e^{A_L t1})^{-1}`` as for the relay: that matrix is
    singular on the orbit.  The orbit is found by iterating the exact half-period map (each
    crossing located on the exact flow) from the ideal relay's orbit, then polished by Newton on
    the shooting system; it is stable iff the eigenvalues of ``J`` other than 1 lie inside the
    unit circle.
    """
    import numpy as np
    from scipy.optimize import brentq, fsolve

    from .errors import NumericError
    from .numeric._linear import RelayLoop, as_loop
    from .numeric.orbit import limit_cycle

    base = as_loop(A, B, C, C_x)
    Mf, d = float(relay_amplitude), float(limit)
    sat = RelayLoop(base.A, base.B * Mf, base.C, base.C_x)
    lin = RelayLoop(base.A + np.outer(base.B * Mf / d, base.C), base.B * Mf, base.C, base.C_x)
    n = base.n

    def lin_flow(w, t):
        return lin.exp_parts(t)[0] @ w

    def sat_flow(w, t):
        return sat.flow(w, 1.0, t)

    def crossing(flow, w, level, rising, horizon, inside):
        """First t > 0 where C flow(w, t) crosses ``level`` (rising or falling), and the state;
        ``None`` if sigma leaves through the other side first (``inside``: the zone |sigma| < d)."""
        steps = 400
        h = horizon / steps
        prev_t, prev = 0.0, float(sat.C @ w)
        for k in range(1, 4 * steps):
            t = k * h
            v = float(sat.C @ flow(w, t))
            if inside and v <= -d and prev > -d:
                return None
            if rising and prev < level <= v or (not rising and prev > level >= v):
                if k == 1 and abs(prev - level) <= 1e-12 * d:
                    prev_t, prev = t, v
                    continue
                tc = brentq(lambda x: float(sat.C @ flow(w, x)) - level, prev_t, t, xtol=1e-15 * t)
                return tc, flow(w, tc)
            prev_t, prev = t, v
        return None

    def half_map(w0, horizon):
        c1 = crossing(lin_flow, w0, d, True, horizon, True)
        if c1 is None:
            return None
        t1, w1 = c1
        c2 = crossing(sat_flow, w1, d, False, horizon, False)
        if c2 is None:
            return None
        t2, w2 = c2
        return t1, t2, w1, w2

    try:
        rc = limit_cycle(A, B, C, C_x, relay_amplitude=Mf)
    except NumericError as exc:
        raise NumericError(f"no periodic orbit of the saturation loop (no relay orbit to start "
                           f"from: {str(exc).splitlines()[0]})") from None
    # start: the relay orbit's state where sigma rises through -d (or its switch state)
    wf = rc.waveform(2048)
    sig = wf["sigma"]
    k = next((i for i in range(1, len(sig)) if sig[i - 1] < -d <= sig[i]), None)
    w = rc.state(wf["times"][k]) if k is not None else rc.initial_state.copy()
    if abs(float(sat.C @ w) + d) > 1e-9 * d:  # move onto sigma = -d along the relay orbit's state
        w = w + (-d - float(sat.C @ w)) * sat.C / float(sat.C @ sat.C)
    horizon = rc.half_period
    res = None
    for _ in range(300):
        res = half_map(w, horizon)
        if res is None:
            break
        t1, t2, w1, w2 = res
        new = -w2
        if np.max(np.abs(new - w)) <= 1e-13 * max(1.0, float(np.max(np.abs(w)))):
            w = new
            break
        w = new
    if res is None:
        raise NumericError("no periodic orbit of the saturation loop: the crossing sequence "
                           "-d -> +d -> +d (a unimodal symmetric orbit) does not occur")
    t1, t2, _, _ = res

    def shoot(x):
        w0, a, b = x[:n], abs(x[n]), abs(x[n + 1])
        w1 = lin_flow(w0, a)
        w2 = sat_flow(w1, b)
        scale = max(d, 1e-300)
        return list((w2 + w0) / scale) + [(float(sat.C @ w0) + d) / scale, (float(sat.C @ w1) - d) / scale]

    x0 = list(w) + [t1, t2]
    x, info, ier, msg = fsolve(shoot, x0, full_output=True, xtol=1e-14)
    # the residual decides (fsolve reports "no further improvement" from an already-converged start)
    if max(abs(v) for v in shoot(x)) > max(abs(v) for v in shoot(x0)):
        x = x0
    if max(abs(v) for v in shoot(x)) > 1e-9:
        raise NumericError(f"no periodic orbit of the saturation loop: Newton on the shooting system "
                           f"did not converge ({msg.strip()[:60]})")
    w0, t1, t2 = np.array(x[:n]), abs(float(x[n])), abs(float(x[n + 1]))
    check = half_map(w0, t1 + t2)
    if check is None or abs(check[0] - t1) > 1e-8 * (t1 + t2) or abs(check[1] - t2) > 1e-8 * (t1 + t2):
        raise NumericError("no periodic orbit of the saturation loop: the Newton solution crosses "
                           "sigma = +-d at other times (not a unimodal orbit)")
    E_L = lin.exp_parts(t1)[0]
    E, _ = sat.exp_parts(t2)
    ev = np.linalg.eigvals(-E @ E_L)
    j = int(np.argmin(np.abs(ev - 1.0)))
    if abs(ev[j] - 1.0) > 1e-6:
        raise NumericError(f"saturation orbit: trivial multiplier {ev[j]:.6g} != 1")
    rest = np.delete(ev, j)
    T = t1 + t2

    def peak(row):
        """max |row . w| over the half period: grid maximum, refined where the exact derivative
        row . w' (w' = A_L w in the zone, A w + M B above it) changes sign."""
        best = 0.0
        for flow, rhs, start, dur in ((lin_flow, lambda v: lin.A @ v, w0, t1),
                                      (sat_flow, lambda v: sat.rhs(v, 1.0), lin_flow(w0, t1), t2)):
            ts = np.linspace(0.0, dur, 400)
            vals = [float(row @ flow(start, t)) for t in ts]
            i = int(np.argmax(np.abs(vals)))
            best = max(best, abs(vals[i]))
            sgn = 1.0 if vals[i] >= 0 else -1.0
            der = lambda t: sgn * float(row @ rhs(flow(start, t)))  # noqa: E731
            for lo, hi in ((ts[max(i - 1, 0)], ts[i]), (ts[i], ts[min(i + 1, len(ts) - 1)])):
                if lo < hi and der(lo) > 0 > der(hi):
                    tm = brentq(der, lo, hi, xtol=1e-14 * T)
                    best = max(best, abs(float(row @ flow(start, tm))))
        return best

    return {"frequency": math.pi / T, "period": 2 * T, "half_period": T,
            "time_in_linear_zone": t1, "amplitude": peak(sat.C), "amplitude_x": peak(sat.C_x),
            "stable": bool(np.all(np.abs(rest) < 1.0)),
            "multipliers_abs": sorted((float(abs(m)) for m in rest), reverse=True),
            "method": "shooting: w(T) = -w0, C w0 = -d, C e^{A_L t1} w0 = d (piecewise linear, exact flows)"}


# --------------------------------------------------------------------------- stability


def _zero_roots(P):
    """Multiplicity of the root ``s = 0`` of a Poly (lowest exponent with a nonzero coefficient)."""
    k = 0
    coeffs = list(reversed(P.all_coeffs()))
    while k < len(coeffs) and sp.cancel(coeffs[k]) == 0:
        k += 1
    return k


def hurwitz_expressions(q, s=S.s):
    """``[(name, expr)]``: the monic polynomial ``q`` is Hurwitz iff every ``expr > 0``.

    Lienard-Chipart (as :mod:`dsm_symbolic.routh`): the coefficients ``c_0 .. c_{n-1}`` of the
    monic polynomial and the Hurwitz minors ``Delta_{n-1}, Delta_{n-3}, ...``
    (:func:`dsm_symbolic.routh.hurwitz_matrix`).  Conditions SymPy shows positive under the
    symbols' assumptions are dropped.
    """
    from .routh import hurwitz_matrix

    P = sp.Poly(q, s)
    n = P.degree()
    c = [sp.cancel(x / P.LC()) for x in P.all_coeffs()]
    out = [(f"c_{n - k}", sp.factor(c[k])) for k in range(1, n + 1)]
    H = hurwitz_matrix(c)
    for k in range(n - 1, 0, -2):
        out.append((f"Delta_{k}", sp.factor(H[:k, :k].det())))
    return [(name, e) for name, e in out if e.is_positive is not True]


def _hurwitz_report(poly, values, label):
    """Routh-Hurwitz conditions of ``poly`` (roots at 0 set aside) symbolic and at the values.

    The conditions are derived once with the parameters symbolic (:func:`hurwitz_expressions`)
    and evaluated exactly at the rational values; a condition whose expression is not positive
    there fails.
    """
    from .notation import to_latex

    P = sp.Poly(sp.expand(poly), S.s)
    k = _zero_roots(P)
    q = sp.Poly(sp.cancel(P.as_expr() / S.s**k), S.s) if k else P
    report = {"label": label, "polynomial": str(sp.factor(P.as_expr())), "roots_at_zero": k,
              "hurwitz_part": str(q.as_expr()), "conditions": [], "conditions_latex": [],
              "failed": []}
    qv = sp.Poly(sp.expand(q.as_expr().xreplace(values)), S.s)
    kv = _zero_roots(qv)
    if kv:
        report["failed"].append(f"{kv} more root(s) at s = 0 at the given values")
    if q.degree() >= 1:
        conds = hurwitz_expressions(q.as_expr())
        report["conditions"] = [str(e > 0) if not e.is_number else f"{name} = {e} > 0"
                                for name, e in conds]
        report["conditions_latex"] = [to_latex(sp.StrictGreaterThan(e, 0, evaluate=False))
                                      for _, e in conds]
        for name, e in conds:
            v = sp.cancel(e.xreplace(values))
            if not v.is_number:
                raise ModelError(f"{label}: condition {e} > 0 has no value (parameters "
                                 f"{', '.join(sorted(x.name for x in v.free_symbols))})")
            if not v > 0:
                report["failed"].append(f"{name}: {e} > 0 ({v} at the values)" if not e.is_number
                                        else f"{name} = {e} > 0")
    report["at_values"] = not report["failed"]
    return report


def sliding_dynamics_polynomial(model):
    """Characteristic polynomial of the ideal sliding dynamics of an ``[smc]`` model.

    Derivation: without actuator ``w_m' = F w_m + G u``, ``sigma = S w_m``; the equivalent control
    ``u_eq = -(S G)^{-1} S F w_m`` gives ``w_m' = F_eq w_m`` with ``F_eq = (I - G (SG)^{-1} S) F``.
    ``S F_eq = 0``, so ``ker S`` is invariant, ``im F_eq`` lies in it and
    ``det(sI - F_eq) = s p(s)`` with ``p`` the characteristic polynomial of the motion on
    ``sigma = 0`` (for the integrator with a dynamic manifold ``p = s - (f - g h/l)``).
    """
    from .models import DynamicManifold

    pl = model.plant
    man = model.manifold
    if isinstance(man, DynamicManifold):
        n = pl.order
        F = sp.zeros(n + 1, n + 1)
        F[0, 0] = man.f
        F[0, 1:] = man.g * pl.C
        F[1:, 1:] = pl.A
        G = sp.zeros(n + 1, 1)
        G[1:, 0] = pl.B
        Srow = sp.Matrix([[man.h] + list(man.l * pl.C)])
    else:
        F, G, Srow = pl.A, pl.B, sp.Matrix(man.c)
    SG = sp.cancel((Srow * G)[0, 0])
    Feq = ((sp.eye(F.rows) - G * Srow / SG) * F).applyfunc(sp.cancel)
    char = sp.expand(sp.cancel((S.s * sp.eye(F.rows) - Feq).det(method="berkowitz")))
    q, r = sp.div(sp.Poly(char, S.s), sp.Poly(S.s, S.s))
    if not r.is_zero:
        raise ModelError(f"{model.source}: det(sI - F_eq) has no root at 0 (S F_eq != 0)")
    return sp.expand(q.as_expr())


def stability(model):
    """Routh-Hurwitz reports; raises :class:`ModelError` where a polynomial must be Hurwitz.

    * ``[smc]``: the sliding dynamics (roots of ``p``, :func:`sliding_dynamics_polynomial`) must
      be Hurwitz, or the sliding mode is unstable;
    * both forms: the linear part's characteristic polynomial ``det(sI - A)``, with its roots at
      ``s = 0`` (integrators, closed by the switching element) set aside, must be Hurwitz, or
      the linear part has modes that grow whatever the switching does.
    """
    A = model.linear_part()[0]
    out = {}
    if model.form == "smc":
        p = sliding_dynamics_polynomial(model)
        out["sliding_dynamics"] = _hurwitz_report(p, model.values, "sliding dynamics")
    char = sp.expand((S.s * sp.eye(A.rows) - A).det(method="berkowitz"))
    out["linear_part"] = _hurwitz_report(char, model.values, "linear part")
    for key, rep in out.items():
        if not rep["at_values"]:
            name = rep["label"]
            raise ModelError(f"{model.source}: {name} not Hurwitz at the given values: "
                             f"{rep['hurwitz_part']} fails {rep['failed'][0]}")
    return out


# --------------------------------------------------------------------------- analyze


def numeric_matrices(model):
    """Float ``(A, B_eff, C, C_x)`` at the values (for the ``[smc]`` form through
    :meth:`Loop.numeric`, the same path as ``dsm cycle``)."""
    import numpy as np

    if model.form == "smc":
        L = model.composed()
        vals = {p.name: model.values[p] for p in L.parameters()}
        return L.numeric(**vals)
    A, B, C, Cx = (M.xreplace(model.values) for M in model.linear_part())
    return tuple(np.array(M.evalf(30).tolist(), dtype=float) for M in (A, B, C, Cx))


def analyze(model, *, orbit=True):
    """Everything ``dsm analyze`` reports, as a JSON-ready dict (sorted keys when dumped).

    Keys: ``model``, ``convention``, ``transfer_function`` (the file's convention),
    ``transfer_function_effective`` (``G_eff`` of ``w' = A w + B_eff n1``), ``stability``,
    ``nonlinearity``, ``hb`` and ``cycle`` (lists of solutions with ``frequency`` and
    ``amplitude``).
    """
    from .models import resolvent_tf
    from .notation import to_latex

    model.check_values()
    A, B, C, Cx = model.linear_part()
    for mname, M in (("A", A), ("B", B), ("C", C), ("C_x", Cx)):
        if any(e.xreplace(model.values).has(sp.zoo, sp.nan, sp.oo, -sp.oo) for e in M):
            raise ModelError(f"{model.source}: matrix {mname} of the loop divides by zero at the "
                             "given values (a leading coefficient or a manifold parameter is 0)")
    if model.form == "smc":
        G = model.composed().transfer_function
        Gx = model.composed().transfer_function_x
        Geff = G
    else:
        G = model.loop_tf
        Geff = sp.cancel(-G)
        Gx = resolvent_tf(A, B, Cx)
    Gv = _ratfun_at_values(G, model.values, model.source)
    Geff_v = _ratfun_at_values(Geff, model.values, model.source)
    Gx_v = _ratfun_at_values(Gx, model.values, model.source)
    if Geff_v == 0:
        raise ModelError(f"{model.source}: the transfer function is zero at the given values")
    stab = stability(model)
    nl = model.nonlinearity
    out = {
        "model": {"name": model.name, "form": model.form, "source": model.source,
                  "description": model.description,
                  "symbols": dict(sorted(model.assumptions.items())),
                  "values": {k.name: str(v) for k, v in sorted(model.values.items(), key=lambda kv: kv[0].name)},
                  "order": A.rows},
        "convention": CONVENTION[model.form],
        "transfer_function": {"expr": str(sp.factor(G)), "latex": to_latex(sp.factor(G)),
                              "at_values": str(sp.factor(Gv))},
        "transfer_function_x": {"expr": str(sp.factor(Gx)), "at_values": str(sp.factor(Gx_v))},
        "transfer_function_effective": {"expr": str(sp.factor(Geff)), "at_values": str(sp.factor(Geff_v))},
        "matrices": {"A": str(A.tolist()), "B_eff": str(B.tolist()), "C": str(C.tolist()),
                     "C_x": str(Cx.tolist())},
        "stability": stab,
        "nonlinearity": {**nl.to_json(), "describing_function": str(nl.describing_function()),
                         "describing_function_latex": to_latex(nl.describing_function())},
    }
    sols = hb_solutions(Geff_v, Gx_v, nl)
    out["hb"] = sols
    out["cycle"] = []
    out["cycle_note"] = ""
    if orbit:
        out["cycle"], out["cycle_note"] = _cycles(model, sols)
    return out


def _cycles(model, sols):
    from .errors import NumericError

    nl = model.nonlinearity
    A, B, C, Cx = numeric_matrices(model)
    M = float(nl.amplitude)
    try:
        if nl.kind == "saturation":
            data = saturation_cycle(A, B, C, Cx, limit=float(nl.limit), relay_amplitude=M, hb=sols)
            return [data], ""
        if nl.kind == "relay":
            from .numeric.orbit import limit_cycle

            lc = limit_cycle(A, B, C, Cx, relay_amplitude=M)
            return [{"frequency": lc.frequency, "period": lc.period, "half_period": lc.half_period,
                     "amplitude": lc.amplitude_sigma, "amplitude_x": lc.amplitude_x,
                     "stable": lc.stable,
                     "multipliers_abs": [float(abs(m)) for m in lc.multipliers],
                     "method": "exact symmetric orbit (switching condition, matrix exponentials)"}], ""
        data = hysteresis_cycle(A, B, C, Cx, hysteresis=float(nl.hysteresis), relay_amplitude=M,
                                hb_frequencies=[s["frequency"] for s in sols])
        return [data], ""
    except NumericError as exc:
        return [], str(exc).splitlines()[0]


def render(result):
    """Human-readable report of :func:`analyze`."""
    lines = []
    m = result["model"]
    lines.append(f"{m['name']} ({m['form']}, {m['order']} states) from {m['source']}")
    if m["values"]:
        lines.append("  values: " + ", ".join(f"{k} = {v}" for k, v in m["values"].items()))
    lines.append(f"  convention: {result['convention']}")
    tf = result["transfer_function"]
    lines.append(f"  G(s) = {tf['expr']}")
    if tf["at_values"] != tf["expr"]:
        lines.append(f"       = {tf['at_values']}  (at the values)")
    for key, rep in result["stability"].items():
        conds = "; ".join(rep["conditions"]) or "always (under the symbols' assumptions)"
        zero = f", {rep['roots_at_zero']} root(s) at s = 0 set aside" if rep["roots_at_zero"] else ""
        lines.append(f"  {rep['label']}: {rep['polynomial']}{zero}")
        lines.append(f"    Hurwitz iff {conds}  [{'holds' if rep['at_values'] else 'FAILS'} at the values]")
    nl = result["nonlinearity"]
    lines.append(f"  nonlinearity: {nl['kind']} (M = {nl['amplitude']}"
                 + (f", b = {nl['hysteresis']}" if "hysteresis" in nl else "")
                 + (f", d = {nl['limit']}" if "limit" in nl else "") + f"), N1(a) = {nl['describing_function']}")
    if not result["hb"]:
        lines.append("  harmonic balance: no solution")
    for s in result["hb"]:
        ex = f" = {s['frequency_exact']}" if s.get("frequency_exact") else ""
        ax = f" = {s['amplitude_exact']}" if s.get("amplitude_exact") else ""
        lines.append(f"  HB: w = {s['frequency']:.10g}{ex} rad/s, a = {s['amplitude']:.10g}{ax}, "
                     f"a_x = {s['amplitude_x']:.10g}, {'stable' if s['stable'] else 'unstable'} (Loeb)")
    for c in result["cycle"]:
        lines.append(f"  exact orbit: w = {c['frequency']:.10g} rad/s (T = {c['period']:.10g} s), "
                     f"max|sigma| = {c['amplitude']:.10g}, max|x| = {c['amplitude_x']:.10g}, "
                     f"{'stable' if c['stable'] else 'unstable'}")
    if result.get("cycle_note"):
        lines.append(f"  exact orbit: {result['cycle_note']}")
    return "\n".join(lines)
