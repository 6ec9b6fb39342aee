"""A claim's own names for derived quantities: ``derive = { xhat = { model = "m", quantity =
"hb_amplitude", output = "x" } }``.

A theorem compares quantities the paper derived elsewhere (``\\hat x_D < \\hat x_S``).  ``define`` on
the claim that derives one names it for the whole file; ``derive`` names it for one claim only,
straight from a model, so that the claim does not rest on how (or whether) another claim of the
file states it.  Within the claim, the declared symbol stands for the quantity; everywhere else it
stays a symbol.

Quantities (of the model's loop, in its parameters, exact):

* ``hb_frequency``: the unique closed-form positive HB frequency (:func:`.loops.frequencies`);
* ``hb_amplitude``: the HB amplitude of ``output`` (``sigma`` default, or ``x``) at that
  frequency (:func:`.loops.amplitude`); of a kind that balances at two (the dead-zone relay),
  the one ``branch`` names (``largest``, ``smallest``), in closed form, the claim's decisions
  taken where the two exist (:func:`compile_derive`'s ``conditions``, :mod:`.twobranch`).

A loop with no or several closed-form frequencies raises :class:`.loops.NoClosedForm` when the
claim is decided (the claim is UNDECIDED).

At a point (an existential statement's ``witness``) the quantities are derived at the point's
exact values: the loop's transfer function there (rational coefficients), its frequency response,
the positive zeros of the frequency equation (in radicals, else exact algebraic numbers, else --
``pi`` in the coefficients -- certified numbers, :mod:`dsm_symbolic.decision.exact.certroot`), kept where every
balance condition holds (decided by the prover at the number; a condition left open leaves the
count open); exactly one must remain.  The amplitude there is the kind's closed form at that
frequency, or, for a kind without one (saturation), the certified root of its amplitude equation
(:mod:`.hbamplitude`).  ``hurwitz =
[models]`` adds, at the point, the Routh-Hurwitz conditions of the loop's characteristic
polynomial ``det(sI - A)`` with its roots at ``s = 0`` divided out
(:func:`dsm_symbolic.analysis.stability.polynomials.loop_polynomial`, the ``hurwitz`` kind's ``loop``: a mode the transfer function
cancels is still a mode), so that a witness is also an admissible design.
"""

from __future__ import annotations

import sympy as sp

from ...errors import DsmError
from .schema import ClaimsFileError, expect, show

QUANTITIES = ("hb_frequency", "hb_amplitude")
KEYS = {"model", "quantity", "output", "branch", "values"}


def compile_derive(c, ctx, where):
    """``substitute(e)``: ``e`` with the claim's derived quantities in place of their symbols."""
    spec = c.get("derive")
    if spec is None:
        def unchanged(e, point=None, closed_first=False):
            return e

        unchanged.fixed_in = lambda e: {}
        unchanged.conditions = lambda e, strict=False: ()
        return unchanged
    expect(spec, (dict,), f"{where}.derive")
    thunks = {}
    for name, q in spec.items():
        sym, thunk = _entry(ctx, name, q, f"{where}.derive.{name}", lambda: context)
        thunks[sym] = thunk
    context = _context(c, ctx, where)
    values = {}
    N = ctx.notation

    def substitute(e, point=None, closed_first=False):
        """``e`` with each derived quantity in place of its symbol: a closed form (``point`` None),
        or the quantity derived at the exact values ``point``.  A quantity derived at values (a
        ``branch`` or ``values`` entry: a number, at its own values with ``point`` over them) puts
        the same values into the rest of ``e``, the paper's definitions expanded first (a number
        derived at values is compared with the claim at the same values, never with its symbols).
        ``closed_first``: a closed-form entry is derived in closed form, at ``point`` only where
        it has none (``between``: the quantity at each end; the caller puts the point in)."""
        if not hasattr(e, "free_symbols"):
            return e
        need = e.free_symbols & set(thunks)
        if not need:
            return e
        key = (tuple(sorted((k.name, str(v)) for k, v in (point or {}).items())), closed_first)
        fixed = {}
        for sym in need:
            own = getattr(thunks[sym], "fixed", None)
            if own is not None:
                fixed.update(own)
            if (sym, key) not in values:
                values[(sym, key)] = _derived(thunks[sym], point, closed_first)
        out = e.xreplace({s: values[(s, key)] for s in need})
        if fixed:
            out = N.expand(out, where).xreplace({**fixed, **(point or {})})
        return out

    def fixed_in(e):
        """The values at which the quantities ``e`` holds are derived as numbers (``branch`` or
        ``values`` entries; empty for closed forms)."""
        out = {}
        for sym in getattr(e, "free_symbols", set()) & set(thunks):
            out.update(getattr(thunks[sym], "fixed", None) or {})
        return out

    def conditions(e, strict=False):
        """Where the closed-form amplitudes ``e`` holds exist: the balance conditions of each
        model whose ``branch`` names one of two amplitudes (the dead-zone relay's ``4 M X/pi >=
        2 delta``), as relations in the parameters (empty for every other quantity); ``strict``:
        their interior (``>`` for ``>=``: where a derivative of the amplitudes is defined)."""
        out = []
        for sym in sorted(getattr(e, "free_symbols", set()) & set(thunks), key=str):
            out += list(getattr(thunks[sym], "conditions", lambda: ())())
        if strict:
            out = [sp.StrictGreaterThan(r.lhs, r.rhs, evaluate=False) if isinstance(r, sp.GreaterThan)
                   else r for r in out]
        return tuple(N.expand(r, where) for r in out)

    substitute.fixed_in = fixed_in
    substitute.conditions = conditions
    return substitute


