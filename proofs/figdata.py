"""The figures' data, one function per figure, each with one place that picks its source.

=========================  ==============================================================
function                   source
=========================  ==============================================================
:func:`nyquist`            transfer functions of ``paper_static_loop()`` /
                           ``paper_dynamic_loop()``, lambdified; HB crossings from the numeric
                           layer's ``harmonic_balance`` (fallback: the exact roots of the
                           rational imaginary-part numerator)
:func:`simulation`         the numeric layer's event-driven ``simulate`` and exact
                           ``limit_cycle`` (fallback: ``scipy`` with sign-change events, and
                           the HB amplitude as the band)
:func:`region_map`         ``results/region_map.json`` of ``dsm region`` (fallback: the same
                           rigorous classification computed now at the coarse depth
                           :data:`COARSE_DEPTH`, more area left undecided)
:func:`amplitudes_vs_tau`  the closed forms of the proofs (lambdified) and the numeric layer's
                           HB and orbits at the example's parameters
=========================  ==============================================================

Every function returns plain floats, lists and strings (JSON-ready) plus a ``"source"`` string
naming what produced the numbers; the figures print it in their captions.
"""

from __future__ import annotations

import copy
import importlib
import json
import math
from functools import lru_cache
from pathlib import Path

import numpy as np
import sympy as sp

from . import symbols as S

#: the example of Section V; g = 39.6 as printed ("g = 0.98 f = 39.6", see claim example:g)
EXAMPLE = {"K": 1, "f": -40, "g": sp.Rational("39.6"), "h": -1, "l": 1}
TAUS = (sp.Rational(1, 100), sp.Rational(1, 10))
REGION_MAP = Path("results/region_map.json")
#: bisection depth of the region map computed when no ``dsm region`` map is present: sides of
#: 2^-5 of the box (a few CPU seconds; ``dsm region`` defaults to depth 20, sides of 2^-10)
COARSE_DEPTH = 10


def _numeric(name):
    """A function of the numeric layer, wherever it lives (package or submodule), else None."""
    for modname in ("dsm_symbolic.analysis.orbits", "dsm_symbolic.analysis.hb.numeric", "dsm_symbolic.analysis.orbits.orbit",
                    "dsm_symbolic.analysis.orbits.simulate", "proofs.numeric", "proofs.table"):
        try:
            mod = importlib.import_module(modname)
        except Exception:  # noqa: BLE001 - a module in progress may fail to import
            continue
        fn = getattr(mod, name, None)
        if callable(fn) and not isinstance(fn, type(importlib)):
            return fn
    return None


# --------------------------------------------------------------------------- loops


@lru_cache(maxsize=None)
def _symbolic(manifold):
    from .models import paper_dynamic_loop, paper_static_loop

    return paper_static_loop() if manifold == "static" else paper_dynamic_loop()


def _values(manifold, tau):
    v = {"tau": sp.Rational(tau), "K": EXAMPLE["K"]}
    if manifold == "dynamic":
        v.update({k: EXAMPLE[k] for k in ("f", "g", "h", "l")})
    return v


def loop_arrays(manifold, tau):
    """``(A, B, C, C_x)`` at the example's parameters, from the symbolic loop."""
    L = _symbolic(manifold)
    return L.numeric(**{k: float(v) for k, v in _values(manifold, tau).items()})


def transfer_function(manifold, tau):
    """``G(s)`` (u_HB -> sigma) at the example's parameters, exact rationals, cancelled."""
    L = _symbolic(manifold)
    sub = {getattr(S, k): v for k, v in _values(manifold, tau).items()}
    return sp.cancel(L.transfer_function.subs(sub))


def frequency_response(manifold, tau):
    """``omega -> G(i omega)`` as a NumPy callable, lambdified from :func:`transfer_function`."""
    G = transfer_function(manifold, tau)
    return sp.lambdify(S.s, G, "numpy")


def _crossings_exact(manifold, tau):
    """HB solutions from the exact transfer function: positive roots of Im G(i w), Re G > 0."""
    G = transfer_function(manifold, tau)
    w = sp.Symbol("w", positive=True)
    Giw = sp.cancel(G.subs(S.s, sp.I * w))
    num, den = sp.fraction(Giw)
    # Im G = Im(num * conj(den)) / |den|^2; the numerator is a real polynomial in w.
    prod = sp.expand(num * den.subs(sp.I, -sp.I))
    im_num = sp.Poly(sp.im(prod).expand(), w) if prod.has(sp.I) else sp.Poly(0, w)
    out = []
    for r in sp.Poly(im_num, w).nroots(n=30):
        if not r.is_real or r <= 0:
            continue
        wr = float(r)
        g = complex(sp.N(Giw.subs(w, r), 20))
        if g.real > 0:
            Gx = complex(sp.N(sp.cancel(_symbolic(manifold).transfer_function_x.subs(
                {getattr(S, k): v for k, v in _values(manifold, tau).items()})).subs(S.s, sp.I * r), 20))
            out.append({"frequency": wr, "re_G": g.real, "amplitude_sigma": 4 * g.real / math.pi,
                        "amplitude_x": 4 * abs(Gx) / math.pi, "stable": None})
    return sorted(out, key=lambda d: d["frequency"])


