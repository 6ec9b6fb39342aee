"""A loop printed as differential equations in the paper's own names, drafted with its matrices.

The paper prints

* a plant: a linear equation of a state ``theta`` and its derivatives (``\\dot\\theta``,
  ``\\ddot\\theta``) driven by a signal ``u_a`` (``\\ddot\\theta = b\\,u_a``);
* an actuator: a linear equation of ``u_a`` and its derivatives driven by the control ``v``
  (``\\ddot u_a + 2\\zeta\\varpi_n\\dot u_a + \\varpi_n^2 u_a = \\varpi_n^2 v``);
* a sliding variable, linear in ``theta`` and its derivatives below the plant's order
  (``\\varsigma = \\dot\\theta + c\\theta``);
* the switching law on it, ``v = -M\\,\\mathrm{sgn}(\\varsigma)``: the relay alone, no
  equivalent control (what an ``[smc]`` model would compose).

Plant and actuator without zeros (constant numerators) have the states of their outputs and
their derivatives, ``w = (theta, theta', .., u_a, u_a', ..)``, so the loop is a ``[loop]``
model with ``A, B, C`` (``C`` the sliding variable's row) and ``C_x`` (``theta``), closed as
``v = -n(varsigma)``.  Each equation is the model's definition (:func:`defining_equation`
drafts a claim on it as not checked); a printed transfer function of the loop is a check.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

S = sp.Symbol("s")


@dataclass
class OdeLoop:
    """What the equations give: names, blocks, law and manifold, each with its item."""

    state: str           # theta
    plant: sp.Expr       # X/Y
    middle: str          # u_a, the plant's input and the actuator's output
    actuator: sp.Expr    # Y/V
    control: str         # v
    gain: sp.Expr        # M
    sliding: str         # varsigma
    row: list            # the sliding variable's coefficients of theta, theta', ..
    items: dict          # role -> item ("plant", "actuator", "manifold", "control law")


def _equations(sc):
    for it in sc.paper.items:
        ch = it.chain
        if ch is not None and ch.relations == ["="] and len(ch.parts) == 2 \
                and all(isinstance(p, sp.Expr) for p in ch.parts):
            yield it, ch.parts[0], ch.parts[1]


def _switching_law(sc):
    """``v = -M sign(s)``: ``(item, v, M, s)`` of the one such law, else None."""
    found = []
    for it, lhs, rhs in _equations(sc):
        signs = rhs.atoms(sp.sign)
        if not isinstance(lhs, sp.Symbol) or "dot" in str(lhs) or len(signs) != 1:
            continue
        (sg,) = signs
        sig = sg.args[0]
        gain = sp.simplify(-rhs / sg)
        if isinstance(sig, sp.Symbol) and gain.free_symbols and not gain.has(sig) and not gain.has(lhs):
            found.append((it, str(lhs), gain, str(sig)))
    return found[0] if len(found) == 1 else None


def _derivatives(x):
    """The reader's names of ``x, x', x''`` (``\\dot u_a`` is ``udot_a``), each a list of spellings."""
    from .models import _dots

    (d1, d1b), (d2, d2b) = _dots(x)
    return [[x], [d1, d1b], [d2, d2b]]


def _row(rhs, x, order):
    """The coefficients of ``x, x', .., x^(order-1)`` of a linear form ``rhs`` in them (None if
    ``rhs`` holds anything else of a signal, or none of them)."""
    e = sp.expand(rhs)
    groups = [sorted({sp.Symbol(n) for n in spell}, key=str) for spell in _derivatives(x)[:order]]
    row = [sp.Add(*(e.coeff(s) for s in g)) for g in groups]
    rest = sp.expand(e - sum(e.coeff(s) * s for g in groups for s in g))
    if rest != 0 or any(c.has(*[s for g in groups for s in g]) for c in row) \
            or any("dot" in str(s) for c in row for s in c.free_symbols):
        return None
    return row if any(c != 0 for c in row) else None


def read_loop(sc):
    """The :class:`OdeLoop` of a paper's equations, or None when they are not such a loop."""
    from .models import _transfer

    law = _switching_law(sc)
    if law is None:
        return None
    law_it, v, gain, sig = law
    eqs = list(_equations(sc))
    for act_it, lhs, rhs in eqs:
        e = lhs - rhs
        if sp.Symbol(v) not in e.free_symbols:
            continue
        outs = {str(x) for x in e.free_symbols} - {v} - {str(x) for x in gain.free_symbols}
        for y in sorted(outs):
            act = _transfer(e, y, v)
            if act is None or "dot" in y:
                continue
            found = _plant(eqs, y, sig, act_it)
            if found is not None:
                (plant_it, x, plant), (man_it, row) = found
                return OdeLoop(x, plant, y, act, v, gain, sig, row, {
                    "plant": plant_it, "actuator": act_it, "manifold": man_it, "control law": law_it})
    return None


