"""The forensics search of ``dsm explain`` for the simulated cells of a claims file's tables.

A table column of quantity ``orbit_amplitude`` holds printed amplitudes of simulated relay
loops.  Each such cell of a row whose model is an ``[smc]`` relay loop becomes a
:class:`~dsm_symbolic.analysis.orbits.explain.Cell` of the search, each row a
:class:`~dsm_symbolic.analysis.orbits.explain.Scenario` (the row's model at the row's values), so a
refuted cell gets the same ranked hypotheses as the first paper's Python setup did: every
integrator and step of the default :class:`~dsm_symbolic.analysis.orbits.explain.Space`, the four
amplitude measures, every state and output, the equivalent control dropped or sign-flipped.

An optional ``forensics`` table in the table claim widens or narrows that space
(:data:`KEYS`, documented in ``docs/CLAIMS_FILE.md``): readings of an ambiguous printed
parameter, the parameters printed as rounded decimals (searched at the ends of their rounding
interval), the paper's initial state (without it the runs start on the exact orbit and no
finite windows are searched: the decay from a state the paper does not give means nothing),
the paper's own realisation of the actuator (the same transfer function, checked exactly;
states and adaptive error norms depend on the realisation), and the integrators, steps,
measures, windows and change counts.

Everything here is validated when the file is compiled (:func:`check`), so a bad declaration
is a one-line error before anything runs; :func:`setups` builds the search's input.
"""

from __future__ import annotations

from fractions import Fraction

from .schema import ClaimsFileError, check_keys, expect, show

#: the keys of a table claim's ``forensics`` table
KEYS = {"readings", "rounded", "initial_state", "actuator", "measure", "methods", "steps", "adaptive",
        "measures", "windows", "window_periods", "steady_periods", "variants", "all_signals",
        "max_changes", "max_run_changes", "t_max"}
#: the column quantity whose cells are simulated values
SIMULATED = ("orbit_amplitude",)
#: bounds that keep a declared space finite (a step below 1e-7 s over 80 s is 8e8 steps a run)
MIN_STEP, MAX_T, MAX_STEPS, MAX_WINDOWS, MAX_CHANGES, MAX_READINGS = 1e-7, 1000.0, 40, 40, 6, 20


def decimal_text(q):
    """An exact rational as the decimal it is (``7/4`` -> ``"1.75"``), else ``"p/q"``."""
    q = Fraction(q)
    for k in range(0, 19):
        n = q * 10**k
        if n.denominator == 1:
            s = f"{abs(n.numerator):0{k + 1}d}"
            return ("-" if q < 0 else "") + (s if k == 0 else s[:-k] + "." + s[-k:])
    return f"{q.numerator}/{q.denominator}"


def _number(v, where, positive=True):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ClaimsFileError(f"{where}: expected a number, got {show(v)}")
    if not (v == v and abs(v) != float("inf")) or (positive and not v > 0):
        raise ClaimsFileError(f"{where}: {v!r} must be a positive number")
    return float(v)


def _exact(v, where):
    from ..modelfile.grammar import exact_number

    return Fraction(str(exact_number(v, where)))


def _rows(c):
    return [(r.get("name", f"r{r.get('row')}"), r.get("model", c.get("model")), r.get("values", {}))
            for r in c["rows"]]


def _simulated_columns(c):
    return [col for col in c["columns"] if col.get("quantity") in SIMULATED]


def _relay_smc(pm):
    """Whether the search can simulate ``pm``: an ``[smc]`` loop with the unit relay."""
    nl = pm.model.nonlinearity
    return pm.model.form == "smc" and nl.kind == "relay" and getattr(nl, "amplitude", 1) == 1


