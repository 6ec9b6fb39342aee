"""``dsm figures``: a paper's figures, re-made from the derivations and the numeric layer.

The builders here are generic; which figures a paper has, their data and the words of their
captions are the paper's (its claims file's ``[[figures]]``, or a client's ``figures()``), given
to :func:`write_all` by the caller:

==========================  ================================================================
builder                     content
==========================  ================================================================
harmonic_balance_figure     Nyquist curves of a static- and a dynamic-manifold loop per time
                            constant, the HB locus 1/N(a) = pi a/4 and the intersections
simulation_figure           sigma(t), x(t) of both loops (event-driven) with the exact orbit's
                            amplitude as a band
region_map_figure           a region map of two parameters: boxes proved true / false / undecided
amplitude_figure            sigma_hat and x_hat against tau (closed forms, HB, orbits)
==========================  ================================================================

Each data dict may carry the paper's words: ``names`` (curve or predicate -> label),
``params`` (the example's parameters as text), ``markers``, ``xlabel``, ``ylabel``, ``what``.

All figures: matplotlib's Agg backend (no display), one IEEE column wide (3.5 in), black and
greys only with distinct line styles, markers and hatches (readable in grey print), PNG and SVG.
:func:`write_all` also writes ``figures.json``: per figure its files, caption and the numbers
it shows (the report and the tests read it).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path


#: one IEEE column
WIDTH = 3.5

STYLE = {
    "font.size": 8, "axes.labelsize": 8, "axes.titlesize": 8, "legend.fontsize": 6.5,
    "xtick.labelsize": 7, "ytick.labelsize": 7, "lines.linewidth": 1.0, "axes.linewidth": 0.6,
    "grid.linewidth": 0.4, "grid.color": "0.85", "legend.frameon": True, "legend.framealpha": 0.9,
    "legend.edgecolor": "0.7", "savefig.dpi": 300, "figure.dpi": 100, "mathtext.fontset": "cm",
    "font.family": "serif", "svg.hashsalt": "dsm-symbolic", "path.simplify": True,
    "axes.prop_cycle": None,
}

#: line styles per loop: black solid for the SSM, dark grey dashed for the DSM
LOOK = {
    "static": {"color": "0.0", "linestyle": "-", "label": "SSM"},
    "dynamic": {"color": "0.35", "linestyle": (0, (4, 1.5)), "label": "DSM"},
}
MARK = {"static": "o", "dynamic": "s"}

def quiet_agg():
    """Matplotlib's Agg backend, without its font manager's warnings: a font family of the style
    missing on this machine (STIX, Computer Modern) falls back to DejaVu, the figure is made all
    the same, and a line per glyph family on standard error says nothing to the reader."""
    import logging

    import matplotlib

    matplotlib.use("Agg", force=True)
    logging.getLogger("matplotlib.font_manager").setLevel(logging.ERROR)


def pyplot():
    quiet_agg()
    import matplotlib.pyplot as plt
    from cycler import cycler

    style = dict(STYLE)
    style["axes.prop_cycle"] = cycler(color=["0.0", "0.35", "0.55"])
    plt.rcParams.update(style)
    return plt


def log_scale_if_wide(ax, values, axis="y"):
    """A logarithmic ``axis`` (``"y"`` or ``"x"``) for positive data spanning a decade or more; a
    linear one otherwise.  Within one decade a log axis has no labelled power of ten, and
    matplotlib labels its minor ticks ``4.75\times10^{-1}``, one under another (or run together,
    ``3\times10^{-2}4\times10^{-2}``, along x); a linear axis shows the same curve with plain numbers."""
    vs = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    if vs and min(vs) > 0 and max(vs) >= 10 * min(vs):
        (ax.set_yscale if axis == "y" else ax.set_xscale)("log")


def file_stem(fig_id):
    """``fig:name`` -> ``name`` (file names without the colon)."""
    return fig_id.split(":", 1)[-1]


def _params(data):
    """`` (K = 1, ...)`` from the data's ``params`` text, or nothing."""
    return f" ({data['params']})" if data.get("params") else ""


def _note(data, sep=" "):
    """The paper's remark on the figure (``note``), or nothing."""
    return f"{sep}{data['note']}" if data.get("note") else ""


# --------------------------------------------------------------------------- HB crossings


