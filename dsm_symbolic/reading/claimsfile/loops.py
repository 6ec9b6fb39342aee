"""The paper's loops: models of the claims file, their transfer functions, describing functions
and harmonic balance, derived symbolically in the parameters.

Sign convention (the one of :mod:`dsm_symbolic.reading.modelfile.read` and :mod:`dsm_symbolic.analysis.hb.derive`): a model's
linear part is ``w' = A w + B_eff n1(sigma)``, ``sigma = C w``, with the unit nonlinearity
``n1 = n/M`` (``M`` the nonlinearity's amplitude; for ``[smc]`` the gain ``-K`` is inside
``B_eff``).  Its transfer function from ``n1`` to ``sigma`` is ``G_sw`` (``input = "switch"``);
the negative-feedback form ``P = -G_sw`` (``input = "feedback"``) is the textbook one, closed by
``u = -n(sigma)``.  With ``sigma = a sin(w t)`` the fundamental of ``n`` is ``N(a) sigma``,
``N = M N1``, so the HB equation is

    G_sw(i w) = 1/N(a)        equivalently        P(i w) = -1/N(a).

Each concern has one dispatch function, keyed by the nonlinearity's kind, built on
``Model.nonlinearity.describing_function`` and :mod:`dsm_symbolic.analysis.hb.derive`:
:func:`describing_function`, :func:`frequency_equation`, :func:`balance_conditions`,
:func:`amplitude`, :func:`orbit` and :func:`hb_numeric`, each delegating to
:mod:`dsm_symbolic.analysis.describing` (:mod:`~dsm_symbolic.analysis.hb.forms` for the symbolic HB
forms of every kind, :mod:`~dsm_symbolic.analysis.hb.balance` for closed forms and solutions at
values, :mod:`~dsm_symbolic.analysis.analyze` for periodic orbits).  What a kind lacks (a
closed-form amplitude for saturation) raises :class:`NoClosedForm` (the claim is then
UNDECIDED, never passed).
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from ...errors import DsmError
from .schema import ClaimsFileError, show


class NoClosedForm(DsmError, ValueError):
    """No closed form for this nonlinearity and concern (the claim is UNDECIDED)."""


@dataclasses.dataclass
class PaperModel:
    """A model of the claims file: the model file's :class:`~dsm_symbolic.reading.modelfile.read.Model`
    (numbers at the example values) and its nonlinearity with symbolic parameters."""

    name: str
    model: object
    nonlinearity: object  # Nonlinearity with the parameters as printed (symbols allowed)
    store: dict = dataclasses.field(default_factory=dict, repr=False)
    delay: object = None  # the input delay theta as printed (symbols allowed), or None
    signals: object = None  # the paper's names for the model's signals (:mod:`.signals`)

    def linear_part(self):
        return self.model.linear_part()

    def memo(self, key, fn):
        """``fn()`` once per key.  The symbolic derivations do not depend on the example values,
        so a model rebuilt at other values (a table row) shares the store of its base model."""
        if key not in self.store:
            self.store[key] = fn()
        return self.store[key]

    def at_values(self, expr):
        """``expr`` at this model's (example or row) values."""
        return expr.xreplace(self.model.values)


def _spellings(notation):
    """``{reader's name: symbol name}`` of the declared symbols' ``latex`` spellings, so that a
    model's expressions may write a symbol as the paper prints it."""
    declared = {sym: name for name, sym in getattr(notation, "symbols", {}).items()}
    return {k: declared[v] for k, v in getattr(notation, "table", {}).items()
            if isinstance(v, sp.Symbol) and v in declared and k != declared[v]}


def strings_in(v):
    """Every string of a TOML value (tables and arrays walked)."""
    if isinstance(v, str):
        yield v
    elif isinstance(v, dict):
        for x in v.values():
            yield from strings_in(x)
    elif isinstance(v, (list, tuple)):
        for x in v:
            yield from strings_in(x)