def check(c, ctx, where):
    """Validate the ``forensics`` table of the table claim ``c`` (``ClaimsFileError`` naming the
    key and its value); the rows and columns are already checked by the table kind."""
    decl = c.get("forensics")
    if decl is None:
        return
    w = f"{where}.forensics"
    check_keys(decl, KEYS, w)
    if not _simulated_columns(c):
        raise ClaimsFileError(f"{w}: the table claim has no column of quantity "
                              f"{' or '.join(SIMULATED)} to search")
    rows = _rows(c)
    models = {}
    for rname, mname, vals in rows:
        pm = ctx.model_at(mname, vals, f"{where}.rows")
        if not _relay_smc(pm):
            raise ClaimsFileError(f"{w}: model {show(mname)} (row {show(rname)}) is not an [smc] loop with "
                                  f"the relay (kind {show(pm.model.nonlinearity.kind)}); the search "
                                  "simulates relay loops")
        models[mname] = pm
    for name, readings in expect(decl.get("readings", {}), (dict,), f"{w}.readings").items():
        _declared(ctx, name, f"{w}.readings")
        if len(expect(readings, (dict,), f"{w}.readings.{name}")) > MAX_READINGS:
            raise ClaimsFileError(f"{w}.readings.{name}: {len(readings)} readings, more than {MAX_READINGS}")
        for label, v in readings.items():
            expect(label, (str,), f"{w}.readings.{name}")
            _exact(v, f"{w}.readings.{name}.{label}")
    for k, name in enumerate(expect(decl.get("rounded", []), (list,), f"{w}.rounded")):
        _declared(ctx, expect(name, (str,), f"{w}.rounded[{k}]"), f"{w}.rounded")
        for rname, mname, _ in rows:
            v = _row_values(ctx, c, rname, where).get(name)
            if v is not None and "/" in decimal_text(v):
                raise ClaimsFileError(f"{w}.rounded: {name}={v} in row {show(rname)} is no decimal, "
                                      "so it has no printed rounding")
    states = set()
    for mname in models:
        states |= {str(s) for s in _loop(ctx, c, mname, where).states}
    for name, v in expect(decl.get("initial_state", {}), (dict,), f"{w}.initial_state").items():
        if name not in states:
            raise ClaimsFileError(f"{w}.initial_state: {show(name)} is not a state of the rows' loops "
                                  f"({', '.join(sorted(states))})")
        _exact(v, f"{w}.initial_state.{name}")
    from ...analysis.orbits.searchspace import MEASURES, METHODS

    m = expect(decl.get("measure", "peak"), (str,), f"{w}.measure")
    if m not in MEASURES:
        raise ClaimsFileError(f"{w}.measure: {show(m)} is not one of {', '.join(MEASURES)}")
    for key, allowed in (("methods", METHODS), ("measures", MEASURES)):
        for k, v in enumerate(expect(decl.get(key, list(allowed)), (list,), f"{w}.{key}")):
            if v not in allowed:
                raise ClaimsFileError(f"{w}.{key}[{k}]: {show(v)} is not one of {', '.join(allowed)}")
    for key, lo in (("steps", MIN_STEP), ("windows", 0.0)):
        vals = expect(decl.get(key, []), (list,), f"{w}.{key}")
        if len(vals) > (MAX_STEPS if key == "steps" else MAX_WINDOWS):
            raise ClaimsFileError(f"{w}.{key}: {len(vals)} values, more than "
                                  f"{MAX_STEPS if key == 'steps' else MAX_WINDOWS}")
        for k, v in enumerate(vals):
            if _number(v, f"{w}.{key}[{k}]") < lo:
                raise ClaimsFileError(f"{w}.{key}[{k}]: {v!r} is below {lo:g}")
    if "t_max" in decl and _number(decl["t_max"], f"{w}.t_max") > MAX_T:
        raise ClaimsFileError(f"{w}.t_max: {decl['t_max']!r} is above {MAX_T:g}")
    for key, lo, hi in (("window_periods", 1, 100), ("steady_periods", 1, 100),
                        ("max_changes", 0, MAX_CHANGES), ("max_run_changes", 0, 3)):
        if key in decl:
            v = expect(decl[key], (int,), f"{w}.{key}")
            if not lo <= v <= hi:
                raise ClaimsFileError(f"{w}.{key}: {v} is not in {lo}..{hi}")
    for key in ("variants", "all_signals", "adaptive"):
        expect(decl.get(key, True), (bool,), f"{w}.{key}")
    if "actuator" in decl:
        for mname in models:
            _loop(ctx, c, mname, where)  # read, composed and checked against the model


def _declared(ctx, name, where):
    if name not in ctx.spec.symbols:
        raise ClaimsFileError(f"{where}: {show(name)} is not declared in [symbols]")


def _row_values(ctx, c, rname, where):
    """``{symbol name: Fraction}``: the row's model's values (examples and the row's)."""
    for name, mname, vals in _rows(c):
        if name == rname:
            pm = ctx.model_at(mname, vals, f"{where}.rows")
            return {str(k): Fraction(str(v)) for k, v in pm.model.values.items()}
    return {}


