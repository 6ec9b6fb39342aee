"""The figures of a claims-file paper: per model, the data readers of the field look at.

=====================  ====================================================================
figure id              data
=====================  ====================================================================
``fig:nyquist-M``      the loop's frequency response in the convention of the paper's HB
                       equation (``P(jw)`` with ``-1/N(a)``, or ``G_sw(jw)`` with
                       ``1/N(a)``), the locus of the describing function and each HB
                       solution marked, with the residual of ``G_sw(jw) N(a, w) = 1`` there
``fig:sweep-M-P``      the HB frequency and amplitude (and the orbit's, where the kind has
                       one) against each parameter ``P`` the claims file varies: a table's
                       rows, a ``monotone`` or ``extremum`` claim's ``over``, or a range given
                       on the command line; the closed form beside the numbers where the loop
                       has one
``fig:orbit-M``        the periodic orbit at the example values: ``sigma(t)`` over two
                       periods and the phase portrait ``(sigma, dsigma/dt)``; for the ideal
                       relay the orbit's start is simulated event-driven over several periods
                       and the measured period and amplitude are recorded beside the orbit's
=====================  ====================================================================

Every number comes from the library (:mod:`dsm_symbolic.reading.claimsfile.loops`: the model's
transfer and describing functions, ``hb_numeric``, ``orbit``); the drawing is
:mod:`.loop_figures`.  All data are plain floats and lists (the JSON of ``dsm figures``).
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy as sp

from ..reading.claimsfile import loops as L
from ..errors import DsmError

#: points of a frequency response and of a describing function's locus
CURVE_POINTS = 600


def convention(spec, name):
    """``"feedback"`` (``P = -G_sw`` against ``-1/N``) or ``"switch"`` (``G_sw`` against
    ``1/N``): the ``transfer`` of the paper's ``hb_equation`` claim on the model (default
    feedback, the textbook form)."""
    for c in spec.claims:
        if c.get("kind") == "hb_equation" and c.get("model") == name:
            return c.get("transfer", "feedback")
    return "feedback"


def loop_function(spec, name, conv):
    """The name the paper gives the curve a Nyquist plot of model ``name`` draws in convention
    ``conv``: the function a ``transfer_function`` claim on the model ``define``s from the same
    input (``feedback``: ``P = -G_sw``; ``switch``: ``G_sw``) to ``sigma``, else the one such
    claim on a model of the same linear part (the same ``loop`` or ``smc`` table: an ideal relay
    and a dead zone around one loop); None if none does."""
    def named(models):
        return [c["define"] for c in spec.claims
                if c.get("kind") == "transfer_function" and c.get("model") in models and c.get("define")
                and c.get("input", "switch") == conv and c.get("output", "sigma") == "sigma"]

    own = named({name})
    if own:
        return own[0]
    linear = _linear_part(spec.models.get(name))
    same = {m for m, t in spec.models.items() if m != name and linear is not None and _linear_part(t) == linear}
    other = set(named(same))
    return other.pop() if len(other) == 1 else None


def _linear_part(table):
    """A model table's linear part (its ``loop`` or ``smc`` entry, with the delay), or None."""
    if not isinstance(table, dict):
        return None
    part = {k: table[k] for k in ("loop", "smc", "delay") if k in table}
    return repr(sorted(part.items())) if part.keys() & {"loop", "smc"} else None


def principal(sols):
    """The HB solution a figure follows: the one stable solution, else the only one."""
    stable = [s for s in sols if s.get("stable")]
    if len(stable) == 1:
        return stable[0]
    return sols[0] if len(sols) == 1 else None


# --------------------------------------------------------------------------- Nyquist


