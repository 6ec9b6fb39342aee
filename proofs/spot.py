"""Spot checks for ``make proofs``: the symbolic layer and the numeric layer agree.

At the paper's example parameters (``tau in {0.01, 0.1}``, ``K = 1``; DSM ``f = -40``,
``g = 39.6``, ``h = -1``, ``l = 1``), each check evaluates one quantity twice:

* symbolically, from the SymPy transfer functions ``paper_*_loop().transfer_function`` /
  ``transfer_function_x`` with the parameters as exact rationals: ``Im G(i w)`` is formed with
  ``sympy.expand_complex`` for a real ``w``, its numerator's positive real roots are isolated
  by SymPy (``Poly.real_roots``) and evaluated to 30 digits, and ``4 Re G / pi``,
  ``4 |G_x| / pi`` are evaluated there; the paper's closed forms (SSM) and limit formulas (DSM)
  are evaluated as SymPy expressions;
* numerically, by :func:`harmonic_balance` on ``Loop.numeric`` arrays.

The exact orbit (:func:`limit_cycle`) is also checked against the event-driven simulation
(:func:`simulate` from the paper's initial state until steady to ``1e-9``).

Tolerances: harmonic balance ``1e-10`` relative (both sides are exact up to float rounding of
``tau`` and ``g``, ~1e-16, and of the root refinement); orbit vs simulation ``1e-6`` relative
(the simulation's steady-state tolerance is ``1e-9``; its slow mode decays as ``e^{(f+g) t}``).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import sympy as sp

from dsm_symbolic.analysis.hb.numeric import harmonic_balance, principal_solution
from dsm_symbolic.analysis.orbits.orbit import limit_cycle
from dsm_symbolic.analysis.orbits.simulation import simulate

from .formulas import dsm_limit
from .numeric import EXAMPLE, paper_initial_state, paper_loop, symbolic_loop

HB_RTOL = 1e-10
ORBIT_SIM_RTOL = 1e-6


class SpotCheck(NamedTuple):
    """One check; a tuple ``(id, description, value_symbolic, value_numeric, rel_error,
    tolerance, passed)``.  For the orbit-vs-simulation checks ``value_symbolic`` holds the
    exact orbit's value and ``value_numeric`` the simulation's."""

    id: str
    description: str
    value_symbolic: float
    value_numeric: float
    rel_error: float
    tolerance: float
    passed: bool

    def to_json(self):
        return dict(self._asdict())


def _check(cid, desc, sym, num, tol):
    sym, num = float(sym), float(num)
    rel = abs(num - sym) / abs(sym) if sym != 0 else abs(num)
    return SpotCheck(cid, desc, sym, num, rel, tol, bool(rel <= tol))


def _rational(v):
    return sp.Rational(str(v))


def _symbolic_hb(manifold, params):
    """(w, 4 Re G/pi, 4 |G_x|/pi) from the SymPy transfer functions, 30 digits.

    Picks the lowest positive crossing with ``Re G > 0`` and ``d Im G/dw < 0`` (the same rule
    as :func:`principal_solution`, decided here on the SymPy expressions).
    """
    from dsm_symbolic.loops import symbols as S

    loop = symbolic_loop(manifold)
    subs = {p: _rational(params[p.name]) for p in loop.parameters()}
    w = sp.Symbol("w", positive=True)
    G = sp.cancel(loop.transfer_function.subs(subs))
    Gx = sp.cancel(loop.transfer_function_x.subs(subs))
    Giw = sp.expand_complex(G.subs(S.s, sp.I * w))
    num_im = sp.numer(sp.together(sp.im(Giw)))
    roots = [r for r in sp.Poly(num_im, w).real_roots() if r.is_positive]
    for r in sorted(roots, key=lambda r: r.evalf(40)):
        wr = sp.Float(r.evalf(40), 40)
        Gv = sp.N(G.subs(S.s, sp.I * wr), 35)
        dIm = sp.N(sp.diff(sp.im(Giw), w).subs(w, wr), 35)
        if sp.re(Gv) > 0 and dIm < 0:
            Gxv = sp.N(Gx.subs(S.s, sp.I * wr), 35)
            return wr, 4 * sp.re(Gv) / sp.pi, 4 * sp.Abs(Gxv) / sp.pi
    raise ValueError(f"no symbolic harmonic-balance solution for {manifold} at {params}")


def spot_checks(orbit_vs_sim=True):
    """List of :class:`SpotCheck` (id, description, value_symbolic, value_numeric, rel_error,
    tolerance, passed) at the paper's example parameters (module docstring)."""
    out = []
    scenarios = [("ssm", "static", 0.01), ("ssm", "static", 0.1),
                 ("dsm", "dynamic", 0.01), ("dsm", "dynamic", 0.1)]
    for tag, manifold, tau in scenarios:
        sid = f"{tag}-{tau:g}"
        params = dict(EXAMPLE, tau=tau)
        A, B, C, Cx = paper_loop(manifold, **params)
        hbp = principal_solution(harmonic_balance(A, B, C, Cx))
        w_s, a_s, x_s = _symbolic_hb(manifold, params)
        where = f"{manifold} loop, tau={tau:g}" + ("" if manifold == "static" else f", g={params['g']:g}")
        out.append(_check(f"spot:{sid}:hb-frequency", f"HB frequency, root of Im G(iw) ({where})",
                          w_s, hbp.frequency, HB_RTOL))
        out.append(_check(f"spot:{sid}:hb-amplitude-sigma", f"HB amplitude 4 Re G(iw)/pi ({where})",
                          a_s, hbp.amplitude_sigma, HB_RTOL))
        out.append(_check(f"spot:{sid}:hb-amplitude-x", f"HB amplitude 4 |G_x(iw)|/pi ({where})",
                          x_s, hbp.amplitude_x, HB_RTOL))
        tau_q, K_q = _rational(tau), _rational(params["K"])
        if manifold == "static":
            # eq:SMC_periodic_frequency, eq:SMC_Amp_sigma (= eq:SMC_magnitude_x)
            out.append(_check(f"spot:{sid}:closed-form-frequency", "w_p,S = 1/tau vs numeric HB",
                              sp.N(1 / tau_q, 30), hbp.frequency, HB_RTOL))
            out.append(_check(f"spot:{sid}:closed-form-amplitude", "sigma_S = x_S = 2 K tau/pi vs numeric HB",
                              sp.N(2 * K_q * tau_q / sp.pi, 30), hbp.amplitude_sigma, HB_RTOL))
        else:
            # the limit formulas against the numeric HB of the loop at g = -f exactly
            f_q = _rational(params["f"])
            ft = f_q * tau_q
            lim_params = dict(params, g=-params["f"])
            Al, Bl, Cl, Cxl = paper_loop(manifold, **lim_params)
            hbl = principal_solution(harmonic_balance(Al, Bl, Cl, Cxl))
            w_lim = sp.sqrt(1 - 2 * ft) / tau_q
            s_lim = 4 * K_q * tau_q / (sp.pi * (2 * ft**2 - 5 * ft + 2))
            x_lim = sp.Abs(4 * K_q * tau_q * (ft - 1) / (sp.pi * sp.sqrt(1 - 2 * ft) * (2 * ft**2 - 5 * ft + 2)))
            num_lim = dsm_limit(tau, params["K"], params["f"])
            out.append(_check(f"spot:{sid}:limit-frequency", "w_lim = sqrt(1-2 f tau)/tau vs numeric HB at g = -f",
                              sp.N(w_lim, 30), hbl.frequency, HB_RTOL))
            out.append(_check(f"spot:{sid}:limit-amplitude-sigma",
                              "sigma_lim = 4 K tau/(pi (2ft^2-5ft+2)) vs numeric HB at g = -f",
                              sp.N(s_lim, 30), hbl.amplitude_sigma, HB_RTOL))
            out.append(_check(f"spot:{sid}:limit-amplitude-x",
                              "x_lim (eq:DSM_magnitude_x) vs numeric HB at g = -f",
                              sp.N(x_lim, 30), hbl.amplitude_x, HB_RTOL))
            out.append(_check(f"spot:{sid}:limit-formula-float", "dsm_limit() (floats) vs the SymPy formula",
                              sp.N(x_lim, 30), num_lim["amplitude_x"], HB_RTOL))
        if orbit_vs_sim:
            lc = limit_cycle(A, B, C, Cx)
            sim = simulate(A, B, C, Cx, w0=paper_initial_state(manifold, 0.1), t_end=200.0,
                           stop_when_steady=True, steady_rtol=1e-9, fundamentals=False)
            for key, desc in (("frequency", "frequency"), ("amplitude_sigma", "peak |sigma|"),
                              ("amplitude_x", "peak |x|")):
                v_sim = getattr(sim, key)
                out.append(_check(f"spot:{sid}:orbit-vs-sim-{key.replace('_', '-')}",
                                  f"exact orbit vs event-driven simulation, {desc} ({where})",
                                  getattr(lc, key), v_sim if v_sim is not None else math.inf,
                                  ORBIT_SIM_RTOL))
    return out
