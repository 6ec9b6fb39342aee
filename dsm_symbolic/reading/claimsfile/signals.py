"""The paper's own names for a model's states and signals, and the equations it prints in them.

``[models.NAME] signals = { x1 = "x1", x2 = "x'", ua = "actuator_output", u = "u" }`` maps
declared symbols (the paper's names: ``x_1``, ``u_a``, with their ``latex``) onto the model's
signals, each a linear form in the model's states ``w`` and the switching element's output
``n`` (``w' = A w + B n``, the model's linear part with ``B = B_eff``):

* a state, by the model file's name (``x`` or ``x1 .. xn`` of an ``[smc]`` plant, ``xi1 ..`` of
  its actuator, ``z`` of a dynamic manifold, ``w1 .. wn`` of a ``[loop]`` given by ``A, B,
  C``); only of a block given by matrices (or the manifold), since the states of a transfer
  function are those of the model file's realization, not the paper's;
* ``sigma`` (``C w``: the sliding variable, the switch's input), ``x`` (the plant's output,
  ``C_x w``), ``u`` (the control input: an ``[smc]`` model's control law, the reaching law solved
  for ``u`` with ``n = sign(sigma)`` for the relay; a ``[loop]``'s input ``u = -n``),
  ``actuator_output`` (an ``[smc]`` model's plant input: the actuator's output, or ``u`` without
  actuator), ``switch`` (``n`` itself);
* any of these followed by primes, its time derivatives (``"x'"``, ``"x1''"``): ``c (A w + B
  n)`` for ``c w``, while the signal holds no ``n`` (the derivative of the switch is no signal).

``model_equation`` with ``quantity = "equation"`` decides every equation of the location
(``\\dot x_1 = x_2``, ``u = -k\\,\\mathrm{sign}(\\sigma)``, ``\\dot u_a = (u - u_a)/\\mu``): both sides
with the mapped names replaced by their forms, and, for a relay, ``sign(r sigma)`` by
``sign(r) n/M`` (``r`` of known sign, ``M`` the relay's amplitude), must be the same linear
form in ``w`` and ``n`` for all parameters (VERIFIED), else REFUTED with a point: the forms then
differ at some state (any initial state is allowed) with ``sigma > 0``.  Every other symbol must
be a parameter of the model (a one-line error otherwise); a sign of anything but a multiple of
``sigma``, or a sign with a switch that is no relay, leaves the claim UNDECIDED.  A twisting
element (``n = c1 sign(sigma) + c2 sign(sigma')``) is the exception: its two signs are
variables of their own (:func:`_twisting_switches`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp

from ...errors import DsmError
from .schema import ClaimsFileError, expect, show

SIGNALS = ("sigma", "x", "u", "actuator_output", "switch")
_VALUE = re.compile(r"([A-Za-z][A-Za-z0-9_]*)('*)\Z")


@dataclass
class Signals:
    """A model's signals as linear forms in the states ``w`` (Dummies) and the switch ``n``."""

    forms: dict      # declared Symbol -> form
    w: tuple
    n: sp.Dummy
    sigma: sp.Expr
    relay: object    # the relay's amplitude M, or None (the switch is no relay)
    kind: str = "relay"  # the switching element's kind (the model's nonlinearity)
    twisting: tuple = None  # (c1, c2, sigma', n1, n2) of a twisting element, n = c1 n1 + c2 n2


def state_names(pm, table):
    """``(names, realized)``: the model's state names and those of a transfer function's
    realization (no meaning in the paper)."""
    model = pm.model
    if model.form == "smc":
        loop = model.composed()
        names = [x.name for x in loop.states]
        realized = set()
        smc = table.get("smc", {})
        for role, blk in (("plant", loop.plant), ("actuator", loop.actuator)):
            raw = smc.get(role)
            if blk is not None and (isinstance(raw, str) or (isinstance(raw, dict) and "transfer_function" in raw)):
                realized |= {x.name for x in blk.states}
        return names, realized
    n = model.loop_A.rows
    names = [f"w{k + 1}" for k in range(n)]
    return names, (set(names) if "transfer_function" in table.get("loop", {}) else set())