def _entry(ctx, name, q, w, context):
    """``(symbol, thunk)`` of one ``derive`` entry, its keys checked (one-line errors)."""
    from . import loops as L

    sym = ctx.notation.symbols.get(name)
    if sym is None:
        raise ClaimsFileError(f"{w}: {show(name)} is not declared in [symbols]")
    expect(q, (dict,), w)
    extra = sorted(set(q) - KEYS)
    if extra:
        raise ClaimsFileError(f"{w}: unknown key {show(extra[0])} (keys: {', '.join(sorted(KEYS))})")
    for k in ("model", "quantity"):
        if k not in q:
            raise ClaimsFileError(f"{w}: missing key {k}")
        expect(q[k], (str,), f"{w}.{k}")
    if q["model"] not in ctx.models:
        raise ClaimsFileError(f"{w}.model: no model named {show(q['model'])} (models: "
                              f"{', '.join(sorted(ctx.models)) or 'none'})")
    if q["quantity"] not in QUANTITIES:
        raise ClaimsFileError(f"{w}.quantity: {show(q['quantity'])} is not one of {', '.join(QUANTITIES)}")
    output = q.get("output", "sigma")
    expect(output, (str,), f"{w}.output")
    pm = ctx.models[q["model"]]
    L.check_output(pm, output, f"{w}.output")
    if _names_an_amplitude(pm, q):  # one of two closed-form amplitudes: symbolic, as without branch
        return sym, _thunk(pm, q["quantity"], output, context, q["branch"])
    if "branch" in q or "values" in q:
        return sym, _branch_thunk(pm, q, output, ctx, w)
    return sym, _thunk(pm, q["quantity"], output, context)


def _names_an_amplitude(pm, q):
    """An ``hb_amplitude`` entry without ``values`` whose ``branch`` names one of the two
    closed-form amplitudes of its model's kind (:func:`.loops.amplitude_branches`)."""
    from ...analysis.hb.forms import AMPLITUDE_BRANCHES
    from . import loops as L

    return (q["quantity"] == "hb_amplitude" and "values" not in q and q.get("branch") in AMPLITUDE_BRANCHES
            and L.amplitude_branches(pm, L._W) is not None)


def _derived(at, point, closed_first):
    """``at(point)``, or for ``closed_first`` and a closed-form entry the closed form, and the
    quantity at ``point`` where it has none and ``point`` gives every parameter of the model."""
    from . import loops as L

    if not closed_first or getattr(at, "fixed", None) is not None or not point:
        return at(point)
    try:
        return at(None)
    except L.NoClosedForm as exc:
        left = sorted(x.name for x in L.parameters(at.model) - set(point))
        if left:
            raise L.NoClosedForm(f"{str(exc).splitlines()[0]} (and {', '.join(left)} without a value "
                                 "to derive it at)") from None
        return at(point)


def _context(c, ctx, where):
    """The claim's assumptions (``assume``) and its ``values`` as equations: the relations under
    which the sign of a derived frequency is decided (a root's sign the declarations alone may
    not settle, ``1 - 2 f tau`` for ``f < 0``)."""
    from ..modelfile.grammar import exact_number

    N = ctx.notation
    out = [N.expand(N.expr(t, f"{where}.assume[{k}]"), where) for k, t in enumerate(c.get("assume", []))]
    vals = c.get("values")
    if isinstance(vals, dict):
        for name, v in vals.items():
            sym = N.symbols.get(name)
            if sym is not None:
                out.append(sp.Eq(sym, exact_number(v, f"{where}.values.{name}")))
    return tuple(out)


