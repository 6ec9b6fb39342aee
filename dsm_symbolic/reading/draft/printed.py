"""What a paper prints of its loop beyond the loop's equations: a switch's describing function,
and the linear part as a transfer function closed through the switch by an HB equation.

* ``N_h(A) = \\frac{4M}{\\pi A}(\\sqrt{1 - b^2/A^2} - i b/A)``: the relay with hysteresis of a
  relay law's amplitude ``M`` and one more name ``b`` (the switch stated in words, its law in
  the describing function).  A paper whose loop is a printed transfer function alone states no
  law either: then a describing function in its own names is the switch, the hysteretic relay's
  of two names (amplitude and hysteresis told apart by the formula) or the ideal relay's
  ``4M/(\\pi A)`` of one.
* ``P(s) = ...`` with an HB equation ``1 + N(A) P(i\\omega) = 0`` (or ``P(i\\omega) = -1/N(A)``,
  ``P = -G_sw``; ``G(i\\omega) = 1/N(A)``, ``G = G_sw``): the linear part the switch sees, so the
  loop is this transfer function in the model file's ``[loop]`` form.  The HB equation fixes the
  sign; without one the printed transfer function is no loop (a sign misread would refute every
  HB claim of the draft).

Each is drafted only from what the paper prints, and says where it came from.
"""

from __future__ import annotations

from functools import lru_cache
from itertools import permutations

import sympy as sp

from ...analysis.hb import derive as hb
from .common import _balance_form

_I = sp.Symbol("i")


def _printed_dfs(sc):
    """``(item, a, rhs)`` of every display ``N...(a) = rhs`` (``i`` read as the imaginary unit)."""
    for it in sc.paper.items:
        ch = it.chain
        if ch is None or ch.relations != ["="] or len(ch.parts) != 2:
            continue
        lhs, rhs = ch.parts
        if not isinstance(lhs, sp.Function) or not type(lhs).__name__.startswith("N") or len(lhs.args) != 1 \
                or not isinstance(lhs.args[0], sp.Symbol) or not isinstance(rhs, sp.Expr):
            continue
        yield it, lhs.args[0], rhs.subs(_I, sp.I)


def describing_function_laws(sc, laws, own=False):
    """The switches the paper's printed describing functions give, as ``(kind, keys, gain,
    source)`` laws: a relay law's (``laws``) with hysteresis; with ``own`` and no law read, a
    describing function in its own names (module docstring)."""
    gains = [g for k, _, g, _ in laws if k == "relay" and g is not None]
    out = []
    for it, a, rhs in _printed_dfs(sc):
        for g in gains:
            for b in sorted(rhs.free_symbols - g.free_symbols - {a}, key=str):
                if any(k == "relay_hysteresis" and v.get("hysteresis") == b for k, v, _, _ in laws + out):
                    continue
                if _same_function(rhs, hb.hysteresis_relay_describing_function(a, g, b), a, b):
                    out.append(_hysteresis_law(it, g, b))
                elif not any(k == "dead_zone_relay" and v.get("dead_zone") == b for k, v, _, _ in laws + out) \
                        and _same_function(rhs, g * _dead_zone(a, b), a, b):
                    out.append(_dead_zone_law(it, g, b))
        if own and not laws:
            out += _own_switch(it, a, rhs)
    return out


@lru_cache(maxsize=1)
def _unit_dead_zone():
    from ...analysis.describing.relays import dead_zone_describing_function

    a, d = sp.Symbol("a", positive=True), sp.Symbol("d", positive=True)
    return a, d, dead_zone_describing_function(a, d)


def _dead_zone(a, b):
    """The describing function of the unit relay with dead zone ``b`` at the amplitude ``a``
    (the library's derivation, :mod:`dsm_symbolic.analysis.describing.relays`)."""
    ua, ud, n = _unit_dead_zone()
    return n.xreplace({ua: a, ud: b})


def _dead_zone_law(it, g, b):
    return ("dead_zone_relay", {"dead_zone": b}, g,
            f"describing function, line {it.line}: ${it.latex}$ (a relay of amplitude {g} with the dead zone {b})")


def _hysteresis_law(it, g, b):
    return ("relay_hysteresis", {"hysteresis": b}, g,
            f"describing function, line {it.line}: ${it.latex}$ (a relay of amplitude {g} with hysteresis {b})")


def _own_switch(it, a, rhs):
    """The one switch whose describing function ``rhs`` is, in its own names: ``[law]`` or ``[]``
    (none, or several readings)."""
    names = sorted(rhs.free_symbols - {a}, key=str)
    found = []
    if len(names) == 2:
        found = [_hysteresis_law(it, g, b) for g, b in permutations(names)
                 if _same_function(rhs, hb.hysteresis_relay_describing_function(a, g, b), a, b)] + \
            [_dead_zone_law(it, g, b) for g, b in permutations(names) if _same_function(rhs, g * _dead_zone(a, b), a, b)]
    elif len(names) == 1 and _same_function(rhs, hb.relay_describing_function(a, names[0]), a, sp.Dummy()):
        found = [("relay", {}, names[0], f"describing function, line {it.line}: ${it.latex}$ (the ideal relay "
                                         f"of amplitude {names[0]})")]
    return found if len(found) == 1 else []


def _same_function(e1, e2, a, b):
    """Are two expressions in the amplitude ``a > b > 0`` (and positive parameters) equal?  Read
    at three points, to 30 digits."""
    names = sorted((e1.free_symbols | e2.free_symbols) - {a, b}, key=str)
    for k, (av, bv) in enumerate([(sp.Rational(7, 3), sp.Rational(1, 2)), (sp.Rational(11, 5), sp.Rational(3, 2)),
                                  (sp.Rational(13, 4), sp.Rational(2, 7))]):
        point = {a: av, b: bv, **{x: sp.Rational(3 + 2 * j + k, 5 + j) for j, x in enumerate(names)}}
        try:
            d = sp.N(e1.subs(point) - e2.subs(point), 30)
        except (TypeError, ValueError, ArithmeticError):
            return False
        if not d.is_number or abs(complex(d)) > 1e-20:
            return False
    return True


def printed_loop(sc, printed_tf):
    """``(item, name, loop, hb item)``: the printed transfer function ``name`` (``printed_tf``:
    ``(item, name, expr)``) that an HB equation closes through a describing function, and the
    loop in the model file's ``[loop]`` form (``P = -G_sw``: the printed one, or its negative
    where the HB equation is ``G(i w) = 1/N``); ``None`` unless exactly one printed transfer
    function is closed so."""
    printed = {name: (it, e) for it, name, e in printed_tf}
    found = {}
    for hb_it in sc.paper.items:
        ch = hb_it.chain
        if ch is None or ch.relations != ["="] or len(ch.parts) != 2 or not all(isinstance(p, sp.Expr) for p in ch.parts):
            continue
        lhs, rhs = _balance_form(*ch.parts)
        if isinstance(rhs, sp.Function) and not isinstance(lhs, sp.Function):
            lhs, rhs = rhs, lhs
        if not isinstance(lhs, sp.Function) or type(lhs).__name__ not in printed or len(lhs.args) != 1 \
                or not (lhs.args[0].has(_I) or lhs.args[0].has(sp.I)):
            continue
        ns = [f for f in rhs.atoms(sp.Function) if type(f).__name__.startswith("N")]
        sign = sp.cancel(rhs * ns[0]) if len(ns) == 1 else None
        if sign in (1, -1):
            name = type(lhs).__name__
            it, e = printed[name]
            found.setdefault(name, (it, name, sp.cancel(-sign * e), hb_it))
    return next(iter(found.values())) if len(found) == 1 else None
