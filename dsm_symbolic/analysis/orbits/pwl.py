"""Exact symmetric orbits of the relay with hysteresis and of the saturation loop.

Both loops are linear between the crossings of ``sigma = +-b`` (``+-d``), so each piece of the
orbit is an exact flow (matrix exponentials, :mod:`dsm_symbolic.analysis.orbits._linear`); the
derivations sit in the docstrings.  The ideal relay's orbit is
:func:`dsm_symbolic.analysis.orbits.orbit.limit_cycle`; the other piecewise-constant loops (dead zone,
twisting, relay with delay) are :mod:`dsm_symbolic.analysis.orbits.switching`.
"""

from __future__ import annotations

import math

def hysteresis_cycle(A, B, C, C_x=None, *, hysteresis, relay_amplitude=1.0, hb_frequencies=()):
    """The exact symmetric orbit of ``w' = A w + B M h_b(sigma)`` (relay with hysteresis ``b``).

    Derivation (Tsypkin's switching condition with thresholds ``+-b``).  Put the switch to
    ``u = +1`` at ``t = 0``, where ``sigma`` rises through ``+b``; the next switch is where
    ``sigma`` first falls through ``-b``, at the half period ``T``, and the symmetric orbit has
    ``w(T) = -w(0)``.  With ``E = e^{A T}``, ``Gamma = int_0^T e^{A s} B ds`` (one augmented
    matrix exponential, :class:`~dsm_symbolic.analysis.orbits._linear.RelayLoop`):

        E w0 + Gamma = -w0   =>   w0 = -(I + E)^{-1} Gamma,   and   C w0 = b

    is the scalar condition ``phi(T) = C w0(T) - b = 0``.  A root is an orbit if ``sigma > -b``
    on ``(0, T)`` and the crossing at ``T`` is transversal (``sigma'(T-) < 0``).  Stability: the
    saltation matrix at the switch, ``S = I + (f+ - f-) C / (C f-)`` with ``f-+ = A w(T) +- B``
    (the surface ``C w = -b`` has the normal ``C``), and the half-period map with the symmetry
    ``w -> -w`` has the Jacobian ``J = -S E``; the flow direction gives the trivial multiplier 1,
    the orbit is stable iff the others lie inside the unit circle.  With ``b = 0`` this is the
    ideal relay's orbit (:func:`dsm_symbolic.analysis.orbits.orbit.limit_cycle`).

    Returns a dict with ``frequency``, ``period``, ``half_period``, ``amplitude`` (max
    ``|sigma|``), ``amplitude_x`` (max ``|x|``), ``stable`` and ``multipliers_abs``.
    """
    import numpy as np

    from ...errors import NumericError
    from ._linear import RelayLoop, as_loop
    from .brent import brentq  # scipy.optimize's, without importing it (0.6 s)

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

    from .brent import brentq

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

    from ...errors import NumericError
    from ._linear import as_loop
    from .orbit import limit_cycle

    base = as_loop(A, B, C, C_x)
    Mf, d = float(relay_amplitude), float(limit)
    loop = _SaturationLoop(base, Mf, d)
    sat, lin = loop.sat, loop.lin

    try:
        rc = limit_cycle(A, B, C, C_x, relay_amplitude=Mf)
    except NumericError as exc:
        raise NumericError(f"no periodic orbit of the saturation loop (no relay orbit to start "
                           f"from: {str(exc).splitlines()[0]})") from None
    w, t1, t2 = loop.iterate_from(rc)
    w0, t1, t2 = loop.polish(w, t1, t2)
    E_L = lin.exp_parts(t1)[0]
    E, _ = sat.exp_parts(t2)
    ev = np.linalg.eigvals(-E @ E_L)
    j = int(np.argmin(np.abs(ev - 1.0)))
    if abs(ev[j] - 1.0) > 1e-6:
        raise NumericError(f"saturation orbit: trivial multiplier {ev[j]:.6g} != 1")
    rest = np.delete(ev, j)
    T = t1 + t2
    return {"frequency": math.pi / T, "period": 2 * T, "half_period": T,
            "time_in_linear_zone": t1, "amplitude": loop.peak(sat.C, w0, t1, t2),
            "amplitude_x": loop.peak(sat.C_x, w0, t1, t2),
            "stable": bool(np.all(np.abs(rest) < 1.0)),
            "multipliers_abs": sorted((float(abs(m)) for m in rest), reverse=True),
            "method": "shooting: w(T) = -w0, C w0 = -d, C e^{A_L t1} w0 = d (piecewise linear, exact flows)"}