def compile_hurwitz(c, ctx, where):
    """``conditions(point)``: the Routh-Hurwitz conditions of the models named in ``hurwitz``
    at the point (a list of exact relations, see the module docstring)."""
    names = c.get("hurwitz")
    if names is None:
        return lambda point: []
    expect(names, (list,), f"{where}.hurwitz")
    pms = []
    for k, name in enumerate(names):
        expect(name, (str,), f"{where}.hurwitz[{k}]")
        if name not in ctx.models:
            raise ClaimsFileError(f"{where}.hurwitz[{k}]: no model named {show(name)} (models: "
                                  f"{', '.join(sorted(ctx.models)) or 'none'})")
        pms.append(ctx.models[name])

    def conditions(point):
        from ...analysis.stability.routh import hurwitz_conditions
        from . import loops as L
        from ...analysis.stability.polynomials import loop_polynomial

        out = []
        for pm in pms:
            s = L._laplace(pm)
            P = sp.Poly(loop_polynomial(pm.linear_part()[0].xreplace(point), s), s)
            if P.free_symbols - {s}:
                raise ClaimsFileError(f"{where}.hurwitz: model {pm.name} still holds "
                                      f"{', '.join(sorted(x.name for x in P.free_symbols - {s}))} "
                                      "at the witness (give it a value)")
            if P.degree() > 0:
                out += hurwitz_conditions(P.as_expr(), s)
        return out

    return conditions


def _branch_thunk(pm, q, output, ctx, where):
    """``at(point)``: the quantity of the named branch (:mod:`.branches`) at ``point``, or, for a
    claim without one, at the entry's ``values`` over the model's example values; ``at.fixed``
    is that point, which :func:`compile_derive` puts into the rest of the claim too (a number
    derived at values is compared with the claim at the same values, never with its symbols)."""
    from ..modelfile.grammar import exact_number
    from .branches import AMPLITUDE_ONLY, amplitude_at, frequency_at, frequency_branches

    branch = q.get("branch")  # none: the one root that balances, as without values
    if branch is not None and (expect(branch, (str,), f"{where}.branch") not in frequency_branches(q["quantity"])):
        raise ClaimsFileError(f"{where}.branch: {show(branch)} is not one of "
                              f"{', '.join(frequency_branches(q['quantity']))}{AMPLITUDE_ONLY}")
    vals = expect(q.get("values", {}), (dict,), f"{where}.values")
    fixed = dict(pm.model.values)
    for name, v in vals.items():
        sym = ctx.notation.symbols.get(name)
        if sym is None:
            raise ClaimsFileError(f"{where}.values: {show(name)} is not declared in [symbols]")
        fixed[sym] = exact_number(v, f"{where}.values.{name}")

    def at(point):
        p = {**fixed, **point} if point else fixed
        if branch is None:
            return hb_at_point(pm, q["quantity"], output, p)
        if q["quantity"] == "hb_frequency":
            return frequency_at(pm, p, branch)
        return amplitude_at(pm, p, branch, output)

    at.fixed = fixed
    return at


def _thunk(pm, quantity, output, context, branch=None):
    """``at(point)``: the quantity, symbolic (``point`` None, derived once per model and
    ``context()``, the relations a root's sign is decided under) or at the point's values;
    ``branch``: which of two amplitudes (:func:`.loops.amplitude`)."""
    from . import loops as L

    def frequency():
        w = sp.Dummy("w", positive=True)
        roots = L.frequencies(pm, w, context())
        if len(roots) != 1:
            raise L.NoClosedForm(f"model {pm.name} has {len(roots)} closed-form HB frequencies")
        return roots[0]

    def at(point):
        if point and branch is not None:
            from .branches import amplitude_at

            return amplitude_at(pm, point, branch, output)
        if point:
            return hb_at_point(pm, quantity, output, point)
        got = pm.store.get("hb_values")
        if isinstance(got, tuple) and branch is None:  # the closed forms a table cell derived already
            w0, a, ax = got
            return w0 if quantity == "hb_frequency" else a if output == "sigma" else ax
        # only what is asked (the amplitude of x costs more than the rest), once per model
        key = tuple(sorted(map(str, context())))
        w0 = pm.memo(("derive", "hb_frequency", key), frequency)
        if quantity == "hb_frequency":
            return w0
        return pm.memo(("derive", quantity, output, key, branch), lambda: L.amplitude(pm, w0, output, branch))

    at.model = pm
    if branch is not None:  # where the two amplitudes exist (the balance conditions at w0)
        at.conditions = lambda: _existence(pm, pm.memo(("derive", "hb_frequency", tuple(sorted(
            map(str, context())))), frequency))
    return at


