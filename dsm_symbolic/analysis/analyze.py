"""``dsm analyze``: a model file's loop analysed whole, as a JSON-ready dict and as text.

Transfer functions, Routh-Hurwitz conditions (:mod:`dsm_symbolic.analysis.stability.loop`), the
nonlinearity with its describing function (:mod:`dsm_symbolic.analysis.describing`), the harmonic
balance (:mod:`.balance`, :mod:`.delay`) and the periodic orbit in the time domain: exact for
the piecewise-linear loops (:mod:`dsm_symbolic.analysis.orbits.orbit`, ``.pwl``, ``.switching``),
by shooting with an error estimate for the others (:mod:`dsm_symbolic.analysis.orbits.shooting`).
"""

from __future__ import annotations

import sympy as sp

from ..errors import ModelError
from .hb.balance import hb_solutions
from .hb.core import CONVENTION, _ratfun_at_values

#: kinds without a time-domain orbit (harmonic balance only: :mod:`.balance_more`)
NO_ORBIT_KINDS = ("backlash", "three_level_relay", "dead_zone", "asymmetric_saturation", "static")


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
    from ..loops.models import resolvent_tf
    from ..outputs.notation import to_latex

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
    from .stability.loop import stability

    stab = stability(model)
    nl = model.nonlinearity
    out = {
        "model": {"name": model.name, "form": model.form, "source": model.source,
                  "description": model.description,
                  "symbols": dict(sorted(model.assumptions.items())),
                  "values": {k.name: str(v) for k, v in sorted(model.values.items(), key=lambda kv: kv[0].name)},
                  "order": A.rows, "delay": str(model.delay) if model.delay is not None else None,
                  "x_defined": getattr(model, "x_defined", True)},
        "convention": CONVENTION[model.form],
        "transfer_function": {"expr": str(sp.factor(G)), "latex": to_latex(sp.factor(G)),
                              "at_values": str(sp.factor(Gv))},
        "transfer_function_x": {"expr": str(sp.factor(Gx)), "at_values": str(sp.factor(Gx_v))},
        "transfer_function_effective": {"expr": str(sp.factor(Geff)), "at_values": str(sp.factor(Geff_v))},
        "matrices": {"A": str(A.tolist()), "B_eff": str(B.tolist()), "C": str(C.tolist()),
                     "C_x": str(Cx.tolist())},
        "stability": stab,
        # the formula where it holds, and the domain in words (0, the linear gain, undefined)
        "nonlinearity": {**nl.to_json(), "describing_function": str(nl.formula()),
                         "describing_function_latex": to_latex(nl.formula()),
                         "describing_function_domain": nl.domain(), **_bias(nl)},
    }
    sols = hb_solutions(Geff_v, Gx_v, nl, delay=model.delay)
    out["hb"] = sols
    out["cycle"] = []
    out["cycle_note"] = ""
    if orbit:
        out["cycle"], out["cycle_note"] = periodic_orbits(model, sols)
    if not getattr(model, "x_defined", True):
        # a [loop] model without C_x: the "x" computed is sigma again, not a plant output
        for entry in list(out["hb"]) + list(out["cycle"]):
            for key in ("amplitude_x", "amplitude_x_exact"):
                if isinstance(entry, dict) and key in entry:
                    entry[key] = None
    return out


def _bias(nl):
    """``{"bias": a0(a)}`` for a single-valued element that is not odd, else ``{}``."""
    if nl.kind not in ("asymmetric_saturation", "static"):
        return {}
    from .describing import piecewise_kinds as P
    from ..loops import symbols as S

    return {} if P.is_odd(nl) else {"bias": str(P.bias(nl, S.sigmahat))}