def _numeric_functions(pm):
    """``(G_sw(s), N(a, w))`` at the model's values as NumPy callables (the delay included)."""
    a, w = sp.Dummy("a", positive=True), sp.Dummy("w", positive=True)
    s = L._laplace(pm)
    G = sp.cancel(pm.at_values(L.transfer_function(pm)))
    if pm.model.delay is not None:
        G = G * sp.exp(-s * pm.model.delay)
    nl = pm.nonlinearity
    N = pm.at_values(nl.amplitude * nl.formula(a, w))
    return sp.lambdify(s, G, "numpy"), sp.lambdify((a, w), N, "numpy")


def _finite(z):
    import numpy as np

    z = np.asarray(z, dtype=complex)
    return np.isfinite(z.real) & np.isfinite(z.imag)


def nyquist(pm, spec):
    """The Nyquist data of one model (module docstring)."""
    import numpy as np

    conv = convention(spec, pm.name)
    sign = -1.0 if conv == "feedback" else 1.0
    Gf, Nf = _numeric_functions(pm)
    sols = L.hb_numeric(pm)
    ws = [s["frequency"] for s in sols]
    lo, hi = (min(ws) / 100, max(ws) * 100) if ws else _band(Gf)
    omega = np.logspace(math.log10(lo), math.log10(hi), CURVE_POINTS)
    with np.errstate(all="ignore"):
        G = np.asarray(Gf(1j * omega), dtype=complex) * np.ones_like(omega)
    ok = _finite(G)
    curve = {"omega": omega[ok].tolist(), "re": (sign * G[ok]).real.tolist(), "im": (sign * G[ok]).imag.tolist()}
    points, loci = [], []
    for sol in sols:
        wk, ak = sol["frequency"], sol["amplitude"]
        g = complex(Gf(1j * wk))
        n = complex(Nf(ak, wk))
        points.append({"frequency": wk, "amplitude": ak, "stable": sol.get("stable"),
                       "re": (sign * g).real, "im": (sign * g).imag,
                       "locus_re": (sign / n).real, "locus_im": (sign / n).imag,
                       "hb_residual": abs(g * n - 1)})
        amps = np.logspace(math.log10(ak / 30), math.log10(ak * 30), CURVE_POINTS)
        with np.errstate(all="ignore"):
            inv = sign / (np.asarray(Nf(amps, wk), dtype=complex) * np.ones_like(amps))
        good = _finite(inv)
        loci.append({"frequency": wk, "amplitude": amps[good].tolist(), "re": inv[good].real.tolist(),
                     "im": inv[good].imag.tolist()})
    return {"model": pm.name, "kind": pm.nonlinearity.kind, "convention": conv, "curve": curve,
            "loci": loci, "intersections": points, "frequency_dependent": _depends_on_frequency(pm),
            "values": _values_text(pm)}


def _band(Gf):
    """A frequency band for a loop without HB solutions: where ``|G(jw)|`` falls from its
    largest to a thousandth of it, searched over 1e-4 .. 1e6 rad/s."""
    import numpy as np

    w = np.logspace(-4, 6, 401)
    with np.errstate(all="ignore"):
        m = np.abs(np.asarray(Gf(1j * w), dtype=complex) * np.ones_like(w))
    ok = np.isfinite(m) & (m > 0)
    if not ok.any():
        return 1e-2, 1e2
    keep = w[ok & (m >= m[ok].max() * 1e-3)]
    return float(keep.min()), float(keep.max())


def _depends_on_frequency(pm):
    a, w = sp.Dummy("a"), sp.Dummy("w")
    return pm.nonlinearity.formula(a, w).has(w)


def _values_text(pm):
    return ", ".join(f"{k.name} = {v}" for k, v in sorted(pm.model.values.items(), key=lambda kv: kv[0].name))


# --------------------------------------------------------------------------- sweeps


def _exact(text, where):
    from ..reading.modelfile.grammar import exact_number

    return Fraction(str(exact_number(text, where)))