def _used_symbols(table, notation, names):
    """The declared names a model's table may use: each whose ``latex`` spelling stands in one of
    its strings, or whose name or reader's name stands in a run of letters once every LaTeX
    command but a declared name's (``\\tau``) is taken out (``T`` in ``Ts + 1``, not ``f`` in
    ``\\frac``), or once braces, ``_`` and ``^`` are too (``k1`` in ``k_{1}``).  A paper that
    declares more names than a model file takes (its states, signals and printed quantities
    beside the parameters) gives each model only these (a name left out is an undeclared symbol
    of the model, a one-line error); one within the limit gives every model all of them."""
    from ..modelfile.grammar import MAX_SYMBOLS

    if len(names) <= MAX_SYMBOLS:
        return set(names)
    import re

    text = "\n".join(strings_in(table))
    spelled = {}
    for key, name in _spellings(notation).items():
        spelled.setdefault(name, []).append(key)
    words = set(names) | {k for ks in spelled.values() for k in ks}
    plain = re.sub(r"\\([A-Za-z]+)", lambda m: f" {m.group(1)} " if m.group(1) in words else " ", text)
    joined = re.sub(r"[\s{}_^]", "", plain)  # k_{1} is the name k1
    latex = getattr(notation, "latex_spellings", {})
    return {n for n in names
            if any(tok in plain or tok in joined for tok in [n, *spelled.get(n, ())])
            or any(tex in text for tex in latex.get(n, ()))}


def build_model(name, table, notation, examples):
    """Read ``[models.NAME]`` through :func:`dsm_symbolic.reading.modelfile.read.model_from_dict`.

    The paper's symbols (with their assumptions) and example values are the model's
    ``[symbols]`` and ``[values]``; ``values = {...}`` in the table overrides examples.
    """
    from ..modelfile.read import model_from_dict
    from ..modelfile.grammar import parse_expression

    where = f"models.{name}"
    data = {k: v for k, v in table.items() if k not in ("values", "signals")}
    data.setdefault("model", {})
    data["model"] = {"name": name, **data["model"]} if isinstance(data["model"], dict) else data["model"]
    over = table.get("values", {})
    if not isinstance(over, dict):
        raise ClaimsFileError(f"{where}.values: expected a table")
    used = _used_symbols(table, notation, examples["assume"]) | set(over)
    data["symbols"] = {n: a for n, a in examples["assume"].items() if n in used}
    vals = {n: v for n, v in examples["values"].items() if n in used}
    vals.update(over)
    data["values"] = vals
    try:
        model = model_from_dict(data, source=where, aliases=_spellings(notation))
    except DsmError as exc:
        msg = str(exc).splitlines()[0]
        raise ClaimsFileError(msg if msg.startswith(where) else f"{where}: {msg}") from None
    nl = model.nonlinearity
    raw = table.get("nonlinearity") or {}
    fields = {f.name for f in dataclasses.fields(nl)}
    sym = {}
    for key, value in raw.items():
        if key != "kind" and key in fields:
            try:
                sym[key] = parse_expression(value, f"{where}.nonlinearity.{key}", model.symbols)
            except DsmError as exc:
                raise ClaimsFileError(str(exc).splitlines()[0]) from None
    delay = None
    loop = table.get("loop")
    if isinstance(loop, dict) and "delay" in loop:
        # the model file keeps the delay at the example values; the claims read it as printed
        delay = parse_expression(loop["delay"], f"{where}.loop.delay", model.symbols)
        if delay.is_real is not True:
            raise ClaimsFileError(f"{where}.loop.delay: {show(loop['delay'])} is not real by the "
                                  "declarations of its symbols")
        if delay == 0:
            delay = None
    return PaperModel(name, model, dataclasses.replace(nl, **sym), delay=delay)


def parameters(pm):
    """The symbols of the model: its loop's matrices or transfer function, the nonlinearity's
    printed parameters and the delay."""
    out = set()
    for M in pm.linear_part():
        out |= M.free_symbols
    for f in dataclasses.fields(pm.nonlinearity):
        v = getattr(pm.nonlinearity, f.name)
        out |= getattr(v, "free_symbols", set())
    out |= getattr(pm.delay, "free_symbols", set())
    return frozenset(out - {_laplace(pm)})


# ------------------------------------------------------------------ transfer functions

OUTPUTS = ("sigma", "x")
INPUTS = ("switch", "feedback")


def check_output(pm, output, where, extra=()):
    """A one-line error unless ``output`` is one of :data:`OUTPUTS` (or ``extra``) and the model
    defines it: ``x`` of a ``[loop]`` model is its ``C_x``; without one there is no ``x`` (it is
    never taken to be ``sigma``)."""
    allowed = OUTPUTS + tuple(extra)
    if output not in allowed:
        raise ClaimsFileError(f"{where}: {show(output)} is not one of {', '.join(allowed)}")
    if output == "x" and not getattr(pm.model, "x_defined", True):
        raise ClaimsFileError(f"{where}: model {pm.name} defines no output x (its [loop] gives no C_x; "
                              "give loop A, B, C and C_x, or state the claim for sigma)")