def harmonic_balance_figure(data):
    """Nyquist plot with the HB locus in the loop's sign convention; returns ``(fig, caption)``.

    One panel per ``tau``; the window is scaled to the static loop's crossing ``X = Re G(i w_p)``, an
    inset zooms on the DSM's crossing, and the legend carries ``(w_p, sigma_hat)`` of each one.
    """
    plt = pyplot()
    panels = data["panels"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(WIDTH, 2.45 * len(panels)), squeeze=False)
    for ax, p in zip(axes[:, 0], panels):
        tau = p["tau"]
        s_int = p["intersections"].get("static")
        d_int = p["intersections"].get("dynamic")
        X = s_int["re_G"] if s_int else 0.5 * tau
        inset = ax.inset_axes([0.56, 0.05, 0.41, 0.29])
        r = d_int["re_G"] if d_int else 0.1 * X
        for a, (xlo, xhi, ylo, yhi) in ((ax, (-0.3 * X, 1.45 * X, -1.05 * X, 1.0 * X)),
                                        (inset, (-0.25 * r, 1.9 * r, -0.7 * r, 0.7 * r))):
            a.axhline(0, color="0.6", lw=0.5)
            a.axvline(0, color="0.6", lw=0.5)
            # HB locus 1/N(a) = pi a / 4, a > 0: the positive real axis
            a.plot([0, xhi], [0, 0], color="0.75", lw=3.2, solid_capstyle="butt", zorder=1,
                   label=r"$1/N(\hat\sigma)=\pi\hat\sigma/4$, $\hat\sigma>0$")
            for manifold in ("static", "dynamic"):
                c = p["curves"][manifold]
                lk = LOOK[manifold]
                name = data.get("names", {}).get(manifold, rf"$G(\mathrm{{i}}\omega)$, {lk['label']}")
                a.plot(c["re"], c["im"], color=lk["color"], linestyle=lk["linestyle"], label=name, zorder=3)
            for manifold in ("static", "dynamic"):
                it = p["intersections"].get(manifold)
                if not it:
                    continue
                lab = (rf"{LOOK[manifold]['label']}: $\omega_{{\mathrm{{p}}}}={it['frequency']:.4g}\,$rad/s, "
                       rf"$\hat\sigma={it['amplitude_sigma']:.3g}$")
                a.plot([it["re_G"]], [0], marker=MARK[manifold], ms=4.5 if a is ax else 3.5,
                       mfc="white" if manifold == "static" else "0.35", mec="black", mew=0.8, ls="none",
                       zorder=5, label=lab)
            a.set_xlim(xlo, xhi)
            a.set_ylim(ylo, yhi)
        from matplotlib.ticker import MaxNLocator

        inset.xaxis.set_major_locator(MaxNLocator(3))
        inset.yaxis.set_major_locator(MaxNLocator(3))
        inset.tick_params(labelsize=5, length=2, pad=1)
        inset.set_title("DSM crossing", fontsize=5.5, pad=1.5)
        for sp_ in inset.spines.values():
            sp_.set_linewidth(0.5)
        inset.xaxis.get_offset_text().set_fontsize(5)
        inset.yaxis.get_offset_text().set_fontsize(5)
        ax.set_xlabel(r"$\mathrm{Re}\,G(\mathrm{i}\omega)$ (a.u.)")
        ax.set_ylabel(r"$\mathrm{Im}\,G(\mathrm{i}\omega)$ (a.u.)")
        ax.set_title(rf"$\tau={tau:g}\,$s", loc="left")
        ax.grid(True)
        ax.legend(loc="upper left", handlelength=2.4, fontsize=5.6, borderaxespad=0.3)
    fig.tight_layout()
    caption = (f"Nyquist curves of {data.get('what', 'the static and the dynamic loop')}"
               f"{_params(data)} and the HB "
               "locus. The loop is w' = A w + B sign(sigma) with -K inside B, so the HB equation is "
               "G(i omega) = 1/N(sigma_hat) and the locus 1/N = pi sigma_hat/4 lies on the positive real axis "
               "(the form -1/N(sigma_hat) = G(i omega) has no positive amplitude with this G). "
               "Markers: the intersections, with omega_p and sigma_hat in the legend; the inset zooms on the "
               f"DSM's.{_note(data)} Crossings: {data['source']}.")
    return fig, caption


def harmonic_balance_numbers(data):
    out = []
    for p in data["panels"]:
        row = {"tau": p["tau"]}
        for m, it in p["intersections"].items():
            row[m] = None if it is None else {k: it[k] for k in ("frequency", "re_G", "amplitude_sigma",
                                                                "amplitude_x") if k in it}
        out.append(row)
    return out