def swept_parameters(spec, ctx, name, declared=None, pm=None):
    """``{symbol name: (lo, hi)}`` the figures sweep for model ``name``: the values a table's
    rows of the model give (widened by 2 on each side, or 4 where the rows agree), the ``over``
    of every ``monotone`` and ``extremum`` claim that is a parameter of the model (around its
    value in ``pm``, default the model at its example values), and the ranges of ``declared``
    (``{name: (lo, hi)}``, the command line's)."""
    pm = pm or ctx.models[name]
    params = {p.name for p in L.parameters(pm)}
    seen = {}
    for c in spec.claims:
        if c.get("kind") == "table":
            for r in c["rows"]:
                if r.get("model", c.get("model")) == name:
                    for k, v in r.get("values", {}).items():
                        seen.setdefault(k, set()).add(_exact(v, f"claim {c['id']}.rows.values.{k}"))
        elif c.get("kind") in ("monotone", "extremum") and c.get("over") in params:
            seen.setdefault(c["over"], set())
    out = {}
    for k, vals in seen.items():
        sym = ctx.notation.symbols.get(k)
        if sym is None or sym not in pm.model.values:
            continue
        vals = vals | {Fraction(str(pm.model.values[sym]))}
        out[k] = _widen(min(vals), max(vals))
    for k, (lo, hi) in (declared or {}).items():
        sym = ctx.notation.symbols.get(k)
        if sym is None or sym not in params and sym not in {s for s in pm.model.values}:
            raise DsmError(f"--sweep {k}: no parameter {k!r} of model {name}")
        out[k] = (Fraction(lo), Fraction(hi))
    return out


def _widen(lo, hi):
    if lo > 0:
        f = 2 if hi > lo else 4
        return lo / f, hi * f
    span = (hi - lo) or max(abs(lo), 1)
    return lo - span / 2, hi + span / 2


def grid(lo, hi, points):
    """``points`` exact rationals from ``lo`` to ``hi``: geometric for a positive range."""
    n = max(2, int(points))
    out = []
    for k in range(n):
        t = k / (n - 1)
        x = float(lo) * (float(hi) / float(lo)) ** t if lo > 0 else float(lo) + (float(hi) - float(lo)) * t
        out.append(Fraction(x).limit_denominator(10**9) if k not in (0, n - 1) else (lo if k == 0 else hi))
    return out


def _closed(pm):
    """``(w0, a)`` in closed form, symbolic in the parameters, or ``None``."""
    try:
        w0, a, _ = L.hb_values(pm)
        return w0, a
    except (L.NoClosedForm, DsmError, ValueError):
        return None


def _amplitude_x(pm, value):
    """``value`` as a float, or ``None`` where there is none or the model names no output ``x``
    (a ``[loop]`` model without ``C_x``: the number would be ``sigma``'s)."""
    return None if value is None or not getattr(pm.model, "x_defined", True) else float(value)


def _orbit_values(pm):
    from ..errors import NumericError

    try:
        o = L.orbit(pm)
    except (NumericError, L.NoClosedForm, DsmError):
        return None
    return {"frequency": float(o["frequency"]), "amplitude": float(o["amplitude"]),
            "amplitude_x": _amplitude_x(pm, o.get("amplitude_x"))}


