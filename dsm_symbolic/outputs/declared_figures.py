"""The figures a claims file declares (``[[figures]]``): which models, at which values, side by side.

Without a declaration ``dsm figures`` draws, per model, its Nyquist plot, its sweeps and its
orbit (:mod:`.paper_figures`).  A paper that prints figures of its own comparing loops (a static
and a dynamic manifold at two time constants, the amplitudes of three loops against a
parameter) declares them, each a table of ``[[figures]]``:

=============  ==========================================================================
key            meaning
=============  ==========================================================================
``kind``       ``nyquist`` (each model's frequency response, the describing function's
               locus and the HB solutions), ``sweep`` (HB and orbit against ``over``),
               ``orbit`` (the periodic orbit's signals over two periods)
``models``     the models compared: a name, or ``{ model, values, label, closed_form }``
               (values of that model alone, the legend's label; ``closed_form = false``:
               a sweep draws its numeric HB without deriving a closed form)
``values``     values for every model that has the parameter
``panels``     ``{ name = [v1, v2, ...] }``: one panel per value (nyquist, orbit)
``over``,      the swept parameter and its range (sweep; ``points``, default the
``range``      command's ``--points``; ``log``: a geometric grid, default for a
               positive range)
``outputs``    the signals shown (``sigma``, ``x``; default ``["sigma"]``; sweep, orbit)
``id``,        the figure's id (default ``fig:<kind>-<models>``) and its title
``title``
=============  ==========================================================================

Every number comes from the same functions as the per-model figures; :mod:`.compare_figures`
draws them.  A bad declaration is a one-line :class:`~dsm_symbolic.errors.DsmError` naming
the figure and the key.
"""

from __future__ import annotations

from fractions import Fraction

from ..errors import DsmError

KINDS = ("nyquist", "sweep", "orbit", "region")
KEYS = {"id", "kind", "models", "values", "panels", "over", "range", "points", "log", "outputs", "title",
        "region", "depth", "markers"}
#: bisection depth of a region figure's map (sides of 2^-5 of the box: seconds, every box proved)
REGION_DEPTH = 10
OUTPUTS = ("sigma", "x")


def _fail(where, text):
    raise DsmError(f"{where}: {text}")


def _models(decl, ctx, where):
    """``[(name, own values, label)]`` of a declaration's ``models``."""
    got = decl.get("models")
    if not isinstance(got, list) or not got:
        _fail(where, "models must be a non-empty list of model names or { model, values, label } tables")
    out = []
    for k, m in enumerate(got):
        if isinstance(m, str):
            m = {"model": m}
        if not isinstance(m, dict) or not isinstance(m.get("model"), str) or set(m) - {"model", "values", "label", "closed_form"}:
            _fail(f"{where}.models[{k}]", f"{m!r} is not a model name or a {{ model, values, label }} table")
        if not isinstance(m.get("closed_form", True), bool):
            _fail(f"{where}.models[{k}].closed_form", f"{m['closed_form']!r} is not true or false")
        if m["model"] not in ctx.models:
            _fail(f"{where}.models[{k}]", f"no model {m['model']!r} (models: {', '.join(ctx.models)})")
        vals = m.get("values", {})
        if not isinstance(vals, dict):
            _fail(f"{where}.models[{k}].values", "must be a table of values")
        out.append((m["model"], {k2: str(v) for k2, v in vals.items()}, str(m.get("label", m["model"]))))
    return out


def _has(ctx, model, param):
    """Whether ``param`` is a parameter of ``model`` (with an example value or without one)."""
    from ..reading.claimsfile.loops import parameters

    sym = ctx.notation.symbols.get(param)
    pm = ctx.models[model]
    return sym is not None and (sym in pm.model.values or sym in parameters(pm))


def _at(ctx, model, shared, own, where):
    """The model at the shared values it has, then its own (each read exactly, as a table row's)."""
    vals = {k: v for k, v in shared.items() if _has(ctx, model, k)}
    vals.update(own)
    try:
        return ctx.model_at(model, vals, where), vals
    except DsmError as exc:
        _fail(where, str(exc).splitlines()[0])