# --------------------------------------------------------------------------- simulations


def _needs_zoom(data, key):
    a_d = (data["runs"]["dynamic"].get("band") or {}).get(key)
    a_s = (data["runs"]["static"].get("band") or {}).get(key)
    return bool(a_d and a_s and a_s > 4 * a_d)


def simulation_figure(data):
    """sigma(t) and x(t), SSM against DSM, with the exact orbit amplitude as bands.

    Where the DSM's amplitude is under a quarter of the SSM's, a row with the DSM
    alone on its own scale follows each signal's row.
    """
    plt = pyplot()
    hatches = {"static": "////", "dynamic": "\\\\\\\\"}
    shades = {"static": "0.88", "dynamic": "0.70"}
    rows = []
    for key, ylabel in (("sigma", r"$\sigma$ (a.u.)"), ("x", r"$x$ (a.u.)")):
        rows.append((key, ylabel, ("static", "dynamic")))
        if _needs_zoom(data, key):
            rows.append((key, ylabel, ("dynamic",)))
    ratios = [1.0 if len(m) == 2 else 0.62 for _, _, m in rows]
    fig, axes = plt.subplots(len(rows), 1, figsize=(WIDTH, 1.05 + 1.2 * sum(ratios)), sharex=True,
                             gridspec_kw={"height_ratios": ratios}, squeeze=False)
    axes = axes[:, 0]
    for ax, (key, ylabel, manifolds) in zip(axes, rows):
        for manifold in manifolds:
            band = data["runs"][manifold].get("band") or {}
            a = band.get(key)
            if a:
                ax.axhspan(-a, a, facecolor=shades[manifold], edgecolor="0.5", hatch=hatches[manifold],
                           lw=0.0, alpha=0.6, zorder=0,
                           label=rf"{LOOK[manifold]['label']} orbit $\pm${a:.3g}")
        for manifold in manifolds:
            run = data["runs"][manifold]
            lk = LOOK[manifold]
            ax.plot(run["t"], run[key], color=lk["color"], linestyle=lk["linestyle"], label=lk["label"], zorder=3)
        ax.set_ylabel(ylabel)
        ax.grid(True)
        if len(manifolds) == 2:
            ax.legend(loc="upper right", ncol=2, handlelength=2.4, fontsize=5.8)
            lo, hi = ax.get_ylim()
            ax.set_ylim(lo, hi + 0.45 * (hi - lo))  # room for the legend
        else:
            a = (data["runs"]["dynamic"].get("band") or {}).get(key, 1.0)
            ax.set_ylim(-1.75 * a, 1.75 * a)
            ax.text(0.01, 0.96, "DSM alone, enlarged", transform=ax.transAxes, fontsize=5.8, va="top",
                    ha="left", bbox={"facecolor": "white", "edgecolor": "none", "pad": 0.6})
    axes[-1].set_xlabel(r"$t$ (s)")
    axes[0].set_title(rf"$\tau={data['tau']:g}\,$s, steady state", loc="left")
    fig.tight_layout(h_pad=0.4)
    bands = {m: (r.get("band") or {}).get("source", "none") for m, r in data["runs"].items()}
    zoom = " The rows 'DSM alone' repeat the DSM on its own scale." if len(rows) > 2 else ""
    caption = (f"Simulation with tau = {data['tau']:g} s{_params(data)}, "
               f"from x0 = {data['x0']:g}, z0 = x0 and the actuator at rest, over {data['t_end']:.3g} s; "
               "shown: the last periods. Solid: SSM, dashed: DSM. Bands: +- the amplitude of the "
               f"exact periodic orbit ({bands['static']}).{zoom} Simulation: {data['source']}.")
    return fig, caption


def simulation_numbers(data):
    out = {"tau": data["tau"], "t_end": data["t_end"], "x0": data["x0"]}
    for m, r in data["runs"].items():
        out[m] = {"band": r.get("band"), "simulated": r.get("simulated"),
                  "window_peak_sigma": max((abs(v) for v in r["sigma"]), default=None),
                  "window_peak_x": max((abs(v) for v in r["x"]), default=None)}
    return out


# --------------------------------------------------------------------------- region maps