def _existence(pm, w0):
    from . import loops as L
    from .hbvariety import conditions_at

    conds = conditions_at(pm, w0)
    if conds is None:
        raise L.NoClosedForm(f"model {pm.name}: a balance condition fails at the HB frequency: no HB amplitude")
    return conds


def hb_at_point(pm, quantity, output, point):
    """The quantity of the loop at the exact values ``point`` (module docstring); the frequency
    and the amplitude of sigma are derived once per model and point; so is a failure (no exact
    value there: the same error again for the next cell, as :func:`.loops.hb_values` does)."""
    key = ("point", tuple(sorted((k.name, str(v)) for k, v in point.items())))

    def derive():
        try:
            return _hb_at_point(pm, point)
        except (DsmError, ArithmeticError, TypeError, ValueError) as exc:  # never OutOfTime
            return exc

    got = pm.memo(key, derive)
    if isinstance(got, Exception):
        raise got
    w0, a, ratio = got
    if quantity == "hb_frequency":
        return w0
    if callable(a):  # a certified root, found only when asked (a frequency cell needs none)
        a = pm.memo(key + ("a",), a)
    if output == "sigma":
        return a
    return a * pm.memo(key + ("x",), ratio)


def _hb_at_point(pm, point):
    """``(w0, amplitude of sigma, thunk of |G_x/G_sw|(i w0))`` of the loop at ``point``."""
    import dataclasses

    from ...analysis.hb import derive as hb
    from ...verdicts.registry import REFUTED, VERIFIED
    from ...decision.exact.decide import holds
    from ...decision.exact.intervals import certainly_nonreal
    from ...analysis.hb import forms as hbforms
    from ...decision.exact.ratfunc import cancel
    from . import loops as L

    s, w = L._laplace(pm), sp.Dummy("w", positive=True)
    nl = pm.nonlinearity
    nl = dataclasses.replace(nl, **{f.name: getattr(nl, f.name).xreplace(point)
                                    for f in dataclasses.fields(nl)
                                    if isinstance(getattr(nl, f.name), sp.Expr)})
    G = L.tf_at(pm, point)
    if G.free_symbols - {s}:
        raise ClaimsFileError(f"model {pm.name} still holds "
                              f"{', '.join(sorted(x.name for x in G.free_symbols - {s}))} at the witness "
                              "(give it a value)")
    X, Y = hb.frequency_response(G, s, w)
    m = cancel(X**2 + Y**2)
    try:
        E = hbforms.frequency_equation(nl, X, Y, m, w)
        conds = hbforms.balance_conditions(nl, X, Y, m, w)
        roots, _ = hb.positive_roots(E, w, numeric=True)
    except (KeyError, ValueError) as exc:
        raise L.NoClosedForm(f"model {pm.name} at the witness: {str(exc).splitlines()[0]}") from None
    # a root in radicals that a ball proves non-real (a cubic's complex pair, Cardano's form) is
    # no frequency: dropped before its conditions, whose evaluation SymPy cannot finish
    roots = [r for r in roots if not (r.has(sp.I) and certainly_nonreal(r))]
    keep = []
    for r in roots:
        # each balance condition decided at the root (a number): a root is kept when every one
        # holds, dropped when one fails; one left open leaves the count open
        verdicts = [holds(cd.xreplace({w: r}), ()).verdict for cd in conds]
        if all(v is VERIFIED for v in verdicts):
            keep.append(r)
        elif REFUTED not in verdicts:
            raise L.NoClosedForm(f"model {pm.name} at the witness: a balance condition at the root "
                                 f"{sp.N(r, 12)} is not decided")
    if len(keep) != 1:
        raise L.NoClosedForm(f"model {pm.name} has {len(keep)} HB frequencies at the witness")
    w0 = keep[0]

    def ratio():
        # the same fundamental drives x: |G_x(i w0)| / |G_sw(i w0)|
        Gx = L.tf_at(pm, point, "x")
        return sp.sqrt(cancel(hb.magnitude_squared(Gx, s, w) / m).xreplace({w: w0}))

    a = hbforms.amplitude(nl, X, Y, m, w)
    if a is None and hbforms.amplitude_branches(nl, X, Y, m, w) is not None:
        def unnamed():  # two amplitudes: the claim must say which (branch)
            return L.pick_branch(pm, None)

        return w0, unnamed, ratio
    if a is None:  # the root of the amplitude equation at w0, certified (:mod:`.hbamplitude`)
        from .hbamplitude import certified_amplitude

        def root():
            return certified_amplitude(nl, X.xreplace({w: w0}), m.xreplace({w: w0}),
                                       f"model {pm.name} at the witness")

        return w0, root, ratio
    return w0, a.xreplace({w: w0}), ratio