def transfer_function(pm, input="switch", output="sigma"):
    """``G_sw`` or ``P = -G_sw`` from the switching element to ``sigma`` or ``x`` (symbolic)."""
    from ...loops.models import resolvent_tf

    if input not in INPUTS:
        raise ClaimsFileError(f"input={show(input)} is not one of {', '.join(INPUTS)}")
    check_output(pm, output, "output")
    def tf():
        A, B, C, Cx = pm.linear_part()
        return resolvent_tf(A, B, C if output == "sigma" else Cx)

    G = pm.memo(("tf", output), tf)
    return G if input == "switch" else -G


def tf_at(pm, point, output="sigma"):
    """The loop's transfer function (switch form) to ``output`` at the exact values ``point``:
    its matrices at the point, then the resolvent in rational coefficients (the same function as
    the symbolic one at the point, derived faster), once per model, point and output."""
    from ...loops.models import resolvent_tf

    check_output(pm, output, "output")

    def derive():  # resolvent_tf's result is in lowest terms already
        A, B, C, Cx = (M.xreplace(point) for M in pm.linear_part())
        return resolvent_tf(A, B, C if output == "sigma" else Cx)

    return pm.memo(("tf at", tuple(sorted((k.name, str(v)) for k, v in point.items())), output), derive)


def loop_transfer_function(pm, input="switch", output="sigma"):
    """The loop's whole transfer function: :func:`transfer_function` times the input delay's
    ``e^{-theta s}`` (exactly, ``theta`` as printed) when the model has one."""
    G = transfer_function(pm, input, output)
    return G if pm.delay is None else G * sp.exp(-pm.delay * _laplace(pm))


def response(pm, input="switch", output="sigma", w=None):
    """``(Re, Im)`` of the loop's whole frequency response from ``input`` to ``output`` at ``w``
    (default the fixed frequency symbol): that of the rational part
    (:func:`dsm_symbolic.analysis.hb.derive.frequency_response`, derived once per model) times the delay's
    ``e^{-i w theta} = cos(w theta) - i sin(w theta)``."""
    from ...analysis.hb import derive as hb

    if output == "sigma":
        re, im = _response(pm, _W)
    else:
        re, im = pm.memo(("response", "switch", output), lambda: _delayed(pm, *hb.frequency_response(
            transfer_function(pm, "switch", output), _laplace(pm), _W)))
    if input == "feedback":
        re, im = -re, -im
    return (re, im) if w is None or w == _W else (re.xreplace({_W: w}), im.xreplace({_W: w}))


def _delayed(pm, re, im):
    from ...decision.exact.exponentials import delayed

    return (re, im) if pm.delay is None else delayed(re, im, _W * pm.delay)


# ------------------------------------------------------------------ dispatch: describing function


def describing_function(pm, a, omega=None):
    """``N(a)`` (``N(a, omega)`` for super-twisting) of the nonlinearity ``n`` itself
    (amplitude ``M`` included), symbolic: ``M N1`` of :mod:`dsm_symbolic.analysis.describing`."""
    nl = pm.nonlinearity
    # the formula where it holds (a > delta, a > d, a >= b, a > 0; Nonlinearity.formula): a
    # paper prints N(a) for the amplitudes where the element switches
    N = pm.memo("df", lambda: nl.amplitude * nl.formula(_A, _W))
    sub = {_A: a}
    if omega is not None:
        sub[_W] = omega
    elif N.has(_W):
        raise NoClosedForm(f"the describing function of the {nl.kind} depends on the frequency: "
                           "give frequency = the symbol of the frequency (or write N(a, omega))")
    return N.xreplace(sub)


# ------------------------------------------------------------------ dispatch: harmonic balance


