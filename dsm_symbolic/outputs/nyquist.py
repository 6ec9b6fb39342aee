"""``dsm analyze --figure OUT.png``: the Nyquist plot with the ``-1/N`` locus, and the orbit.

Left: the linear part in the negative-feedback form ``P(i w) = -M G_eff(i w)`` (with the delay
``e^{-i w theta}`` if any) and the locus ``-1/N1(a, w)`` over the amplitude; for a
frequency-dependent ``N1`` (super-twisting) one curve per frequency, at the harmonic-balance
frequency and at half and twice it.  Each HB solution is marked where the two meet.  Right:
``sigma(t)`` over the half period of the time-domain orbit, extended by the symmetry
``sigma(t + T) = -sigma(t)``.  matplotlib's Agg backend (no display).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..loops import symbols as S


def write_figure(model, result, path):
    """Write the figure of :func:`.analysis.analyze`'s ``result`` for ``model`` to ``path``."""
    from .figures import quiet_agg

    quiet_agg()
    import matplotlib.pyplot as plt

    from ..analysis.hb.core import _A, _W

    nl = model.nonlinearity
    G = _geff(model)
    M = float(nl.amplitude)
    f = sp.lambdify(S.s, G, "numpy")
    hb = result["hb"]
    w_c = hb[0]["frequency"] if hb else 1.0
    ws = np.geomspace(w_c / 30, w_c * 30, 2000)
    theta = float(model.delay) if model.delay is not None else 0.0
    P = -M * f(1j * ws) * np.exp(-1j * ws * theta)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7.0, 3.0))
    ax1.plot(P.real, P.imag, "k-", lw=1, label="P(iw)")
    # the locus is drawn over amplitudes above the threshold, where the formula holds
    N = sp.lambdify((_A, _W), nl.formula(_A, _W), "numpy")
    a_c = hb[0]["amplitude"] if hb else 1.0
    from ..analysis.describing.domain import threshold

    lo = 1.0001 * float(threshold(nl)) or a_c / 30
    amps = np.geomspace(max(lo, a_c / 30), max(a_c * 30, 2 * lo), 800)
    freqs = [w_c / 2, w_c, 2 * w_c] if nl.family.depends_on_frequency else [w_c]
    for k, w in enumerate(freqs):
        with np.errstate(invalid="ignore", divide="ignore"):  # a Piecewise's unused branches
            loc = -1 / np.asarray(N(amps, w) * np.ones_like(amps), dtype=complex)
        lab = "-1/N(a)" if len(freqs) == 1 else f"-1/N(a, {w:.3g})"
        ax1.plot(loc.real, loc.imag, ["b--", "r-", "g:"][k % 3] if len(freqs) > 1 else "r-",
                 lw=1, label=lab)
    for h in hb:
        z = -1 / complex(N(h["amplitude"], h["frequency"]))
        ax1.plot([z.real], [z.imag], "ko", ms=4)
    span = max(abs(-1 / complex(N(a_c, w_c))), 1e-300) * 4
    ax1.set_xlim(-span, span)
    ax1.set_ylim(-span, span)
    ax1.axhline(0, color="0.7", lw=0.5)
    ax1.axvline(0, color="0.7", lw=0.5)
    ax1.set_xlabel("Re")
    ax1.set_ylabel("Im")
    ax1.legend(fontsize=6)
    ax1.set_title("Nyquist and -1/N", fontsize=8)
    cycles = result.get("cycle", [])
    for c in [c for c in cycles if c.get("stable")] or cycles:  # the observed orbit(s)
        wf = c.get("waveform")
        if not wf:
            continue
        t = np.array(wf["t"])
        s = np.array(wf["sigma"])
        T = c["half_period"]
        ax2.plot(np.concatenate([t, t + T]), np.concatenate([s, -s]), "k-", lw=1)
        ax2.set_title(f"orbit: w = {c['frequency']:.4g} rad/s, max|sigma| = {c['amplitude']:.3g}",
                      fontsize=8)
    ax2.set_xlabel("t (s)")
    ax2.set_ylabel("sigma")
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def _geff(model):
    """``G_eff(s)`` at the values (as :func:`.analysis.analyze` forms it)."""
    from ..loops.models import resolvent_tf

    if model.form == "smc":
        G = model.composed().transfer_function
    else:
        A, B, C, _ = model.linear_part()
        G = resolvent_tf(A, B, C)
    return sp.cancel(G.xreplace(model.values))
