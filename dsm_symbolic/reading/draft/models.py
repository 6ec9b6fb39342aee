"""The loops a paper describes, recognised from its equations.

* the plant: ``\\dot x = y`` (an integrator of the actuator's output ``y``);
* the actuator: a linear differential equation in ``y`` driven by ``u``
  (``\\tau\\dot\\xi = -\\xi + u``, ``\\mu^2\\ddot v + 2\\mu\\dot v + v = u``: ``d/dt`` read as
  ``s``), or an inline transfer function near the word *actuator* (``$1/(\\tau s + 1)^3$``);
* the control law: ``u = -K\\sign(\\sigma)`` (relay), ``u = -k_1|\\sigma|^{1/2}\\sign\\sigma + w``
  with ``\\dot w = -k_2\\sign\\sigma`` (super-twisting), ``u = -K h_b(\\sigma)`` in a paper
  about hysteresis (relay with hysteresis ``b``);
* the printed transfer functions ``G(s) = ...``: the loop is written in the form (``[smc]`` with
  the gain inside, or ``[loop]`` with the gain as the switch's amplitude) in which the printed
  one is the loop's; a printed one equal to neither leaves that choice to the reader.

A model is proposed only from equations the paper prints; each records where it came from.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import sympy as sp

from ...errors import ParseError
from ..latex.convert import parse_chain
from . import printed as P
from ...verdicts.lint import reader as R

S = sp.Symbol("s")


@dataclass
class Model:
    name: str
    kind: str                 # nonlinearity kind
    form: str                 # "smc" or "loop"
    loop_tf: sp.Expr          # plant * actuator (no gain)
    nonlin: dict              # the nonlinearity table (kind included)
    smc: dict = field(default_factory=dict)
    tf_latex: str = ""
    sources: list = field(default_factory=list)   # "line N: ..." of what it was read from
    params: set = field(default_factory=set)      # names of its parameters
    gain: sp.Expr = None
    keywords: tuple = ()
    manifold: dict = None     # the [smc] manifold table ({"kind": "static", ...} or dynamic f, g, h, l)
    suffix: str = ""          # the manifold's subscript (sigma_S: "S"), "" for sigma itself
    reaching: bool = False    # the switch came from a reaching law (the control law is derived)
    printed_at: int = 0       # the line of the printed transfer function the loop is read from (0: equations)
    delay: str = ""           # the input delay's symbol (``e^{-\\theta s}`` of the printed loop), "" for none
    hb_at: int = 0            # the line of the HB equation that fixed the printed loop's sign (0: none)
    switch_at: int = 0        # the line of the printed describing function the switch was read from (0: a law)
    matrices: dict = None     # a [loop] given by A, B, C, C_x (:mod:`.odes`), else None
    signals: dict = None      # the paper's names of its states and signals (a hint; :mod:`.odes`)
    defines: dict = field(default_factory=dict)   # (line, latex) -> role of each equation it was read from


@dataclass
class Loop:
    """What the paper says of its loop, before models are formed."""

    plant_state: str = ""
    actuator_out: str = ""
    plant: sp.Expr = None                             # the plant's transfer function (None: 1/s)
    actuator: sp.Expr = None
    actuator_latex: str = ""
    laws: list = field(default_factory=list)          # (kind, dict, gain expr, source)
    printed_tf: list = field(default_factory=list)    # (item, name, expr)
    outputs: dict = field(default_factory=dict)       # y -> state: the actuator's output equation u = xi_1
    manifolds: list = field(default_factory=list)     # (suffix, table, source)
    flows: dict = field(default_factory=dict)         # zdot = f z + g x: state -> (item, rhs)
    laplace: str = "s"                                # the paper's Laplace letter (read as s, :mod:`.scan`)
    sources: list = field(default_factory=list)
    notes: list = field(default_factory=list)         # what could not be placed
    unread_laws: list = field(default_factory=list)   # control laws printed but not read (twisting, ...)
    printed_loop: tuple = None                        # (item, name, loop, HB item): :func:`.printed.printed_loop`


def _sym(name):
    return sp.Symbol(name)


def _read(text):
    try:
        return parse_chain(text, symbols=R._PlainNames())
    except ParseError:
        return None


def recognise(sc) -> tuple[list, list]:
    """``(models, notes)`` for a scanned paper (:mod:`.scan`)."""
    lp = Loop(laplace=sc.laplace)
    for it in sc.paper.items:
        ch = it.chain
        if ch is None or ch.relations != ["="] or len(ch.parts) != 2:
            continue
        lhs, rhs = ch.parts
        _plant(lp, it, lhs, rhs)
        _plant_ode(lp, sc, it, lhs, rhs)
        _law(lp, sc, it, lhs, rhs)
        _printed_tf(lp, it, ch, lhs, rhs)
        _notes_of_states(lp, it, lhs, rhs)
    for it in sc.paper.items if not lp.plant_state else ():
        ch = it.chain
        if ch is not None and ch.relations == ["="] and len(ch.parts) == 2:
            _plant_ode(lp, sc, it, *ch.parts, sliding=True)
    for it in sc.paper.items:
        ch = it.chain
        if ch is not None and ch.relations == ["="] and len(ch.parts) == 2 and lp.actuator_out:
            _actuator_ode(lp, it, *ch.parts)
            _actuator_state_space(lp, it, *ch.parts)
    _manifolds(lp, sc)
    lp.laws += P.describing_function_laws(sc, lp.laws, own=not lp.plant_state)
    if lp.actuator is None:
        _actuator_inline(lp, sc)
    if not lp.plant_state:
        lp.printed_loop = P.printed_loop(sc, lp.printed_tf)
    return _models(lp), lp.notes


def _plant(lp, it, lhs, rhs):
    if lp.plant_state or not isinstance(lhs, sp.Symbol) or not isinstance(rhs, sp.Symbol):
        return
    name = str(lhs)
    if name.endswith("dot") and not name.endswith("ddot") and not str(rhs).endswith("dot") \
            and not name.startswith(("sigma", "z")):
        lp.plant_state, lp.actuator_out = name[:-3], str(rhs)
        lp.sources.append(f"plant, line {it.line}: ${it.latex}$")


def _dots(y):
    """The reader's names of ``y``'s first and second derivatives (``\\dot u_a`` is ``udot_a``)."""
    base, sep, sub = y.partition("_")
    return (y + "dot", base + "dot" + sep + sub), (y + "ddot", base + "ddot" + sep + sub)


def _transfer(e, y, u):
    """``Y/U`` of the linear equation ``e = 0`` in ``y``, its derivatives and ``u`` (``d/dt`` read
    as ``s``), or None when ``e`` is not such an equation."""
    Y, U = sp.Symbol("Y__"), sp.Symbol("U__")
    (d1, d1b), (d2, d2b) = _dots(y)
    sub = {_sym(d2): S**2 * Y, _sym(d2b): S**2 * Y, _sym(d1): S * Y, _sym(d1b): S * Y, _sym(y): Y, _sym(u): U}
    e = sp.expand(e).subs(sub)
    if any("dot" in str(x) for x in e.free_symbols):
        return None
    if not e.is_polynomial(Y, U) or sp.degree(e, Y) != 1 or sp.degree(e, U) != 1 or e.coeff(Y).has(U):
        return None
    if sp.expand(e - e.coeff(Y) * Y - e.coeff(U) * U) != 0:
        return None
    tf = sp.cancel(-e.coeff(U) / e.coeff(Y))
    return tf if tf.has(S) and tf.is_rational_function(S) else None


def _plant_ode(lp, sc, it, lhs, rhs, sliding=False):
    """``T\\ddot x + \\dot x = k u_a``: a linear equation of the state ``x`` driven by the output of
    another linear equation that the control ``u`` drives (the actuator's).  With ``sliding``
    (a second pass, when no other plant was read) the state may be the sliding variable itself,
    ``\\dot\\sigma = b u_a``: a loop that switches on the plant's output."""
    if lp.plant_state or not isinstance(lhs, sp.Expr) or not isinstance(rhs, sp.Expr):
        return
    e = lhs - rhs
    names = {str(x) for x in e.free_symbols}
    states = {n[:-3] if n.endswith("dot") and not n.endswith("ddot") else n[:-4] for n in names if n.endswith("dot")}
    if len(states) != 1 or "u" in names:
        return
    (x,) = states
    if x.startswith(("sigma", "z")) and not (sliding and x == "sigma"):
        return
    for y in sorted(names - {x, x + "dot", x + "ddot"}):
        if not _drives(sc, y):
            continue
        tf = _transfer(e, x, y)
        if tf is not None:
            lp.plant_state, lp.actuator_out, lp.plant = x, y, tf
            lp.sources.append(f"plant, line {it.line}: ${it.latex}$")
            return


def _drives(sc, y):
    """Does some equation of the paper make ``y`` the output of a linear equation driven by ``u``?"""
    for it in sc.paper.items:
        ch = it.chain
        if ch is None or ch.relations != ["="] or len(ch.parts) != 2 or not isinstance(ch.parts[0], sp.Expr) \
                or not isinstance(ch.parts[1], sp.Expr):
            continue
        e = ch.parts[0] - ch.parts[1]
        if _sym("u") in e.free_symbols and _transfer(e, y, "u") is not None:
            return True
    return False


def _law(lp, sc, it, lhs, rhs):
    if not isinstance(rhs, sp.Expr):
        return
    if isinstance(lhs, sp.Symbol) and str(lhs).startswith("sigma") and str(lhs).endswith("dot"):
        sig = _sym(str(lhs)[:-3])
        gain = sp.simplify(-rhs / sp.sign(sig)) if rhs.atoms(sp.sign) == {sp.sign(sig)} else None
        if gain is not None and gain.free_symbols and not gain.has(sig) and not any(k == "reaching" for k, *_ in lp.laws):
            lp.laws.insert(0, ("reaching", {}, gain, f"reaching law, line {it.line}: ${it.latex}$"))
        return
    if lhs != _sym("u"):
        return
    signs = rhs.atoms(sp.sign)
    if len(signs) > 1:
        _unread_law(lp, it, signs)
        return
    sig = next(iter(signs)).args[0] if len(signs) == 1 else _sym("sigma")
    if not (isinstance(sig, sp.Symbol) and (str(sig).startswith("sigma") or str(sig) == lp.plant_state)):
        return  # the switch acts on a sliding variable, or on the plant's state itself
    if signs == {sp.sign(sig)}:
        rest = sp.expand(rhs)
        root = [t for t in sp.Add.make_args(rest) if t.has(sp.Abs)]
        if root:
            k1 = sp.simplify(-root[0] / (sp.sqrt(sp.Abs(sig)) * sp.sign(sig)))
            others = [t for t in sp.Add.make_args(rest) if not t.has(sig)]
            if k1.free_symbols and not k1.has(sig) and len(others) == 1 and isinstance(others[0], sp.Symbol):
                k2 = _integral_gain(sc, str(others[0]))
                if k2 is not None:
                    lp.laws.append(("super_twisting", {"k1": k1, "k2": k2}, None,
                                    f"control law, line {it.line}: ${it.latex}$"))
            return
        gain = sp.simplify(-rhs / sp.sign(sig))
        if gain.free_symbols and not gain.has(sig) and not gain.atoms(sp.Symbol) & {_sym("z"), _sym("x")}:
            lp.laws.append(("relay", {}, gain, f"control law, line {it.line}: ${it.latex}$"))
        return
    m = re.search(r"u\s*=\s*-\s*([A-Za-z])\s*(?:\\[,;!]\s*)?h_\{?([A-Za-z])\}?\s*\(\s*\\sigma\s*\)", it.latex)
    if m and re.search(r"hyster", sc.doc.clean, re.I):
        lp.laws.append(("relay_hysteresis", {"hysteresis": _sym(m.group(2))}, _sym(m.group(1)),
                        f"control law, line {it.line}: ${it.latex}$ (a switch with hysteresis {m.group(2)})"))


def _unread_law(lp, it, signs):
    """A control law switching on several signals (``u = -\\alpha\\sign(y) - \\beta\\sign(\\dot
    y)``, the twisting law): no switch the draft knows, so no model is built from it; it is
    listed, and every model built from another law of the paper says so."""
    on = ", ".join(sorted(f"sign({sp.sstr(x.args[0])})" for x in signs))
    lp.unread_laws.append(f"line {it.line}")
    lp.notes.append((it.line, it.latex, f"a control law switching on several signals ({on}), which the draft "
                     "does not read (the twisting law, for one): no model is built from it"))


def _integral_gain(sc, w):
    sig = _sym("sigma")
    for it in sc.paper.items:
        ch = it.chain
        if ch is None or len(ch.parts) != 2 or ch.parts[0] != _sym(w + "dot"):
            continue
        k2 = sp.simplify(-ch.parts[1] / sp.sign(sig))
        if k2.free_symbols and not k2.has(sig):
            return k2
    return None


def _notes_of_states(lp, it, lhs, rhs):
    """``u = \\xi_1`` (the actuator's output), ``\\dot z = f z + g x`` (a manifold's filter)."""
    if isinstance(lhs, sp.Symbol) and isinstance(rhs, sp.Symbol) and not str(lhs).endswith("dot"):
        lp.outputs.setdefault(str(lhs), str(rhs))
    if isinstance(lhs, sp.Symbol) and str(lhs).endswith("dot") and isinstance(rhs, sp.Expr):
        lp.flows.setdefault(str(lhs)[:-3], (it, rhs))


def _actuator_state_space(lp, it, lhs, rhs):
    """``\\dot\\xi = A\\xi + B u_a`` printed as a column of derivatives: the transfer function from
    its one input to the state that drives the plant (``u = \\xi_1``)."""
    if lp.actuator is not None or not isinstance(lhs, sp.MatrixBase) or lhs.shape[1] != 1:
        return
    names = [str(x) for x in lhs]
    if not all(isinstance(x, sp.Symbol) and n.endswith("dot") for x, n in zip(lhs, names)):
        return
    states = [_sym(n[:-3]) for n in names]
    out = lp.outputs.get(lp.actuator_out, lp.actuator_out)
    if _sym(out) not in states:
        return
    inputs = set().union(*(e.free_symbols for e in rhs)) - set(states)
    ins = [x for x in inputs if str(x).startswith("u")]
    if len(ins) != 1:
        return
    X = [sp.Symbol(f"X{k}__") for k in range(len(states))]
    eqs = [S * X[k] - e.subs(dict(zip(states, X))).subs(ins[0], 1) for k, e in enumerate(rhs)]
    try:
        sol = sp.solve(eqs, X, dict=True)
    except Exception:
        return
    if len(sol) != 1:
        return
    tf = sp.cancel(sol[0][X[states.index(_sym(out))]])
    if tf.free_symbols - {S} and tf.is_rational_function(S) and tf != 0:
        lp.actuator, lp.actuator_latex = tf, _latex(tf)
        lp.sources.append(f"actuator, line {it.line}: the state equations with output {out}")


def _manifolds(lp, sc):
    """``\\sigma_S = x`` (static), ``\\sigma_D = h z + l x`` with ``\\dot z = f z + g x`` (dynamic)."""
    x = _sym(lp.plant_state) if lp.plant_state else None
    seen = set()
    for it in sc.paper.items:
        ch = it.chain
        if x is None or ch is None or ch.relations != ["="] or len(ch.parts) != 2:
            continue
        lhs, rhs = ch.parts
        if not isinstance(lhs, sp.Symbol) or not str(lhs).startswith("sigma") or "hat" in str(lhs) \
                or str(lhs).endswith("dot") or not isinstance(rhs, sp.Expr) or str(lhs) in seen:
            continue
        suffix = str(lhs)[len("sigma"):].lstrip("_")
        if rhs == x:
            seen.add(str(lhs))
            lp.manifolds.append((suffix, {"kind": "static", "c": ["1"]}, f"manifold, line {it.line}: ${it.latex}$"))
            continue
        dyn = _dynamic(lp, rhs, x)
        if dyn is not None:
            seen.add(str(lhs))
            lp.manifolds.append((suffix, dyn, f"manifold, line {it.line}: ${it.latex}$ with "
                                              f"${lp.flows[dyn['state']][0].latex}$"))


def _dynamic(lp, rhs, x):
    for z, (it, flow) in lp.flows.items():
        zs = _sym(z)
        if z == lp.plant_state or not rhs.has(zs) or not flow.has(zs):
            continue
        p = sp.Poly(sp.expand(rhs), zs, x) if rhs.is_polynomial(zs, x) else None
        q = sp.Poly(sp.expand(flow), zs, x) if flow.is_polynomial(zs, x) else None
        if p is None or q is None or p.total_degree() != 1 or q.total_degree() != 1:
            continue
        h, l = p.coeff_monomial(zs), p.coeff_monomial(x)
        f, g = q.coeff_monomial(zs), q.coeff_monomial(x)
        if p.coeff_monomial(1) != 0 or q.coeff_monomial(1) != 0 or 0 in (h, l, f, g):
            continue
        return {"kind": "dynamic", "f": f, "g": g, "h": h, "l": l, "state": z}
    return None


def _printed_tf(lp, it, ch, lhs, rhs):
    if it.kind != "display" or not isinstance(lhs, sp.Function) or lhs.args != (S,):
        return
    if not isinstance(rhs, sp.Expr) or not rhs.has(S) or rhs.atoms(sp.Function):
        return
    lp.printed_tf.append((it, type(lhs).__name__, rhs))


def printed_tfs(sc):
    """``[(item, name, expr)]``: every transfer function the paper prints in a display."""
    lp = Loop()
    for it in sc.paper.items:
        ch = it.chain
        if ch is not None and ch.relations == ["="] and len(ch.parts) == 2:
            _printed_tf(lp, it, ch, *ch.parts)
    return lp.printed_tf


def _actuator_ode(lp, it, lhs, rhs):
    if lp.actuator is not None or not isinstance(lhs, sp.Expr) or not isinstance(rhs, sp.Expr):
        return
    e = lhs - rhs
    names = {str(x) for x in e.free_symbols}
    if "u" not in names or not (set(sum(_dots(lp.actuator_out), ())) & names):
        return
    tf = _transfer(e, lp.actuator_out, "u")
    if tf is None:
        return
    lp.actuator, lp.actuator_latex = tf, _latex(tf)
    lp.sources.append(f"actuator, line {it.line}: ${it.latex}$")


def _actuator_inline(lp, sc):
    for off, text, e in sc.inline_exprs:
        if not e.has(S) or e.atoms(sp.Function) or not e.is_rational_function(S):
            continue
        before = sc.doc.clean[max(0, off - 300):off].lower()
        if "actuator" in before or "transfer function" in before:
            lp.actuator, lp.actuator_latex = e, text
            lp.sources.append(f"actuator, line {sc.line_of(off)}: ${text}$")
            return


def _latex(e):
    """LaTeX for a derived expression that the reader reads back as the same expression."""
    text = sp.latex(e)
    back = _read(text)
    if back is None or back.relations or sp.cancel(back.parts[0] - e) != 0:
        return ""
    return text


_KEYWORDS = {"relay": ("smc", "relay", "first-order"), "super_twisting": ("sta", "st", "super"),
             "relay_hysteresis": ("hyst",)}
_MANIFOLD_WORDS = {"static": ("ssm", "static"), "dynamic": ("dsm", "dynamic")}


def feedback_tf(m, output="sigma"):
    """The loop's transfer function to ``output`` (``sigma`` or ``x``) in the feedback form
    (``P = -G_sw``): for ``[smc]`` the reaching law's control solved through the manifold."""
    if m.form == "loop":
        return m.loop_tf if output == "sigma" else None
    K = m.gain
    if m.manifold is None or m.manifold["kind"] == "static":
        return sp.cancel(K * m.loop_tf)
    f, g, h, l = (m.manifold[k] for k in "fghl")
    pa = m.loop_tf
    x_n = -pa * K / (l + pa * h * g * S / (S - f))   # x over the switch's output
    if output == "x":
        return sp.cancel(-x_n)
    return sp.cancel(-(h * g / (S - f) + l) * x_n)


def _models(lp):
    if not lp.laws:
        return []
    plant = (lp.plant if lp.plant is not None else sp.Integer(1) / S) if lp.plant_state else None
    if plant is None or lp.actuator is None or not lp.actuator_latex:
        if lp.plant_state:
            lp.notes.append("the actuator: no transfer function or linear equation of it was read")
        return _printed_only(lp)
    loop = sp.cancel(plant * lp.actuator)
    form = _form(lp, loop)
    manifolds = lp.manifolds or [("", {"kind": "static", "c": ["1"]}, "")]
    out = []
    for kind, keys, gain, source in _laws(lp):
        reaching = keys.pop("reaching", False) if isinstance(keys, dict) else False
        keys = dict(keys)
        per = manifolds if kind != "super_twisting" else manifolds[:1]
        for suffix, table, msource in per:
            name = kind if len(per) == 1 else f"{kind}_{table['kind']}"
            m = Model(name=name, kind=kind, form=form if kind != "super_twisting" else "loop", loop_tf=loop,
                      nonlin={"kind": kind, **keys}, sources=lp.sources + [source] + ([msource] if msource else [])
                      + [f"NOT READ: the control law at {w}, which switches on several signals; this model is "
                         f"built from the {source.split(':')[0].replace(', line', ' at line')} instead, which may not be the paper's loop"
                         for w in lp.unread_laws],
                      gain=gain, keywords=_KEYWORDS.get(kind, ()) + (_MANIFOLD_WORDS[table["kind"]] if len(per) > 1 else ()),
                      manifold=table, suffix=suffix, reaching=reaching, switch_at=_switch_line(source))
            if table["kind"] == "dynamic":
                m.form = "smc"
            elif m.form == "smc" and (_order(plant) > 1 or sp.cancel(plant * S - 1) != 0):
                # sigma = x of a plant with more states than x, or with a gain (b/s): the
                # manifold's c is over the model file's realization, which the draft cannot name;
                # the relay on x through the loop's transfer function is the same loop
                m.form = "loop"
            if m.form == "smc":
                man = {k: v for k, v in table.items() if k != "state"}
                m.smc = {"plant": _latex(plant) if lp.plant is not None else "\\frac{1}{s}", "actuator": lp.actuator_latex, "manifold": man, "K": gain}
            else:
                m.tf_latex = _latex(loop)
                if gain is not None:
                    m.nonlin["amplitude"] = gain
                if not m.tf_latex:
                    continue
            m.params = {str(x) for x in loop.free_symbols} | _names_in(keys.values()) | _names_in([gain]) \
                | _names_in(v for k, v in table.items() if k in "fghl")
            out.append(m)
    return out


def _switch_line(source):
    """The line of the printed describing function a switch law was read from (0: a law the
    paper prints as a law): :func:`.printed.describing_function_laws` names it in the source."""
    m = re.match(r"describing function, line (\d+):", source)
    return int(m.group(1)) if m else 0


def _names_in(values):
    return {str(x) for v in values for x in getattr(v, "free_symbols", ())}


def _laws(lp):
    """The switching laws, a control law that restates the reaching law's relay left out."""
    laws = []
    for law in lp.laws:
        kind, keys, gain, source = law
        if kind == "reaching":
            law = ("relay", dict(keys, reaching=True), gain, source)
        elif kind == "relay" and any(k == "reaching" and g == gain for k, _, g, _ in lp.laws):
            continue
        if law[0] == "relay" and any(k == "relay" and g == gain for k, _, g, _ in laws):
            continue
        laws.append(law)
    return laws


def _order(tf):
    """The number of states of a transfer function's realization (its denominator's degree)."""
    den = sp.fraction(sp.cancel(tf))[1]
    return sp.degree(den, S) if den.has(S) else 0


def _form(lp, loop):
    """``smc`` when a printed transfer function is the gain times the loop (up to its sign),
    ``loop`` when it is the loop itself (or there is none)."""
    gains = [g for k, _, g, _ in lp.laws if g is not None]
    for it, name, rhs in lp.printed_tf:
        if sp.cancel(rhs - loop) == 0 or sp.cancel(rhs + loop) == 0:
            return "loop"
        if any(sp.cancel(rhs - g * loop) == 0 or sp.cancel(rhs + g * loop) == 0 for g in gains):
            return "smc"
    return "smc" if gains else "loop"


def _printed_only(lp):
    """Without the loop's equations: a model only where an HB equation closes a printed transfer
    function through a switch the paper gives (:func:`_printed_models`); its transfer-function
    claim then restates the model, and says so."""
    models = _printed_models(lp) if lp.printed_loop is not None else []
    if not models and lp.printed_tf:
        it = lp.printed_tf[0][0]
        lp.notes.append(f"line {it.line}: ${it.latex}$ is a transfer function, but the loop's equations "
                        "(plant, actuator) were not read and no HB equation closes it through a switch the "
                        "paper gives, so no model is proposed")
    return models


def _printed_models(lp):
    """One ``[loop]`` model per switch law, its linear part the printed transfer function the HB
    equation closes (:func:`.printed.printed_loop`)."""
    it, name, loop, hb_it = lp.printed_loop
    # (in the paper's Laplace letter respelled s, which the model file reads)
    printed = re.sub(r"(?<![A-Za-z\\])" + re.escape(lp.laplace) + r"(?![A-Za-z])", "s", R.part_latex(it.chain, 1))
    rational, delay = split_delay(loop)
    if rational is None:
        lp.notes.append((it.line, it.latex, "a delay the model files do not take (e^(-theta s) of one "
                         "declared symbol theta is their [loop] delay): no model is proposed"))
        return []
    back = _read(printed)
    same = back is not None and not back.relations and sp.cancel(back.parts[0] - loop) == 0
    # as the paper prints it, where that is the loop (a delay is the model's key, not its tf)
    tf_latex = printed if same and not delay else _latex(rational)
    out = []
    for kind, keys, gain, source in _laws(lp):
        keys = {k: v for k, v in keys.items() if k != "reaching"}
        m = Model(name=kind, kind=kind, form="loop", loop_tf=loop, nonlin={"kind": kind, **keys},
                  tf_latex=tf_latex, gain=gain, keywords=_KEYWORDS.get(kind, ()), printed_at=it.line, delay=delay,
                  hb_at=hb_it.line, switch_at=_switch_line(source),
                  sources=[f"loop, line {it.line}: ${it.latex}$, the linear part the HB equation at line "
                           f"{hb_it.line} closes through the switch (no plant equations were read)", source])
        if gain is not None:
            m.nonlin["amplitude"] = gain
        m.params = {str(x) for x in loop.free_symbols} | _names_in(keys.values()) | _names_in([gain])
        if m.tf_latex:
            out.append(m)
    return out


def split_delay(loop):
    """``(rational part, delay name)`` of a loop ``R(s) e^{-theta s}`` (``""``: no delay), or
    ``(None, "")`` when its exponentials are not one input delay by a symbol.  A power of the
    name ``e`` in ``s`` (lint's reader keeps ``e`` a name) is the exponential."""
    e = sp.Symbol("e")
    loop = loop.replace(lambda x: isinstance(x, sp.Pow) and x.base == e and x.exp.has(S),
                        lambda x: sp.exp(x.exp))
    if not loop.has(sp.exp):
        return loop, ""
    exps = [f for f in sp.Mul.make_args(sp.powsimp(sp.factor(loop))) if isinstance(f, sp.exp)]
    theta = sp.cancel(-exps[0].args[0] / S) if len(exps) == 1 else None
    if not isinstance(theta, sp.Symbol):
        return None, ""
    rational = sp.cancel(loop / exps[0])
    return (rational, str(theta)) if not rational.has(sp.exp) else (None, "")