def _forms(pm, fn, w):
    """``fn(nl, X, Y, m, w)`` of :mod:`dsm_symbolic.analysis.hb.forms` with ``X + i Y =
    G_sw(i w)``, ``m = X^2 + Y^2``."""
    nl = pm.nonlinearity

    def derive():
        re, im = _response(pm, _W)
        try:
            return fn(nl, re, im, _magnitude2(pm), _W)
        except KeyError:
            raise NoClosedForm(f"no HB equation for the nonlinearity kind {nl.kind!r}") from None

    got = pm.memo(("forms", fn.__module__, fn.__name__), derive)
    return _at_frequency(got, w)


def _at_frequency(got, w):
    """A form derived at the fixed frequency symbol, renamed to ``w`` (lists elementwise)."""
    if w == _W or got is None:
        return got
    if isinstance(got, (list, tuple)):
        return type(got)(_at_frequency(g, w) for g in got)
    if isinstance(got, sp.core.relational.Relational):  # kept unevaluated, as the forms build it
        return type(got)(got.lhs.xreplace({_W: w}), got.rhs.xreplace({_W: w}), evaluate=False)
    return got.xreplace({_W: w})


def _magnitude2(pm, output="sigma"):
    """``|G(i w)|^2`` (of ``G_sw``, or of ``G_x``) at the fixed frequency symbol, derived once
    per model: :func:`dsm_symbolic.analysis.hb.derive.magnitude_squared`, equal to ``Re^2 + Im^2`` (a delay's
    ``e^{-i w theta}`` has modulus 1)."""
    from ...analysis.hb import derive as hb

    return pm.memo(("mag2", output), lambda: hb.magnitude_squared(transfer_function(pm, output=output),
                                                                  _laplace(pm), _W))


def frequency_equation(pm, w):
    """``E(w)``: the HB frequencies are positive zeros of ``E`` (a rational function of ``w``),
    from :func:`dsm_symbolic.analysis.hb.forms.frequency_equation` (the amplitude eliminated
    from the real and imaginary parts of ``G_sw(i w) N(a, w) = 1``)."""
    from ...analysis.hb import forms as hbforms

    return _forms(pm, hbforms.frequency_equation, w)  # derived once per model (_forms)


def balance_conditions(pm, w):
    """The relations in ``w`` (``expr > 0`` or ``expr >= 0``) under which a zero of the
    frequency equation has a positive amplitude
    (:func:`dsm_symbolic.analysis.hb.forms.balance_conditions`)."""
    from ...analysis.hb import forms as hbforms

    return _forms(pm, hbforms.balance_conditions, w)


def _closed_form(pm):
    """``(w0, a)`` of :func:`dsm_symbolic.analysis.hb.forms.closed_form` (or ``None``)."""
    from ...analysis.hb import forms as hbforms

    if pm.delay is not None:
        return None
    return pm.memo("closed_form", lambda: hbforms.closed_form(pm.nonlinearity, transfer_function(pm),
                                                              _laplace(pm)))


def frequencies(pm, w, assumptions=()):
    """The closed-form positive HB frequencies (may be empty): the closed form of
    :mod:`dsm_symbolic.analysis.hb.balance` where the loop has one, else the positive zeros of
    :func:`frequency_equation` (:func:`dsm_symbolic.analysis.hb.derive.positive_roots`), counted and found
    exactly under the declarations and ``assumptions`` (a claim's ``assume``): a root whose sign
    they do not settle is :class:`NoClosedForm`, never counted on a guess."""
    from ...analysis.hb import derive as hb

    def derive():
        cf = _closed_form(pm)
        if cf is not None:
            return [cf[0]]
        if pm.delay is not None:
            return NoClosedForm(f"model {pm.name} has an input delay: its frequency equation is "
                                "transcendental (no closed-form frequencies; give frequency = the "
                                "symbol of the HB frequency, or check a printed equation)")
        try:
            roots, _ = hb.positive_roots(frequency_equation(pm, _W), _W, exact=True,
                                         assumptions=tuple(assumptions))
        except ValueError as exc:
            return NoClosedForm(str(exc).splitlines()[0])  # remembered, raised at each call
        return roots

    got = pm.memo(("frequencies", tuple(sorted(map(str, assumptions)))), derive)
    if isinstance(got, NoClosedForm):
        raise got
    return _at_frequency(list(got), w)


