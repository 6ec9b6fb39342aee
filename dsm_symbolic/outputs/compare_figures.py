"""Figures that compare loops, drawn from the data of :mod:`.declared_figures`.

==================  =====================================================================
builder             content
==================  =====================================================================
nyquist_figure      per panel, each model's frequency response in its paper's HB
                    convention, the describing function's locus and each HB solution
sweep_figure        HB (closed form where there is one, numeric, orbit) of each model
                    against one parameter: one row per output's amplitude, and the frequency
orbit_figure        per panel, each model's periodic orbit over two periods, one row per
                    output, with the amplitude as a band
==================  =====================================================================

Each builder returns ``(figure, caption)`` and has a numbers twin (:data:`NUMBERS`) for
``figures.json``.  Style: :mod:`.figures` (Agg, one IEEE column, greys and line styles).
"""

from __future__ import annotations

from .figures import WIDTH, log_scale_if_wide, pyplot

#: one look per compared model, in declaration order
LOOKS = ({"color": "0.0", "ls": "-", "marker": "o"}, {"color": "0.35", "ls": (0, (4, 1.5)), "marker": "s"},
         {"color": "0.55", "ls": (0, (1, 1.2)), "marker": "^"}, {"color": "0.2", "ls": "-.", "marker": "D"})


def _look(k):
    return LOOKS[k % len(LOOKS)]


def nyquist_figure(data):
    from .loop_figures import _window

    plt = pyplot()
    panels = data["panels"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(WIDTH, 2.6 * len(panels)), squeeze=False)
    for ax, p in zip(axes[:, 0], panels):
        ax.axhline(0, color="0.6", lw=0.5)
        ax.axvline(0, color="0.6", lw=0.5)
        points = []
        for k, c in enumerate(p["curves"]):
            lk = _look(k)
            ax.plot(c["curve"]["re"], c["curve"]["im"], color=lk["color"], ls=lk["ls"], label=c["label"], zorder=3)
            for lo in c["loci"][:1] if k == 0 else ():
                inv = "-1/N" if c["convention"] == "feedback" else "1/N"
                ax.plot(lo["re"], lo["im"], color="0.75", lw=3.0, zorder=1, label=f"${inv}(a)$")
            for it in c["intersections"]:
                points.append(it)
                ax.plot([it["re"]], [it["im"]], marker=lk["marker"], ms=4.5, mfc="white", mec="black", mew=0.8,
                        ls="none", zorder=5,
                        label=rf"{c['label']}: $\omega={it['frequency']:.4g}$, $a={it['amplitude']:.3g}$")
        (x0, x1), (y0, y1) = _window(points, p["curves"][0]["curve"])
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_xlabel("real part")
        ax.set_ylabel("imaginary part")
        if p["label"]:
            ax.set_title(p["label"], loc="left")
        ax.grid(True)
        ax.legend(loc="upper left", fontsize=5.6, handlelength=2.4)
    fig.tight_layout()
    names = ", ".join(c["label"] for c in panels[0]["curves"])
    caption = (f"Nyquist plots of {names}" + (f", at {'; '.join(p['label'] for p in panels)}" if panels[0]["label"]
                                               else "") +
               ", each in its paper's HB convention, with the describing function's locus. Markers: the "
               "harmonic-balance solutions (frequency and amplitude in the legend; the residual of "
               "G_sw(jw) N(a) = 1 in figures.json).")
    return fig, caption


def nyquist_numbers(data):
    """``{"intersections": rows}``: one row per panel, model and HB solution (the curves are
    the data's)."""
    keys = ("frequency", "amplitude", "stable", "re", "im", "hb_residual")
    return {"intersections": [{"panel": p["label"], "label": c["label"], "model": c["model"], "values": c["values"],
                               **{k: it.get(k) for k in keys}}
                              for p in data["panels"] for c in p["curves"] for it in c["intersections"]]}


def _series(rows, key):
    return [r.get(key) for r in rows]