def region_map_figure(data):
    plt = pyplot()
    from matplotlib.patches import Patch, Rectangle

    style = {"true": {"facecolor": "0.80", "hatch": "", "edgecolor": "0.80"},
             "false": {"facecolor": "white", "hatch": "////", "edgecolor": "0.45"},
             "undecided": {"facecolor": "0.15", "hatch": "", "edgecolor": "0.15"},
             "undefined": {"facecolor": "white", "hatch": "....", "edgecolor": "0.6"}}
    if data is None or not data.get("maps"):
        # a figure is drawn from a computed map, never a placeholder: the client's data
        # function computes one when no file holds it (a declared region figure)
        raise ValueError("region_map_figure: no region map given (compute one with dsm region)")
    names = data.get("names", {})
    maps = data["maps"]
    fig, axes = plt.subplots(len(maps), 1, figsize=(WIDTH, 1.55 * len(maps) + 0.5), sharex=True, squeeze=False)
    from matplotlib.collections import PatchCollection

    for ax, (name, m) in zip(axes[:, 0], maps.items()):
        # one collection per kind (a map has up to ~10^5 boxes); raster inside the SVG
        for kind in ("true", "false", "undecided", "undefined"):
            rects = [Rectangle((fl, al), fh - fl, ah - al) for fl, fh, al, ah, st in m["boxes"] if st == kind]
            if rects:
                ax.add_collection(PatchCollection(rects, lw=0.1, rasterized=len(rects) > 2000,
                                                  label=kind, **style[kind]))
        if m["boxes"]:
            ax.set_xlim(min(b[0] for b in m["boxes"]), max(b[1] for b in m["boxes"]))
            ax.set_ylim(min(b[2] for b in m["boxes"]), max(b[3] for b in m["boxes"]))
        # the paper's example points, if it marks any: (x, y, label)
        for k, (mx, my, mlabel) in enumerate(data.get("markers", ())):
            ax.plot([mx], [my], marker="*" if k else "P", ms=5, mfc="white", mec="black", mew=0.6,
                    ls="none", zorder=5, clip_on=False, label=mlabel)
        ax.set_ylabel(data.get("ylabel", "second parameter"))
        ax.set_title(names.get(name, name), loc="left")
    axes[-1, 0].set_xlabel(data.get("xlabel", "first parameter"))
    handles = [Patch(label="proved true", **style["true"]), Patch(label="proved false", **style["false"]),
               Patch(label="undecided", **style["undecided"])]
    if any(b[4] == "undefined" for m in maps.values() for b in m["boxes"]):
        handles.append(Patch(label="undefined", **style["undefined"]))
    handles += axes[0, 0].get_lines()[-len(data.get("markers", ())):] if data.get("markers") else []
    fig.legend(handles=handles, loc="lower center", ncol=3, bbox_to_anchor=(0.5, 0.0), fontsize=6)
    fig.tight_layout(rect=(0, 0.075 if len(handles) > 3 else 0.05, 1, 1))
    caption = (f"{data.get('what', 'Region map')}. Boxes of the plane in "
               "which each predicate is proved true (grey), proved false (hatched) or undecided (black) by "
               "rigorous interval evaluation (dotted: the predicate has no value there)"
               f"{_note(data, '; ')}. Source: {data['source']}.")
    return fig, caption


def region_map_numbers(data):
    if data is None:
        return None
    out = {}
    for name, m in data["maps"].items():
        counts = {"true": 0, "false": 0, "undecided": 0, "undefined": 0}
        for *_, st in m["boxes"]:
            counts[st] += 1
        out[name] = {"boxes": counts, **m.get("areas", {})}
    return out


# --------------------------------------------------------------------------- amplitudes vs tau


