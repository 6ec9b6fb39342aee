"""The paper's loops: models of the claims file, their transfer functions, describing functions
and harmonic balance, derived symbolically in the parameters.

Sign convention (the one of :mod:`dsm_symbolic.modelfile` and :mod:`dsm_symbolic.hb`): a model's
linear part is ``w' = A w + B_eff n1(sigma)``, ``sigma = C w``, with the unit nonlinearity
``n1 = n/M`` (``M`` the nonlinearity's amplitude; for ``[smc]`` the gain ``-K`` is inside
``B_eff``).  Its transfer function from ``n1`` to ``sigma`` is ``G_sw`` (``input = "switch"``);
the negative-feedback form ``P = -G_sw`` (``input = "feedback"``) is the textbook one, closed by
``u = -n(sigma)``.  With ``sigma = a sin(w t)`` the fundamental of ``n`` is ``N(a) sigma``,
``N = M N1``, so the HB equation is

    G_sw(i w) = 1/N(a)        equivalently        P(i w) = -1/N(a).

Each concern has one dispatch function, keyed by the nonlinearity's kind, built on
``Model.nonlinearity.describing_function`` and :mod:`dsm_symbolic.hb`:
:func:`describing_function`, :func:`frequency_equation` and :func:`amplitude`.  A kind they do
not know raises :class:`NoClosedForm` (the claim is then UNDECIDED, never passed).
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from ..errors import DsmError
from .schema import ClaimsFileError, show


class NoClosedForm(DsmError, ValueError):
    """No closed form for this nonlinearity and concern (the claim is UNDECIDED)."""


@dataclasses.dataclass
class PaperModel:
    """A model of the claims file: the model file's :class:`~dsm_symbolic.modelfile.Model`
    (numbers at the example values) and its nonlinearity with symbolic parameters."""

    name: str
    model: object
    nonlinearity: object  # Nonlinearity with the parameters as printed (symbols allowed)
    store: dict = dataclasses.field(default_factory=dict, repr=False)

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


def build_model(name, table, notation, examples):
    """Read ``[models.NAME]`` through :func:`dsm_symbolic.modelfile.model_from_dict`.

    The paper's symbols (with their assumptions) and example values are the model's
    ``[symbols]`` and ``[values]``; ``values = {...}`` in the table overrides examples.
    """
    from ..modelfile import model_from_dict, parse_expression

    where = f"models.{name}"
    data = {k: v for k, v in table.items() if k != "values"}
    data.setdefault("model", {})
    data["model"] = {"name": name, **data["model"]} if isinstance(data["model"], dict) else data["model"]
    data["symbols"] = {n: a for n, a in examples["assume"].items()}
    vals = dict(examples["values"])
    over = table.get("values", {})
    if not isinstance(over, dict):
        raise ClaimsFileError(f"{where}.values: expected a table")
    vals.update(over)
    data["values"] = vals
    try:
        model = model_from_dict(data, source=where)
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
    return PaperModel(name, model, dataclasses.replace(nl, **sym))


# ------------------------------------------------------------------ transfer functions

OUTPUTS = ("sigma", "x")
INPUTS = ("switch", "feedback")


def transfer_function(pm, input="switch", output="sigma"):
    """``G_sw`` or ``P = -G_sw`` from the switching element to ``sigma`` or ``x`` (symbolic)."""
    from ..models import resolvent_tf

    if input not in INPUTS:
        raise ClaimsFileError(f"input={show(input)} is not one of {', '.join(INPUTS)}")
    if output not in OUTPUTS:
        raise ClaimsFileError(f"output={show(output)} is not one of {', '.join(OUTPUTS)}")
    def tf():
        A, B, C, Cx = pm.linear_part()
        return resolvent_tf(A, B, C if output == "sigma" else Cx)

    G = pm.memo(("tf", output), tf)
    return G if input == "switch" else -G


# ------------------------------------------------------------------ dispatch: describing function


def describing_function(pm, a):
    """``N(a)`` of the nonlinearity ``n`` itself (amplitude ``M`` included), symbolic."""
    nl = pm.nonlinearity
    N = pm.memo("df", lambda: nl.amplitude * nl.describing_function(_A))
    return N if a == _A else N.xreplace({_A: a})


# ------------------------------------------------------------------ dispatch: harmonic balance


def frequency_equation(pm, w):
    """``E(w)``: the HB frequencies are the positive zeros of ``E`` (a rational function of ``w``).

    Derivation from ``G_sw(i w) N(a) = 1`` (module docstring), ``G_sw(i w) = R + i J``:

    * ``N`` real (relay, saturation): ``J = 0``, so ``E = J``;
    * relay with hysteresis ``b``: ``1/N = (pi/(4M)) (sqrt(a^2 - b^2) + i b)`` (the inverse of
      ``4M/(pi a) (sqrt(1 - b^2/a^2) - i b/a)``, a unit complex number times ``pi a/(4M)``), so
      the imaginary part gives ``E = J - pi b/(4M)``.
    """
    kind = pm.nonlinearity.kind
    re, im = _response(pm, w)
    if kind in ("relay", "saturation"):
        return im
    if kind == "relay_hysteresis":
        nl = pm.nonlinearity
        return im - sp.pi * nl.hysteresis / (4 * nl.amplitude)
    raise NoClosedForm(f"no HB frequency equation for the nonlinearity kind {kind!r}")


def balance_condition(pm, w):
    """The relation in ``w`` under which a zero of the frequency equation has an amplitude.

    From the real part of the HB equation, ``R = Re G_sw(i w)``: the relay's ``a = 4MR/pi``
    needs ``R > 0``; the hysteresis relay's ``sqrt(a^2 - b^2) = 4MR/pi`` needs ``R >= 0``
    (``a = b`` at ``R = 0``); the saturation's ``N1(a) = 1/(M R)`` has a root ``a > d`` iff
    ``M R > d`` (``N1`` falls from ``1/d`` towards 0)."""
    kind = pm.nonlinearity.kind
    re, _ = _response(pm, w)
    if kind == "relay":
        return sp.StrictGreaterThan(re, 0, evaluate=False)
    if kind == "relay_hysteresis":
        return sp.GreaterThan(re, 0, evaluate=False)
    if kind == "saturation":
        nl = pm.nonlinearity
        return sp.StrictGreaterThan(nl.amplitude * re - nl.limit, 0, evaluate=False)
    raise NoClosedForm(f"no HB balance condition for the nonlinearity kind {kind!r}")


def frequencies(pm, w):
    """The closed-form positive zeros of :func:`frequency_equation` (may be empty)."""
    from .. import hb

    try:
        roots, _ = hb.positive_roots(frequency_equation(pm, w), w)
    except ValueError as exc:
        raise NoClosedForm(str(exc).splitlines()[0]) from None
    return roots


def amplitude(pm, w0, output="sigma"):
    """The HB amplitude of ``sigma`` (or ``x``) at the HB frequency ``w0``, symbolic.

    * relay: ``N(a) = 4M/(pi a)`` and ``R = 1/N`` give ``a = 4 M R/pi``
      (:func:`dsm_symbolic.hb.hb_amplitude`, positive convention);
    * relay with hysteresis: the real part ``R = (pi/(4M)) sqrt(a^2 - b^2)`` gives
      ``a = sqrt((4 M R/pi)^2 + b^2)``;
    * saturation: ``N(a) = 1/R`` has no closed form (:class:`NoClosedForm`).

    The amplitude of ``x`` is ``a |G_x(i w0)| / |G_sw(i w0)|`` (the same fundamental drives both).
    """
    from .. import hb

    nl = pm.nonlinearity
    w = sp.Dummy("w", positive=True)
    re, _ = _response(pm, w)
    R = sp.cancel(re.subs(w, w0))
    if nl.kind == "relay":
        a = hb.hb_amplitude(R, "positive", N=describing_function(pm, _A), a=_A)
    elif nl.kind == "relay_hysteresis":
        a = sp.sqrt((4 * nl.amplitude * R / sp.pi) ** 2 + nl.hysteresis ** 2)
    else:
        raise NoClosedForm(f"no closed-form HB amplitude for the nonlinearity kind {nl.kind!r}")
    if output == "sigma":
        return a
    s = _laplace(pm)
    m2 = hb.magnitude_squared(transfer_function(pm), s, w).subs(w, w0)
    m2x = hb.magnitude_squared(transfer_function(pm, output="x"), s, w).subs(w, w0)
    return a * sp.sqrt(sp.cancel(m2x / m2))


_W = sp.Dummy("w", positive=True)
_A = sp.Dummy("a", positive=True)


def _response(pm, w):
    """``(Re, Im)`` of ``G_sw(i w)`` (:func:`dsm_symbolic.hb.frequency_response`), derived once
    per model with a fixed frequency symbol and renamed to ``w``."""
    from .. import hb

    re, im = pm.memo("response", lambda: hb.frequency_response(transfer_function(pm), _laplace(pm), _W))
    return (re.xreplace({_W: w}), im.xreplace({_W: w})) if w != _W else (re, im)


def hb_values(pm):
    """``(w0, amplitude of sigma, amplitude of x)`` in closed form, symbolic in the parameters
    (:class:`NoClosedForm` unless there is exactly one closed-form HB frequency)."""
    def derive():
        roots = frequencies(pm, _W)
        if len(roots) != 1:
            raise NoClosedForm(f"model {pm.name} has {len(roots)} closed-form HB frequencies")
        return roots[0], amplitude(pm, roots[0], "sigma"), amplitude(pm, roots[0], "x")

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
    """The exact symmetric periodic orbit of the model at its values, as a dict with
    ``frequency``, ``amplitude``, ``amplitude_x``, ``stable`` (the routines of ``dsm analyze``:
    :func:`dsm_symbolic.numeric.orbit.limit_cycle` for the relay, the model file's
    ``hysteresis_cycle`` and ``saturation_cycle``)."""
    from .. import modelfile as MF

    def derive():
        nl = pm.model.nonlinearity
        A, B, C, Cx = MF.numeric_matrices(pm.model)
        M = float(nl.amplitude)
        if nl.kind == "relay":
            from ..numeric.orbit import limit_cycle

            lc = limit_cycle(A, B, C, Cx, relay_amplitude=M)
            return {"frequency": lc.frequency, "amplitude": lc.amplitude_sigma,
                    "amplitude_x": lc.amplitude_x, "stable": bool(lc.stable)}
        sols = hb_numeric(pm)
        if nl.kind == "relay_hysteresis":
            return MF.hysteresis_cycle(A, B, C, Cx, hysteresis=float(nl.hysteresis), relay_amplitude=M,
                                       hb_frequencies=[x["frequency"] for x in sols])
        if nl.kind == "saturation":
            return MF.saturation_cycle(A, B, C, Cx, limit=float(nl.limit), relay_amplitude=M, hb=sols)
        raise NoClosedForm(f"no exact-orbit routine for the nonlinearity kind {nl.kind!r}")

    return pm.memo(("orbit", tuple(sorted(pm.model.values.items(), key=str))), derive)


def hb_numeric(pm):
    """HB solutions at the model's values (:func:`dsm_symbolic.modelfile.hb_solutions`:
    30-digit mpmath, reported as doubles)."""
    from .. import modelfile as MF
    from ..models import resolvent_tf

    def derive():
        A, B, C, Cx = pm.linear_part()
        v = pm.model.values
        G = sp.cancel(resolvent_tf(A, B, C).xreplace(v))
        Gx = sp.cancel(resolvent_tf(A, B, Cx).xreplace(v))
        return MF.hb_solutions(G, Gx, pm.model.nonlinearity)

    return pm.memo(("hb_numeric", tuple(sorted(pm.model.values.items(), key=str))), derive)


def _laplace(pm):
    """The Laplace variable of the model's expressions (the model file's ``s``)."""
    from ..modelfile import parse_expression

    return parse_expression("s", "s", {}, allow_s=True)