def sweep(ctx, name, param, lo, hi, points, orbits=True, base=None, closed_form=True):
    """HB (and orbit) frequency and amplitude of model ``name`` against ``param`` (the other
    parameters at their example values, or at ``base``, ``{name: exact text}``); the
    amplitudes of ``x`` beside those of ``sigma`` where the model defines ``x``;
    ``closed_form=False``: without the closed form (its derivation can take long where there
    is none, a frequency equation of high degree in many parameters)."""
    closed = _closed(ctx.models[name]) if closed_form else None
    rows, skipped = [], []
    for v in grid(lo, hi, points):
        text = f"{v.numerator}/{v.denominator}"
        try:
            pmv = ctx.model_at(name, {**(base or {}), param: text}, f"sweep {param}")
        except DsmError as exc:
            skipped.append({"value": float(v), "why": str(exc).splitlines()[0]})
            continue
        sol = principal(L.hb_numeric(pmv))
        row = {"value": float(v), "hb_frequency": None, "hb_amplitude": None}
        if sol is not None:
            row.update(hb_frequency=sol["frequency"], hb_amplitude=sol["amplitude"],
                       hb_amplitude_x=_amplitude_x(pmv, sol.get("amplitude_x")))
        if closed is not None:
            row["closed_frequency"] = _float(pmv.at_values(closed[0]))
            row["closed_amplitude"] = _float(pmv.at_values(closed[1]))
        if orbits:
            o = _orbit_values(pmv)
            row["orbit_frequency"] = o and o["frequency"]
            row["orbit_amplitude"] = o and o["amplitude"]
            row["orbit_amplitude_x"] = o and o.get("amplitude_x")
        rows.append(row)
    return {"model": name, "parameter": param, "range": [float(lo), float(hi)], "rows": rows,
            "skipped": skipped, "closed_form": None if closed is None else [str(closed[0]), str(closed[1])],
            "log": lo > 0}


def _float(e):
    try:
        v = float(sp.N(e, 17))
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


# --------------------------------------------------------------------------- the orbit


def orbit(pm, periods=2, outputs=("sigma",)):
    """The periodic orbit of model ``pm`` at its values over ``periods`` periods (module
    docstring); ``orbit`` is ``None`` where the kind has no orbit or none is found (``why``).
    With ``"x"`` in ``outputs`` a relay's orbit also gives ``x(t)`` (``"x"``) where the model
    names an output ``x``."""
    from ..errors import NumericError

    try:
        o = L.orbit(pm)
    except (NumericError, L.NoClosedForm, DsmError) as exc:
        return {"model": pm.name, "orbit": None, "why": str(exc).splitlines()[0]}
    head = {"frequency": float(o["frequency"]), "period": float(o["period"]),
            "amplitude": float(o["amplitude"]), "stable": bool(o.get("stable")), "method": o.get("method", ""),
            "amplitude_x": _amplitude_x(pm, o.get("amplitude_x"))}
    kind = pm.model.nonlinearity.kind
    if kind in ("relay", "relay_hysteresis") and pm.model.delay is None:
        data = _switching_orbit(pm, float(o["half_period"]), periods,
                                x="x" in outputs and getattr(pm.model, "x_defined", True))
    else:
        data = _from_waveform(o, periods)
    if data is None:
        return {"model": pm.name, "orbit": None, "why": f"the {kind} orbit gives no waveform"}
    return {"model": pm.name, "orbit": head, "values": _values_text(pm), **data}


def _from_waveform(o, periods):
    """A symmetric orbit from its half-period ``sigma`` (``sigma(t + T/2) = -sigma(t)``);
    ``dsigma/dt`` by differences of the samples."""
    import numpy as np

    wave = o.get("waveform") or {}
    t, sig = np.asarray(wave.get("t", ()), float), np.asarray(wave.get("sigma", ()), float)
    if t.size < 3:
        return None
    half = float(o["half_period"])
    ts = np.concatenate([t + k * half for k in range(2 * periods)])
    ss = np.concatenate([sig * (-1) ** k for k in range(2 * periods)])
    keep = np.concatenate([[True], np.diff(ts) > 0])
    ts, ss = ts[keep], ss[keep]
    return {"t": ts.tolist(), "sigma": ss.tolist(), "dsigma": np.gradient(ss, ts).tolist(), "check": None}


