"""Model files: a user's loop described in TOML, read safely and analysed like a paper's loops.

A model file has one of two forms.

``[smc]``: a sliding-mode design composed from its parts exactly as a paper's loops are
(:func:`dsm_symbolic.loops.models.compose`): a plant, an optional actuator, a static manifold
(``sigma = c x``) or a dynamic one (``z' = f z + g y``, ``sigma = h z + l y``) and the reaching
law ``sigma' = -K sign(sigma)``.  The switching element is ``sign(sigma)`` (or the
``[nonlinearity]`` given), entering the partially closed loop ``w' = A w + B n(sigma)`` with the
gain ``-K`` inside ``B``.

``[loop]``: the linear part ``P`` seen by the switching element, as a transfer function or as
matrices ``A, B, C``, with the loop closed in *negative feedback*

    u = -n(y),   y = P u,

where ``n`` is the nonlinearity of ``[nonlinearity]`` with its amplitude ``M``
(``n = M sign`` for the ideal relay).  Sign convention (the one of :mod:`dsm_symbolic.analysis.hb.derive` and the
numeric layer): the loop is rewritten as ``w' = A w + B_eff n1(sigma)``, ``sigma = C w`` with the
unit nonlinearity ``n1 = n / M`` and ``B_eff = -M B``; then the harmonic-balance equation is
``G_eff(i w) = 1/N1(a)`` with ``G_eff = -M P``, i.e. the textbook ``P(i w) = -1/N(a)``.

Every expression goes through the LaTeX reader (:func:`dsm_symbolic.reading.latex.parse_math`), except
an entry that is one plain word of several letters naming a declared symbol (``delay =
"theta"``: LaTeX would read ``t h e t a``; :func:`~dsm_symbolic.reading.modelfile.grammar.parse_expression`);
numbers in ``[values]`` are read by a strict decimal/rational grammar (:func:`exact_number`).  Nothing
reaches ``eval``, ``exec``, ``sympify`` or ``parse_expr``.  Unknown keys are errors naming the
key; every error is a one-line :class:`~dsm_symbolic.errors.ModelError` or
:class:`~dsm_symbolic.errors.ParseError`.

Reference (keys marked * are required)::

    [model]         name, description                        (optional)
    [symbols]       NAME = "positive" | "negative" | "real" | "nonzero" | "nonnegative" | "nonpositive"
    [values]        NAME = "0.01" | "1/100" | 3              (exact; every symbol needs one)
    [smc]
      plant*        "\\frac{1}{s}"  or  {A, B, C}  or  {transfer_function}
                    (states x1 .. xn: the rows of A; of b/(s^n + ..) y, y', ..; x the output)
      actuator      same forms (omitted: no actuator)
      manifold*     {kind = "static", c = [...]}  or  {kind = "dynamic", f, g, h, l}
                    (c: one entry per plant state, in their order)
      K*            reaching-law gain (expression)
    [loop]          transfer_function = "..."  or  A, B, C (and optionally C_x, the output x);
                    delay (theta >= 0: the input delay e^{-theta s}; "theta" or "\\theta")
    [nonlinearity]  kind = "relay" | "relay_hysteresis" | "saturation" | "dead_zone_relay" |
                    "power_relay" | "super_twisting" | "twisting" | "backlash" |
                    "three_level_relay" | "dead_zone" | "asymmetric_saturation" | "static",
                    amplitude (M, default 1; for the relays, saturation and power_relay),
                    hysteresis (b), limit (d), dead_zone (delta), exponent (rho, 0 < rho < 1),
                    k1, k2 (super_twisting), c1 > c2 (twisting), width (b) and slope (k)
                    (backlash), dead_zone and hysteresis (0 < h < delta, three_level_relay),
                    slope and dead_zone (dead_zone), slope, lower < 0 < upper
                    (asymmetric_saturation), y = '\\begin{cases} ... \\end{cases}' and
                    input (default x) (static; :mod:`dsm_symbolic.reading.modelfile.nonlinearity`)

The nonlinearities (:mod:`dsm_symbolic.analysis.describing`, one module per family, each with its
definition and its describing function derived from the Fourier integral):

* ``relay``: ``n(e) = M sign(e)``;
* ``relay_hysteresis``: ``n`` switches to ``+M`` when ``e`` rises through ``+b`` and to ``-M``
  when it falls through ``-b``;
* ``saturation``: ``n(e) = M e/d`` for ``|e| <= d``, ``M sign(e)`` beyond;
* ``dead_zone_relay``: ``M sign(e)`` for ``|e| > delta``, ``0`` inside;
* ``power_relay``: ``M |e|^rho sign(e)``;
* ``super_twisting``: ``n = k1 |e|^{1/2} sign(e) + v``, ``v' = k2 sign(e)`` (so ``u = -n`` is
  the super-twisting algorithm);
* ``twisting``: ``n = c1 sign(e) + c2 sign(e')``; needs a linear part of relative degree >= 2;
* ``backlash``: ``n = k c`` with ``c`` the centre of a gap of total width ``b``
  (:mod:`dsm_symbolic.analysis.describing.hysteretic`, python-control's ``friction_backlash_nonlinearity``
  for ``k = 1``);
* ``three_level_relay``: ``0, +-M``; ``+-M`` once ``+-e >= delta + h``, ``0`` once
  ``+-e < delta - h``;
* ``dead_zone``: ``k (e - delta sign(e))`` for ``|e| > delta``, ``0`` inside;
* ``asymmetric_saturation``: ``k e`` clipped to ``[lower, upper]``;
* ``static``: the user's piecewise polynomial ``y`` (:mod:`dsm_symbolic.analysis.describing.fourier`).

The new kinds have a harmonic balance (:mod:`dsm_symbolic.analysis.hb.balance_more`) but no
time-domain orbit (the report says so) and no input delay.

This module reads and validates only.  :func:`analyze` and :func:`render` (re-exported from
:mod:`dsm_symbolic.analysis.analyze`) report the transfer function, the Routh-Hurwitz
conditions (:mod:`dsm_symbolic.analysis.stability.loop`), the harmonic-balance solutions
(:mod:`dsm_symbolic.analysis.hb.balance`) and the periodic orbit (:mod:`dsm_symbolic.analysis.orbits`:
``orbit``, ``pwl``, ``switching``, ``delay_orbit``, ``shooting``).

With ``[loop] delay`` the HB equation is transcendental (:mod:`dsm_symbolic.analysis.hb.delay`):
every root on ``(0, 4 pi/theta + 2 rho]`` (``rho`` the largest modulus of a pole or zero) is
enclosed, the slow branch near the delay-free crossing and the fast branches, one per turn of
``e^{-i w theta}``.  Loeb's test is no stability criterion there (it calls the fast branches
stable); each balance's ``criterion`` says what decided it: for the ideal relay the Poincare
multipliers of its exact orbit, on the state and the crossings still pending at the input
(:mod:`dsm_symbolic.analysis.orbits.delay_orbit`); for the other kinds ``stable`` is ``None``
(undecided).
"""