def sweep_figure(data):
    plt = pyplot()
    keys = [("amplitude" if o == "sigma" else "amplitude_x", rf"$\hat{{{chr(92) + 'sigma' if o == 'sigma' else 'x'}}}$")
            for o in data["outputs"]] + [("frequency", r"$\omega$ (rad/s)")]
    fig, axes = plt.subplots(len(keys), 1, figsize=(WIDTH, 1.6 * len(keys) + 0.6), sharex=True, squeeze=False)
    for ax, (key, ylabel) in zip(axes[:, 0], keys):
        for k, c in enumerate(data["curves"]):
            lk = _look(k)
            x = [r["value"] for r in c["rows"]]
            closed = key != "amplitude_x" and c.get("closed_form")
            src = f"closed_{key}" if closed else f"hb_{key}"
            ax.plot(x, _series(c["rows"], src), color=lk["color"], ls=lk["ls"],
                    label=f"{c['label']}, HB" + (" (closed form)" if closed else ""))
            orb = [r for r in c["rows"] if r.get(f"orbit_{key}") is not None]
            if orb:
                ax.plot([r["value"] for r in orb], [r[f"orbit_{key}"] for r in orb], marker=lk["marker"], ms=2.5,
                        ls="none", mfc="white", mec=lk["color"], mew=0.6, label=f"{c['label']}, orbit")
        if data["log"]:
            log_scale_if_wide(ax, [v for ln in ax.get_lines() for v in ln.get_xdata()], axis="x")
            log_scale_if_wide(ax, [y for ln in ax.get_lines() for y in ln.get_ydata()])
        ax.set_ylabel(ylabel)
        ax.grid(True)
    axes[0, 0].legend(loc="best", fontsize=5.2, handlelength=2.4)
    axes[-1, 0].set_xlabel(data.get("parameter_latex") or data["parameter"])
    fig.tight_layout()
    names = ", ".join(c["label"] for c in data["curves"])
    caption = (f"HB amplitude and frequency of {names} against {data['parameter']} from "
               f"{data['curves'][0]['range'][0]:.4g} to {data['curves'][0]['range'][1]:.4g} (lines: the closed "
               "form where the loop has one, else the numeric HB; markers: the periodic orbit in the time domain).")
    return fig, caption


def sweep_numbers(data):
    """``{"parameter", "closed_forms", "rows", "skipped"}``: one row per model and point."""
    return {"parameter": data["parameter"],
            "closed_forms": {c["label"]: c["closed_form"] for c in data["curves"]},
            "rows": [{"label": c["label"], "model": c["model"], **r} for c in data["curves"] for r in c["rows"]],
            "skipped": [{"label": c["label"], **r} for c in data["curves"] for r in c["skipped"]]}


def orbit_figure(data):
    plt = pyplot()
    rows = [(p, o) for p in data["panels"] for o in data["outputs"]]
    fig, axes = plt.subplots(len(rows), 1, figsize=(WIDTH, 1.5 * len(rows) + 0.6), squeeze=False)
    for ax, (p, out) in zip(axes[:, 0], rows):
        for k, r in enumerate(p["runs"]):
            if r.get("orbit") is None or out not in r:
                continue
            lk = _look(k)
            a = r["orbit"]["amplitude" if out == "sigma" else "amplitude_x"]
            ax.plot(r["t"], r[out], color=lk["color"], ls=lk["ls"], label=f"{r['label']} (±{a:.3g})")
        ax.set_ylabel(r"$\sigma$" if out == "sigma" else "$x$")
        ax.set_xlabel(r"$t$ (s)")
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))
        ax.grid(True)
        if p["label"]:
            ax.set_title(p["label"], loc="left")
        ax.legend(loc="upper right", fontsize=5.6, handlelength=2.4)
    fig.tight_layout()
    names = ", ".join(r["label"] for r in data["panels"][0]["runs"])
    missing = [f"{r['label']} ({r['why']})" for p in data["panels"] for r in p["runs"] if r.get("orbit") is None]
    caption = (f"Periodic orbits of {names} over two periods, each from its switch (exact matrix exponentials for "
               "a relay); the legend gives each amplitude." + (f" No orbit: {'; '.join(missing)}." if missing else ""))
    return fig, caption


def orbit_numbers(data):
    """``{"orbits": rows}``: one row per panel and model (the orbit, its checks, or why none)."""
    rows = []
    for p in data["panels"]:
        for r in p["runs"]:
            rows.append({"panel": p["label"], "label": r["label"], "model": r["model"], **(r.get("orbit") or {}),
                         **(r.get("check") or {}), "why": r.get("why")})
    return {"orbits": rows}


FIGURE = {"nyquist": nyquist_figure, "sweep": sweep_figure, "orbit": orbit_figure}
NUMBERS = {"nyquist": nyquist_numbers, "sweep": sweep_numbers, "orbit": orbit_numbers}
