"""Parts of a drafted transfer function: ``\\Im\\{G(i\\omega_p)\\} = F(\\omega_p) = 0``, a
frequency response as a formula and at a frequency a claim derives."""

from __future__ import annotations

import sympy as sp

from .common import _FIXED_FREQ, Claim, _plain, _sym


def part_head(ch):
    """``(G(i w), w)`` of a chain headed by ``\\Re``, ``\\Im`` or ``|.|`` of one function at
    ``i w`` whose other sides apply no function, else None."""
    head = ch.parts[0]
    if not isinstance(head, (sp.re, sp.im, sp.Abs)) or not isinstance(head.args[0], sp.Function):
        return None
    g = head.args[0]
    if len(g.args) != 1 or any(p.atoms(sp.Function) for p in ch.parts[1:]):
        return None
    w = g.args[0] / (sp.I if g.args[0].has(sp.I) else _sym("i"))
    return (g, w) if isinstance(w, sp.Symbol) else None


def add_response(out, it, at, keys, why, w):
    """The ``frequency_response`` claim; at a marked frequency (``\\omega_p``) it waits for a
    claim that derives it (:func:`settle_pending`)."""
    c = out.add(Claim("frequency-response", "frequency_response", at, why, keys, it.line))
    if _FIXED_FREQ.match(str(w)) or "_" in str(w):
        c.pending = str(w)
    return True


def frequency_response(sc, models, it, ch, at, out):
    """``\\Im\\{G(i\\omega_p)\\} = F(\\omega_p) = 0``: a part of a drafted transfer function, as a
    formula and then as its value at a frequency a claim derives (checked when every claim is
    matched: the frequency may be derived further on)."""
    if len(ch.parts) < 3 or ch.relations != ["="] * (len(ch.parts) - 1) or not _plain(ch.parts):
        return None
    found = part_head(ch)
    if found is None or type(found[0]).__name__ not in out.functions:
        return None
    w, name = found[1], type(found[0]).__name__
    tf = next(c for c in out.claims if c.id == out.functions[name])
    keys = {"model": tf.keys["model"], "input": tf.keys["input"]}
    if "output" in tf.keys:
        keys["output"] = tf.keys["output"]
    return add_response(out, it, at, keys, f"a part of {name} (claim {tf.id}) as a formula in {w}, then its value "
                        "there", w)


def settle_pending(out):
    """Take out the frequency responses at a frequency no claim derives."""
    for c in [c for c in out.claims if c.pending]:
        if c.pending not in out.defined:
            out.claims.remove(c)
            out.notes.append((c.line, c.id, f"a frequency response at {c.pending}, which no claim derives"))