def check(decl, ctx, k):
    """The declaration ``figures[k]`` validated: ``(id, kind, models, where)``."""
    where = f"figures[{k}]"
    if not isinstance(decl, dict):
        _fail(where, "must be a table")
    extra = sorted(set(decl) - KEYS)
    if extra:
        _fail(where, f"unknown key {extra[0]!r} (known: {', '.join(sorted(KEYS))})")
    kind = decl.get("kind")
    if kind not in KINDS:
        _fail(f"{where}.kind", f"{kind!r} is not one of {', '.join(KINDS)}")
    if kind == "region":
        return _check_region(decl, ctx, where), kind, [], where
    models = _models(decl, ctx, where)
    for key in ("values", "panels"):
        if not isinstance(decl.get(key, {}), dict):
            _fail(f"{where}.{key}", "must be a table")
    for name in list(decl.get("values", {})) + list(decl.get("panels", {})):
        if not any(_has(ctx, m, name) for m, _, _ in models):
            _fail(f"{where}.values", f"{name!r} is no parameter of the models {', '.join(m for m, _, _ in models)}")
    if len(decl.get("panels", {})) > 1:
        _fail(f"{where}.panels", "one parameter at most")
    outs = decl.get("outputs", ["sigma"])
    if not isinstance(outs, list) or not outs or any(o not in OUTPUTS for o in outs):
        _fail(f"{where}.outputs", f"{outs!r}: a list of {', '.join(OUTPUTS)}")
    no_x = [m for m, _, _ in models if not getattr(ctx.models[m].model, "x_defined", True)]
    if "x" in outs and no_x:
        _fail(f"{where}.outputs", f"model {no_x[0]} defines no output x (its [loop] gives no C_x)")
    if kind == "sweep":
        if not isinstance(decl.get("over"), str) or not any(_has(ctx, m, decl["over"]) for m, _, _ in models):
            _fail(f"{where}.over", f"{decl.get('over')!r} is no parameter of the models")
        rng = decl.get("range")
        if not (isinstance(rng, list) and len(rng) == 2):
            _fail(f"{where}.range", "must be [LO, HI]")
    fid = decl.get("id") or f"fig:{kind}-{'-'.join(m for m, _, _ in models)}"
    return str(fid), kind, models, where


def _check_region(decl, ctx, where):
    """The id of a ``region`` figure: ``region`` names a ``[[regions]]`` table (read now, so a
    bad one is an error before anything is drawn); ``depth`` 1..20; ``markers`` points of it."""
    from ..reading.claimsfile.regions import region_named

    if not isinstance(decl.get("region"), str):
        _fail(f"{where}.region", "must name a [[regions]] table by its id")
    region = region_named(ctx.spec, decl["region"], ctx.notation)
    depth = decl.get("depth", REGION_DEPTH)
    if isinstance(depth, bool) or not isinstance(depth, int) or not 1 <= depth <= 20:
        _fail(f"{where}.depth", f"{depth!r} is not a depth from 1 to 20")
    names = [s.name for s in region.box]
    for k, m in enumerate(decl.get("markers", [])):
        if not isinstance(m, dict) or set(m) - set(names) - {"label"} or set(names) - set(m):
            _fail(f"{where}.markers[{k}]", f"{m!r} must give {' and '.join(names)} (and a label)")
    return str(decl.get("id") or f"fig:region-{decl['region']}")


def region_data(decl, ctx):
    """The data of :func:`.figures.region_map_figure`: each predicate's map of the region's box
    at ``depth``, boxes ``(x_lo, x_hi, y_lo, y_hi, status)`` in the box's order of parameters."""
    from ..decision.prover.region import classify_region
    from ..reading.claimsfile.regions import region_named
    from ..reading.modelfile.grammar import exact_number
    from .printing import paper_latex

    region = region_named(ctx.spec, decl["region"], ctx.notation)
    depth = decl.get("depth", REGION_DEPTH)
    xs, ys = list(region.box)
    maps = {}
    for name, pred in region.predicates.items():
        rm = classify_region(pred, region.box, depth=depth)
        order = list(rm.variables)
        ix, iy = (order.index(xs.name), order.index(ys.name)) if len(order) == 2 else (0, 1)
        boxes = [(float(b[ix][0]), float(b[ix][1]), float(b[iy][0]), float(b[iy][1]), kind)
                 for kind in ("true", "false", "undecided", "undefined") for b in getattr(rm, f"{kind}_boxes")]
        maps[name] = {"boxes": boxes, "areas": {f"{k}_area": float(getattr(rm, f"{k}_area"))
                                                for k in ("true", "false", "undecided", "undefined")}}
    markers = [(float(exact_number(str(m[xs.name]), "marker")), float(exact_number(str(m[ys.name]), "marker")),
                str(m.get("label", ""))) for m in decl.get("markers", [])]
    names = {n: sy.latex[0] for n, sy in ctx.spec.symbols.items() if sy.latex}
    return {"maps": maps, "markers": markers, "xlabel": f"${paper_latex(xs, names)}$",
            "ylabel": f"${paper_latex(ys, names)}$", "what": region.statement or f"Region {decl['region']}",
            "source": f"[[regions]] {decl['region']} of the claims file, classified at depth {depth}"}


def _panels(decl):
    """``[(label, {name: value})]``: one per value of ``panels`` (one unnamed panel without)."""
    panels = decl.get("panels") or {}
    if not panels:
        return [("", {})]
    (name, vals), = panels.items()
    return [(f"{name} = {v}", {name: str(v)}) for v in vals]


def _values(pm, vals):
    """The model's parameters at their values, as text (``K = 1, tau = 1/100``)."""
    from ..reading.claimsfile.loops import parameters

    names = {p.name for p in parameters(pm)} | set(vals)
    return ", ".join(f"{k.name} = {v}" for k, v in sorted(pm.model.values.items(), key=lambda kv: kv[0].name)
                     if k.name in names)


