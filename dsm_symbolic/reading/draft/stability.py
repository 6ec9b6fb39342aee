"""Stability claims of a dynamic sliding manifold: a printed condition that is the Routh-Hurwitz
condition of the manifold's filter (``f < 0``) or of the motion on the manifold
(``f - g l^{-1} h < 0``), in a sentence about stability, and the printed motion on the
manifold itself (``\\dot z = (f - g l^{-1} h) z``)."""

from __future__ import annotations

import sympy as sp

from . import scan as SC
from .common import Claim, _names_of


def _roots(m):
    """The one pole of each first-order polynomial of a dynamic manifold's model."""
    f, g, h, l = (m.manifold[k] for k in "fghl")
    return {"manifold": f, "sliding": f - g * h / l}


def hurwitz_claim(sc, models, it, ch, at, out):
    """``e < 0`` (or ``0 > e``) with ``e`` one of the poles, after the word *stable*."""
    if at is None or len(ch.parts) != 2 or ch.relations[0] not in ("<", ">"):
        return False
    lhs, rhs = ch.parts
    if not isinstance(lhs, sp.Expr) or not isinstance(rhs, sp.Expr):
        return False
    e = lhs if (ch.relations[0] == "<" and rhs == 0) else (rhs if ch.relations[0] == ">" and lhs == 0 else None)
    if e is None or "stab" not in SC.prose_before(sc.doc, it.offset, words=25).lower():
        return False
    for m in models:
        if not m.manifold or m.manifold.get("kind") != "dynamic":
            continue
        for poly, root in _roots(m).items():
            if sp.cancel(e - root) == 0:
                c = out.add(Claim(f"hurwitz-{poly}", "hurwitz", at, f"the stability condition of the {poly} "
                                  f"polynomial of model {m.name} (its pole is {sp.sstr(root)})",
                                  {"model": m.name, "polynomial": poly}, it.line))
                c.names |= _names_of(ch)
                return True
    return False


def sliding_claim(sc, models, it, ch, at, out):
    """``\\dot z = c z`` for the state ``z`` of a dynamic manifold: its motion on the manifold."""
    if at is None or ch.relations != ["="] or len(ch.parts) != 2:
        return False
    lhs, rhs = ch.parts
    for m in models:
        if not m.manifold or m.manifold.get("kind") != "dynamic":
            continue
        z = sp.Symbol(m.manifold["state"])
        if lhs != sp.Symbol(m.manifold["state"] + "dot") or not isinstance(rhs, sp.Expr):
            continue
        c = sp.cancel(rhs / z)
        if c.has(z) or c.has(sp.Symbol(m.name)) or any(str(x) in ("x", "u") for x in c.free_symbols):
            continue
        claim = out.add(Claim("sliding-dynamics", "sliding_dynamics", at, f"the motion of {z} on the manifold of "
                              f"model {m.name}", {"model": m.name, "state": str(z)}, it.line))
        claim.names |= _names_of(ch) | {str(z)}
        return True
    return False


def hurwitz_polynomials(sc, models, out):
    """``such that $P(s)$ is a Hurwitz polynomial``: the printed polynomial against the loop's, for
    a model whose transfer function a drafted claim has already matched to the paper's."""
    import re

    S = sp.Symbol("s")
    checked = {c.keys.get("model") for c in out.claims if c.kind == "transfer_function"}
    for off, text, e in sc.inline_exprs:
        after = sc.doc.clean[off + len(text):off + len(text) + 80]
        if not re.search(r"\bHurwitz\b", after) or not e.is_polynomial(S) or sp.degree(e, S) < 2:
            continue
        names = {str(x) for x in e.free_symbols} - {"s"}
        expanded = {str(x) for x in _expand(e, out).free_symbols} - {"s"}
        fits = [m for m in models if m.name in checked and expanded <= m.params and expanded]
        if len(fits) != 1:
            out.notes.append((sc.line_of(off), text, "called Hurwitz, but no checked model (or several) fits it"))
            continue
        it = type("Item", (), {"offset": off, "latex": text, "line": sc.line_of(off)})
        from .common import _inline_at

        at = _inline_at(sc, it)
        if at is None:
            continue
        c = out.add(Claim("hurwitz-polynomial", "hurwitz", at, f"called a Hurwitz polynomial: against the "
                          f"characteristic polynomial of model {fits[0].name}", {"model": fits[0].name}, it.line))
        c.names |= names


def _expand(e, out):
    return e.subs({sp.Symbol(n): v for _, n, v in out.definitions if isinstance(v, sp.Expr)})