def _switching_orbit(pm, half, periods, samples=256, x=False):
    """A relay's (with or without hysteresis) symmetric orbit of half period ``half``: the state
    from its switch ``w0 = -(I + e^{A T/2})^{-1} Gamma`` stepped by exact matrix exponentials,
    ``dsigma/dt = C (A w + B M)`` exactly; ``check`` holds how far the stepped state at ``T/2``
    is from ``-w0`` (the symmetry that makes the orbit periodic) and, for the ideal relay, the
    period and amplitude an event-driven simulation from ``w0`` measures over twelve periods."""
    import numpy as np

    from ..analysis.analyze import numeric_matrices
    from ..analysis.orbits._linear import RelayLoop, as_loop

    A, B, C, Cx = numeric_matrices(pm.model)
    M = float(pm.model.nonlinearity.amplitude)
    base = as_loop(A, B, C, Cx)
    loop = RelayLoop(base.A, base.B * M, base.C, base.C_x)
    E, G = loop.exp_parts(half)
    w0 = -np.linalg.solve(np.eye(loop.n) + E, G)
    h = half / samples
    Eh, Gh = loop.exp_parts(h)
    W = np.empty((samples + 1, loop.n))
    W[0] = w0
    for i in range(samples):
        W[i + 1] = Eh @ W[i] + Gh
    closure = float(np.max(np.abs(W[-1] + w0)) / max(float(np.max(np.abs(w0))), 1e-300))
    sig = W[:-1] @ loop.C
    dsig = (W[:-1] @ loop.A.T + loop.B.reshape(-1)) @ loop.C
    t = np.arange(samples) * h
    ts = np.concatenate([t + k * half for k in range(2 * periods)])
    ss = np.concatenate([sig * (-1) ** k for k in range(2 * periods)])
    ds = np.concatenate([dsig * (-1) ** k for k in range(2 * periods)])
    check = {"symmetry_residual": closure}
    extra = {}
    if x:
        xs = W[:-1] @ loop.C_x
        extra["x"] = np.concatenate([xs * (-1) ** k for k in range(2 * periods)]).tolist()
    if pm.model.nonlinearity.kind == "relay":
        from ..analysis.orbits.simulation import simulate

        sim = simulate(A, B, C, Cx, w0=w0, t_end=24 * half, relay_amplitude=M, window_periods=5,
                       fundamentals=False)
        check.update(simulated_frequency=sim.frequency, simulated_amplitude=sim.amplitude_sigma,
                     simulated_periods=12)
    return {"t": ts.tolist(), "sigma": ss.tolist(), "dsigma": ds.tolist(), "check": check, **extra}


# --------------------------------------------------------------------------- the registry


def figures(paper, models=None, declared=None, points=25, orbits=True, values=None):
    """``({id: (data(), figure(data), numbers(data), title)}, notes)`` for the claims file's
    models (``models``: only those) at their example values and ``values`` (``--set``,
    ``{name: exact text}``, each given to the models it is a parameter of), as
    :func:`.figures.write_all` takes them; ``notes`` says which figure a model has not and why
    (a parameter without a value, no periodic orbit, no parameter to sweep).  These are the
    figures of a claims file that declares none (:func:`.declared_figures.figures_of`)."""
    from .printing import paper_latex
    from .unvalued import note, unvalued

    reg, notes = {}, []
    _, ctx = paper.compiled()
    names = paper.latex_names()

    def spell(param):  # the paper's LaTeX of a parameter, for an axis label
        return paper_latex(ctx.notation.symbols.get(param, sp.Symbol(param)), names)

    chosen = paper.models(models)
    own = _set_values(ctx, chosen, values or {})
    for name, pm in chosen.items():
        if own[name]:
            try:
                pm = ctx.model_at(name, own[name], "--set")
            except DsmError as exc:  # "--set.values.k: ..." as "--set k=VALUE: ..."
                where, _, why = str(exc).splitlines()[0].partition(": ")
                key = where.rpartition(".")[2]
                raise DsmError(f"--set {key}={own[name].get(key, '')}: {why}") from None
        missing = unvalued(pm)
        swept = [p for p in (declared or {}) if [p] == missing]  # --sweep k=LO:HI gives k its values
        if missing:
            notes.append(note(name, missing, "no Nyquist or orbit figure" if swept else "no figures"))
            for param in swept:
                _sweep_figure(reg, (ctx, name, param, declared[param], own[name]), (points, orbits), spell)
            continue
        _model_figures(reg, notes, (paper, ctx, name, pm, own[name]), declared, (points, orbits), spell)
    return reg, notes