def nyquist_data(decl, ctx, spec, models, where):
    from .paper_figures import nyquist

    out = []
    for label, pv in _panels(decl):
        curves = []
        for name, own, legend in models:
            pm, vals = _at(ctx, name, {**decl.get("values", {}), **pv}, own, where)
            curves.append({**nyquist(pm, spec), "label": legend, "values": _values(pm, vals)})
        out.append({"label": label, "curves": curves})
    return {"kind": "nyquist", "panels": out}


def orbit_data(decl, ctx, models, where):
    from .paper_figures import orbit

    out = []
    for label, pv in _panels(decl):
        runs = []
        for name, own, legend in models:
            pm, _ = _at(ctx, name, {**decl.get("values", {}), **pv}, own, where)
            runs.append({**orbit(pm, outputs=tuple(decl.get("outputs", ["sigma"]))), "label": legend})
        out.append({"label": label, "runs": runs})
    return {"kind": "orbit", "panels": out, "outputs": list(decl.get("outputs", ["sigma"]))}


def sweep_data(decl, ctx, models, where, points, orbits=True, names=None):
    from ..reading.modelfile.grammar import exact_number
    from .paper_figures import sweep

    param = decl["over"]
    lo, hi = (Fraction(str(exact_number(str(v), f"{where}.range"))) for v in decl["range"])
    if not lo < hi:
        _fail(f"{where}.range", "LO must be below HI")
    curves = []
    for k, (name, own, legend) in enumerate(models):
        raw = decl["models"][k]
        closed_form = raw.get("closed_form", True) if isinstance(raw, dict) else True
        if not _has(ctx, name, param):
            _fail(f"{where}.over", f"{param!r} is no parameter of model {name}")
        base = {k: v for k, v in {**decl.get("values", {}), **own}.items() if _has(ctx, name, k) and k != param}
        curves.append({**sweep(ctx, name, param, lo, hi, int(decl.get("points", points)), orbits, base=base,
                               closed_form=closed_form),
                       "label": legend})
    import sympy as sp

    from .printing import paper_latex

    spelled = paper_latex(ctx.notation.symbols.get(param, sp.Symbol(param)), names or {})
    return {"kind": "sweep", "parameter": param, "parameter_latex": f"${spelled}$", "curves": curves,
            "outputs": list(decl.get("outputs", ["sigma"])), "log": bool(decl.get("log", lo > 0))}


def _unvalued_note(decl, ctx, fid, kind, models):
    """The note of a declared figure one of whose models, at the values the figure gives it,
    has a parameter without a value (the swept one aside), or ``None``."""
    from .unvalued import note, unvalued

    over = decl.get("over") if kind == "sweep" else None
    for _, pv in _panels(decl):
        for name, own, _ in models:
            given = {**decl.get("values", {}), **pv, **own}
            missing = [m for m in unvalued(ctx.models[name]) if m != over and m not in given]
            if missing:
                return note(name, missing, f"no figure {fid}", hint=False)
    return None


def declared(paper, points=25, orbits=True):
    """``({id: (data(), figure(data), numbers(data), title)}, notes)`` of the claims file's
    ``[[figures]]`` (every declaration validated first; a figure whose model lacks a
    parameter's value is left out with a note), or ``None`` when it declares none."""
    from . import compare_figures as CF

    decls = getattr(paper.spec, "figures", None) or []
    if not decls:
        return None
    _, ctx = paper.compiled()
    spec = paper.spec
    reg, notes = {}, []
    for k, d in enumerate(decls):
        fid, kind, models, where = check(d, ctx, k)
        if fid in reg:
            _fail(f"{where}.id", f"{fid!r} is declared twice")
        why = None if kind == "region" else _unvalued_note(d, ctx, fid, kind, models)
        if why:
            notes.append(why)
            continue
        title = str(d.get("title", f"{kind}: {', '.join(m for _, _, m in models)}"))
        if kind == "region":
            from .figures import region_map_figure, region_map_numbers

            reg[fid] = (lambda d=d: region_data(d, ctx), region_map_figure, region_map_numbers,
                        str(d.get("title", f"Region {d['region']}")))
            continue
        if kind == "nyquist":
            fn = lambda d=d, m=models, w=where: nyquist_data(d, ctx, spec, m, w)  # noqa: E731
        elif kind == "orbit":
            fn = lambda d=d, m=models, w=where: orbit_data(d, ctx, m, w)  # noqa: E731
        else:
            fn = lambda d=d, m=models, w=where: sweep_data(d, ctx, m, w, points, orbits,  # noqa: E731
                                                           paper.latex_names())
        reg[fid] = (fn, CF.FIGURE[kind], CF.NUMBERS[kind], title)
    return reg, notes


def figures_of(paper, models=None, sweeps=None, points=25, orbits=True, values=None):
    """``(registry, notes)`` of ``dsm figures PAPER``: the claims file's declared figures
    (:func:`declared`), else, or when the command line chooses ``models``, ``sweeps`` or
    ``values`` (``--set``), the per-model figures of :func:`.paper_figures.figures`."""
    from .paper_figures import figures

    if not (models or sweeps or values):
        got = declared(paper, points=points, orbits=orbits)
        if got is not None:
            return got
    return figures(paper, models, sweeps, points=points, orbits=orbits, values=values)