from __future__ import annotations

import keyword
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from ...loops import symbols as S
from ...errors import ModelError, ParseError
from .grammar import (MAX_FILE_BYTES, MAX_ORDER, MAX_SYMBOLS, _check_keys, _fail, _prefix, _shape_error,
                      _show, _type_name, exact_number, parse_expression, read_matrix, read_transfer_function)
from .nonlinearity import read_nonlinearity as _read_nonlinearity
from ...analysis.describing.base import Nonlinearity  # noqa: F401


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
LOOP_KEYS = {"A", "B", "C", "C_x", "transfer_function", "delay"}
STATIC_KEYS = {"kind", "c"}
DYNAMIC_KEYS = {"kind", "f", "g", "h", "l"}
#: kinds whose harmonic balance with an input delay is implemented (real or hysteresis DF)
DELAY_KINDS = ("relay", "relay_hysteresis", "dead_zone_relay", "saturation", "power_relay")

_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}\Z")


# --------------------------------------------------------------------------- the model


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
    #: whether the file names the output ``x`` (``[smc]``: the plant's output; ``[loop]``: only
    #: with ``C_x``, else ``x`` would silently be ``sigma``)
    x_defined: bool = True
    loop_tf: sp.Expr | None = None
    delay: sp.Expr | None = None
    _composed: object = field(default=None, repr=False)

    # ------------------------------------------------------------------ composition
    def composed(self):
        """The :class:`~dsm_symbolic.loops.models.Loop` of an ``[smc]`` model (symbolic parameters)."""
        if self.form != "smc":
            raise ModelError(f"{self.source}: a [loop] model has no sliding-mode composition")
        if self._composed is None:
            from ...loops.models import compose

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
    from ...loops.models import ReachingLaw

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