class _SaturationLoop:
    """The saturation loop's two linear zones, their exact flows and the half-period map."""

    def __init__(self, base, Mf, d):
        import numpy as np

        from ._linear import RelayLoop

        self.d = d
        self.n = base.n
        self.sat = RelayLoop(base.A, base.B * Mf, base.C, base.C_x)
        self.lin = RelayLoop(base.A + np.outer(base.B * Mf / d, base.C), base.B * Mf, base.C, base.C_x)
        # the grid of a crossing search: the states at k h (k < 4 steps) of the zone's flow, by
        # repeated doubling of one exponential (RelayLoop.grid_states; lin has the input 0)
        self.grid_of = {self.lin_flow: lambda w, h, count: self.lin.grid_states(w, 0.0, h, count),
                        self.sat_flow: lambda w, h, count: self.sat.grid_states(w, 1.0, h, count)}

    def lin_flow(self, w, t):
        return self.lin.exp_parts(t)[0] @ w

    def sat_flow(self, w, t):
        return self.sat.flow(w, 1.0, t)

    def crossing(self, flow, w, level, rising, horizon, inside):
        """First t > 0 where C flow(w, t) crosses ``level`` (rising or falling), and the state;
        ``None`` if sigma leaves through the other side first (``inside``: the zone |sigma| < d).

        ``sigma`` is sampled at ``t = k h`` (one exponential for all samples), the first sample
        interval where it crosses is refined by ``brentq`` on the exact flow."""
        import numpy as np
        from scipy.optimize import brentq

        d, sat = self.d, self.sat
        steps = 400
        h = horizon / steps
        v = self.grid_of[flow](w, h, 4 * steps) @ sat.C
        v[0] = float(sat.C @ w)
        prev, cur = v[:-1], v[1:]
        if rising:
            cross = (prev < level) & (level <= cur)
        else:
            cross = (prev > level) & (level >= cur)
        # a start on the level itself is no crossing (the first interval is skipped)
        if abs(v[0] - level) <= 1e-12 * d:
            cross[0] = False
        leave = (cur <= -d) & (prev > -d) if inside else np.zeros_like(cross)
        hits = np.nonzero(cross | leave)[0]
        if not hits.size:
            return None
        k = int(hits[0]) + 1
        if leave[k - 1]:
            return None
        prev_t, t = (k - 1) * h, k * h
        tc = brentq(lambda x: float(sat.C @ flow(w, x)) - level, prev_t, t, xtol=1e-15 * t)
        return tc, flow(w, tc)

    def half_map(self, w0, horizon):
        d = self.d
        c1 = self.crossing(self.lin_flow, w0, d, True, horizon, True)
        if c1 is None:
            return None
        t1, w1 = c1
        c2 = self.crossing(self.sat_flow, w1, d, False, horizon, False)
        if c2 is None:
            return None
        t2, w2 = c2
        return t1, t2, w1, w2

    def iterate_from(self, rc):
        """The half-period map iterated from the relay orbit ``rc``: the state and the times."""
        import numpy as np

        from ...errors import NumericError

        d, sat = self.d, self.sat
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
            res = self.half_map(w, horizon)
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
        return w, t1, t2

    def polish(self, w, t1, t2):
        """Newton (fsolve) on the shooting system from ``(w, t1, t2)``, checked on the exact map."""
        import numpy as np
        from scipy.optimize import fsolve

        from ...errors import NumericError

        n, d, sat = self.n, self.d, self.sat

        def shoot(x):
            w0, a, b = x[:n], abs(x[n]), abs(x[n + 1])
            w1 = self.lin_flow(w0, a)
            w2 = self.sat_flow(w1, b)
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
        check = self.half_map(w0, t1 + t2)
        if check is None or abs(check[0] - t1) > 1e-8 * (t1 + t2) or abs(check[1] - t2) > 1e-8 * (t1 + t2):
            raise NumericError("no periodic orbit of the saturation loop: the Newton solution crosses "
                               "sigma = +-d at other times (not a unimodal orbit)")
        return w0, t1, t2

    def peak(self, row, w0, t1, t2):
        """max |row . w| over the half period: grid maximum, refined where the exact derivative
        row . w' (w' = A_L w in the zone, A w + M B above it) changes sign."""
        import numpy as np
        from scipy.optimize import brentq

        lin, sat, lin_flow, sat_flow = self.lin, self.sat, self.lin_flow, self.sat_flow
        T = t1 + t2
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

