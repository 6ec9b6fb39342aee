"""State equations as a paper prints them (kind ``state_space``): a block's or the loop's
``\\dot w = A w + B u`` (and ``y = C w``), each row of a matrix equation an equation of its own,
against the model's plant, actuator or partially closed loop.

``part`` says which: ``plant`` (``\\dot x = A_p x + B_p u``, ``y = C_p x``, ``u`` the plant's
input), ``actuator`` (``\\dot\\xi = A_a \\xi + B_a u_a``, ``u = C_a \\xi``) of an ``[smc]`` model, or
``loop`` (default): the partially closed loop ``dsm analyze`` composes, ``\\dot w = A w + B_eff
u_HB``, ``sigma = C w`` (``output = "x"``: ``x = C_x w``), the switch's output ``u_HB`` in place of
``sign(sigma)`` (for ``[smc]`` the gain ``-K`` is inside ``B_eff``); a ``[loop]`` model's own
``w' = A w + B u`` (its input ``u = -n(sigma)``).

The printed states are declared symbols named as the model's states (``x``, ``xi1``, ``z``,
``w1``), or mapped onto them by the model's ``signals``; ``\\dot x`` is the symbol ``xdot`` (the
reader's name: a declared name ending in ``dot`` whose stem is a state).  They are taken in the
printed order, so a permuted state vector is compared with the matching permutation of the
model's matrices; every state of the part must be printed once.  The input is the one symbol of
the state equations that is neither a state nor a parameter of the model.  A row whose left side
is no derivative is the output equation; its left side is the paper's name for the output.

Each printed right side, states and input replaced, must equal the model's row for all
parameters (VERIFIED), else REFUTED with the first differing entry and a point.  A state of a
block given as a transfer function is the model file's realization, not the paper's: such a
part is a one-line error (give the block as ``A, B, C``).
"""

from __future__ import annotations

import sympy as sp

from ...errors import DsmError
from .compiled import Compiled, explain, no_undefined
from .schema import ClaimsFileError, show

PARTS = ("plant", "actuator", "loop")


def _part(pm, part, output, where):
    """``(state names, A, B, C)`` of the part, ``C`` the row of its output."""
    model = pm.model
    if part != "loop" and model.form != "smc":
        raise ClaimsFileError(f"{where}.part: {part} is a block of an [smc] model; model {pm.name} "
                              "is a [loop] (part = \"loop\")")
    if part == "loop":
        A, B, C, Cx = pm.linear_part()
        if model.form != "smc":  # a [loop] as its file gives it: w' = A w + B u, u = -n(sigma)
            A, B = model.loop_A, model.loop_B
        if output not in ("sigma", "x"):
            raise ClaimsFileError(f"{where}.output: {show(output)} is not sigma or x")
        if output == "x" and not getattr(model, "x_defined", True):
            raise ClaimsFileError(f"{where}.output: model {pm.name} defines no x")
        names = ([x.name for x in model.composed().states] if model.form == "smc"
                 else [f"w{k + 1}" for k in range(A.rows)])
        return names, A, B, (Cx if output == "x" else C)
    loop = model.composed()
    blk = loop.plant if part == "plant" else loop.actuator
    if blk is None:
        raise ClaimsFileError(f"{where}.part: model {pm.name} has no actuator")
    return [x.name for x in blk.states], blk.A, blk.B, blk.C


def _state_symbols(ctx, pm, names, where):
    """``{declared symbol: state index}``: by name, or through the model's ``signals``."""
    out = {}
    for k, n in enumerate(names):
        if n in ctx.notation.symbols:
            out[ctx.notation.symbols[n]] = k
    sig = pm.signals
    if sig is not None:  # its states are Dummies named w_<state>
        for sym, form in sig.forms.items():
            if form in sig.w and form.name[2:] in names:
                out.setdefault(sym, names.index(form.name[2:]))
    return out


def _equations(loc, where, N):
    """The scalar equations of the location: a matrix equation row by row."""
    eqs = []
    for ch in loc.chains:
        if ch.relations != ["="]:
            raise ClaimsFileError(f"{where}: a state equation a = b, not {show(ch.latex[:60])}")
        a, b = ch.parts
        a, b = no_undefined(a, where, N.functions), no_undefined(b, where, N.functions)
        if isinstance(a, sp.MatrixBase) != isinstance(b, sp.MatrixBase) or (
                isinstance(a, sp.MatrixBase) and a.shape != b.shape):
            raise ClaimsFileError(f"{where}: the two sides of {show(ch.latex[:60])} differ in shape")
        pairs = zip(a, b) if isinstance(a, sp.MatrixBase) else [(a, b)]
        eqs += [(x, N.expand(y, where)) for x, y in pairs]
    return eqs