def hb_solutions(manifold, tau):
    """HB solutions ``G(i w) = 1/N(a)`` (positive convention) at the example's parameters."""
    hb = _numeric("harmonic_balance")
    if hb is not None:
        sols = hb(*loop_arrays(manifold, tau))
        return [{"frequency": s.frequency, "re_G": s.re_G, "amplitude_sigma": s.amplitude_sigma,
                 "amplitude_x": s.amplitude_x, "stable": bool(s.stable)} for s in sols], \
            "numeric layer harmonic_balance"
    return _crossings_exact(manifold, tau), "exact roots of Im G(i w) (symbolic fallback)"


def _principal(sols):
    for s in sols:
        if s.get("stable"):
            return s
    return sols[0] if sols else None


def nyquist(taus=TAUS, n=3000):
    """Curves ``G(i w)`` of both loops for each ``tau`` and the HB intersections.

    Returns ``{"panels": [{"tau", "curves": {manifold: {"re", "im", "omega"}}, "intersections":
    {manifold: {...}}}], "source"}``.
    """
    panels, sources = [], set()
    for tau in taus:
        tau_f = float(tau)
        omega = np.logspace(math.log10(0.02 / tau_f), math.log10(200 / tau_f), n)
        curves, inter = {}, {}
        for manifold in ("static", "dynamic"):
            G = frequency_response(manifold, tau)(1j * omega)
            curves[manifold] = {"omega": omega.tolist(), "re": np.real(G).tolist(), "im": np.imag(G).tolist()}
            sols, src = hb_solutions(manifold, tau)
            sources.add(src)
            p = _principal(sols)
            inter[manifold] = p
        panels.append({"tau": tau_f, "curves": curves, "intersections": inter})
    return {"panels": panels, "source": ", ".join(sorted(sources)),
            "convention": "G(i w) = 1/N(a) = pi a/4 (loop w' = A w + B sign(sigma), -K inside B)"}


# --------------------------------------------------------------------------- simulation


def _initial_state(manifold, x0):
    init = _numeric("paper_initial_state")
    if init is not None:
        return np.asarray(init(manifold, x0=x0), dtype=float)
    n = 3 if manifold == "static" else 4
    w0 = np.zeros(n)
    if manifold == "static":
        w0[0] = x0
    else:
        w0[0] = w0[1] = x0  # z0 = x0 (sigma_D(t0) = 0 with h = -1, l = 1)
    return w0


def _simulate_fallback(A, B, C, Cx, w0, t_end, max_step):
    from scipy.integrate import solve_ivp

    t0, w, u = 0.0, np.array(w0, float), 1.0 if float(C @ w0) >= 0 else -1.0
    ts, ws = [0.0], [w.copy()]

    def ev(t, y):
        return float(C @ y)

    ev.terminal = True
    while t0 < t_end:
        sol = solve_ivp(lambda t, y: A @ y + B[:, 0] * u, (t0, t_end), w, events=ev, max_step=max_step,
                        rtol=1e-9, atol=1e-12, first_step=max_step / 100)
        ts.extend(sol.t[1:].tolist())
        ws.extend(sol.y.T[1:])
        if sol.status != 1:
            break
        t0, w = float(sol.t[-1]), sol.y[:, -1].copy()
        u = -u
        # step off the switching surface
        t0 += 1e-12
    W = np.array(ws)
    return np.array(ts), W @ C, W @ Cx


