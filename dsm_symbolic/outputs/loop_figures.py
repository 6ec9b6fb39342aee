"""Generic figures of one loop, drawn from the data of :mod:`.paper_figures`.

==================  =====================================================================
builder             content
==================  =====================================================================
nyquist_figure      the frequency response in the paper's HB convention, the locus of
                    ``-1/N(a)`` (or ``1/N(a)``), each HB solution marked where they meet
sweep_figure        HB frequency and amplitude (and the orbit's) against one parameter
orbit_figure        the periodic orbit's ``sigma(t)`` and its phase portrait
==================  =====================================================================

Each builder returns ``(figure, caption)`` and has a ``*_numbers`` twin: the numbers it plots,
for ``figures.json``.  Style: :mod:`.figures` (Agg, one IEEE column, greys and line styles).
"""

from __future__ import annotations

from .figures import WIDTH, log_scale_if_wide, pyplot


def _window(points, curve):
    """Axis limits around the HB intersections, else around the bulk of the curve (a loop
    with an integrator runs off to infinity at low frequencies)."""
    import numpy as np

    if points:
        r = max(max(abs(p["re"]), abs(p["im"])) for p in points) or 1.0
        cx = sum(p["re"] for p in points) / len(points)
        return (cx - 3 * r, cx + 3 * r), (-3 * r, 3 * r)
    out = []
    for key in ("re", "im"):
        v = np.asarray(curve[key] or [0.0], float)
        lo, hi = np.percentile(v, 10), np.percentile(v, 90)
        pad = 0.2 * (hi - lo) or max(abs(lo), abs(hi), 1.0) * 0.2
        out.append((float(lo - pad), float(hi + pad)))
    return out[0], out[1]


def nyquist_figure(data):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(WIDTH, 2.8))
    feedback = data["convention"] == "feedback"
    head = data.get("head") or ("P" if feedback else "G_{sw}")  # the paper's name, if it gives one
    ax.axhline(0, color="0.6", lw=0.5)
    ax.axvline(0, color="0.6", lw=0.5)
    c = data["curve"]
    ax.plot(c["re"], c["im"], color="0.0", label=rf"${head}(j\omega)$", zorder=3)
    inv = r"-1/N" if feedback else r"1/N"
    for k, lo in enumerate(data["loci"]):
        lab = rf"${inv}(a{', ' + chr(92) + 'omega' if data['frequency_dependent'] else ''})$"
        if data["frequency_dependent"]:
            lab += rf", $\omega={lo['frequency']:.4g}$"
        ax.plot(lo["re"], lo["im"], color="0.55", ls=(0, (4, 1.5)), lw=1.4, zorder=2,
                label=lab if k == 0 or data["frequency_dependent"] else None)
    for p in data["intersections"]:
        ax.plot([p["re"]], [p["im"]], marker="o", ms=4.5, mfc="white" if p.get("stable") else "0.3",
                mec="black", mew=0.8, ls="none", zorder=5,
                label=rf"HB: $\omega={p['frequency']:.4g}$, $a={p['amplitude']:.3g}$"
                      + ("" if p.get("stable") else " (unstable)"))
    (x0, x1), (y0, y1) = _window(data["intersections"], c)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel("real part")
    ax.set_ylabel("imaginary part")
    ax.set_title(f"model {data['model']} ({data['kind']})", loc="left")
    ax.grid(True)
    ax.legend(loc="upper left", fontsize=5.6, handlelength=2.4)
    fig.tight_layout()
    form = ("P(jw) = -G_sw(jw) against -1/N(a), the paper's feedback form" if feedback else
            "G_sw(jw) against 1/N(a), the paper's switch form")
    caption = (f"Nyquist plot of model {data['model']} at {data['values']}: {form}. "
               "Markers: the harmonic-balance solutions, where the curve meets the locus "
               "(each with the residual of G_sw(jw) N(a) = 1 in figures.json).")
    return fig, caption


def nyquist_numbers(data):
    return {"convention": data["convention"], "intersections": data["intersections"],
            "curve": data["curve"], "loci": data["loci"]}