def _classify(eqs, states, names, part, where):
    """``(rows, output)``: ``[(state index, printed side)]`` in printed order, and the output
    equation's printed side (or None)."""
    by_name = {s.name: k for s, k in states.items()}
    rows, output = [], None
    for lhs, rhs in eqs:
        if not isinstance(lhs, sp.Symbol):
            raise ClaimsFileError(f"{where}: left side {show(sp.sstr(lhs)[:40])} is neither a state's "
                                  "derivative nor an output")
        if lhs.name.endswith("dot") and lhs.name[:-3] in by_name:
            rows.append((by_name[lhs.name[:-3]], rhs))
        elif lhs.name.endswith("dot") and len(lhs.name) > 3:
            raise ClaimsFileError(f"{where}: {lhs.name[:-3]} is not a state of the {part} "
                                  f"({', '.join(names)}; map the paper's name in signals)")
        elif lhs in states:
            raise ClaimsFileError(f"{where}: {lhs.name} = ... sets a state; the output equation's left "
                                  "side is the paper's name for the output (output = sigma or x)")
        elif output is None:
            output = rhs
        else:
            raise ClaimsFileError(f"{where}: two output equations ({lhs.name} is no state's derivative)")
    return rows, output


def _check_rows(rows, names, where):
    got = [k for k, _ in rows]
    missing = [names[k] for k in range(len(names)) if k not in got]
    twice = sorted({names[k] for k in got if got.count(k) > 1})
    if twice or missing:
        raise ClaimsFileError(f"{where}: the state equations must give each state of the part once "
                              f"({', '.join(names)}): " + (f"{twice[0]} twice" if twice else
                                                           f"no equation for {missing[0]}"))


def _input(rows, output, states, params, where):
    """The one symbol of the printed sides that is neither a state nor a parameter."""
    seen = set()
    for e in [r for _, r in rows] + ([output] if output is not None else []):
        seen |= e.free_symbols
    extra = sorted(seen - set(states) - set(params), key=lambda x: x.name)
    if len(extra) > 1:
        raise ClaimsFileError(f"{where}: {extra[0].name} and {extra[1].name} are neither states of the "
                              "part nor parameters of the model (one input, the others mapped in signals)")
    return extra[0] if extra else None


def state_space(c, ctx, loc, where, assume):
    """The printed state equations against the model's part (module docstring)."""
    from ...decision.exact.decide import equal
    from . import loops as L
    from .signals import state_names

    pm = ctx.models[c["model"]]
    part, output = c.get("part", "loop"), c.get("output", "sigma")
    if part not in PARTS:
        raise ClaimsFileError(f"{where}.part: {show(part)} is not one of {', '.join(PARTS)}")
    try:
        names, A, B, C = _part(pm, part, output, where)
        _, realized = state_names(pm, ctx.spec.models[pm.name])
    except DsmError as exc:
        if isinstance(exc, ClaimsFileError):
            raise
        raise ClaimsFileError(f"{where}.model: {str(exc).splitlines()[0]}") from None
    if set(names) & realized:
        raise ClaimsFileError(f"{where}: the states {', '.join(sorted(set(names) & realized))} are the model "
                              "file's realization of a transfer function, not the paper's: give the "
                              "block as A, B, C")
    states = _state_symbols(ctx, pm, names, where)
    rows, out_side = _classify(_equations(loc, where, ctx.notation), states, names, part, where)
    _check_rows(rows, names, where)
    u = _input(rows, out_side, states, L.parameters(pm), where)
    # the model's rows in the paper's own names: each state the symbol printed for it (the first,
    # if two names map onto one), the input the printed one
    W = [None] * len(names)
    for s, k in states.items():
        W[k] = W[k] or s
    one = {s: W[k] for s, k in states.items()}
    n = u if u is not None else sp.Dummy("u", real=True)
    wv = sp.Matrix(W)
    derived = [sp.expand((A[k, :] * wv)[0] + B[k, 0] * n) for k, _ in rows]
    printed = [r.xreplace(one) for _, r in rows]
    if out_side is not None:
        derived.append(sp.expand((C * wv)[0]))
        printed.append(out_side.xreplace(one))
    what = f"the {part} of model {pm.name}" if part != "loop" else f"the partially closed loop of model {pm.name}"

    def decide(ctx):
        # one equation (x' = u) as the scalar it is, several as one column (the first differing
        # entry named)
        p, d = (printed[0], derived[0]) if len(printed) == 1 else (sp.Matrix(printed), sp.Matrix(derived))
        out = explain(equal(p, d, assume(ctx), why=f"row by row {what}"), f"not {what}")
        if part != "loop" and str(out.verdict) == "VERIFIED":
            s = ctx.notation.laplace
            tf = sp.factor(sp.cancel((C * (s * sp.eye(A.rows) - A).inv() * B)[0]))
            out.extra = dict(out.extra or {}, transfer_function=str(tf))
            out.why = f"{out.why}; its transfer function {sp.sstr(tf)}"
        return out

    return Compiled(decide, f"state equations of {what}")


STATE_KINDS = {"state_space": state_space}