def _base_forms(pm, W, n):
    """``{signal name: form}`` of the model (module docstring), states included."""
    model = pm.model
    A, B, C, Cx = pm.linear_part()
    wv = sp.Matrix(W)
    out = {"sigma": (C * wv)[0], "switch": n}
    if getattr(model, "x_defined", True):
        out["x"] = (Cx * wv)[0]
    if model.form == "smc":
        loop = model.composed()
        to_w = dict(zip(loop.states, W))
        out["u"] = sp.expand(loop.control_law.xreplace({sp.sign(sp.Symbol("sigma")): n}).xreplace(to_w))
        act = loop.actuator
        out["actuator_output"] = (sp.expand((act.C * sp.Matrix(act.states))[0].xreplace(to_w))
                                  if act is not None else out["u"])
        states = {x.name: w for x, w in zip(loop.states, W)}
    else:
        out["u"] = -n
        states = {f"w{k + 1}": w for k, w in enumerate(W)}
    # a signal's name is that signal (a one-state plant's x is its output)
    return {**states, **out}, (A, B)


def _derivative(f, W, n, AB, where):
    A, B = AB
    if sp.diff(f, n) != 0:
        raise ClaimsFileError(f"{where}: the signal holds the switch's output, whose derivative is no signal")
    grad = sp.Matrix([[sp.diff(f, w) for w in W]])
    return sp.expand((grad * (A * sp.Matrix(W) + B * n))[0])


def read_signals(pm, table, notation):
    """The model's ``signals`` table read (one-line errors), or None without one."""
    raw = table.get("signals")
    if raw is None:
        return None
    where = f"models.{pm.name}.signals"
    expect(raw, (dict,), where)
    try:
        names, realized = state_names(pm, table)
    except DsmError as exc:
        raise ClaimsFileError(f"{where}: {str(exc).splitlines()[0]}") from None
    W = tuple(sp.Dummy(f"w_{x}", real=True) for x in names)
    n = sp.Dummy("n", real=True)
    base, AB = _base_forms(pm, W, n)
    forms = {}
    for key, value in raw.items():
        w = f"{where}.{show(key)}"
        sym = notation.symbols.get(key)
        if sym is None:
            raise ClaimsFileError(f"{w}: {show(key)} is not declared in [symbols] (declare the paper's name)")
        expect(value, (str,), w)
        m = _VALUE.match(value.strip())
        if m is None or m.group(1) not in base:
            raise ClaimsFileError(f"{w}: {show(value)} is not a signal of model {pm.name} (one of "
                                  f"{', '.join([s for s in SIGNALS if s in base] + names)}, primes for derivatives)")
        if m.group(1) in realized and m.group(1) not in SIGNALS:
            raise ClaimsFileError(f"{w}: {m.group(1)} is a state of the model file's realization of a "
                                  "transfer function, not the paper's: map an output (x, sigma, u, "
                                  "actuator_output) or its derivatives, or give the block as A, B, C")
        f = base[m.group(1)]
        for _ in m.group(2):
            f = _derivative(f, W, n, AB, w)
        forms[sym] = f
    nl = pm.nonlinearity
    relay = nl.amplitude if nl.kind == "relay" else None
    return Signals(forms, W, n, base["sigma"], relay, nl.kind, _twisting(nl, base["sigma"], W, n, AB))


def _twisting(nl, sigma, W, n, AB):
    """``(c1, c2, sigma', n1, n2)`` of a twisting element (``n = c1 sign(sigma) + c2
    sign(sigma')``, ``n1``, ``n2`` the two signs), or None: another element, or a loop whose
    ``sigma'`` holds the switch (relative degree 1: no twisting law to compare with)."""
    if nl.kind != "twisting" or nl.c1 is None or nl.c2 is None:
        return None
    A, B = AB
    grad = sp.Matrix([[sp.diff(sigma, w) for w in W]])
    if any(sp.simplify(x) != 0 for x in grad * B):
        return None
    dsigma = sp.expand((grad * A * sp.Matrix(W))[0])
    return nl.c1, nl.c2, dsigma, sp.Dummy("n1", real=True), sp.Dummy("n2", real=True)


def _switches(e, sig):
    """``e`` with ``sign(r sigma)`` replaced by ``sign(r) n/M``, or a reason it cannot be."""
    if sig.twisting is not None:
        return _twisting_switches(e, sig)
    for atom in sorted(e.atoms(sp.sign), key=sp.default_sort_key):
        arg = atom.args[0]
        if not (arg.free_symbols & set(sig.w)):
            continue
        r = sp.cancel(arg / sig.sigma)
        if r.free_symbols & (set(sig.w) | {sig.n}):
            return None, f"{sp.sstr(atom)[:40]} switches on another signal than the model's sigma"
        if sig.relay is None:
            return None, (f"the model's switch is a {sig.kind} element, not a relay: an equation with "
                          "a sign of the model's signals is decided only for a relay (n = M sign(sigma)); the "
                          "element's law is the model's [nonlinearity], and an equation in its output "
                          "(the paper's name mapped to \"switch\") is decided as written")
        if r.is_positive is not True and r.is_negative is not True:
            return None, f"the sign of {sp.sstr(r)[:40]} in {sp.sstr(atom)[:40]} is not settled by the declarations"
        e = e.xreplace({atom: (1 if r.is_positive else -1) * sig.n / sig.relay})
    return e, None