def _sweep_figure(reg, what, run, spell):
    """``fig:sweep-M-P`` into ``reg``: ``what`` is ``(ctx, model, parameter, (lo, hi), base
    values)``, ``run`` is ``(points, orbits)``."""
    from . import loop_figures as LF

    ctx, name, param, (lo, hi), base = what
    points, orbits = run
    keep = {k: v for k, v in base.items() if k != param}
    reg[f"fig:sweep-{name}-{param}"] = (
        lambda: {**sweep(ctx, name, param, lo, hi, points, orbits, base=keep), "parameter_latex": spell(param)},
        LF.sweep_figure, LF.sweep_numbers, f"HB against {param}, model {name}")


def _set_values(ctx, chosen, values):
    """``{model: {name: text}}``: each ``--set`` value for the models it is a parameter of (a
    name no chosen model has is a one-line error)."""
    out = {name: {} for name in chosen}
    for k, v in values.items():
        sym = ctx.notation.symbols.get(k)
        for name, pm in chosen.items():
            if sym is not None and (sym in L.parameters(pm) or sym in pm.model.values):
                out[name][k] = v
        if not any(k in o for o in out.values()):
            raise DsmError(f"--set {k}={v}: no parameter {k!r} of the models {', '.join(chosen)}")
    return out


def _model_figures(reg, notes, where, declared, run, spell):
    """The Nyquist plot, the sweeps and the orbit of one model into ``reg`` (what it has not
    into ``notes``); ``where`` is ``(paper, ctx, name, pm, base values)``, ``run`` is
    ``(points, orbits)``."""
    from . import loop_figures as LF

    paper, ctx, name, pm, base = where
    points, orbits = run
    names = paper.latex_names()
    head = loop_function(paper.spec, name, convention(paper.spec, name))
    head = names.get(head, head) if head else None
    reg[f"fig:nyquist-{name}"] = (lambda pm=pm, head=head: {**nyquist(pm, paper.spec), "head": head},
                                  LF.nyquist_figure,
                                  LF.nyquist_numbers, f"Nyquist plot and HB, model {name}")
    ranges = swept_parameters(paper.spec, ctx, name, declared, pm=pm)
    if ranges and not L.hb_numeric(pm) and not declared:
        notes.append(f"model {name}: no sweep (no harmonic-balance solution at its example values; "
                     "give --sweep NAME=LO:HI to sweep it anyway)")
        ranges = {}
    elif not ranges:
        notes.append(f"model {name}: no parameter to sweep (no table row, monotone or extremum "
                     "claim varies one; give --sweep NAME=LO:HI)")
    for param, rng in ranges.items():
        _sweep_figure(reg, (ctx, name, param, rng, base), run, spell)
    o = orbit(pm)
    if o["orbit"] is None:
        notes.append(f"model {name}: no orbit figure ({o['why']})")
    else:
        reg[f"fig:orbit-{name}"] = (lambda o=o: o, LF.orbit_figure, LF.orbit_numbers,
                                    f"Periodic orbit, model {name}")


def parse_sweep(text):
    """``NAME=LO:HI`` of ``--sweep`` as ``(name, (lo, hi))``, exact numbers (one-line errors)."""
    name, eq, rng = str(text).partition("=")
    lo, colon, hi = rng.partition(":")
    if not (eq and colon and name.strip()):
        raise DsmError(f"--sweep {text!r}: write NAME=LO:HI (e.g. tau=0.001:0.1)")
    where = f"--sweep {name.strip()}"
    a, b = _exact(lo.strip(), where), _exact(hi.strip(), where)
    if not a < b:
        raise DsmError(f"--sweep {text!r}: LO must be below HI")
    return name.strip(), (a, b)
