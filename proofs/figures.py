"""The first paper's figures: which ones, their data (:mod:`.figdata`) and the paper's words.

=========================  =================================================================
id                         content
=========================  =================================================================
fig:harmonic_balance       Nyquist curves of G_S and G_D,sigma for tau = 0.01 s and 0.1 s,
                           the HB locus 1/N(a) = pi a/4 and the intersections (omega, amplitude)
fig:Simulation_tau_001     sigma(t), x(t) of SSM and DSM (event-driven), tau = 0.01 s, with
                           the exact orbit's amplitude as a band
fig:Simulation_tau_010     the same for tau = 0.1 s
fig:remark2_region_map     Remark 2: boxes proved true / proved false / undecided
fig:amplitude_vs_tau       sigma_hat and x_hat against tau (closed forms, finite-g HB, orbits)
=========================  =================================================================

The builders are the library's (:mod:`dsm_symbolic.outputs.figures`).
"""

from __future__ import annotations

FIGURES = ("fig:harmonic_balance", "fig:Simulation_tau_001", "fig:Simulation_tau_010",
           "fig:remark2_region_map", "fig:amplitude_vs_tau")

TITLES = {
    "fig:harmonic_balance": "Harmonic balance: Nyquist curves and the HB locus",
    "fig:Simulation_tau_001": "Simulation, tau = 0.01 s",
    "fig:Simulation_tau_010": "Simulation, tau = 0.1 s",
    "fig:remark2_region_map": "Remark 2 region map",
    "fig:amplitude_vs_tau": "Amplitudes against tau",
}

#: the example of Section V, as the captions print it
PARAMS = "K = 1, f = -40, g = 39.6, h = -1, l = 1"


def _words(data, **words):
    """The data dict with the paper's words added (the data functions return plain numbers)."""
    if isinstance(data, dict):
        return {**words, **data}
    return data


def nyquist(**kw):
    from . import figdata

    return _words(figdata.nyquist(**kw), what="G_S and G_D,sigma", params=PARAMS,
                  names={"static": r"$G_{\mathrm{S}}(\mathrm{i}\omega)$",
                         "dynamic": r"$G_{\mathrm{D},\sigma}(\mathrm{i}\omega)$"},
                  note="For both tau the DSM's intersection lies closer to the origin.")


def simulation(k, **kw):
    from . import figdata

    return _words(figdata.simulation(figdata.TAUS[k], **kw), params=PARAMS)


def region_map(*args):
    from . import figdata

    data = figdata.region_map(*args)
    if data is None:
        return None
    # the example of Section V: g = 39.6 = -alpha f with f = -40 (alpha = 0.99), f~ = f tau
    markers = [(-40 * tau, 0.99, rf"example, $\tau={tau:g}\,$s") for tau in (0.01, 0.1)]
    return _words(data, markers=markers, xlabel=r"$\tilde f = f\tau$ (–)", ylabel=r"$\alpha$ (–)",
                  what="Remark 2 without the limit: g~ = -alpha f~, h = -1, l = 1, the (f~, alpha) plane",
                  note="markers: the example of Section V (f = -40, g = 39.6, alpha = 0.99) at tau = 0.01 s "
                       "and 0.1 s",
                  names={"hurwitz": "loop Hurwitz",
                         "sigma_lower": r"$\hat\sigma_{\mathrm{D}}<\hat\sigma_{\mathrm{S}}$",
                         "x_lower": r"$\hat x_{\mathrm{D}}<\hat x_{\mathrm{S}}$"})


def amplitudes_vs_tau(*args):
    from . import figdata

    return _words(figdata.amplitudes_vs_tau(*args), title=r"$K=1$, $f=-40$, $h=-1$, $l=1$",
                  names={"ssm": r"SSM $2K\tau/\pi$", "dsm_limit": r"DSM, limit $g\to-f$",
                         "dsm_hb": r"DSM HB, $g=39.6$"},
                  what="the SSM's 2 K tau/pi, the DSM's limit formulas (22) and (27) at f = -40, the "
                       "finite-g HB (g = 39.6) and the exact orbits at tau = 0.01 s and 0.1 s")


def figures():
    """``{id: (data(), figure(data), numbers(data), title)}`` in the paper's order."""
    from dsm_symbolic.outputs import figures as F

    return {
        "fig:harmonic_balance": (nyquist, F.harmonic_balance_figure, F.harmonic_balance_numbers,
                                 TITLES["fig:harmonic_balance"]),
        "fig:Simulation_tau_001": (lambda: simulation(0), F.simulation_figure, F.simulation_numbers,
                                   TITLES["fig:Simulation_tau_001"]),
        "fig:Simulation_tau_010": (lambda: simulation(1), F.simulation_figure, F.simulation_numbers,
                                   TITLES["fig:Simulation_tau_010"]),
        "fig:remark2_region_map": (region_map, F.region_map_figure, F.region_map_numbers,
                                   TITLES["fig:remark2_region_map"]),
        "fig:amplitude_vs_tau": (amplitudes_vs_tau, F.amplitude_figure, F.amplitude_numbers,
                                 TITLES["fig:amplitude_vs_tau"]),
    }