def _twisting_switches(e, sig):
    """``e`` of a twisting model with ``sign(r sigma)`` replaced by ``sign(r) n1``, ``sign(r
    sigma')`` by ``sign(r) n2`` and the switch's output ``n`` by ``c1 n1 + c2 n2``: a linear form in
    the states and the two signs.  Two such forms that differ differ at some state: ``sigma`` and
    ``sigma'`` are independent forms (checked where a refutation is made,
    :func:`independent_switches`), so every pair of signs holds on an open cone of states, and
    scaling a state keeps its signs."""
    c1, c2, dsigma, n1, n2 = sig.twisting
    for atom in sorted(e.atoms(sp.sign), key=sp.default_sort_key):
        arg = atom.args[0]
        if not (arg.free_symbols & set(sig.w)):
            continue
        for form, nk in ((sig.sigma, n1), (dsigma, n2)):
            r = sp.cancel(arg / form)
            if not (r.free_symbols & (set(sig.w) | {sig.n})):
                break
        else:
            return None, f"{sp.sstr(atom)[:40]} switches on another signal than the model's sigma and sigma'"
        if r.is_positive is not True and r.is_negative is not True:
            return None, f"the sign of {sp.sstr(r)[:40]} in {sp.sstr(atom)[:40]} is not settled by the declarations"
        e = e.xreplace({atom: (1 if r.is_positive else -1) * nk})
    return sp.expand(e.xreplace({sig.n: c1 * n1 + c2 * n2})), None


def independent_switches(sig, point):
    """Are ``sigma`` and ``sigma'`` of a twisting model independent linear forms at ``point``
    (the parameters' values), exactly?"""
    _c1, _c2, dsigma, _n1, _n2 = sig.twisting
    rows = [[sp.diff(f, w).xreplace(point) for w in sig.w] for f in (sig.sigma, dsigma)]
    return sp.Matrix(rows).rank(simplify=True) == 2


def signals_of(ctx, c, where):
    """``(model, its Signals)`` of a claim that writes the model's signals in the paper's names."""
    pm = ctx.models[c["model"]]
    if pm.signals is None:
        raise ClaimsFileError(f"{where}: model {pm.name} declares no signals (give [models.{pm.name}] "
                              "signals = {{ paper name = \"model signal\" }})")
    return pm, pm.signals


def signal_equation(c, ctx, loc, where, assume):
    """``model_equation`` with ``quantity = "equation"`` (module docstring)."""
    from ...verdicts.registry import REFUTED, UNDECIDED, Outcome
    from ...decision.exact.decide import equal
    from . import loops as L
    from .compiled import Compiled, explain, no_undefined

    N = ctx.notation
    pm, sig = signals_of(ctx, c, where)
    pairs = []
    for ch in loc.chains:
        if not ch.relations or any(r != "=" for r in ch.relations):
            raise ClaimsFileError(f"{where}: an equation a = b of the model's signals, not {show(ch.latex)}")
        for a, b in zip(ch.parts, ch.parts[1:]):
            a, b = no_undefined(a, where, N.functions), no_undefined(b, where, N.functions)
            if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):  # row by row
                if not (isinstance(a, sp.MatrixBase) and isinstance(b, sp.MatrixBase) and a.shape == b.shape):
                    raise ClaimsFileError(f"{where}: the two sides of {show(ch.latex[:60])} differ in shape")
                pairs += list(zip(a, b))
            else:
                pairs.append((a, b))
    allowed = set(sig.forms) | set(L.parameters(pm))
    for a, b in pairs:
        extra = sorted(x.name for x in (N.expand(a, where).free_symbols | N.expand(b, where).free_symbols) - allowed)
        if extra:
            raise ClaimsFileError(f"{where}: {extra[0]} is neither a signal in [models.{pm.name}] signals "
                                  f"nor a parameter of model {pm.name} (map it, or write the model's parameter)")

    def decide(ctx):
        sides = []
        for e in (x for pair in pairs for x in pair):
            got, why = _switches(sp.expand(N.expand(e, where).xreplace(sig.forms)), sig)
            if got is None:
                return Outcome(UNDECIDED, "signals of the model", why=why)
            sides.append(got)
        P, D = sides[0::2], sides[1::2]
        p, d = (P[0], D[0]) if len(P) == 1 else (sp.Matrix(P), sp.Matrix(D))
        out = explain(equal(p, d, assume(ctx), why=f"the same linear form in the states of model {pm.name}"),
                      f"not an equation of model {pm.name}")
        if out.verdict is REFUTED and sig.twisting is not None:
            point = {x: v for x, v in (out.counterexample or {}).items()} if isinstance(out.counterexample, dict) else None
            syms = {x.name: x for x in L.parameters(pm)}
            at = {syms[k]: sp.Rational(v) if isinstance(v, (int, str)) else v for k, v in (point or {}).items()
                  if k in syms}
            if point is None or not independent_switches(sig, at):
                return Outcome(UNDECIDED, "signals of the model", p, d, why=(
                    "the printed law differs from the twisting element's as a form in the states and the "
                    "two signs, but sigma and sigma' are not shown independent at the point, so the "
                    f"difference may never show [as read: {out.why}]"))
            out.why = (f"not an equation of model {pm.name}: as forms in its states and the twisting "
                       f"element's signs (n1 = sign(sigma), n2 = sign(sigma')) the left side is "
                       f"{sp.sstr(p)[:60]} and the right side {sp.sstr(d)[:60]}; sigma and sigma' are "
                       "independent there, so every pair of signs occurs")
        return out

    return Compiled(decide, f"equation of the signals of model {pm.name}: {loc.latex[:80]}")