def periodic_orbits(model, sols):
    """The periodic orbit in the time domain for each kind (module docstring), as
    ``(list of dicts, note)``; the list is empty (and the note says why) without one.

    ``sols``: the HB solutions that seed the searches, or a function returning them, called
    only by the kinds that use a seed (the ideal relay's exact orbit needs none, and deriving
    HB in closed form can cost more than the orbit).  With a delay the ideal relay has one
    orbit per HB branch, and each balance in ``sols`` gets its ``stable`` and ``criterion``
    from its orbit, in place (:func:`_delay_orbits`)."""
    from ..errors import NumericError
    from .orbits import switching
    from .orbits.pwl import hysteresis_cycle, saturation_cycle

    nl = model.nonlinearity
    if nl.kind in NO_ORBIT_KINDS:
        return [], (f"not available: no exact orbit or simulation for kind {nl.kind} (implemented "
                    "for relay, relay_hysteresis, saturation, dead_zone_relay, power_relay, "
                    "super_twisting, twisting); the harmonic balance above is not checked in "
                    "the time domain")
    A, B, C, Cx = numeric_matrices(model)
    M = float(nl.amplitude)
    if callable(sols) and (nl.kind != "relay" or model.delay is not None):
        sols = sols()
    try:
        if model.delay is not None:
            if nl.kind != "relay":
                return [], (f"no time-domain orbit for kind {nl.kind} with an input delay "
                            "(implemented for the ideal relay)")
            return _delay_orbits(A, B, C, Cx, float(model.delay), M, sols)
        if nl.kind == "saturation":
            data = saturation_cycle(A, B, C, Cx, limit=float(nl.limit), relay_amplitude=M, hb=sols)
            return [data], ""
        if nl.kind == "relay":
            from .orbits.orbit import limit_cycle

            lc = limit_cycle(A, B, C, Cx, relay_amplitude=M)
            wf = lc.waveform(128)
            half = len(wf["times"]) // 2 + 1
            wave = {"t": [float(v) for v in wf["times"][:half]],
                    "sigma": [float(v) for v in wf["sigma"][:half]]}
            return [{"frequency": lc.frequency, "period": lc.period, "half_period": lc.half_period,
                     "waveform": wave,
                     "amplitude": lc.amplitude_sigma, "amplitude_x": lc.amplitude_x,
                     "stable": lc.stable,
                     "multipliers_abs": [float(abs(m)) for m in lc.multipliers],
                     "method": "exact symmetric orbit (switching condition, matrix exponentials)"}], ""
        if nl.kind == "relay_hysteresis":
            data = hysteresis_cycle(A, B, C, Cx, hysteresis=float(nl.hysteresis), relay_amplitude=M,
                                    hb_frequencies=[s["frequency"] for s in sols])
            return [data], ""
        if nl.kind == "dead_zone_relay":
            return [switching.dead_zone_cycle(A, B, C, Cx, dead_zone=float(nl.dead_zone),
                                              relay_amplitude=M, hb=sols)], ""
        if nl.kind == "twisting":
            return [switching.twisting_cycle(A, B, C, Cx, c1=float(nl.c1), c2=float(nl.c2),
                                             hb=sols)], ""
        from .orbits.shooting import shooting_cycle

        if nl.kind == "super_twisting":
            return [shooting_cycle(A, B, C, Cx, kind="super_twisting", k1=float(nl.k1),
                                   k2=float(nl.k2), hb=sols)], ""
        return [shooting_cycle(A, B, C, Cx, kind="power_relay", exponent=float(nl.exponent),
                               gain=M, hb=sols)], ""
    except NumericError as exc:
        return [], str(exc).splitlines()[0]


def _delay_orbits(A, B, C, Cx, theta, M, sols):
    """The ideal relay with a delay: the exact orbit of every HB branch
    (:func:`dsm_symbolic.analysis.orbits.delay_orbit.delay_relay_orbits`), and each balance's
    ``stable`` and ``criterion`` set in place from its orbit's multipliers (Loeb's test is no
    criterion with a delay, :mod:`.delay`); a balance without an orbit stays undecided."""
    from .orbits.delay_orbit import CRITERION, delay_relay_orbits

    orbits, notes = delay_relay_orbits(A, B, C, Cx, delay=theta, relay_amplitude=M, hb=sols)
    for s, o in zip(sols, orbits):
        if o is not None:
            s.update(stable=o["stable"], criterion=f"{CRITERION} (orbit at w = {o['frequency']:.10g})")
    cycles = [o for o in orbits if o is not None]
    note = "" if cycles else (notes[0] if notes else "no harmonic-balance solution to start from")
    return cycles, note