def model_from_dict(data, *, source="<model>", aliases=None):
    """Build a :class:`Model` from the parsed TOML tables (all checks happen here).

    ``aliases`` maps other spellings of declared symbols to their names (a claims file's
    ``latex`` spellings: ``T_e`` for the symbol ``Te``); the model's expressions may use either."""
    try:
        return _model_from_dict(data, source, aliases or {})
    except RecursionError:
        raise ModelError(f"{source}: model nested too deeply") from None


def _model_from_dict(data, source, aliases):
    _check_keys(data, TOP_KEYS, "")
    meta = data.get("model", {})
    _check_keys(meta, MODEL_KEYS, "model")
    for k in MODEL_KEYS:
        if k in meta and not isinstance(meta[k], str):
            _fail(f"model.{k}", f"expected a string, got {_type_name(meta[k])}")
    name = meta.get("name", Path(source).stem if source else "model")[:200]
    description = meta.get("description", "")[:2000]

    symbols, assumptions = _read_symbols(data.get("symbols", {}))
    for spelled, name in sorted(aliases.items()):
        if name in symbols and spelled not in symbols:
            symbols[spelled] = symbols[name]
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
    _check_relative_degree(m)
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
        if keyword.iskeyword(name) and name != "lambda":  # lambda is the Greek letter \lambda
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


def _check_relative_degree(m):
    """Twisting switches on ``sigma' = C A w``, which is a function of the state only when
    ``C B = 0``: the linear part needs relative degree >= 2."""
    if m.nonlinearity.kind != "twisting":
        return
    G = m.composed().transfer_function if m.form == "smc" else m.loop_tf
    num, den = sp.fraction(sp.cancel(sp.together(G.xreplace(m.values))))
    rd = sp.degree(den, S.s) - sp.degree(num, S.s)
    if rd < 2:
        raise ModelError(f"{m.source}: nonlinearity.kind twisting switches on sigma' and needs a "
                         f"linear part of relative degree >= 2, got {rd} ({sp.factor(G)})")


def _read_block(value, where, symbols, role):
    """A plant or actuator: a transfer-function string, or a table of A, B, C."""
    from ...loops.models import StateSpace, actuator_from_tf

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
        if role == "plant":
            blk = _output_coordinates(blk)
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


def _output_coordinates(blk):
    """A plant ``b/(s^n + ...)`` without zeros in the coordinates ``x1 = y, x2 = y', ..,
    xn = y^(n-1)`` (``x = y`` for one state) (``B = b e_n``, ``C = e_1``), the ones a manifold ``c = [c1, .., 1]`` is
    written in and the same realization as the plant given by those matrices; the controllable
    canonical form's states would be ``y/b, y'/b, ..``.  A plant with zeros keeps that form
    (its states are no derivatives of ``y``, :func:`_check_manifold_states`)."""
    from ...loops.models import StateSpace

    b = blk.C[0, 0]
    if any(e != 0 for e in blk.C[0, 1:]):
        return blk
    e1 = sp.zeros(1, blk.order)
    e1[0, 0] = 1
    return StateSpace(blk.A, blk.B * b, e1, blk.states, blk.name)