def simulation(tau, *, x0=1e-3, periods=6, t_end=None, samples=2000):
    """Event-driven runs of both loops at ``tau`` and their exact orbits.

    The run starts from the paper's initial state (``z0 = x0``, actuator at rest) and lasts
    ``t_end``.  The default is long enough for the slow mode of the DSM's sliding dynamics,
    ``z' = (f - g h/l) z = -0.4 z`` at the example, to decay by 1e-3 (an offset of ``x`` that
    would otherwise shift the DSM's ``x`` off its symmetric orbit), and at least 80 tau.  The
    figure shows the last ``periods`` periods of the SSM orbit.
    """
    tau_f = float(tau)
    slow = abs(EXAMPLE["f"] + float(EXAMPLE["g"]))  # |f - g h/l| with h = -1, l = 1
    if t_end is None:
        t_end = max(80 * tau_f, math.log(1e3) / slow)
    sim = _numeric("simulate")
    cyc = _numeric("limit_cycle")
    out = {"tau": tau_f, "t_end": t_end, "x0": x0, "runs": {}}
    src = []
    for manifold in ("static", "dynamic"):
        A, B, C, Cx = loop_arrays(manifold, tau)
        w0 = _initial_state(manifold, x0)
        period_guess = 2 * math.pi * tau_f
        t_lo = t_end - periods * period_guess
        if sim is not None:
            res = sim(A, B, C, Cx, w0, t_end, method="event")
            t_stop = float(getattr(res, "t_stop", t_end))
            t_lo = t_stop - periods * period_guess
            if hasattr(res, "sample"):
                # exact states on the shown window only (the run's own dense grid spans [0, t_end])
                t = np.linspace(max(t_lo, 0.0), t_stop, samples)
                W = np.asarray(res.sample(t))
                sig, x = W @ np.ravel(C), W @ np.ravel(Cx)
            else:
                t, sig, x = np.asarray(res.times), np.asarray(res.sigma), np.asarray(res.x)
            sim_src = "numeric layer simulate(method='event')"
            sim_amp = {"sigma": res.amplitude_sigma, "x": res.amplitude_x, "frequency": res.frequency}
        else:
            t, sig, x = _simulate_fallback(A, B, C.reshape(-1), Cx.reshape(-1), w0, t_end, tau_f / 20)
            sim_src = "scipy solve_ivp with sign-change events (fallback)"
            sim_amp = {}
        keep = t >= t_lo
        band = None
        if cyc is not None:
            try:
                lc = cyc(A, B, C, Cx)
                band = {"sigma": lc.amplitude_sigma, "x": lc.amplitude_x, "frequency": lc.frequency,
                        "period": lc.period, "stable": bool(lc.stable), "source": "exact orbit (limit_cycle)"}
            except Exception as exc:  # noqa: BLE001 - no orbit: the figure says so
                band = {"error": f"{type(exc).__name__}: {exc}".splitlines()[0]}
        if band is None or "error" in band:
            sols, hsrc = hb_solutions(manifold, tau)
            p = _principal(sols)
            if p is not None:
                band = {"sigma": p["amplitude_sigma"], "x": p["amplitude_x"], "frequency": p["frequency"],
                        "source": f"HB amplitude ({hsrc}); no exact orbit available"}
        src.append(sim_src)
        out["runs"][manifold] = {
            "t": t[keep].tolist(), "sigma": np.ravel(sig)[keep].tolist(), "x": np.ravel(x)[keep].tolist(),
            "band": band, "simulated": sim_amp, "w0": np.asarray(w0).tolist(),
        }
    out["source"] = ", ".join(sorted(set(src)))
    return out


# --------------------------------------------------------------------------- Remark 2


def _box_of(b, names):
    """``(f_lo, f_hi, a_lo, a_hi, status)`` of one box of a region map, in any of its spellings."""
    status = None
    for key in ("status", "verdict", "value", "result", "state"):
        if key in b:
            status = b[key]
            break
    status = str(status).lower()
    if status in ("true", "verified", "proved true", "1"):
        status = "true"
    elif status in ("false", "refuted", "proved false", "0"):
        status = "false"
    else:
        status = "undecided"
    if "box" in b:
        bx = b["box"]
        if isinstance(bx, dict):
            fl = bx.get(names[0]) or bx.get("ftilde")
            al = bx.get(names[1]) or bx.get("alpha")
        else:
            fl, al = bx[0], bx[1]
    else:
        fl = b.get(names[0]) or b.get("ftilde") or b.get("f")
        al = b.get(names[1]) or b.get("alpha") or b.get("a")
    return (float(sp.Rational(str(fl[0]))), float(sp.Rational(str(fl[1]))),
            float(sp.Rational(str(al[0]))), float(sp.Rational(str(al[1]))), status)