def _plant(eqs, y, sig, act_it):
    """``((item, x, X/Y), (item, row))``: the plant driven by ``y`` and the sliding variable ``sig``
    defined in its state, or None."""
    from .models import _transfer

    for it, lhs, rhs in eqs:
        e = lhs - rhs
        if it is act_it or sp.Symbol(y) not in e.free_symbols:
            continue
        bases = {n.replace("ddot", "").replace("dot", "") for n in map(str, e.free_symbols) if "dot" in n}
        for x in sorted(bases - {y}):
            tf = _transfer(e, x, y)
            if tf is None:
                continue
            order = sp.degree(sp.fraction(sp.cancel(tf))[1], S)
            for man_it, mlhs, mrhs in eqs:
                if mlhs == sp.Symbol(sig):
                    row = _row(mrhs, x, order)
                    if row is not None:
                        return (it, x, tf), (man_it, row)
    return None


def _companion(tf):
    """``(A, b)`` of ``k/den(s)`` in the coordinates ``y, y', ..``: ``y^(n) = -a y - .. + b u``
    (None when ``tf`` has zeros)."""
    num, den = sp.fraction(sp.cancel(tf))
    if num.has(S):
        return None
    p = sp.Poly(den, S)
    n, lead = p.degree(), p.LC()
    a = [sp.cancel(c / lead) for c in reversed(p.all_coeffs())]
    A = sp.zeros(n, n)
    for i in range(n - 1):
        A[i, i + 1] = 1
    for j in range(n):
        A[n - 1, j] = -a[j]
    return A, sp.cancel(num / lead)


def matrices(loop):
    """``{A, B, C, C_x}`` of the loop in ``w = (x, x', .., y, y', ..)``, input ``v``; None when a
    block has zeros (its states would be no derivatives of its output)."""
    plant, act = _companion(loop.plant), _companion(loop.actuator)
    if plant is None or act is None:
        return None
    (Ap, bp), (Aa, ba) = plant, act
    n, m = Ap.rows, Aa.rows
    A = sp.zeros(n + m, n + m)
    A[:n, :n], A[n:, n:] = Ap, Aa
    A[n - 1, n] = bp
    B = sp.zeros(n + m, 1)
    B[n + m - 1, 0] = ba
    C = sp.zeros(1, n + m)
    for k, c in enumerate(loop.row):
        C[0, k] = c
    Cx = sp.zeros(1, n + m)
    Cx[0, 0] = 1
    return {"A": A, "B": B, "C": C, "C_x": Cx}


def signals(loop, order):
    """The ``signals`` table naming the model's states in the paper's names (a hint for whoever
    checks these equations against another source)."""
    out = {}
    for base, first in ((loop.state, 1), (loop.middle, order + 1)):
        for k, spell in enumerate(_derivatives(base)):
            out[spell[-1]] = f"w{first}" + "'" * k
    out[loop.control], out[loop.sliding] = "u", "sigma"
    return out


def _on_the_state(m):
    """A relay model :mod:`.models` read with the default manifold ``sigma = x`` (no manifold
    equation of the paper read), not from a reaching law."""
    return m.kind == "relay" and not m.reaching and m.manifold in (None, {"kind": "static", "c": ["1"]})


def ode_models(sc, models):
    """The models of the loop the equations give (:func:`read_loop`), one per switch (the law's
    relay, and those its printed describing functions give), in place of ``models`` when these
    were read from printed transfer functions only (or none were read), or are relays on the
    plant's state where the paper switches on another linear form of it (``\\sigma = \\dot\\theta
    + c\\theta``, which :mod:`.models` does not read); else ``models``."""
    from ...loops.models import resolvent_tf
    from . import printed as P
    from .models import _KEYWORDS, Model, _latex, _names_in, _switch_line

    from_equations = [m for m in models if not m.printed_at]
    if not all(_on_the_state(m) for m in from_equations):
        return models
    loop = read_loop(sc)
    if loop is None or (from_equations and loop.row[0] == 1 and not any(loop.row[1:])):
        return models  # no such loop, or the one read already (the relay on the state itself)
    mats = matrices(loop)
    if mats is None:
        return models
    text = {k: [[_latex(e) for e in M.row(i)] for i in range(M.rows)] for k, M in mats.items()}
    tf = resolvent_tf(mats["A"], mats["B"], mats["C"], S)
    tf_latex = _latex(tf)
    if not tf_latex or any(e == "" for M in text.values() for row in M for e in row):
        return models
    sources = [f"{role}, line {it.line}: ${it.latex}$" for role, it in loop.items.items()]
    law = sources.pop()
    laws = [("relay", {}, loop.gain, law)]
    laws += P.describing_function_laws(sc, laws)
    out = []
    for kind, keys, gain, source in laws:
        m = Model(name=kind, kind=kind, form="loop", loop_tf=tf, nonlin={"kind": kind, **keys, "amplitude": gain},
                  tf_latex=tf_latex, gain=gain, keywords=_KEYWORDS.get(kind, ()), switch_at=_switch_line(source),
                  sources=sources + [source], matrices=text, signals=signals(loop, sp.degree(sp.fraction(sp.cancel(loop.plant))[1], S)),
                  defines={(it.line, it.latex): role for role, it in loop.items.items()})
        m.params = {str(x) for x in tf.free_symbols} | _names_in(keys.values()) | _names_in([gain])
        out.append(m)
    return out