def _check_manifold_states(table, plant, n):
    """A static manifold of several entries on a plant with zeros given as a transfer function
    weighs states that are not the output and its derivatives (the realization's): no
    manifold the user can have meant, a one-line error."""
    given = table["plant"]
    if n == 1 or not (isinstance(given, str) or "transfer_function" in given):
        return
    if any(e != 0 for e in plant.C[0, 1:]):
        num = sp.Poly(sp.Matrix(plant.C).dot(sp.Matrix([S.s**k for k in range(n)])), S.s).as_expr()
        _fail("smc.manifold.c", f"the plant's transfer function has zeros (numerator {num}), so its "
              "states are not the output and its derivatives and sigma = c x would weigh the "
              "realization's states: give the plant as A, B, C")


def _rename(blk, role):
    """Name the states: the plant's ``x`` (or ``x1 .. xn``), the actuator's ``xi1 .. xin``."""
    from ...loops.models import StateSpace

    n = blk.order
    if role == "plant":
        states = (S.x,) if n == 1 else tuple(sp.symbols(f"x1:{n + 1}", real=True))
    else:
        states = tuple(sp.symbols(f"xi1:{n + 1}", real=True))
    return StateSpace(blk.A, blk.B, blk.C, states, role)


def _read_smc(table, m):
    from ...loops.models import DynamicManifold, StaticManifold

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
        _check_manifold_states(table, m.plant, n)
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
        _fail("smc.manifold.kind", f"unknown kind {_prefix(kind, 30)!r} (static or dynamic)")
    m.K = parse_expression(table["K"], "smc.K", m.symbols)
    Kv = m.K.xreplace(m.values)
    if Kv.is_number and not Kv > 0:
        _fail("smc.K", f"K={Kv} must be positive")
    m.composed()


def _read_loop(table, m):
    where = "loop"
    _check_keys(table, LOOP_KEYS, where)
    if "delay" in table:
        th = parse_expression(table["delay"], "loop.delay", m.symbols).xreplace(m.values)
        if th.free_symbols:
            raise ModelError(f"loop.delay: parameter without a value: "
                             f"{', '.join(sorted(s.name for s in th.free_symbols))}")
        if not th >= 0:
            _fail("loop.delay", f"delay={th} must be nonnegative")
        if th > 0 and m.nonlinearity.kind not in DELAY_KINDS:
            _fail("loop.delay", f"an input delay with kind {m.nonlinearity.kind} is not supported "
                                f"(supported: {', '.join(DELAY_KINDS)})")
        m.delay = th if th > 0 else None
    if "transfer_function" in table:
        extra = sorted(set(table) & {"A", "B", "C", "C_x"})
        if extra:
            _fail(where, f"give either transfer_function or A, B, C, not both (found {extra[0]})")
        num, den = read_transfer_function(table["transfer_function"], "loop.transfer_function",
                                          m.symbols)
        from ...loops.models import actuator_from_tf

        blk = actuator_from_tf(num, den, S.s, name="loop")
        m.loop_A, m.loop_B, m.loop_C = blk.A, blk.B, blk.C
        m.loop_C_x = blk.C
        m.x_defined = False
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
    m.x_defined = "C_x" in table
    if "C_x" in table:
        Cx = read_matrix(table["C_x"], "loop.C_x", m.symbols, vector="row")
        if Cx.shape != (1, n):
            _shape_error("loop.C_x", Cx.shape, f"(1, {n})", f"loop.A {A.shape}")
    m.loop_A, m.loop_B, m.loop_C, m.loop_C_x = A, B, C, Cx
    from ...loops.models import resolvent_tf

    m.loop_tf = resolvent_tf(A, B, C)
    if m.loop_tf == 0:
        _fail(where, "the transfer function C (sI - A)^{-1} B is zero: the switching element "
                     "does not see its own output")