def region_map(path=None, *, depth=None):
    """Boxes of the Remark 2 map per predicate, from ``dsm region``'s JSON at ``path`` (default
    :data:`REGION_MAP`); if there is none, the same classification computed now at bisection
    ``depth`` (default :data:`COARSE_DEPTH`; every box proved)."""
    path = Path(REGION_MAP if path is None else path)
    depth = COARSE_DEPTH if depth is None else depth
    if path.exists():
        doc = json.loads(path.read_text())
        source = f"{path} (dsm region)"
    else:
        doc = copy.deepcopy(_computed_region_document(depth))
        source = f"dsm region at depth {depth}, computed for this figure (no {path})"
    maps = doc.get("maps", doc)
    out = {"domain": doc.get("domain"), "maps": {}, "source": source}
    for name, m in maps.items():
        if not isinstance(m, dict):
            continue
        names = list(m.get("variables") or ["ftilde", "alpha"])
        boxes = []
        # the prover's RegionMap.to_json(): <kind>_boxes = [[[lo, hi], [lo, hi]], ...] in
        # ``variables`` order, bounds as exact rational strings
        fi = names.index("ftilde") if "ftilde" in names else 0
        ai = names.index("alpha") if "alpha" in names else 1
        for kind in ("true", "false", "undecided", "undefined"):
            for bx in m.get(f"{kind}_boxes") or []:
                f_lo, f_hi = (float(sp.Rational(str(v))) for v in bx[fi])
                a_lo, a_hi = (float(sp.Rational(str(v))) for v in bx[ai])
                boxes.append((f_lo, f_hi, a_lo, a_hi, kind))
        # a list of box records, one status each
        boxes += [_box_of(b, names) for b in (m.get("boxes") or m.get("cells") or []) if isinstance(b, dict)]
        out["maps"][name] = {
            "boxes": boxes,
            "areas": {k: m[k] for k in ("true_area", "false_area", "undecided_area", "undefined_area") if k in m},
        }
    return out


@lru_cache(maxsize=None)
def _computed_region_document(depth):
    # the classification is deterministic in the depth: one bisection per depth and process
    # serves every figure that asks (the callers get a copy)
    from .remark2 import region_document

    return region_document(depth=depth)


# --------------------------------------------------------------------------- amplitudes vs tau


def _formulas():
    """Closed forms of the proofs: SSM amplitude, DSM limit amplitudes (sigma, x) in (K, tau, f~)."""
    from proofs.section4 import _sigma_D_lim, _sigma_S, _x_D_lim  # the proofs' own derivations

    from .context import PaperContext as Context

    ctx = Context.__new__(Context)  # derived quantities only; no paper needed
    return _sigma_S(ctx), _sigma_D_lim(ctx), _x_D_lim(ctx)[0]


def amplitudes_vs_tau(taus=None):
    """``sigma_hat`` and ``x_hat`` against ``tau``: closed forms, finite-g HB, exact orbits."""
    if taus is None:
        taus = np.logspace(-3, 0, 61)
    taus = np.asarray(taus, float)
    sS, sD, xD = _formulas()
    f0 = EXAMPLE["f"]
    sub = {S.K: EXAMPLE["K"]}
    fs = sp.lambdify(S.tau, sS.subs(sub), "numpy")
    fd = sp.lambdify(S.tau, sD.subs(sub).subs(S.ftilde, f0 * S.tau), "numpy")
    fx = sp.lambdify(S.tau, xD.subs(sub).subs(S.ftilde, f0 * S.tau), "numpy")
    out = {
        "tau": taus.tolist(),
        "ssm": np.broadcast_to(fs(taus), taus.shape).astype(float).tolist(),
        "dsm_limit_sigma": np.asarray(fd(taus), float).tolist(),
        "dsm_limit_x": np.asarray(fx(taus), float).tolist(),
        "formulas": {"ssm": sp.latex(sS), "dsm_limit_sigma": sp.latex(sD), "dsm_limit_x": sp.latex(xD)},
    }
    hb_sig, hb_x, src = [], [], None
    for t in taus:
        sols, src = hb_solutions("dynamic", sp.Rational(str(float(t))))
        p = _principal(sols)
        hb_sig.append(p["amplitude_sigma"] if p else float("nan"))
        hb_x.append(p["amplitude_x"] if p else float("nan"))
    out["dsm_hb_sigma"], out["dsm_hb_x"], out["hb_source"] = hb_sig, hb_x, src
    cyc = _numeric("limit_cycle")
    orbits = []
    if cyc is not None:
        for t in TAUS:
            row = {"tau": float(t)}
            for manifold in ("static", "dynamic"):
                try:
                    lc = cyc(*loop_arrays(manifold, t))
                    row[manifold] = {"sigma": lc.amplitude_sigma, "x": lc.amplitude_x}
                except Exception:  # noqa: BLE001
                    row[manifold] = None
            orbits.append(row)
    out["orbits"] = orbits
    out["source"] = ("closed forms of proofs/section4 (lambdified); finite g = 39.6: " + str(src)
                     + ("; exact orbits: limit_cycle" if orbits else ""))
    return out


def table_data(path=Path("results/table.json")):
    """Table I as computed by the numeric layer: a JSON file of ``dsm table --json`` if present,
    else ``compute_table()`` when the numeric layer has it, else ``None``."""
    path = Path(path)
    if path.exists():
        return json.loads(path.read_text())
    fn = _numeric("compute_table")
    if fn is None:
        return None
    res = fn()
    if hasattr(res, "to_json"):
        res = res.to_json()
    return json.loads(json.dumps(res, default=str))