def _loop(ctx, c, mname, where):
    """The composed loop the search simulates for model ``mname``: the model's, or with the
    declared ``actuator`` realisation (same transfer functions to sigma and x, else an error)."""
    key = ("forensics-loop", c["id"], mname)
    store = ctx.models[mname].store
    if key in store:
        return store[key]
    base = ctx.models[mname]
    decl = c.get("forensics") or {}
    if "actuator" not in decl:
        store[key] = base.model.composed()
        return store[key]
    from ...loops.models import same_transfer_function
    from .loops import build_model

    raw = dict(ctx.spec.models[mname])
    if not isinstance(raw.get("smc"), dict) or "actuator" not in raw["smc"]:
        raise ClaimsFileError(f"{where}.forensics.actuator: model {show(mname)} has no [smc] actuator to realise")
    raw["smc"] = {**raw["smc"], "actuator": decl["actuator"]}
    try:
        alt = build_model(mname, raw, ctx.notation, ctx.examples).model.composed()
    except ClaimsFileError as exc:
        raise ClaimsFileError(f"{where}.forensics.actuator: {str(exc).splitlines()[0]}") from None
    ref = base.model.composed()
    for row, name in ((lambda L: L.C, "sigma"), (lambda L: L.C_x, "x")):
        if not same_transfer_function((alt.A, alt.B, row(alt)), (ref.A, ref.B, row(ref))):
            raise ClaimsFileError(f"{where}.forensics.actuator: the loop of model {show(mname)} with this "
                                  f"actuator has another transfer function to {name} (not a realisation)")
    store[key] = alt
    return alt


def setups(ctx):
    """``[(cells, scenarios, space)]`` for :func:`dsm_symbolic.analysis.orbits.explain.explain`: one per
    table claim with simulated cells of relay loops (a claim whose rows' models the search
    cannot simulate is left out, unless it declares ``forensics``, which :func:`check` then
    refused)."""
    out = []
    for c in ctx.spec.claims:
        if c["kind"] != "table" or not _simulated_columns(c):
            continue
        got = _setup(c, ctx)
        if got is not None:
            out.append(got)
    return out


def _setup(c, ctx):
    import numpy as np

    from ...analysis.orbits.explain import Cell, Scenario, _numeric
    from ..latex.printed import read_printed

    where = f"claim {c['id']}"
    if ctx.lazy:  # a lazily compiled file has not checked the declaration yet
        check(c, ctx, where)
    decl = c.get("forensics") or {}
    rows_tex = ctx.doc.table(c["table"])
    init = {k: float(_exact(v, k)) for k, v in decl.get("initial_state", {}).items()}
    scenarios, cells = {}, []
    for r in c["rows"]:
        rname, mname = r.get("name", f"r{r['row']}"), r.get("model", c.get("model"))
        pm = ctx.model_at(mname, r.get("values", {}), f"{where}.rows")
        if not _relay_smc(pm):
            return None
        loop = _loop(ctx, c, mname, where)
        names = {p.name for M in (loop.A, loop.B, loop.C, loop.C_x) for p in M.free_symbols}
        vals = {str(k): decimal_text(Fraction(str(v))) for k, v in pm.model.values.items() if str(k) in names}
        if init:
            w0 = {str(s): init[str(s)] for s in loop.states if str(s) in init}
        else:  # no initial state in the paper: start on the exact orbit
            from ...errors import NumericError
            from ...analysis.orbits.orbit import limit_cycle

            A, B, C, Cx = _numeric([loop.A, loop.B, loop.C, loop.C_x], vals)
            try:
                w = limit_cycle(A, B, C, Cx).initial_state
            except NumericError:
                w = np.zeros(len(loop.states))
            w0 = {str(s): float(x) for s, x in zip(loop.states, w)}
        scenarios[rname] = Scenario(rname, loop, vals, w0, output="x")
        for col in _simulated_columns(c):
            digits = read_printed(rows_tex[r["row"] - 1][col["column"] - 1],
                                  source=f"{where}, cell ({r['row']}, {col['column']})")
            cells.append(Cell(f"{c.get('prefix', c['id'])}:{rname}:{col.get('name', 'c' + str(col['column']))}",
                              rname, col.get("output", "sigma"), digits, decl.get("measure", "peak")))
    space = _space(decl, bool(init))
    return cells, scenarios, space


def _space(decl, has_initial_state):
    """The :class:`~dsm_symbolic.analysis.orbits.explain.Space` of a declaration (defaults elsewhere)."""
    from ...analysis.orbits.explain import Space

    kw = {}
    if "readings" in decl:
        kw["readings"] = {p: {str(k): decimal_text(_exact(v, k)) for k, v in r.items()}
                          for p, r in decl["readings"].items()}
    if "rounded" in decl:
        kw["rounded"] = tuple(decl["rounded"])
    for key in ("methods", "measures"):
        if key in decl:
            kw[key] = tuple(decl[key])
    for key in ("steps", "windows"):
        if key in decl:
            kw[key] = tuple(float(v) for v in decl[key])
    if not has_initial_state:
        kw["windows"] = ()
    if decl.get("adaptive", True) is False:
        kw["adaptive"] = ()
    for key in ("window_periods", "steady_periods", "max_changes", "max_run_changes", "variants",
                "all_signals"):
        if key in decl:
            kw[key] = decl[key]
    if "t_max" in decl:
        kw["t_max"] = float(decl["t_max"])
    return Space(**kw)