def amplitude(pm, w0, output="sigma", branch=None):
    """The HB amplitude of ``sigma`` (or ``x``) at the HB frequency ``w0``, symbolic:
    :func:`dsm_symbolic.analysis.hb.forms.amplitude` at ``w0`` (the closed form of
    :mod:`dsm_symbolic.analysis.hb.balance` at its own frequency); :class:`NoClosedForm` for
    saturation.  A kind that balances at two amplitudes (the dead-zone relay,
    :func:`amplitude_branches`) gives the one ``branch`` names (``largest``, ``smallest``), and
    :class:`NoClosedForm` naming both without one.

    The amplitude of ``x`` is ``a |G_x(i w0)| / |G_sw(i w0)|`` (the same fundamental drives both);
    ``output = "switch"``: that fundamental itself, the input of ``G_sw`` (``n1 = n/M``), of
    amplitude ``a / |G_sw(i w0)|``.
    """
    from ...analysis.hb import forms as hbforms

    nl = pm.nonlinearity
    cf = _closed_form(pm)
    two = amplitude_branches(pm, w0)
    if cf is not None and w0 == cf[0]:
        a = cf[1]
    elif two is not None:
        a = _cancel_inside(two[pick_branch(pm, branch)])
    else:
        a = _forms(pm, hbforms.amplitude, _W)
        if a is None:
            raise NoClosedForm(f"no closed-form HB amplitude for the nonlinearity kind {nl.kind!r} "
                               "(with a number for every parameter it is sought as a certified root: a witness, "
                               "values, or between = [a, b])")
        a = a.xreplace({_W: w0})
        a = _cancel(a) if not a.has(sp.Pow) else a
    if output == "sigma":
        return a
    m2 = _magnitude2(pm).xreplace({_W: w0})
    # the fundamental u = sigma_1 / G_sw(i w0) of amplitude |a| / |G_sw|, and x_1 = G_x(i w0) u of
    # amplitude |a| |G_x| / |G_sw|: each the principal root of one function, sqrt(a^2 m2x / m2),
    # rational when a^2 is (a > 0 on an HB solution, so |a| = a)
    if output == "switch":
        return sp.sqrt(_cancel(a**2 / m2))
    m2x = _magnitude2(pm, "x").xreplace({_W: w0})
    return sp.sqrt(_cancel(a**2 * m2x / m2))


def amplitude_branches(pm, w0):
    """``{branch: amplitude of sigma}`` at ``w0`` of a kind that balances at two amplitudes
    (:func:`dsm_symbolic.analysis.hb.forms.amplitude_branches`), or ``None``: real where the
    balance conditions at ``w0`` hold (:func:`balance_conditions`, the existence condition)."""
    from ...analysis.hb import forms as hbforms

    two = _forms(pm, hbforms.amplitude_branches, _W)
    return None if two is None else {k: v.xreplace({_W: w0}) for k, v in two.items()}


def existence_text(pm, w0):
    """The existence condition of the two amplitudes at ``w0`` as a reason prints it
    (``4 M X/pi >= 2 delta`` with ``X = Re G_sw(i w0)``), or ``""``."""
    from ...analysis.hb import forms as hbforms

    got = _forms(pm, hbforms.amplitude_existence, _W)
    if got is None:
        return ""
    lhs, rhs = (sp.factor(_cancel(e.xreplace({_W: w0}))) for e in got)
    return f"4 M Re G_sw/pi >= 2 delta: {sp.sstr(lhs)[:90]} >= {sp.sstr(rhs)[:30]}"


def pick_branch(pm, branch):
    """``branch`` when it names one of the two amplitudes, else :class:`NoClosedForm` naming
    both (the claim is UNDECIDED: it does not say which amplitude it means)."""
    from ...analysis.hb.forms import AMPLITUDE_BRANCHES

    if branch in AMPLITUDE_BRANCHES:
        return branch
    said = "names no branch" if branch is None else f"names the branch {branch!r}"
    raise NoClosedForm(f"the {pm.nonlinearity.kind} of model {pm.name} balances at two HB amplitudes "
                       f"(largest, the stable one, and smallest, the unstable one) and the claim {said}: "
                       'give branch = "largest" or "smallest"')


def _cancel_inside(e):
    """``e`` with each radicand's base in lowest terms (the radicals kept as written)."""
    return e.replace(lambda x: isinstance(x, sp.Pow) and not x.exp.is_Integer,
                     lambda x: sp.Pow(_cancel(x.base), x.exp))