def amplitude_figure(data):
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(WIDTH, 3.6), sharex=True)
    tau = data["tau"]
    for ax, key, ylabel in ((axes[0], "sigma", r"$\hat\sigma$ (a.u.)"), (axes[1], "x", r"$\hat x$ (a.u.)")):
        names = data.get("names", {})
        ax.loglog(tau, data["ssm"], color="0.0", ls="-", label=names.get("ssm", "SSM, closed form"))
        ax.loglog(tau, data[f"dsm_limit_{key}"], color="0.35", ls=(0, (4, 1.5)),
                  label=names.get("dsm_limit", "DSM, closed form"))
        ax.loglog(tau, data[f"dsm_hb_{key}"], color="0.55", ls=(0, (1, 1.2)), lw=1.3,
                  label=data.get("names", {}).get("dsm_hb", "DSM HB"))
        for row in data.get("orbits", []):
            for manifold in ("static", "dynamic"):
                o = row.get(manifold)
                if o:
                    ax.plot([row["tau"]], [o[key]], marker=MARK[manifold], ms=4, ls="none",
                            mfc="white" if manifold == "static" else "0.35", mec="black", mew=0.7,
                            label=f"{LOOK[manifold]['label']} exact orbit" if row is data["orbits"][0] else None)
        ax.set_ylabel(ylabel)
        ax.grid(True, which="major")
        ax.grid(True, which="minor", color="0.93", lw=0.3)
        if key == "sigma":
            ax.legend(loc="upper left", fontsize=5.8, handlelength=2.6)
    axes[1].set_xlabel(r"$\tau$ (s)")
    if data.get("title"):
        axes[0].set_title(data["title"], loc="left")
    fig.tight_layout()
    caption = (f"Chattering amplitudes against tau: {data.get('what', 'closed forms, HB and exact orbits')}. "
               f"Source: {data['source']}.")
    return fig, caption


def amplitude_numbers(data):
    return {"orbits": data.get("orbits"), "hb_source": data.get("hb_source")}


# --------------------------------------------------------------------------- writing


def _save(fig, out_dir, stem, formats):
    import matplotlib.pyplot as plt

    paths = {}
    for fmt in formats:
        p = Path(out_dir) / f"{stem}.{fmt}"
        kw = {"metadata": {"Date": None}} if fmt == "svg" else {"metadata": {"Software": None}}
        fig.savefig(p, format=fmt, bbox_inches="tight", pad_inches=0.02, **kw)
        paths[fmt] = str(p)
    plt.close(fig)
    return paths


def write_all(out_dir, *, figures, only=None, formats=("png", "svg"), progress=None):
    """Make the figures of a paper; returns the manifest (also written to ``out_dir/figures.json``).

    Parameters
    ----------
    figures : dict
        ``{id: (data function, figure function, numbers function, title)}`` in order: the
        paper's, as its caller found them (its claims file's declared figures or those of its
        models, :func:`dsm_symbolic.outputs.declared_figures.figures_of`, or its client's).
    only : iterable of str, optional
        Figure ids to make (default: all of ``figures``).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    reg = figures
    order = list(reg)
    # an id as its files are named (sweep-hyst-h for fig:sweep-hyst-h) is that figure
    stems = {file_stem(f): f for f in order}
    ids = [i if i in reg else stems.get(i, i) for i in only] if only else order
    unknown = [i for i in ids if i not in reg]
    if unknown:
        from ..errors import DsmError

        raise DsmError(f"unknown figure id {unknown[0]!r} (known: {', '.join(order)})")
    manifest = []
    for k, fid in enumerate(ids):
        data_fn, fig_fn, num_fn, title = reg[fid]
        data = data_fn()
        fig, caption = fig_fn(data)
        paths = _save(fig, out_dir, file_stem(fid), formats)
        manifest.append({"id": fid, "title": title, "caption": caption, **paths,
                         "numbers": _jsonable(num_fn(data))})
        if progress:
            progress(k + 1, len(ids), fid)
    if only:
        # keep the other figures of an earlier run in the manifest
        old = read_manifest(out_dir) or []
        made = {m["id"] for m in manifest}
        kept = [m for m in old if m["id"] not in made and m.get("png") and Path(m["png"]).exists()]
        manifest = sorted(kept + manifest, key=lambda m: order.index(m["id"]) if m["id"] in order else 99)
    (out_dir / "figures.json").write_text(json.dumps(manifest, indent=1, sort_keys=True, default=str) + "\n")
    return manifest


def _jsonable(obj):
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):
        try:
            return _jsonable(obj.item())
        except Exception:  # noqa: BLE001
            return str(obj)
    return obj


def read_manifest(out_dir):
    """The manifest of a figures directory, or ``None`` if there is none."""
    p = Path(out_dir) / "figures.json"
    if not p.exists():
        return None
    man = json.loads(p.read_text())
    base = Path(out_dir)
    for f in man:
        for key in ("png", "svg"):
            if f.get(key) and not os.path.isabs(f[key]) and not Path(f[key]).exists():
                cand = base / Path(f[key]).name
                if cand.exists():
                    f[key] = str(cand)
    return man