def _stability_label(s):
    """``stable (Loeb)``, ``unstable (exact orbit's multipliers)``, ``stability undecided ...``:
    the verdict with the criterion that gave it (``criterion`` of the solution)."""
    crit = s.get("criterion") or ""
    if s.get("stable") is None:
        return "stability undecided (with a delay Loeb's test is no criterion)"
    word = "stable" if s["stable"] else "unstable"
    return f"{word} ({'Loeb' if crit.startswith('Loeb') else 'exact orbit multipliers'})"


def render(result):
    """Human-readable report of :func:`analyze`."""
    lines = []
    m = result["model"]
    has_x = m.get("x_defined", True)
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
    no_m = ("super_twisting", "twisting", "backlash", "dead_zone", "asymmetric_saturation", "static")
    params = [f"M = {nl['amplitude']}"] if nl["kind"] not in no_m else []
    hyst = "h" if nl["kind"] == "three_level_relay" else "b"
    for key, name in (("hysteresis", hyst), ("limit", "d"), ("dead_zone", "delta"),
                      ("exponent", "rho"), ("k1", "k1"), ("k2", "k2"), ("c1", "c1"), ("c2", "c2"),
                      ("width", "b"), ("slope", "k"), ("lower", "lower"), ("upper", "upper"),
                      ("pieces", "pieces")):
        if key in nl:
            params.append(f"{name} = {nl[key]}")
    arg = "a, w" if nl.get("depends_on_frequency") else "a"
    lines.append(f"  nonlinearity: {nl['kind']} ({', '.join(params)}), N1({arg}) = "
                 f"{nl['describing_function']}")
    if nl.get("describing_function_domain"):
        lines.append(f"    for {nl['describing_function_domain']}")
    if nl.get("bias"):
        lines.append(f"    bias of the output (not odd): a0(a) = {nl['bias']}")
    if result["model"].get("delay"):
        lines.append(f"  input delay: theta = {result['model']['delay']} (e^(-theta s))")
    if not result["hb"]:
        lines.append("  harmonic balance: no solution")
    for s in result["hb"]:
        ex = f" = {s['frequency_exact']}" if s.get("frequency_exact") else ""
        ax = f" = {s['amplitude_exact']}" if s.get("amplitude_exact") else ""
        lines.append(f"  HB: w = {s['frequency']:.10g}{ex} rad/s, a = {s['amplitude']:.10g}{ax}, "
                     + (f"a_x = {s['amplitude_x']:.10g}, " if has_x else "")
                     + _stability_label(s))
        if s.get("note"):
            lines.append(f"    note: {s['note']}")
        if s.get("closed_form"):
            lines.append(f"    closed form for {s['closed_form']}:")
            lines.append(f"      w = {s['frequency_formula']}")
            lines.append(f"      a = {s['amplitude_formula']}")
    for c in result["cycle"]:
        kind = "exact orbit" if "frequency_error" not in c else "periodic orbit (shooting)"
        err = ""
        if "frequency_error" in c:
            err = (f" [error estimate: w +- {c['frequency_error']:.2g}, "
                   f"a +- {c['amplitude_error']:.2g}]")
        lines.append(f"  {kind}: w = {c['frequency']:.10g} rad/s (T = {c['period']:.10g} s), "
                     f"max|sigma| = {c['amplitude']:.10g}, "
                     + (f"max|x| = {c['amplitude_x']:.10g}, " if has_x else "")
                     + f"{'stable' if c['stable'] else 'unstable'}{err}")
    if not has_x:  # a [loop] model without C_x: its "x" would be sigma's amplitude again
        lines.append("  x: the model file gives no C_x, so there is no plant output x to report")
    if result.get("cycle_note"):
        lines.append(f"  orbit: {result['cycle_note']}")
    return "\n".join(lines)