def sweep_figure(data):
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(WIDTH, 3.6), sharex=True)
    x = [r["value"] for r in data["rows"]]
    for ax, key, ylabel in ((axes[0], "frequency", r"$\omega$ (rad/s)"), (axes[1], "amplitude", r"$a$")):
        if data.get("closed_form"):
            ax.plot(x, [r.get(f"closed_{key}") for r in data["rows"]], color="0.55", lw=2.2,
                    label="HB, closed form")
        ax.plot(x, [r[f"hb_{key}"] for r in data["rows"]], color="0.0", marker=".", ms=3, label="HB")
        if any(r.get(f"orbit_{key}") is not None for r in data["rows"]):
            ax.plot(x, [r.get(f"orbit_{key}") for r in data["rows"]], color="0.35", ls=(0, (4, 1.5)),
                    marker="s", ms=2.5, mfc="white", label="periodic orbit")
        if data["log"]:
            log_scale_if_wide(ax, x, axis="x")
            log_scale_if_wide(ax, [r.get(f"{src}_{key}") for r in data["rows"] for src in ("hb", "closed", "orbit")])
        ax.set_ylabel(ylabel)
        ax.grid(True)
    axes[0].legend(loc="best", fontsize=5.8)
    axes[1].set_xlabel(f"${data['parameter_latex']}$" if data.get("parameter_latex") else data["parameter"])
    axes[0].set_title(f"model {data['model']}", loc="left")
    fig.tight_layout()
    skipped = f" {len(data['skipped'])} values outside the declarations are left out." if data["skipped"] else ""
    caption = (f"HB frequency and amplitude of model {data['model']} against {data['parameter']} "
               f"from {data['range'][0]:.4g} to {data['range'][1]:.4g}, the other parameters at their "
               f"example values; dashed: the periodic orbit in the time domain.{skipped}")
    return fig, caption


def sweep_numbers(data):
    return {k: data[k] for k in ("parameter", "range", "rows", "skipped", "closed_form")}


def orbit_figure(data):
    plt = pyplot()
    if data.get("orbit") is None:
        raise ValueError(f"orbit_figure: model {data['model']} has no orbit ({data.get('why')})")
    o = data["orbit"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(WIDTH, 4.0), gridspec_kw={"height_ratios": [1, 1.3]})
    a1.plot(data["t"], data["sigma"], color="0.0")
    a1.axhspan(-o["amplitude"], o["amplitude"], facecolor="0.9", zorder=0)
    a1.set_xlabel(r"$t$ (s)")
    a1.set_ylabel(r"$\sigma$")
    a1.grid(True)
    a1.set_title(f"model {data['model']}: period {o['period']:.4g} s, amplitude {o['amplitude']:.3g}", loc="left",
                 pad=11)
    a2.plot(data["sigma"], data["dsigma"], color="0.0")
    from matplotlib.ticker import MaxNLocator

    for ax in (a1, a2):
        ax.ticklabel_format(axis="both", style="sci", scilimits=(-3, 4))
    a2.xaxis.set_major_locator(MaxNLocator(5))
    a2.set_xlabel(r"$\sigma$")
    a2.set_ylabel(r"$\dot\sigma$")
    a2.grid(True)
    fig.tight_layout()
    check = data.get("check") or {}
    extra = ""
    if check.get("simulated_frequency"):
        extra = (f" Simulated event-driven from the orbit's start over {check['simulated_periods']} periods: "
                 f"frequency {check['simulated_frequency']:.8g}, amplitude {check['simulated_amplitude']:.6g}.")
    caption = (f"Periodic orbit of model {data['model']} at {data['values']} ({o['method']}; "
               f"{'stable' if o['stable'] else 'unstable'}): sigma over two periods (band: +- the "
               f"amplitude) and the phase portrait (sigma, dsigma/dt).{extra}")
    return fig, caption


def orbit_numbers(data):
    return {k: data.get(k) for k in ("orbit", "check", "t", "sigma", "dsigma")}