def _on_manifold(f, sig, assume):
    """Outcome of "``f = 0`` is the manifold ``sigma = 0``": ``f`` a nonzero constant multiple of
    ``sigma`` (a linear form's zero set is a hyperplane through 0, the same as ``sigma``'s only
    for a multiple of it)."""
    from ...verdicts.registry import REFUTED, UNDECIDED, VERIFIED, Outcome
    from ...decision.exact.decide import holds

    W = set(sig.w)
    poly = sp.Poly(f, *sig.w) if f.free_symbols & W else None
    if poly is not None and poly.total_degree() > 1:
        return Outcome(UNDECIDED, "signals of the model",
                       why=f"{sp.sstr(f)[:60]} = 0 is not linear in the states")
    r = sp.cancel(f / sig.sigma)
    if r.free_symbols & W:
        return Outcome(REFUTED, "exact", f, None,
                       why=f"{sp.sstr(f)[:60]} = 0 is not sigma = {sp.sstr(sig.sigma)[:60]} = 0: "
                           "no constant multiple of it, so some state lies on one and not the other")
    if r.is_number:  # a number: nonzero or not, exactly
        out = Outcome(VERIFIED if r != 0 else REFUTED, "exact: a constant multiple of sigma", f, sig.sigma, why="")
    else:
        out = holds(sp.Ne(r, 0), assume)
    # the identity it rests on: the printed form is r times sigma
    out.paper, out.derived = f, sp.Mul(r, sig.sigma, evaluate=False)
    out.why = f"the printed equation is ({sp.sstr(r)[:40]}) sigma = 0" + (f"; {out.why}" if out.why else "")
    return out


def manifold_equation(c, ctx, loc, where, assume):
    """``model_equation`` with ``quantity = "manifold"``: the printed equation of the model's
    states (in the paper's names, ``signals``: ``z_0 = x_0`` with ``z0 = "z"``, ``x0 = "x"``) says
    that they lie on the sliding manifold ``sigma = 0``, for all parameters of the model (a model
    with the paper's values fixed for a statement at them)."""
    from ...verdicts.registry import UNDECIDED, Outcome
    from . import loops as L
    from .compiled import Compiled, no_undefined

    N = ctx.notation
    pm, sig = signals_of(ctx, c, where)
    if len(loc.chains) != 1 or loc.chains[0].relations != ["="]:
        raise ClaimsFileError(f"{where}: one equation a = b of the model's states, not {show(loc.latex[:60])}")
    a, b = (no_undefined(N.expand(e, where), where, N.functions) for e in loc.chains[0].parts)
    extra = sorted(x.name for x in (a.free_symbols | b.free_symbols) - set(sig.forms) - set(L.parameters(pm)))
    if extra:
        raise ClaimsFileError(f"{where}: {extra[0]} is neither a signal in [models.{pm.name}] signals "
                              f"nor a parameter of model {pm.name} (map it, or write the model's parameter)")

    def decide(ctx):
        f = sp.expand((a - b).xreplace(sig.forms))
        if f.has(sig.n):
            return Outcome(UNDECIDED, "signals of the model", why="the equation holds the switch's output")
        return _on_manifold(f, sig, assume(ctx))

    return Compiled(decide, f"the sliding manifold of model {pm.name}: {loc.latex[:80]}")