def _cancel(e):
    """Numerator over denominator in lowest terms (:func:`dsm_symbolic.decision.exact.ratfunc.cancel`: the
    exact field of rational functions, ``pi`` an indeterminate; ``sympy.cancel`` otherwise)."""
    from ...decision.exact.ratfunc import cancel

    return cancel(e)


_W = sp.Dummy("w", positive=True)
_A = sp.Dummy("a", positive=True)


def _response(pm, w):
    """``(Re, Im)`` of ``G_sw(i w)`` (:func:`dsm_symbolic.analysis.hb.derive.frequency_response`) times the
    delay's ``e^{-i w theta}``, derived once per model with a fixed frequency symbol and renamed
    to ``w``."""
    from ...analysis.hb import derive as hb

    re, im = pm.memo("response", lambda: _delayed(pm, *hb.frequency_response(transfer_function(pm),
                                                                              _laplace(pm), _W)))
    return (re.xreplace({_W: w}), im.xreplace({_W: w})) if w != _W else (re, im)


def hb_values(pm):
    """``(w0, amplitude of sigma, amplitude of x)`` in closed form, symbolic in the parameters
    (``None`` for ``x`` when the model defines no ``x``, :func:`check_output`)
    (:class:`NoClosedForm` unless there is exactly one closed-form HB frequency)."""
    def derive():
        roots = frequencies(pm, _W)
        if len(roots) != 1:
            raise NoClosedForm(f"model {pm.name} has {len(roots)} closed-form HB frequencies")
        x = amplitude(pm, roots[0], "x") if getattr(pm.model, "x_defined", True) else None
        return roots[0], amplitude(pm, roots[0], "sigma"), x

    got = pm.store.get("hb_values")
    if isinstance(got, tuple):
        return got
    try:
        got = pm.memo("hb_values", derive)
    except NoClosedForm as exc:  # remembered: the next cell does not derive it again
        got = pm.store["hb_values"] = exc
    if isinstance(got, NoClosedForm):
        raise got
    return got


# ------------------------------------------------------------------ dispatch: exact orbit


def orbit(pm):
    """The periodic orbit of the model at its values, as a dict with ``frequency``,
    ``amplitude``, ``amplitude_x``, ``stable`` (and ``frequency_error``, ``amplitude_error``
    for a shooting orbit): :func:`dsm_symbolic.analysis.analyze.periodic_orbits`, the
    routines of ``dsm analyze`` for every kind (exact switching orbits for the
    piecewise-linear loops, shooting with an error estimate for the others)."""
    from ...analysis.analyze import periodic_orbits

    def derive():
        cycles, note = periodic_orbits(pm.model, lambda: hb_numeric(pm))
        if len(cycles) > 1:  # a delayed relay's branches: the one stable orbit is the observed one
            stable = [c for c in cycles if c.get("stable")]
            cycles = stable if len(stable) == 1 else cycles
        if len(cycles) != 1:
            raise NoClosedForm(note or f"{len(cycles)} periodic orbits: the cell does not say which")
        return cycles[0]

    return pm.memo(("orbit", tuple(sorted(pm.model.values.items(), key=str))), derive)


def hb_numeric(pm):
    """HB solutions at the model's values (:func:`dsm_symbolic.analysis.hb.balance.hb_solutions`,
    every kind and the input delay: exact roots, arb enclosures or 30-digit mpmath, reported as
    doubles)."""
    from ...loops.models import resolvent_tf
    from ...analysis.hb.balance import hb_solutions

    def derive():
        A, B, C, Cx = pm.linear_part()
        v = pm.model.values
        G = sp.cancel(resolvent_tf(A, B, C).xreplace(v))
        Gx = sp.cancel(resolvent_tf(A, B, Cx).xreplace(v))
        delay = pm.model.delay.xreplace(v) if pm.model.delay is not None else None
        sols = hb_solutions(G, Gx, pm.model.nonlinearity, delay=delay)
        if delay is not None and pm.model.nonlinearity.kind == "relay":
            from ...analysis.analyze import periodic_orbits

            periodic_orbits(pm.model, sols)  # labels each branch by its exact orbit, in place
        return sols

    return pm.memo(("hb_numeric", tuple(sorted(pm.model.values.items(), key=str))), derive)


def _laplace(pm):
    """The Laplace variable of the model's expressions (the model file's ``s``)."""
    from ..modelfile.grammar import parse_expression

    return parse_expression("s", "s", {}, allow_s=True)
